name: hardware-fast
world: /work/wt/fast/worlds/line.yaml
profile: /work/wt/fast/worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
  physics.fidelity: fast
  physics.fast.rate: 100
  physics.fast.planar: false
grid:
  robots.count:
  - 1
  - 2
  - 3
  - 4
trials: 30
seed: 4
duration: 240
plots:
- pucks_in_goal
- proportion_in_goal
