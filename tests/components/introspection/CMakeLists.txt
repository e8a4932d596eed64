icosa_add_gtest(test_dynamic_json SOURCES test_dynamic_json.cpp LIBS icosa::introspection)
icosa_add_gtest(test_node_listing SOURCES test_node_listing.cpp LIBS icosa::introspection)
