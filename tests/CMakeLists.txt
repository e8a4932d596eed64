# Shared helpers for tests (waiting on conditions, the test participant, child processes).
add_library(icosa_test_support STATIC support/test_support.cpp)
target_include_directories(icosa_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icosa_test_support PUBLIC icosa::components_runtime GTest::gtest)
icosa_strict(icosa_test_support)

# A real headless Chromium driven over the DevTools protocol (the viewer's tests; also the
# viewer's frame-rate benchmark, so it does not link GoogleTest).
find_package(Boost 1.74 REQUIRED)
add_library(icosa_headless_chromium STATIC support/headless_chromium.cpp)
target_include_directories(icosa_headless_chromium PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icosa_headless_chromium PUBLIC nlohmann_json::nlohmann_json
                                              PRIVATE Boost::boost Threads::Threads)
icosa_strict(icosa_headless_chromium)

add_subdirectory(components)
add_subdirectory(sim)
add_subdirectory(coordination)
add_subdirectory(apps)
add_subdirectory(sdk)

# Issue 23's rule for the code (tests and benchmarks aside): no function over 60 lines.
find_program(ICOSA_PYTHON3 python3 REQUIRED)
add_test(NAME house.NoFunctionOver60Lines
         COMMAND ${ICOSA_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/function_lengths.py --max 60
                 sim coordination components apps
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# ... and names follow folders: namespaces (icosa::sim::world in sim/world) and libraries.
add_test(NAME house.NamesFollowFolders
         COMMAND ${ICOSA_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/namespace_check.py
                 sim coordination components apps tests
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME house.NamesFollowFoldersFindsAMismatch
         COMMAND ${ICOSA_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/namespace_check.py sim
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/house_fixtures)
set_tests_properties(house.NamesFollowFoldersFindsAMismatch PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrong_namespace.hpp:4: namespace icosa::sim in a file of sim/world/")
