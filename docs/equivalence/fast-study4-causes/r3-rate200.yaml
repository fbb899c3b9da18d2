# Study 4's condition of 3 OC2 robots, 150 trials, seed 4, at fast with physics.fast.rate 200 (10 sweeps):
# the rate that removed fast's bias at 1 robot, checked at the other counts (docs/fidelity.md).
name: study4-r3-rate200
world: ../../../worlds/line.yaml
profile: ../../../worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  robots.count: 3
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
  physics.fidelity: fast
  physics.fast.rate: 200
trials: 150
seed: 4
duration: 240
