# Study 4's condition of 4 OC2 robots with the calibrated profile, 150 more trials on seed 5
# (seed 4's 150 are r4/), as ../fast-study4-causes/r4-rate200-seed5.yaml did for the published
# profile: the two halves pooled compare 300 trials a side.
name: study4-cal-r4-seed5
world: worlds/line.yaml
profile: worlds/profiles/calibrated.yaml
set:
  robots.controller.type: oc2
  robots.count: 4
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
trials: 150
seed: 5
duration: 240
