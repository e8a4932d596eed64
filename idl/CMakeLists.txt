# Topic types: fastddsgen turns every IDL file into C++ in the build tree at
# build time (its output changes run to run, so it is never committed).
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(ICOSA_IDL_FILES
  common clock robot_state muscle_state muscle_command goal path poi_set
  task_assignment mission_score component_status log)

set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated/icosa/msg)
set(idl_paths)
set(gen_sources)
set(gen_headers)
foreach(name IN LISTS ICOSA_IDL_FILES)
  list(APPEND idl_paths ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  foreach(suffix "" PubSubTypes TypeObject)
    list(APPEND gen_sources ${gen_dir}/${name}${suffix}.cxx)
    list(APPEND gen_headers ${gen_dir}/${name}${suffix}.h)
  endforeach()
endforeach()

# One fastddsgen call for all files: its JVM start costs about a second.
add_custom_command(
  OUTPUT ${gen_sources} ${gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -replace -typeobject -d ${gen_dir}
          -I ${CMAKE_CURRENT_SOURCE_DIR} ${idl_paths} > ${gen_dir}/fastddsgen.log
  COMMAND ${CMAKE_COMMAND} -DGENERATED_DIR=${gen_dir} "-DIDL_NAMES=${ICOSA_IDL_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/StripTypeRegistration.cmake
  DEPENDS ${idl_paths} ${PROJECT_SOURCE_DIR}/cmake/StripTypeRegistration.cmake
  COMMENT "Generating topic types from IDL with fastddsgen"
  VERBATIM)

add_library(icosa_idl ${gen_sources})
add_library(icosa::idl ALIAS icosa_idl)
target_include_directories(icosa_idl SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
# The generated sources include their siblings by bare name.
target_include_directories(icosa_idl PRIVATE ${gen_dir})
target_link_libraries(icosa_idl PUBLIC fastrtps fastcdr)
set_target_properties(icosa_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
