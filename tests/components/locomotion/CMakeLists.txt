icosa_add_gtest(test_openloop_locomotion SOURCES test_openloop_locomotion.cpp
                LIBS icosa::components icosa::locomotion nlohmann_json::nlohmann_json)
