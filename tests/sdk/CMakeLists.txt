# The SDK as a user gets it: a fixture installs this build into a temporary prefix and builds
# two projects of their own against it (a component plugin, a plain Fast DDS program); the
# test cases then run the *installed* icosa with them.
set(sdk_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(sdk_work ${CMAKE_CURRENT_BINARY_DIR}/projects)
add_test(NAME sdk_install_and_build_projects
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${sdk_prefix}
          -DWORK_DIR=${sdk_work} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_sdk.cmake)
set_tests_properties(sdk_install_and_build_projects PROPERTIES FIXTURES_SETUP icosa_sdk TIMEOUT 600)

icosa_add_gtest(test_sdk SOURCES test_sdk.cpp LIBS nlohmann_json::nlohmann_json FIXTURE icosa_sdk)
target_compile_definitions(test_sdk PRIVATE
  ICOSA_CLI="${sdk_prefix}/${CMAKE_INSTALL_BINDIR}/icosa"
  ICOSA_SDK_PREFIX="${sdk_prefix}"
  ICOSA_SDK_LIBDIR="${sdk_prefix}/${CMAKE_INSTALL_LIBDIR}"
  ICOSA_SDK_PROJECTS="${sdk_work}"
  ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The fixture installs whatever is built: build everything before the suite runs.
add_dependencies(test_sdk icosa)
