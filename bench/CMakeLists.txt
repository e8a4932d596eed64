# Benchmarks are plain programs (not timed tests); their reports are in docs/benchmarks.md.

# Ping-pong round trip of MuscleState: the component runtime against raw Fast DDS,
# in one process and between two (the binary re-executes itself for the pong side).
add_executable(bench_runtime_latency runtime_latency.cpp)
target_link_libraries(bench_runtime_latency PRIVATE icosa::runtime CLI11::CLI11
                                                    nlohmann_json::nlohmann_json)
icosa_strict(bench_runtime_latency)
