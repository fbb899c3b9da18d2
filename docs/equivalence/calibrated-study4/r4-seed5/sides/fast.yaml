name: study4-cal-r4-seed5-fast
world: /work/wt/runs/worlds/line.yaml
profile: worlds/profiles/calibrated.yaml
set:
  robots.controller.type: oc2
  robots.count: 4
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
  physics.fidelity: fast
trials: 150
seed: 5
duration: 240
