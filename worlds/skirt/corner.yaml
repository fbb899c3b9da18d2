# Skirt bench: a puck in the bottom-left corner, flush with both walls. The robot comes in along the
# diagonal from 0.3 m, pushes, turns 90 deg in place and backs out (randomised per trial by
# zumotwin skirt-bench). Pass: the puck ends >= 0.05 m from every wall.
robots:
  count: 1
  poses: [[0.2280, 0.2280, -2.3561944902]]
  controller:
    type: scripted
    steps: [[0, 200, 200], [1.30, -150, 150], [1.66, -200, -200], [2.26, 0, 0]]
pucks:
  count: 1
  urdf: ../../urdf/lego_4x4_brick.urdf
  poses: [[0.0159, 0.0159]]
trial:
  duration: 2.8
