# Skirt bench: a puck 15 mm from the round flank of a robot that stands still (robot 1, motors off, so
# its tracks hold it); robot 0 drives into the puck from 0.28 m, pinning it, turns 90 deg and backs
# out. Pass: the puck ends >= 0.01 m clear of both skirts, under neither. (Run alone, both robots
# get the script; the bench keeps robot 1 still.)
robots:
  count: 2
  poses: [[0.8, 0.0800, 1.5707963268], [0.8, 0.4600, 3.1415926536]]
  controller:
    type: scripted
    steps: [[0, 200, 200], [1.30, -150, 150], [1.66, -200, -200], [2.26, 0, 0]]
pucks:
  count: 1
  urdf: ../../urdf/lego_4x4_brick.urdf
  poses: [[0.8, 0.3600]]
trial:
  duration: 2.8
