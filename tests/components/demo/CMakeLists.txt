icosa_add_gtest(test_demo_components SOURCES test_demo_components.cpp
                LIBS icosa::components nlohmann_json::nlohmann_json)
