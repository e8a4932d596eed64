icosa_add_gtest(test_icosahedron SOURCES geometry/test_icosahedron.cpp LIBS icosa::sim_geometry)
