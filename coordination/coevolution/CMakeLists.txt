# Cooperative coevolution with pluggable fitness assignment (dissertation chapter 3):
# generic, no robot, no simulator, no DDS.
add_library(icosa_coevolution coevolution.cpp)
add_library(icosa::coevolution ALIAS icosa_coevolution)
target_include_directories(icosa_coevolution PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_coevolution PUBLIC nlohmann_json::nlohmann_json)
icosa_strict(icosa_coevolution)
