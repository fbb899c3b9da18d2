# The pseudo-hardware's Table I (docs/example-calibration-pseudo/): study 4's design
# (worlds/experiments/hardware.yaml: 1-4 OC2 robots, 40 pucks >= 5 cm from the walls, 240 s) run
# with the hidden profile truth.yaml, 6 trials a count on seed 5000, disjoint from the fit's 3000
# and 3001 and the validation's 4. scripts/pseudo-table1.py turns its runs.csv into table1.yaml.
name: pseudo-truth-table1
world: worlds/line.yaml
profile: worlds/calibration/pseudo/truth.yaml
set:
  robots.controller.type: oc2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
grid:
  robots.count: [1, 2, 3, 4]
trials: 6
seed: 5000
duration: 240
plots: [pucks_in_goal]
