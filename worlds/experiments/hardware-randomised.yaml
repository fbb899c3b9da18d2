# Study 4 (Table I) with every unknown of the register drawn per trial from its range
# (docs/unknowns.md, Domain randomisation): the same world, set, grid, trials and seed as
# hardware.yaml. Given to `zumotwin report` beside hardware.yaml's folder, the report sets the two
# side by side: how far the register's ranges alone widen the twin's prediction of a hardware trial.
name: hardware-randomised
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
randomize: all
trials: 30
seed: 4
duration: 240
plots: [pucks_in_goal, proportion_in_goal]
