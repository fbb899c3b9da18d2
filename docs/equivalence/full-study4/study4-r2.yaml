# Study 4's condition of 2 OC2 robots, 150 trials, for the equivalence of physics fidelities
# (the full side). Same world, set and duration as worlds/experiments/hardware.yaml.
name: study4-r2
world: worlds/line.yaml
profile: worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  robots.count: 2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
trials: 150
seed: 4
duration: 240
