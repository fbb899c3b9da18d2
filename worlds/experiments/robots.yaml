# Study 1 (paper §IV-A, Fig. "Performance in simulator on the line shape when the number of robots is
# varied"): 1, 2, 4, 8, 16 robots on the line field with 40 pucks, 30 trials each; the proportion of
# pucks touching the goal over time with 95 % bands.
# Duration: the paper's simulator has no time unit; at the OC2 forward speed v_max = 0.173 m/s one
# of its steps (3.46 mm of travel, docs/peer-2d-simulator.md §1, §4) is one 50 Hz control tick, 0.02 s.
# Its run length is not in the repository; 240 s = 12 000 of its steps, the length of the hardware
# trials, so the robot-count curves and Table I share one time axis.
name: robots
report: robots
world: worlds/line.yaml
profile: worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  pucks.count: 40
  trial.record_rate: 0   # no trace.csv: 150 runs x 44 bodies x 2400 rows is 1 GB
grid:
  robots.count: [1, 2, 4, 8, 16]
trials: 30
seed: 1
duration: 240
plots: [proportion_in_goal]
