# Study 4's condition of 3 OC2 robots, 150 trials, for the equivalence of physics fidelities
# (the fast side: physics.fidelity fast). Same world, set and duration as worlds/experiments/hardware.yaml.
name: study4-r3-fast20
world: ../../../worlds/line.yaml
profile: ../../../worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  robots.count: 3
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
  physics.fidelity: fast
  physics.fast.solver_iterations: 20
trials: 150
seed: 4
duration: 240
