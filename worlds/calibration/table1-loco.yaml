# Leave one robot count out (docs/calibration.md, "Checks on what the fit did not see"): the fit of
# table1-fit.yaml on three of Table I's robot counts, predicting the fourth. Run once per count:
#   zumotwin calibrate worlds/calibration/table1-loco.yaml --hold-out R --out DIR
# Budget: 6 evaluations of 2 trials per count (the start and 5 of the sampler), the winner
# confirmed on 6 fresh trials per count, about 9 min on 2 cores each: a quarter of the
# full fit's trials, so the four fit in the time of one. The base and the start are
# table1-fit.yaml's, p0166; it was picked from the sensitivity design on its 2-4 robot results
# (design seeds 100), so only the 1-robot prediction is wholly blind to the count it predicts.
name: table1-loco
world: worlds/line.yaml
hardware: worlds/calibration/table1.yaml
profile: docs/sensitivity/working/best-points/p0166/profile.yaml
start: profile
unknowns:
  physics.wall_friction: {}
  arena.field: {}
  robots.controller.recovery_stall_fraction: {range: [0.0, 0.45]}
  robots.controller.recovery_change: {range: [0.0125, 0.05]}
  physics.restitution: {}
  robots.controller.omega_max: {range: [2.5, 3.5]}
objective: nll
trials: 2
seed: 3100
budget: 6
sampler: {type: tpe, seed: 0, startup: 3}
confirm: {candidates: 1, trials: 6, seed: 3101}
