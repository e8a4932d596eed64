# The Simbody world: robots, muscles with motors, rod-end contact, terrain.
find_package(Simbody REQUIRED)
icosa_add_library(icosa_sim_world
  SOURCES body_orientation.cpp capsule_contact.hpp controller.cpp episode.cpp muscle_motors.cpp
          node_attachment.cpp placement.cpp reading_json.cpp robot_collisions.cpp robot_forces.cpp
          shaft_contact.cpp shard.cpp step_pool.cpp stick_slip_friction.cpp terrain.cpp world.cpp
          motor_work.cpp world_file.cpp world_reading.cpp world_state.cpp
  PUBLIC icosa::sim_model nlohmann_json::nlohmann_json
  PRIVATE SimTKsimbody SimTKmath SimTKcommon)
# Simbody's headers are not warning-clean under C++20: include them as SYSTEM.
target_include_directories(icosa_sim_world SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
# The two files that include Simbody (through simtk_convert.hpp) are C++17
# (Simbody 3.7's headers hit C++20's rewritten comparisons: ambiguous
# operator== in simmath) and keep NDEBUG undefined: Debian built Simbody
# without it, and StateImpl's inline members change layout with NDEBUG, so a
# -DNDEBUG build crashes in realizeTopology (one definition rule). Each costs
# about 5 s to compile: keep Simbody out of every other file.
set_source_files_properties(robot_forces.cpp shard.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17;-UNDEBUG")
