icosa_add_gtest(test_obstacle_map SOURCES test_obstacle_map.cpp LIBS icosa::routing)
icosa_add_gtest(test_path_planner SOURCES test_path_planner.cpp LIBS icosa::routing)
icosa_add_gtest(test_route_tracker SOURCES test_route_tracker.cpp LIBS icosa::routing)
target_compile_definitions(test_path_planner PRIVATE ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
