# Skirt bench: a puck flush against a straight wall (the bottom wall, y = 0). The robot drives at it
# head-on from 0.3 m, pushes, turns 90 deg toward the puck's side in place and backs out; the bench
# (zumotwin skirt-bench, tools/skirt_bench.hpp) randomises the approach and scripts the same
# manoeuvre per trial. Pass: the puck ends >= 0.05 m from every wall. This file alone is one nominal
# trial at setSpeeds 200 with the default skirt: `zumotwin run worlds/skirt/wall.yaml`.
robots:
  count: 1
  poses: [[0.8, 0.3159, -1.5707963268]]
  controller:
    type: scripted
    steps: [[0, 200, 200], [1.30, -150, 150], [1.66, -200, -200], [2.26, 0, 0]]
pucks:
  count: 1
  urdf: ../../urdf/lego_4x4_brick.urdf
  poses: [[0.8, 0.0159]]
trial:
  duration: 2.8
