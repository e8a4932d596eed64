#pragma once

// The one list of icosa's topics. Adding a topic type takes its IDL file in idl/ (the build
// generates and includes every idl/*.idl) and one line here; the typed topic constants
// (topics.hpp), the message traits, the catalog that `icosa topic echo|hz|types` read and the
// table of docs/runtime.md (`icosa topic types --markdown`, checked by a test) follow from it.
//
//   X(topic name, IDL type, IDL file, key, QoS preset, rate, what)
//
// `key` starts with "robot_id" for robot data (content filters by robot apply), "-" for none,
// else the key fields in words. One line per type: a type's traits are defined once.
#define ICOSA_TOPIC_TABLE(X)                                                                      \
  X(clock, Clock, clock, "-", sensor_data, "world: 100 Hz of sim time (`clock_rate_hz`)",         \
    "the world's sim time and real-time factor")                                                  \
  X(ground_truth, GroundTruth, ground_truth, "robot_id", sensor_data,                             \
    "world: 50 Hz of sim time per robot (`state_rate_hz`)",                                       \
    "the simulator's truth, for scorers, viewers, recorders and tests only: pose, velocity, "     \
    "12 rod-end positions, contact flags and normal forces, base face, obstacle contact flags, "  \
    "robot-robot contacts")                                                                       \
  X(robot_state, RobotState, robot_state, "robot_id", sensor_data,                                \
    "state_estimator: every clock instant (with ground_truth when it copies it)",                 \
    "what controllers read: estimated pose, velocity and their covariances, base face and how "   \
    "it was found, contacts, leaning, degraded end caps")                                         \
  X(end_cap_sensors, EndCapSensors, end_cap_sensors, "robot_id, end_cap", sensor_data,            \
    "each end cap: 100 Hz (world: `sensors.rate_hz`)",                                            \
    "IMU (specific force, angular rate, magnetic field), two tensions, encoders, motor torques, " \
    "contact switch")                                                                             \
  X(battery_state, BatteryState, battery_state, "robot_id, end_cap", sensor_data,                 \
    "each end cap: 1 Hz", "state of charge, energy used, power")                                  \
  X(beacon_ranges, BeaconRanges, beacon_ranges, "robot_id, end_cap", sensor_data,                 \
    "each end cap: 10 Hz (a world with beacons)", "ranges to fixed beacons")                      \
  X(muscle_state, MuscleState, muscle_state, "robot_id", sensor_data, "world: with ground_truth", \
    "24 rest lengths, lengths, tensions")                                                         \
  X(muscle_command, MuscleCommand, muscle_command, "robot_id", command,                           \
    "locomotion: per control step (open loop: every clock instant; flop-and-roll: on each "       \
    "face change)",                                                                               \
    "24 target rest lengths + active mask + the model they are for")                              \
  X(goal, Goal, goal, "robot_id", command,                                                        \
    "router/coordinator: on a new assignment, waypoint or replan", "target point and tolerance")  \
  X(path, Path, path, "robot_id", command, "router: on each plan", "waypoints")                   \
  X(poi_set, PoiSet, poi_set, "-", latched, "once per mission",                                   \
    "the mission's points of interest")                                                           \
  X(task_assignment, TaskAssignment, task_assignment, "robot_id", command,                        \
    "coordinator: every decision period (5-10 s of sim time)", "robot -> POI")                    \
  X(mission_score, MissionScore, mission_score, "-", command, "scorer: 1 Hz of sim time",         \
    "global reward, POIs observed")                                                               \
  X(component_status, ComponentStatus, component_status, "node, component_name", latched,         \
    "on each lifecycle change and report()",                                                      \
    "lifecycle and health (ok/warning/error + message) of every hosted component")                \
  X(log, LogEntry, log, "-", log, "on each log()", "level, node, component, text, stamp")         \
  X(world_map, WorldMap, world_map, "world", latched, "world: once when it activates",            \
    "terrain height grid, obstacles, each robot's rods and cables")
