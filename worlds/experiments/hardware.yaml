# Study 4 (paper §IV-B, Table I): 1, 2, 3, 4 robots, 40 pucks placed >= 5 cm from the boundary
# (worlds/line.yaml: pucks.min_wall_distance 0.05), 240 s (4 minutes, as on the hardware); pucks
# within or touching the goal at the end. The paper ran 3 trials per count; 30 here for statistics,
# the first 3 listed beside the paper's 3 in report.md. Stuck events per trial from summary.json.
name: hardware
report: hardware
world: worlds/line.yaml
profile: worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
grid:
  robots.count: [1, 2, 3, 4]
trials: 30
seed: 4
duration: 240
plots: [pucks_in_goal, proportion_in_goal]
