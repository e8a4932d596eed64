# A SUPERball rolls to a goal by flop and roll (dissertation chapter 5) over DDS, from its
# contact sensing: the world steps in lockstep with the locomotion component's commands, so
# the robot rolls exactly as `icosa sim --policy config/policies/flop_roll.yaml --world
# config/worlds/roll_openloop.yaml --goal 12,6 --time 60` has it roll headless. A goal or
# path published on the `goal` / `path` topics for robot 0 replaces the one here.
#   build/apps/cli/icosa run config/missions/flop_roll.yaml --duration 60
clock: wall
# The controllers read robot_state, the state estimators' estimate from the end caps' sensors
# (`icosa run FILE --state ground_truth`: the truth copied instead).
components:
  - type: world
    name: world
    params:
      world_file: $(icosa_config)/worlds/roll_openloop.yaml
      robot_ids: [0]
      real_time_factor: 0     # as fast as the lockstep allows
      duration_s: 60
      lockstep_robot_ids: [0]
      lockstep_period_s: 0.1  # the policy's control period
  - type: state_estimator     # robot_state for the controller
    name: estimator
    params: {robot_ids: [0], world_file: $(icosa_config)/worlds/roll_openloop.yaml}
  - type: flop_roll_locomotion
    name: roller
    params:
      policy_file: $(icosa_config)/policies/flop_roll.yaml
      robot_id: 0
      goal_m: [12, 6]
      tolerance_m: 1.0
      summary_file: runs/flop_roll/summary.json
