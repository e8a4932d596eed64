icosa_add_gtest(test_helm_coordinator SOURCES test_helm_coordinator.cpp LIBS icosa::components)
icosa_add_gtest(test_poi_source SOURCES test_poi_source.cpp LIBS icosa::components)
