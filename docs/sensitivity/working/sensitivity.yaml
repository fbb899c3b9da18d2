# Morris screening of the whole register on Table I inside the part of it where the twin's swarm
# gathers at all (docs/sensitivity.md, "Stage 2"). The whole-register study
# (sensitivity-table1.yaml) found the box almost everywhere broken: 2-4 robots gather 2.5 of 40
# pucks on average over its first 126 points, where the hardware gathers 29-39. One extreme at a
# time from today's values (scripts/register-extremes.py, docs/sensitivity/extremes/) found the
# values that break a 2-robot trial by themselves (<= 5 pucks on both seeds, 22-26 at today's
# values on those seeds); the hardware's Table I rules those out. Each such unknown keeps the half
# of its range between today's value and the midpoint towards the breaking end (omega_max, broken
# at both ends: 2.5-3.5 rad/s, the turn rates that orbit clockwise from every start,
# docs/oc2-diagnosis.md §7). A cut, not a fit: every other unknown keeps its whole range.
# Budget: 40 unknowns + the dummy, 42 points per trajectory, 6 trajectories = 252 points, each one
# 240 s trial at 2, 3 and 4 robots: ~75 CPU-minutes on an idle core.
register: worlds/calibration/unknowns.yaml
factors: all
ranges:
  robots.controller.omega_max: {range: [2.5, 3.5]}
  robots.controller.v_max: {range: [0.12, 0.2165]}
  robots.controller.recovery_change: {range: [0.0125, 0.05]}
  robots.controller.recovery_stall_fraction: {range: [0.0, 0.45]}
  robots.phototransistors.queue_length: {range: [0, 9]}
  robots.phototransistors.half_angle: {range: [0.82, 1.2]}
  robots.phototransistors.noise: {range: [0.0, 1.25e-5]}
  robots.drive.steering_efficiency: {range: [0.715, 0.91]}
  robots.motor.time_constant: {range: [0.02, 0.075]}
  robots.marker.height: {range: [0.05, 0.0775]}
  camera.mount.height: {range: [0.10, 0.12]}
  arena.gamma: {range: [1.8, 2.4]}
  pucks.urdf: {choices: [urdf/lego_4x4_brick.urdf, urdf/lego_4x4_plate.urdf]}
dummy: true
trajectories: 6
levels: 4
design_seed: 29
primary: pucks_multi
bootstrap: 2000
evaluation:
  trials: 1
  seed: 100
  counts: [2, 3, 4]
  duration: 240
