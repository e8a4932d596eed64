# `icosa view`: the scene model (robots, terrain, POIs, paths, score) from live samples or a
# bag, served over HTTP and the Foxglove WebSocket protocol (Boost.Beast) to the three.js page
# in web/ (its npm packages installed by scripts/setup.sh).
find_package(Boost 1.74 REQUIRED)
icosa_add_library(icosa_components_viewer SOURCES
  bag_scene_source.cpp
  foxglove_client_message.cpp
  foxglove/foxglove_scene.cpp
  foxglove_server.cpp
  sample_feed.cpp
  scene_model.cpp
  viewer_service.cpp
  web_path.cpp
  PUBLIC icosa::components_recorder icosa::sim_config nlohmann_json::nlohmann_json
  PRIVATE Boost::boost Threads::Threads)
