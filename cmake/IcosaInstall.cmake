# `cmake --install build --prefix P` installs the SDK: libraries, headers under
# include/icosa (generated type headers as include/icosa/msg), the IDL files and the shipped
# config under share/icosa, the icosa CLI, and a CMake package: find_package(icosa) gives
# icosa::components_runtime, icosa::sim, ... with their dependencies found.
include(CMakePackageConfigHelpers)

# Everything a user may link: the exported name drops the icosa_ prefix (icosa::components_runtime).
set(ICOSA_EXPORTED_LIBRARIES
  icosa_sim_config icosa_sim_geometry icosa_sim_model icosa_sim_world icosa_sim_sensors
  icosa_sim_abstract icosa_sim
  icosa_idl icosa_components_security icosa_components_runtime icosa_components_introspection icosa_components_recorder icosa_components_viewer
  icosa_components_sensing_estimation icosa_components_sensing_headless icosa_components
  icosa_coordination_domains icosa_coordination_rewards icosa_coordination_ris
  icosa_coordination_learners icosa_coordination_stateless icosa_coordination_helm
  icosa_coordination_experiments icosa_coordination_builtin icosa_coordination_coevolution icosa_coordination_locomotion
  icosa_coordination_locomotion_mpi icosa_coordination_routing)
foreach(target IN LISTS ICOSA_EXPORTED_LIBRARIES)
  string(REGEX REPLACE "^icosa_" "" export_name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
endforeach()

install(TARGETS ${ICOSA_EXPORTED_LIBRARIES}
  EXPORT icosaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  # Both roots: "components/runtime/component.hpp" and "icosa/msg/robot_state.h".
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/icosa ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS icosa RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

foreach(folder components sim coordination)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/icosa
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(DIRECTORY ${PROJECT_BINARY_DIR}/idl/generated/icosa DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/idl/ DESTINATION ${ICOSA_INSTALL_DATADIR}/idl
        FILES_MATCHING PATTERN "*.idl")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${ICOSA_INSTALL_DATADIR}/config)
# The viewer page and the one npm package it loads (three.js), served by `icosa view`.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/components/viewer/web/ DESTINATION ${ICOSA_INSTALL_DATADIR}/viewer
        PATTERN "node_modules/.package-lock.json" EXCLUDE PATTERN "node_modules/three/src" EXCLUDE
        PATTERN ".gitignore" EXCLUDE)

install(EXPORT icosaTargets NAMESPACE icosa:: DESTINATION ${ICOSA_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/icosaConfig.cmake.in
  ${PROJECT_BINARY_DIR}/icosaConfig.cmake
  INSTALL_DESTINATION ${ICOSA_INSTALL_CMAKEDIR}
  PATH_VARS ICOSA_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/icosaConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/icosaConfig.cmake ${PROJECT_BINARY_DIR}/icosaConfigVersion.cmake
        DESTINATION ${ICOSA_INSTALL_CMAKEDIR})
