# The low-fidelity world of chapter 6: kinematic robots that roll at a fixed
# speed and steer by a bounded turn per step (no Simbody, no DDS).
add_library(icosa_sim_rolling rolling_world.cpp)
add_library(icosa::sim_rolling ALIAS icosa_sim_rolling)
target_include_directories(icosa_sim_rolling PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
icosa_strict(icosa_sim_rolling)
