# Study 4's condition of 4 OC2 robots, 150 more trials on seed 5 (seed 4's 150 are r4-rate200 and
# full-study4/r4): with them fast at 200 Hz is compared on 300 trials a side, where 150 left the
# 4-robot difference (+2.99 [+0.94, +5.05]) overlapping 100 Hz's (docs/fidelity.md). The full side;
# `zumotwin equivalence` runs the fast side with --fast-set physics.fast.rate=200.
name: study4-r4-seed5
world: ../../../worlds/line.yaml
profile: ../../../worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  robots.count: 4
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
trials: 150
seed: 5
duration: 240
