find_package(Boost 1.74 REQUIRED)
icosa_add_gtest(test_scene_model SOURCES test_scene_model.cpp LIBS icosa::viewer)
icosa_add_gtest(test_viewer_service SOURCES test_viewer_service.cpp LIBS icosa::viewer Boost::boost)
target_compile_definitions(test_viewer_service PRIVATE ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
