# Morris screening of the whole register of unknowns on Table I (zumotwin sensitivity; results in
# docs/sensitivity/ and docs/sensitivity.md). Budget: r (k + 1) points, k = 40 unknowns + the
# dummy = 41 factors, 42 points per trajectory, each point one 240 s trial at 2, 3 and 4 robots
# (126 runs per trajectory, ~14 CPU-minutes on an idle core): 8 trajectories ~110 CPU-minutes.
# 2-4 robots, not 1-4: the gap to the hardware is at 2-4 robots (1 robot gathers 32.5 of 40
# against the hardware's 35.3), and 1 robot would add a third of the cost again.
register: worlds/calibration/unknowns.yaml
factors: all
dummy: true
trajectories: 8
levels: 4
design_seed: 29
primary: pucks_multi
bootstrap: 2000
evaluation:
  trials: 1
  seed: 100        # the runs c0-t0 / c1-t0 / c2-t0 of every point get the same trial seeds (+ the dummy's level)
  counts: [2, 3, 4]
  duration: 240
