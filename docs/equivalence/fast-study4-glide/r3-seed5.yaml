# Study 4's condition of 3 OC2 robots, 150 more trials on seed 5 (seed 4's 150 are
# ../full-study4/r3): with them fast with gliding pucks is compared on 300 trials a side, where
# 150 left its 3-robot interval crossing +4 (README.md). The full side; `zumotwin equivalence`
# runs the fast side with --fast-set physics.fast.gliding_pucks=true.
name: study4-r3-seed5
world: ../../../worlds/line.yaml
profile: ../../../worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  robots.count: 3
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
trials: 150
seed: 5
duration: 240
