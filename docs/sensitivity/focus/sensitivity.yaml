# Morris screening of the eleven unknowns that docs/oc2-diagnosis.md found deciding the multi-robot
# trials (the turn, the forward speed, the creep, the recovery's window, duration, reverse speed and
# turn, the robot-sensing range, the marker's height, the walls against the lit area, the field's
# fall-off) plus the dummy: 13 points per trajectory, each one 240 s trial at 2 and at 4 robots.
# 5 trajectories = 65 points = 130 runs, ~15 CPU-minutes on an idle core. The whole register
# (sensitivity-table1.yaml, 320 points) is the same study over all 38 unknowns. Results:
# docs/sensitivity/focus/, docs/sensitivity.md.
register: worlds/calibration/unknowns.yaml
factors: [robots.controller.omega_max, robots.controller.v_max, robots.controller.slow_fraction,
  robots.controller.recovery_window, robots.controller.recovery_duration,
  robots.controller.recovery_speed_max, robots.controller.recovery_omega_max, camera.robot_range,
  robots.marker.height, arena.wall_offset, arena.field]
dummy: true
trajectories: 5
levels: 4
design_seed: 29
primary: pucks_multi
bootstrap: 2000
evaluation:
  trials: 1
  seed: 100
  counts: [2, 4]
  duration: 240
