# A tiny fast world with known answers for the calibration's tests: robots that stand still
# (constant controller at 0), up to 8 pucks, 0.2 s. Pucks in the goal = pucks.count when
# pucks.min_wall_distance >= 0.134 m (frame 0.15 m less the puck's half-width), fewer below.
arena:
  tv: urdf/lg_75uk6190.urdf
  field: worlds/fields/line/field.png
  eval: eval.png
robots:
  count: 1
  urdf: urdf/zumo32u4.urdf
  min_wall_distance: 0.05
  controller: {type: constant, left: 0, right: 0}
pucks:
  count: 6
  urdf: urdf/lego_4x4_brick.urdf
  min_wall_distance: 0.05
trial:
  duration: 0.2
  seed: 1
  record_rate: 0
  metric_rate: 1
physics:
  rate: 250
