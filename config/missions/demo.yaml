# The default demo: three kinematic stand-in robots, a commander sending them
# periodic muscle targets, a sim clock, and a monitor reporting what flowed.
# Run with:  build/apps/cli/icosa run config/missions/demo.yaml --duration 10
# While it runs, in another shell:  icosa topic list / topic echo robot_state
# --robot 1 / topic hz muscle_state / node list.
domain_id: 0        # ICOSA_DOMAIN_ID or --domain override this
clock: wall
components:
  - type: clock_source
    name: clock
    params:
      rate_hz: 50
      real_time_factor: 1.0
  - type: demo_robot
    name: robots
    params:
      robot_ids: [0, 1, 2]
      rate_hz: 20
      motor_speed_m_s: 0.2
  - type: demo_commander
    name: commander
    params:
      robot_ids: [0, 1, 2]
      rate_hz: 2
      period_s: 8
  - type: flow_monitor
    name: monitor
    params:
      report_period_s: 2
      summary_file: runs/demo/flow_summary.json
