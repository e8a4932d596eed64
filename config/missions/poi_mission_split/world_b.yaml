# The second world process of the split POI mission (see world_a.yaml): robots 3-5 of the
# same world file, stepped to the sim time world_a publishes on `clock` (follow_clock), with
# their locomotion components. It ends when it reaches duration_s of that time.
clock: wall
# The controllers read robot_state, the state estimators' estimate from the end caps' sensors
# (`icosa run FILE --state ground_truth`: the truth copied instead).
components:
  - type: world
    name: world_b
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      simulate: [3, 4, 5]
      follow_clock: true
      duration_s: 120
      end_run: true
      state_rate_hz: 10
  - type: state_estimator     # robot_state of this world's robots
    name: estimator
    params: {robot_ids: [3, 4, 5], world_file: $(icosa_config)/worlds/poi_field.yaml}
  - type: flop_roll_locomotion
    name: roller3
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 3, follow: goal}
  - type: flop_roll_locomotion
    name: roller4
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 4, follow: goal}
  - type: flop_roll_locomotion
    name: roller5
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 5, follow: goal}
