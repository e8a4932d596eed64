# HELM coordination on DDS (dissertation section 6.2): four rolling robots in the
# low-fidelity world spread over four POIs in the corners of a 50 m x 50 m field.
#
# 1. Learn the HELM policy (a few seconds; the rolling-robot POI domain of 6.2.2):
#      build/apps/cli/icosa learn coordinate config/experiments/coordination_policy.yaml \
#          --out runs/coordination
#    writes runs/coordination/helm_policy_helm-D.json (run 0 of the helm-D variant).
# 2. Run the mission:
#      build/apps/cli/icosa run config/missions/coordination.yaml --duration 60
# 3. Watch, in another shell:
#      build/apps/cli/icosa topic echo task_assignment    # robot -> POI, every 5 s
#      build/apps/cli/icosa topic echo goal
#      build/apps/cli/icosa topic echo robot_state --robot 0
#
# The coordinator picks each robot's POI (the HELM high level); the world steers every
# robot straight to its goal and stops it inside the goal tolerance, standing in for the
# learned low level (and for the router that will sit between them). The field, team size,
# layout and beta match the abstract_poi defaults the policy learns on (50 x 50, 4 robots,
# 4 POIs at the corners, beta 10, robots starting near the centre).
clock: wall
components:
  - type: abstract_world
    name: world
    params:
      robot_count: 4
      width_m: 50
      height_m: 50
      placement: centre
      spread_m: 3
      speed_m_s: 1.0          # the fixed rolling speed
      step_s: 0.1
      max_turn_rad: 0.1       # per step: 1 rad/s, a 1 m turning circle
      real_time_factor: 5     # 0: as fast as possible
      state_rate_hz: 10
      clock_rate_hz: 10
  - type: state_estimator     # the abstract world has no sensors: its truth
    name: estimator
    params: {robot_ids: [0, 1, 2, 3], source: ground_truth}
  - type: poi_source
    name: pois
    params:
      layout: corners         # corners | one_corner | uniform | concentrated, or positions_m
      count: 4
      width_m: 50
      height_m: 50
      seed: 1
      observation_radius_m: 10  # beta of eq. 6.1
  - type: helm_coordinator
    name: coordinator
    params:
      # step 1's output: paths are relative to this file (config/missions/)
      policy_file: ../../runs/coordination/helm_policy_helm-D.json
      decision_period_s: 5    # sim seconds between task choices
      goal_tolerance_m: 2.0   # at least the world's turning radius (speed * step / turn)
  - type: flow_monitor
    name: monitor
    params: {report_period_s: 5}
