# Tools' view of a running domain: discovery, dynamic (type-object based)
# reading of any catalog topic, and component listings.
icosa_add_library(icosa_components_introspection SOURCES
  dynamic_json.cpp
  dynamic_topic_reader.cpp
  node_listing.cpp
  topic_discovery.cpp
  PUBLIC icosa::components_runtime nlohmann_json::nlohmann_json)
