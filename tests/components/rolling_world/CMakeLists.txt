icosa_add_gtest(test_rolling_world_component SOURCES test_rolling_world_component.cpp
                LIBS icosa::components)
