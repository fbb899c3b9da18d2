# Skirt bench: two pucks side by side along the bottom wall (5 mm apart, the least the placement allows), the first in the bottom-left corner.
# The robot aims at the pair's centre along the diagonal from 0.3 m, pushes, turns 90 deg and backs
# out. Pass: both pucks end >= 0.05 m from every wall.
robots:
  count: 1
  poses: [[0.2466, 0.2280, -2.3561944902]]
  controller:
    type: scripted
    steps: [[0, 200, 200], [1.30, -150, 150], [1.66, -200, -200], [2.26, 0, 0]]
pucks:
  count: 2
  urdf: ../../urdf/lego_4x4_brick.urdf
  poses: [[0.0159, 0.0159], [0.0530, 0.0159]]
trial:
  duration: 2.8
