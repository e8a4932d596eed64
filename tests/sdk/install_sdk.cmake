# ctest fixture: cmake -DBUILD_DIR= -DPREFIX= -DWORK_DIR= -DSOURCE_DIR= -P install_sdk.cmake
# Installs the build into PREFIX and builds tests/sdk's own projects against that prefix only.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}")
  endif()
endfunction()

file(REMOVE_RECURSE ${PREFIX} ${WORK_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX})
message(STATUS "installed ${BUILD_DIR} into ${PREFIX}")

# CMAKE_PREFIX_PATH names only the temporary prefix: the projects cannot see the build tree.
# They build without optimisation or debug information (CMAKE_BUILD_TYPE empty): the test is
# that they build and work against the installed tree, and the suite waits for them.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/plugin_project -B ${WORK_DIR}/plugin
    -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/plugin -j 2)
message(STATUS "built the plugin project in ${WORK_DIR}/plugin")

run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/foreign_program -B ${WORK_DIR}/foreign
    -DICOSA_IDL_DIR=${PREFIX}/share/icosa/idl -DCMAKE_BUILD_TYPE=)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/foreign -j 2)
message(STATUS "built the foreign program in ${WORK_DIR}/foreign")

# The same program as a user who skipped fastddsgen's -typeobject gets it.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/foreign_program -B ${WORK_DIR}/foreign_plain
    -DICOSA_IDL_DIR=${PREFIX}/share/icosa/idl -DWITH_TYPE_OBJECTS=OFF
    -DCMAKE_BUILD_TYPE=)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/foreign_plain -j 2)
