# Study 4's condition of 1 OC2 robot, 150 trials, seed 4: fast with Bullet's 0.2 m/s restitution threshold, one of fast's changes undone
# at a time to find which makes fast's robot recover less than full's (docs/fidelity.md).
name: study4-r1-thr02
world: ../../../worlds/line.yaml
set:
  robots.controller.type: oc2
  robots.count: 1
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
  physics.fidelity: fast
  physics.fast.restitution_threshold: 0.2
trials: 150
seed: 4
duration: 240
