# Cooperative coevolution with pluggable fitness assignment (dissertation chapter 3):
# generic, no robot, no simulator, no DDS.
icosa_add_library(icosa_coordination_coevolution SOURCES coevolution.cpp PUBLIC nlohmann_json::nlohmann_json)
