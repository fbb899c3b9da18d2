name: study4-cal-r2-window-full
world: /work/wt/runs/worlds/line.yaml
profile: worlds/profiles/calibrated.yaml
set:
  robots.controller.type: oc2
  robots.count: 2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  robots.controller.recovery_window: 2.0
  robots.controller.recovery_change: 0.02
  trial.record_rate: 0
  physics.fidelity: full
trials: 150
seed: 4
duration: 240
