# Locomotion learning (dissertation chapters 4-5): open-loop signals. Plain C++.
add_library(icosa_locomotion STATIC periodic_signal.cpp)
add_library(icosa::locomotion ALIAS icosa_locomotion)
target_include_directories(icosa_locomotion PUBLIC ${PROJECT_SOURCE_DIR})
icosa_strict(icosa_locomotion)
