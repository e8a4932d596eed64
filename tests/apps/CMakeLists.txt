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

# The short cases share binaries (each file compiled once with GoogleTest and JSON, in one
# unity batch); a case of about 10 s or more, or one that must run alone, has a binary of its
# own, so that it runs beside the others.
# Commands on their own: user errors and --help (no DDS traffic), untrusted input (issue 22),
# `icosa topic types` and docs/runtime.md's topic table, sim, learn, roll, ris, policy.
icosa_add_cli_test(test_cli_commands SOURCES test_cli_bad_input.cpp test_cli_errors.cpp
                   test_cli_learn.cpp test_cli_policy.cpp test_cli_ris.cpp test_cli_roll.cpp
                   test_cli_sim.cpp test_cli_topic_table.cpp COST 8)
# Commands against running containers: `icosa record`, `bag info` and `play` (a recorder killed
# with SIGKILL), `icosa log`, the coordination mission, the main mission (issue 12) with three
# robots, and `mpirun -np N icosa learn roll` (the same curve as local threads).
icosa_add_cli_test(test_cli_containers SOURCES test_cli_bag.cpp test_cli_coordination_mission.cpp
                   test_cli_log.cpp test_cli_poi_mission.cpp test_cli_roll_mpi.cpp COST 10)
target_compile_definitions(test_cli_containers PRIVATE ICOSA_MPIEXEC="${MPIEXEC_EXECUTABLE}")

# topic/node introspection against a running demo; run --duration.
icosa_add_cli_test(test_cli_introspection SOURCES test_cli_introspection.cpp COST 12)
# DDS Security: `icosa security init`, secured containers and tools, refused writers.
icosa_add_cli_test(test_cli_security SOURCES test_cli_security.cpp COST 6)
# `icosa view` in headless Chromium while the POI mission runs: counters and a screenshot.
find_package(PNG REQUIRED)
icosa_add_cli_test(test_cli_view SOURCES test_cli_view.cpp COST 10)
target_link_libraries(test_cli_view PRIVATE icosa_headless_chromium PNG::PNG)
target_compile_definitions(test_cli_view PRIVATE ICOSA_SCREENSHOT="${CMAKE_BINARY_DIR}/viewer_screenshot.png")
# Looks at /dev/shm, so nothing else may run beside it.
icosa_add_cli_test(test_cli_shutdown SOURCES test_cli_shutdown.cpp SERIAL)
icosa_add_cli_test(test_cli_roll_mission SOURCES test_cli_roll_mission.cpp COST 20)
# Robots from elsewhere (a Cyclone DDS robot in C), id conflicts, two world processes.
icosa_add_cli_test(test_cli_mixed_missions SOURCES test_cli_mixed_missions.cpp COST 36)
target_compile_definitions(test_cli_mixed_missions
                           PRIVATE ICOSA_CYCLONE_ROBOT="$<TARGET_FILE:icosa_cyclone_robot>")
add_dependencies(test_cli_mixed_missions icosa_cyclone_robot)
# docs/results.md's figures for the shipped policies, measured again (tests/apps/results_doc.hpp):
# each case plays its policy for minutes of simulated time on all cores.
icosa_add_cli_test(test_results_openloop SOURCES test_results_openloop.cpp TIMEOUT 900 COST 42)
icosa_add_cli_test(test_results_flop_roll SOURCES test_results_flop_roll.cpp TIMEOUT 900 COST 17)
# The POI mission's figures in three binaries (three domains), so that they run side by side.
icosa_add_cli_test(test_results_poi_mission SOURCES test_results_poi_mission.cpp TIMEOUT 900 COST 65)
icosa_add_cli_test(test_results_sensing SOURCES test_results_sensing.cpp TIMEOUT 900 COST 30)
icosa_add_cli_test(test_results_poi_noise SOURCES test_results_poi_noise.cpp TIMEOUT 900 COST 40)
icosa_add_cli_test(test_results_poi_step SOURCES test_results_poi_step.cpp TIMEOUT 900 COST 45)
