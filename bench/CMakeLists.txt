# Benchmarks are plain programs (not timed tests); their reports are in docs/benchmarks.md.

# What every benchmark shares: its JSON report (when and where it ran), the --out check,
# medians and percentiles of measured series, and a child process of its own binary.
add_library(icosa_bench_support STATIC bench_support.cpp)
target_include_directories(icosa_bench_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icosa_bench_support PUBLIC nlohmann_json::nlohmann_json
                                          PRIVATE icosa::sim_config fmt::fmt Threads::Threads)
icosa_strict(icosa_bench_support)

# Ping-pong round trip of MuscleState: the component runtime against raw Fast DDS,
# in one process and between two (the binary re-executes itself for the pong side).
add_executable(bench_runtime_latency runtime_latency.cpp)
target_link_libraries(bench_runtime_latency PRIVATE icosa::components_runtime icosa::components_security icosa_bench_support CLI11::CLI11
                                                    nlohmann_json::nlohmann_json)
icosa_strict(bench_runtime_latency)

# Simulated robot-seconds per wall-second: our Simbody world against MuJoCo on the same model
# (capsule rods colliding with the ground, each other and other robots), on one thread and on
# all cores. MuJoCo (Debian libmujoco-dev 2.2) is a benchmark peer only.
# Its CMake package names a missing qhull include dir, so the library is linked directly.
find_library(MUJOCO_LIB mujoco)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(MUJOCO_LIB AND MUJOCO_INCLUDE_DIR)
  add_executable(bench_sim_speed sim_speed.cpp)
  target_include_directories(bench_sim_speed SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(bench_sim_speed PRIVATE icosa::sim_world icosa_bench_support CLI11::CLI11
                                                nlohmann_json::nlohmann_json fmt::fmt
                                                Threads::Threads ${MUJOCO_LIB})
  icosa_strict(bench_sim_speed)
else()
  message(STATUS "MuJoCo not found (libmujoco-dev): bench_sim_speed is not built")
endif()

# Agent-steps per second of rolling-robot POI learning: HELM + D against the flat learner.
add_executable(bench_coordination_speed coordination_speed.cpp)
target_link_libraries(bench_coordination_speed PRIVATE icosa::coordination_helm
                                                       icosa_bench_support CLI11::CLI11
                                                       nlohmann_json::nlohmann_json fmt::fmt)
icosa_strict(bench_coordination_speed)

# Distance of one fixed open-loop signal at cable damping 0, the preset's and twice it.
add_executable(bench_damping_study damping_study.cpp)
target_link_libraries(bench_damping_study PRIVATE icosa::sim_world CLI11::CLI11
                                                  nlohmann_json::nlohmann_json fmt::fmt)
icosa_strict(bench_damping_study)

# Episodes per wall-second of the open-loop learner's batched evaluator (issue 10).
add_executable(bench_learning_speed learning_speed.cpp)
target_link_libraries(bench_learning_speed PRIVATE icosa::coordination_locomotion icosa_bench_support
                                                   CLI11::CLI11 fmt::fmt)
target_compile_definitions(bench_learning_speed PRIVATE ICOSA_CLI="$<TARGET_FILE:icosa>"
                                                     ICOSA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(bench_learning_speed icosa)
icosa_strict(bench_learning_speed)

# Planning time per query on the mission map: RRTConnect (baseline) against RRT* (issue 12).
add_executable(bench_routing_speed routing_speed.cpp)
target_link_libraries(bench_routing_speed PRIVATE icosa::coordination_routing icosa_bench_support
                                                  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
icosa_strict(bench_routing_speed)

# Recorder throughput against a counting reader, and the player's timing error (issue 14).
add_executable(bench_recording recording.cpp)
target_link_libraries(bench_recording PRIVATE icosa::components_recorder icosa_bench_support CLI11::CLI11
                                              nlohmann_json::nlohmann_json fmt::fmt)
icosa_strict(bench_recording)

# Frames per second of the viewer page in headless Chromium: 24 robots against one (issue 14).
add_executable(bench_viewer_fps viewer_fps.cpp)
target_link_libraries(bench_viewer_fps PRIVATE icosa::components_recorder icosa_bench_support
                                               icosa_headless_chromium CLI11::CLI11 fmt::fmt)
target_compile_definitions(bench_viewer_fps PRIVATE ICOSA_CLI="$<TARGET_FILE:icosa>")
add_dependencies(bench_viewer_fps icosa)
icosa_strict(bench_viewer_fps)

# What sensing costs: world speed with the sensor models on and off, the estimator per robot
# update, 24 robots' sensing on one core (issue 24).
add_executable(bench_sensing_cost sensing_cost.cpp)
target_link_libraries(bench_sensing_cost PRIVATE icosa::components_sensing_headless
                                                 icosa_bench_support CLI11::CLI11 fmt::fmt)
icosa_strict(bench_sensing_cost)

# 24 robots' end_cap_sensors over real Fast DDS into a state_estimator component, one process
# pinned to one core, against publishing alone in the same run (issue 24).
add_executable(bench_sensing_dds sensing_dds.cpp)
target_link_libraries(bench_sensing_dds PRIVATE icosa::components icosa_bench_support CLI11::CLI11
                                                nlohmann_json::nlohmann_json fmt::fmt)
icosa_strict(bench_sensing_dds)
