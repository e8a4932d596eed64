# Pure geometry of the icosahedron tensegrity (no Simbody, no DDS).
icosa_add_library(icosa_sim_geometry SOURCES icosahedron.cpp segment_closest.cpp)
