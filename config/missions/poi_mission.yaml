# The project's main job (dissertation chapters 5-6 as components on one DDS domain): six
# SUPERballs observe the 8 points of interest of a 30 m x 30 m field with obstacles.
#   coordinator (HELM, a learned policy) --task_assignment--> router (OMPL, around the
#   world file's obstacles) --path, goal--> flop-and-roll locomotion (one per robot)
#   --muscle_command--> Simbody world --robot_state--> everyone; the mission scorer
#   publishes mission_score (G of eq. 6.1, POIs observed) and writes
#   runs/poi_mission/summary.json and summary.png (obstacles, POIs, paths, tracks).
#   build/apps/cli/icosa run config/missions/poi_mission.yaml --duration 600
# (`scripts/demo.sh` runs it). The world steps in lockstep with the six locomotion
# components, as fast as they answer (sim time runs faster than real time); it stops at
# duration_s of sim time and the mission ends when the world does.
clock: wall
# The controllers read robot_state, the state estimators' estimate from the end caps' sensors
# (`icosa run FILE --state ground_truth`: the truth copied instead).
components:
  - type: world
    name: world
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      robot_ids: [0, 1, 2, 3, 4, 5]
      real_time_factor: 0          # as fast as the lockstep allows
      duration_s: 120
      end_run: true                # the run ends with the world
      state_rate_hz: 10
      clock_rate_hz: 10
      lockstep_robot_ids: [0, 1, 2, 3, 4, 5]
      lockstep_period_s: 0.1       # the flop-and-roll policy's control period
  - type: state_estimator     # robot_state for the controllers
    name: estimator
    params: {robot_ids: [0, 1, 2, 3, 4, 5], world_file: $(icosa_config)/worlds/poi_field.yaml}
  - type: poi_source
    name: pois
    params:
      positions_m: [4, 4, 26, 4, 4, 26, 26, 26, 15, 3, 15, 27, 3, 15, 27, 15]
      observation_radius_m: 4      # beta of eq. 6.1
  - type: helm_coordinator
    name: coordinator
    params:
      policy_file: $(icosa_config)/policies/helm_poi_field.json
      decision_period_s: 10
      robot_ids: [0, 1, 2, 3, 4, 5]
      publish_goals: false         # the router turns assignments into paths and goals
  - type: router
    name: router
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      bounds_m: [0, 0, 30, 30]
      margin_m: 1.0                # inflation = the robot's radius (world file) + this: flop and
                                   # roll zigzags up to about a metre off its line
      planner: rrt_connect
      seed: 1
      waypoint_tolerance_m: 1.5
      goal_tolerance_m: 1.0
      no_progress_s: 15            # stuck (against an obstacle or a robot): plan from where it is
      summary_file: runs/poi_mission/router.json
  - type: flop_roll_locomotion
    name: roller0
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 0, follow: goal}
  - type: flop_roll_locomotion
    name: roller1
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 1, follow: goal}
  - type: flop_roll_locomotion
    name: roller2
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 2, follow: goal}
  - type: flop_roll_locomotion
    name: roller3
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 3, follow: goal}
  - type: flop_roll_locomotion
    name: roller4
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 4, follow: goal}
  - type: flop_roll_locomotion
    name: roller5
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 5, follow: goal}
  - type: mission_scorer
    name: scorer
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      bounds_m: [0, 0, 30, 30]
      summary_file: runs/poi_mission/summary.json
