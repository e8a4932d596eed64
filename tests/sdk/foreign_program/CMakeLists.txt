# A plain Fast DDS program that does not link icosa: it generates its own types from the
# installed IDL (share/icosa/idl) and sets its QoS from docs/runtime.md's topic table. The
# contract a real robot's software follows (tests/sdk/test_sdk.cpp runs it beside icosa).
cmake_minimum_required(VERSION 3.22)
project(foreign_robot LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)
set(ICOSA_IDL_DIR "" CACHE PATH "the installed IDL: <prefix>/share/icosa/idl")
if(NOT EXISTS ${ICOSA_IDL_DIR}/ground_truth.idl)
  message(FATAL_ERROR "ICOSA_IDL_DIR=${ICOSA_IDL_DIR} has no ground_truth.idl")
endif()

set(gen ${CMAKE_CURRENT_BINARY_DIR}/types)
set(idl_names common ground_truth muscle_command)
set(sources)
set(idl_files)
foreach(name IN LISTS idl_names)
  list(APPEND idl_files ${ICOSA_IDL_DIR}/${name}.idl)
  list(APPEND sources ${gen}/${name}.cxx ${gen}/${name}PubSubTypes.cxx ${gen}/${name}TypeObject.cxx)
endforeach()
# -typeobject: the types carry XTypes type objects, so icosa's content filters
# (`icosa topic echo --robot`) can evaluate on this writer's side (docs/runtime.md). OFF
# builds the program a user who skipped the flag gets (the SDK test runs both).
option(WITH_TYPE_OBJECTS "generate the types with -typeobject" ON)
set(typeobject_flag)
if(WITH_TYPE_OBJECTS)
  set(typeobject_flag -typeobject)
else()
  list(FILTER sources EXCLUDE REGEX "TypeObject\\.cxx$")
endif()
add_custom_command(OUTPUT ${sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND ${FASTDDSGEN} -replace ${typeobject_flag} -d ${gen} -I ${ICOSA_IDL_DIR} ${idl_files}
  DEPENDS ${idl_files} VERBATIM)

add_executable(foreign_robot foreign_robot.cpp ${sources})
if(WITH_TYPE_OBJECTS)
  target_compile_definitions(foreign_robot PRIVATE WITH_TYPE_OBJECTS)
endif()
target_include_directories(foreign_robot PRIVATE ${gen})
target_link_libraries(foreign_robot PRIVATE fastrtps fastcdr)
