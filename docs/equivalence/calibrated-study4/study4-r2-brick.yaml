# Study 4's condition of 2 OC2 robots with the calibrated profile but the published profile's puck,
# the 4 x 4 brick: asks whether the plate is what makes fast gather more than full with this profile
# (study4-r2.yaml, the same seeds, gives +2.11; the published profile −1.41).
name: study4-cal-r2-brick
world: worlds/line.yaml
profile: worlds/profiles/calibrated.yaml
set:
  robots.controller.type: oc2
  robots.count: 2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  pucks.urdf: urdf/lego_4x4_brick.urdf
  trial.record_rate: 0
trials: 150
seed: 4
duration: 240
