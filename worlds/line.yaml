# The default trial: the paper's hardware trial (§IV-B) on the LG 75UK6190: 4 Zumo 32U4 robots and
# 40 red 4x4 Lego bricks placed at random >= 5 cm from the boundary, the line-segment field on the
# TV (worlds/fields/line), 240 s of Orbital Construction 2.0 with the paper's masks. Scored by
# the pucks on the goal mask (metrics.csv, summary.json).
# What the paper does not publish (friction, the field's fall-off, the recovery's stall test, ...)
# takes the calibrated profile's values: on data the fit did not see they come nearer the hardware
# than the published defaults (docs/validation.md). --profile worlds/profiles/published.yaml gives
# the published defaults instead.
profile: worlds/profiles/calibrated.yaml
arena:
  tv: urdf/lg_75uk6190.urdf
  field: worlds/fields/line/field.png
  eval: worlds/fields/line/eval.png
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
