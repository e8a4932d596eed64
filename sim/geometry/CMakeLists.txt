# Pure geometry of the icosahedron tensegrity (no Simbody, no DDS).
add_library(icosa_sim_geometry icosahedron.cpp segment_closest.cpp)
add_library(icosa::sim_geometry ALIAS icosa_sim_geometry)
target_include_directories(icosa_sim_geometry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
icosa_strict(icosa_sim_geometry)
