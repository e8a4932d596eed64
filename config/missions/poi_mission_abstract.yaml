# What the abstraction predicts for config/missions/poi_mission.yaml: the same field, POIs,
# start positions, HELM policy and scorer, on the low-fidelity rolling world that the policy
# learned on (robots roll straight to their goal at the shipped flop-and-roll policy's
# measured speed in each direction, config/experiments/poi_mission_policy.yaml, turning at
# most 1 rad/s; no obstacles, no collisions). The coordinator
# publishes the POI as each robot's goal (no router).
#   build/apps/cli/icosa run config/missions/poi_mission_abstract.yaml --duration 600
clock: wall
components:
  - type: abstract_world
    name: world
    params:
      robot_count: 6
      width_m: 30
      height_m: 30
      placement: explicit
      start_positions_m: [15, 20, 11.1, 17.75, 11.1, 13.25, 15, 11, 18.9, 13.25, 18.9, 17.75]
      speed_m_s: 0.561
      speed_by_heading_m_s: [0.603, 0.464, 0.474, 0.648, 0.685, 0.511, 0.479, 0.694, 0.676, 0.464, 0.492, 0.545]
      step_s: 0.1
      max_turn_rad: 0.1
      real_time_factor: 0
      duration_s: 120
      end_run: true
      state_rate_hz: 10
      clock_rate_hz: 10
  - type: state_estimator     # the abstract world has no sensors: its truth
    name: estimator
    params: {robot_ids: [0, 1, 2, 3, 4, 5], source: ground_truth}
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
      goal_tolerance_m: 1.0
  - type: mission_scorer
    name: scorer
    params:
      bounds_m: [0, 0, 30, 30]
      world_file: $(icosa_config)/worlds/poi_field.yaml
      summary_file: runs/poi_mission_abstract/summary.json
