icosa_add_gtest(test_openloop_locomotion SOURCES test_openloop_locomotion.cpp
                LIBS icosa::components icosa::coordination_locomotion nlohmann_json::nlohmann_json)
icosa_add_gtest(test_flop_roll_locomotion SOURCES test_flop_roll_locomotion.cpp
                LIBS icosa::components icosa::coordination_locomotion nlohmann_json::nlohmann_json)
target_compile_definitions(test_flop_roll_locomotion PRIVATE ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
icosa_add_gtest(test_instant_pairing NO_DDS SOURCES test_instant_pairing.cpp LIBS icosa::components)
