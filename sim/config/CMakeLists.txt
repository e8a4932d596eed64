# Reading users' YAML with errors that name file, line and field. The lowest
# layer: sim/, the runtime and the apps all use it.
add_library(icosa_config STATIC atomic_file.cpp config_error.cpp yaml_field.cpp)
add_library(icosa::config ALIAS icosa_config)
target_include_directories(icosa_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icosa_config PUBLIC yaml-cpp)
icosa_strict(icosa_config)
