# icosa_add_library(NAME SOURCES s.cpp... [PUBLIC lib...] [PRIVATE lib...])
# One of icosa's own libraries: NAME (icosa_<x>) with its alias icosa::<x>, its headers
# included from the repository root ("sim/world/world.hpp") in the build tree (the install
# tree's roots are IcosaInstall.cmake's), linked PUBLIC/PRIVATE, and warnings as errors.
function(icosa_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} ${ARG_SOURCES})
  string(REGEX REPLACE "^icosa_" "icosa::" alias ${name})
  add_library(${alias} ALIAS ${name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE})
  icosa_strict(${name})
endfunction()
