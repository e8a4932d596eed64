# The low-fidelity world of chapter 6: kinematic robots that roll at a fixed
# speed and steer by a bounded turn per step (no Simbody, no DDS).
icosa_add_library(icosa_sim_abstract SOURCES abstract_world.cpp)
