# The paper's hardware trials (Table I, "Summary of hardware trials"; §IV-B "Physical Robots"):
# 1-4 Zumo 32U4 robots running Orbital Construction 2.0 on the line field, 40 red 4x4 Lego pucks
# placed at random >= 5 cm from the boundary, 4 minutes (240 s); scored by the pucks within or
# touching the goal region at the end. 3 trials per robot count, in the paper's order (the third
# trial of 1 and of 4 robots is the paper's Fig. 6: 31 and 39). Source: Vardy et al., "A Swarm of
# Simple Robots Constructing Planar Shapes", Table I. Means 35.3 / 38.7 / 29.7 / 28.3.
# `zumotwin calibrate` fits the twin to these counts (docs/calibration.md); a pseudo-reality test
# hands it a file of this shape made from twin trials instead.
pucks: 40          # pucks in each trial: the largest possible count
duration: 240      # s, the trial length
counts:            # robot count -> pucks in the goal at the end of each trial
  1: [39, 36, 31]
  2: [40, 36, 40]
  3: [36, 40, 13]  # trial 3: "3 robots stuck together during later half of run, trapping 1 puck"
  4: [6, 40, 39]   # trial 1: "various combinations of robots stuck together throughout run"
