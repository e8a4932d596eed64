icosa_add_gtest(test_icosahedron SOURCES geometry/test_icosahedron.cpp LIBS icosa::sim_geometry)
icosa_add_gtest(test_world SOURCES world/test_world.cpp LIBS icosa::sim_world)
icosa_add_gtest(test_tensegrity_model SOURCES model/test_tensegrity_model.cpp LIBS icosa::sim_model)
icosa_add_gtest(test_episode SOURCES world/test_episode.cpp LIBS icosa::sim_world)
