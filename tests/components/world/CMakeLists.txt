icosa_add_gtest(test_world_component SOURCES test_world_component.cpp LIBS icosa::components)
