# A component plugin built outside icosa's tree, against an installed icosa only: the
# test of the SDK (tests/sdk/test_sdk.cpp) and the example docs/runtime.md walks through.
cmake_minimum_required(VERSION 3.22)
project(speed_watcher_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(icosa REQUIRED)

# MODULE: a library loaded at run time (`plugins:` in a container file), never linked.
add_library(speed_watcher MODULE speed_watcher.cpp)
target_link_libraries(speed_watcher PRIVATE icosa::components_runtime)
target_compile_options(speed_watcher PRIVATE -Wall -Wextra -Werror)

# A plugin that tries to take a built-in type's name: the host must refuse it.
add_library(duplicate_type MODULE duplicate_type.cpp)
target_link_libraries(duplicate_type PRIVATE icosa::components_runtime)
