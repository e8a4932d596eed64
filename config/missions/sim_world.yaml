# One simulated SUPERball (Simbody) on DDS, driven by the demo commander's
# periodic muscle targets, with the flow monitor reporting what flowed.
#   build/apps/cli/icosa run config/missions/sim_world.yaml --duration 10
clock: wall
components:
  - type: world
    name: world
    params:
      robot_ids: [0]
      real_time_factor: 1.0
      state_rate_hz: 50
      clock_rate_hz: 100
  - type: demo_commander
    name: commander
    params: {robot_ids: [0], rate_hz: 2, period_s: 4, min_rest_length_m: 0.75, max_rest_length_m: 1.0}
  - type: flow_monitor
    name: monitor
    params: {report_period_s: 2, summary_file: runs/sim_world/flow_summary.json}
