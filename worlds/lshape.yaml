# The L-shape world of the paper's simulation study (§IV-A, Fig. "L shape"): as worlds/line.yaml
# (4 Zumo 32U4 robots, 40 red 4x4 Lego bricks >= 5 cm from the boundary, 240 s of OC2 with the
# paper's masks) on the L field (worlds/fields/L). worlds/experiments/lshape.yaml varies the
# puck-sensing range (camera.puck_range) on it.
arena:
  tv: urdf/lg_75uk6190.urdf
  field: worlds/fields/L/field.png
  eval: worlds/fields/L/eval.png
robots:
  count: 4
  urdf: urdf/zumo32u4.urdf
  min_wall_distance: 0.05
  controller: {type: oc2, puck_mask: 13, align_mask: 18}
pucks:
  count: 40
  urdf: urdf/lego_4x4_brick.urdf
  min_wall_distance: 0.05
trial:
  duration: 240
  seed: 1
  record_rate: 10
  metric_rate: 1
  stuck_contact_time: 2
physics:
  rate: 250
