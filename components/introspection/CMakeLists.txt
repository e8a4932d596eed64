# Tools' view of a running domain: discovery, dynamic (type-object based)
# reading of any catalog topic, and component listings.
add_library(icosa_introspection
  dynamic_json.cpp
  dynamic_topic_reader.cpp
  node_listing.cpp
  topic_discovery.cpp)
add_library(icosa::introspection ALIAS icosa_introspection)
target_link_libraries(icosa_introspection PUBLIC icosa::runtime nlohmann_json::nlohmann_json)
icosa_strict(icosa_introspection)
