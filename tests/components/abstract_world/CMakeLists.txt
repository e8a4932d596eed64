icosa_add_gtest(test_abstract_world_component SOURCES test_abstract_world_component.cpp
                LIBS icosa::components)
