name: evaluate
world: /work/wt/calibrate/worlds/line.yaml
set:
  camera.robot_range: 0.2828041775291803
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  robots.controller.omega_max: 5.699237253942957
  robots.controller.recovery_duration: 1.1448353677413357
  robots.controller.type: oc2
  trial.record_rate: 0
grid:
  robots.count:
  - 1
  - 2
  - 3
  - 4
trials: 3
seed: 1001
duration: 240.0
plots:
- pucks_in_goal
