# TEMPORARY while the folders are being written in parallel: only existing ones are added.
foreach(part domains rewards ris learners stateless rolling experiments)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
