# Study 4's condition of 1 OC2 robot, 150 trials, seed 4: fast at 200 Hz (10 sweeps), one of fast's changes undone
# at a time to find which makes fast's robot recover less than full's (docs/fidelity.md).
name: study4-r1-rate200
world: ../../../worlds/line.yaml
profile: ../../../worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  robots.count: 1
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
  physics.fidelity: fast
  physics.fast.rate: 200
trials: 150
seed: 4
duration: 240
