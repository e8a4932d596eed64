# Shared helpers for tests (waiting on conditions, the test participant, child processes).
add_library(icosa_test_support STATIC support/test_support.cpp)
target_include_directories(icosa_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icosa_test_support PUBLIC icosa::runtime GTest::gtest)
icosa_strict(icosa_test_support)

add_subdirectory(components)
add_subdirectory(sim)
add_subdirectory(coordination)
add_subdirectory(apps)
add_subdirectory(sdk)
