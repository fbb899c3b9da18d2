# The default trial: the paper's hardware set-up (§IV-B) on the LG 75UK6190: 4 Zumo 32U4 robots and
# 40 red 4x4 Lego bricks placed at random >= 5 cm from the boundary, 240 s.
# Until Orbital Construction 2.0 lands (control issue) the robots run the `wander` calibration
# controller: drive, and turn away at random from walls and robots seen by the proximity sensors.
arena:
  tv: urdf/lg_75uk6190.urdf
robots:
  count: 4
  urdf: urdf/zumo32u4.urdf
  min_wall_distance: 0.05
  controller: {type: wander}
pucks:
  count: 40
  urdf: urdf/lego_4x4_brick.urdf
  min_wall_distance: 0.05
trial:
  duration: 240
  seed: 1
  record_rate: 10
physics:
  rate: 250
