name: evaluate
world: /work/wt/calibrate/worlds/line.yaml
set:
  camera.robot_range: 0.21631052855041985
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  robots.controller.omega_max: 5.969691667075002
  robots.controller.recovery_duration: 0.36540397468674013
  robots.controller.type: oc2
  trial.record_rate: 0
grid:
  robots.count:
  - 1
  - 2
  - 3
  - 4
trials: 2
seed: 1000
duration: 240.0
plots:
- pucks_in_goal
