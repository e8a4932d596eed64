# CLI tests: each binary runs the real `icosa` executable as a child process.
function(icosa_add_cli_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  # The rest (SERIAL, TIMEOUT, COST) as icosa_add_gtest takes it.
  icosa_add_gtest(${name} SOURCES ${ARG_SOURCES} LIBS nlohmann_json::nlohmann_json fmt::fmt
                  ${ARG_UNPARSED_ARGUMENTS})
  target_compile_definitions(${name} PRIVATE ICOSA_CLI="$<TARGET_FILE:icosa>"
                                             ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${name} icosa)
endfunction()

# User errors and --help: no DDS traffic needed.
icosa_add_cli_test(test_cli_errors SOURCES test_cli_errors.cpp)
# topic/node introspection against a running demo; run --duration.
icosa_add_cli_test(test_cli_introspection SOURCES test_cli_introspection.cpp COST 12)
# DDS Security: `icosa security init`, secured containers and tools, refused writers.
icosa_add_cli_test(test_cli_security SOURCES test_cli_security.cpp)
# `icosa topic types` and docs/runtime.md's topic table, both from topic_table.hpp.
icosa_add_cli_test(test_cli_topic_table SOURCES test_cli_topic_table.cpp)
# `icosa record`, `bag info` and `play` against a demo container; a recorder killed with SIGKILL.
icosa_add_cli_test(test_cli_bag SOURCES test_cli_bag.cpp)
# `icosa view` in headless Chromium while the POI mission runs: counters and a screenshot.
find_package(PNG REQUIRED)
icosa_add_cli_test(test_cli_view SOURCES test_cli_view.cpp COST 10)
target_link_libraries(test_cli_view PRIVATE icosa_headless_chromium PNG::PNG)
target_compile_definitions(test_cli_view PRIVATE ICOSA_SCREENSHOT="${CMAKE_BINARY_DIR}/viewer_screenshot.png")
# `icosa log` against a container whose components log.
icosa_add_cli_test(test_cli_log SOURCES test_cli_log.cpp)
# Looks at /dev/shm, so nothing else may run beside it.
icosa_add_cli_test(test_cli_shutdown SOURCES test_cli_shutdown.cpp SERIAL)
icosa_add_cli_test(test_cli_sim SOURCES test_cli_sim.cpp)
icosa_add_cli_test(test_cli_learn SOURCES test_cli_learn.cpp)
icosa_add_cli_test(test_cli_roll SOURCES test_cli_roll.cpp)
icosa_add_cli_test(test_cli_ris SOURCES test_cli_ris.cpp)
icosa_add_cli_test(test_cli_coordination_mission SOURCES test_cli_coordination_mission.cpp)
# `mpirun -np N icosa learn roll`: the same curve as local threads.
icosa_add_cli_test(test_cli_roll_mpi SOURCES test_cli_roll_mpi.cpp)
target_compile_definitions(test_cli_roll_mpi PRIVATE ICOSA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
icosa_add_cli_test(test_cli_policy SOURCES test_cli_policy.cpp)
icosa_add_cli_test(test_cli_roll_mission SOURCES test_cli_roll_mission.cpp COST 20)
# The main mission (issue 12) with three robots: coordinator, router, locomotion, world, scorer.
icosa_add_cli_test(test_cli_poi_mission SOURCES test_cli_poi_mission.cpp COST 10)
# Robots from elsewhere (a Cyclone DDS robot in C), id conflicts, two world processes.
icosa_add_cli_test(test_cli_mixed_missions SOURCES test_cli_mixed_missions.cpp COST 36)
target_compile_definitions(test_cli_mixed_missions
                           PRIVATE ICOSA_CYCLONE_ROBOT="$<TARGET_FILE:icosa_cyclone_robot>")
add_dependencies(test_cli_mixed_missions icosa_cyclone_robot)
# Untrusted input (issue 22): alias bombs, non-finite numbers, failed starts beside results.
icosa_add_cli_test(test_cli_bad_input SOURCES test_cli_bad_input.cpp)
# docs/results.md's figures for the shipped policies, measured again (tests/apps/results_doc.hpp):
# each case plays its policy for minutes of simulated time on all cores.
icosa_add_cli_test(test_results_openloop SOURCES test_results_openloop.cpp TIMEOUT 900 COST 42)
icosa_add_cli_test(test_results_flop_roll SOURCES test_results_flop_roll.cpp TIMEOUT 900 COST 17)
# The POI mission's figures in three binaries (three domains), so that they run side by side.
icosa_add_cli_test(test_results_poi_mission SOURCES test_results_poi_mission.cpp TIMEOUT 900 COST 65)
icosa_add_cli_test(test_results_poi_noise SOURCES test_results_poi_noise.cpp TIMEOUT 900 COST 40)
icosa_add_cli_test(test_results_poi_step SOURCES test_results_poi_step.cpp TIMEOUT 900 COST 45)
