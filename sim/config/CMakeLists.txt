# Reading users' YAML with errors that name file, line and field. The lowest
# layer: sim/, the runtime and the apps all use it.
icosa_add_library(icosa_sim_config
  SOURCES atomic_file.cpp config_directory.cpp config_error.cpp text_file.cpp yaml_bounds.cpp
          yaml_field.cpp parameter_reader.cpp
  PUBLIC yaml-cpp
  PRIVATE ${CMAKE_DL_LIBS})
# The shipped config relative to the library's own directory (see config_directory.hpp).
file(RELATIVE_PATH libdir_to_config ${ICOSA_INSTALL_LIBDIR_ABS} ${ICOSA_INSTALL_CONFIGDIR_ABS})
target_compile_definitions(icosa_sim_config PRIVATE ICOSA_LIBDIR_TO_CONFIG="${libdir_to_config}")
