name: study4-cal-r2-brick-fast
world: /work/wt/runs/worlds/line.yaml
profile: worlds/profiles/calibrated.yaml
set:
  robots.controller.type: oc2
  robots.count: 2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  pucks.urdf: urdf/lego_4x4_brick.urdf
  trial.record_rate: 0
  physics.fidelity: fast
trials: 150
seed: 4
duration: 240
