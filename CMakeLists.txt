cmake_minimum_required(VERSION 3.22)
project(icosa VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release is -O2, the optimisation every figure in docs/ was measured with (RelWithDebInfo's,
# without its -g: debug information took a third of the compile time; build with
# -DCMAKE_BUILD_TYPE=RelWithDebInfo to debug). CMake's own Release default would be -O3.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O2 -DNDEBUG")
# Unity builds: each target compiles its sources in batches of 8, so the heavy headers
# (Fast DDS, generated types, nlohmann/json, gtest) are parsed once a batch instead of once a
# file (docs/benchmarks.md, "Build time"). It also keeps file-local helpers honest: two files
# of one target may not define the same name in their anonymous namespaces.
option(ICOSA_UNITY_BUILD "Compile each target's sources in batches (unity build)" ON)
set(CMAKE_UNITY_BUILD ${ICOSA_UNITY_BUILD})

option(ICOSA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ICOSA_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
# Shared, so component plugins loaded by `icosa run` use the same runtime as the host.
option(BUILD_SHARED_LIBS "Build icosa's libraries as shared libraries" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(IcosaWarnings)
include(IcosaLayout)
include(IcosaLibrary)

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
# Open MPI (Debian): the learners' evaluation across ranks and machines
set(MPI_CXX_SKIP_MPICXX ON)  # the C API from C++; not the deprecated C++ bindings
find_package(MPI REQUIRED COMPONENTS CXX)

add_subdirectory(idl)
add_subdirectory(sim)
add_subdirectory(coordination)
add_subdirectory(components)
add_subdirectory(apps)
include(IcosaInstall)

if(ICOSA_BUILD_TESTS)
  enable_testing()
  include(IcosaTesting)
  add_subdirectory(tests)
endif()
if(ICOSA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
