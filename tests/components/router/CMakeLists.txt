icosa_add_gtest(test_router_component SOURCES test_router_component.cpp LIBS icosa::components)
target_compile_definitions(test_router_component PRIVATE ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
