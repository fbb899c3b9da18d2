# Study 4's condition of 1 OC2 robot, 150 trials, seed 4: fast with the URDF's walls, one of fast's changes undone
# at a time to find which makes fast's robot recover less than full's (docs/fidelity.md).
name: study4-r1-urdfwalls
world: ../../../worlds/line.yaml
set:
  robots.controller.type: oc2
  robots.count: 1
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
  physics.fidelity: fast
  physics.fast.wall_height: 0
  physics.fast.wall_thickness: 0
trials: 150
seed: 4
duration: 240
