# The POI mission split over two world processes (this one, and world_b.yaml): robot ids
# 0-2 are simulated here, 3-5 in the other process, from the same world file. This world is
# the mission's one clock source; the other follows its clock. Robots of both worlds see each
# other through robot_state (coordinator, router and scorer run here; they see all six).
# Run each in its own shell (or on its own machine on the same DDS domain):
#   build/apps/cli/icosa run config/missions/poi_mission_split/world_a.yaml --duration 600
#   build/apps/cli/icosa run config/missions/poi_mission_split/world_b.yaml --duration 600
# Robots of different worlds do not collide (each world only knows its own robots).
clock: wall
# The controllers read robot_state, the state estimators' estimate from the end caps' sensors
# (`icosa run FILE --state ground_truth`: the truth copied instead).
components:
  - type: world
    name: world_a
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      simulate: [0, 1, 2]
      real_time_factor: 2
      duration_s: 120
      end_run: true
      state_rate_hz: 10
      clock_rate_hz: 20
  - type: state_estimator     # robot_state of this world's robots
    name: estimator
    params: {robot_ids: [0, 1, 2], world_file: $(icosa_config)/worlds/poi_field.yaml}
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
      robot_ids: [0, 1, 2, 3, 4, 5]
      publish_goals: false
  - type: router
    name: router
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      bounds_m: [0, 0, 30, 30]
      margin_m: 1.0
      no_progress_s: 15
      summary_file: runs/poi_mission_split/router.json
  - type: flop_roll_locomotion
    name: roller0
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 0, follow: goal}
  - type: flop_roll_locomotion
    name: roller1
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 1, follow: goal}
  - type: flop_roll_locomotion
    name: roller2
    params: {policy_file: $(icosa_config)/policies/flop_roll.yaml, robot_id: 2, follow: goal}
  - type: mission_scorer
    name: scorer
    params:
      world_file: $(icosa_config)/worlds/poi_field.yaml
      bounds_m: [0, 0, 30, 30]
      summary_file: runs/poi_mission_split/summary.json
