# A robot from another DDS vendor joins the POI mission: two simulated SUPERballs (robots 0
# and 1 of config/worlds/poi_field.yaml) and robot 10, a separate C program on Cyclone DDS
# (apps/cyclone_robot): a kinematic SUPERball that rolls by flops toward its goal and publishes
# its end caps' end_cap_sensors (100 Hz) and battery_state, as a real one would, and its
# ground_truth as a lab's motion capture would (for the scorer and the viewer only). The
# cyclone_estimator turns its sensors into its robot_state; the coordinator assigns it a POI,
# the router plans for it, the scorer counts it.
# External robots move on the wall clock, so the world runs at a real-time factor of 1 (it
# refuses anything else with external_robot_ids set). Start both, in either order:
#   build/apps/cli/icosa run config/missions/poi_mission_cyclone.yaml --duration 120
#   build/apps/cyclone_robot/icosa_cyclone_robot --robot-id 10 --start 15,15.5 --speed 0.5
# (the coordinator decides only once every listed robot, robot 10 too, has a state).
clock: wall
# The controllers read robot_state, the state estimators' estimate from the end caps' sensors
# (`icosa run FILE --state ground_truth`: the truth copied instead).
components:
  - type: world
    name: world
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      simulate: [0, 1]
      external_robot_ids: [10]
      real_time_factor: 1
      duration_s: 90
      end_run: true
      state_rate_hz: 10
      clock_rate_hz: 10
      lockstep_robot_ids: [0, 1]
      lockstep_period_s: 0.1
  - type: state_estimator     # robot_state of the simulated robots, from their sensors
    name: estimator
    params: {robot_ids: [0, 1], world_file: $(icosa_config)/worlds/poi_field.yaml}
  - type: state_estimator     # robot_state of the Cyclone robot, from its end_cap_sensors:
    name: cyclone_estimator   # no world simulates it, so its model and its --start are given
    params: {robot_ids: [10], model: superball, start_m: [15, 15.5]}
  - type: poi_source
    name: pois
    params:
      positions_m: [4, 4, 26, 4, 4, 26, 26, 26, 15, 3, 15, 27, 3, 15, 27, 15]
      observation_radius_m: 4
  - type: helm_coordinator
    name: coordinator
    params:
      policy_file: $(icosa_config)/policies/helm_poi_field.json
      decision_period_s: 10
      robot_ids: [0, 1, 10]
      publish_goals: false
  - type: router
    name: router
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      bounds_m: [0, 0, 30, 30]
      margin_m: 1.0
      no_progress_s: 15
      summary_file: runs/poi_mission_cyclone/router.json
  - type: flop_roll_locomotion
    name: roller0
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 0, follow: goal}
  - type: flop_roll_locomotion
    name: roller1
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 1, follow: goal}
  - type: mission_scorer
    name: scorer
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      bounds_m: [0, 0, 30, 30]
      summary_file: runs/poi_mission_cyclone/summary.json
