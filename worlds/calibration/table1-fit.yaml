# The calibration of the default trial against Table I (docs/calibration.md, docs/example-calibration/).
# Base: the best point of the stage-2 sensitivity design (p0166, docs/sensitivity.md), which
# gathered like the hardware at 1 and 4 robots on fresh seeds; every unknown not fitted keeps its
# value there. Fitted: the four unknowns whose effect on Table I stands above the noise inside the
# cut register (stage 2's ranks 1, 2, 3 and 7), the next one (rank 4) and the turn rate that
# decides the orbit's sense, each over its cut range; the search starts from p0166 itself. Budget sized for a 2-core machine: 3 trials per count
# (the NLL's noise is 3.8 at 3 against 3.5 at 4, docs/calibration.md) and the best 3 re-run on 6
# fresh trials per count to pick the winner; its fresh-seed Table I of 30 trials a count is the
# validation's (worlds/experiments/hardware.yaml with --profile worlds/profiles/calibrated.yaml).
name: table1-fit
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
trials: 3
seed: 3000
budget: 32
sampler: {type: tpe, seed: 0, startup: 8}
confirm: {candidates: 3, trials: 6, seed: 3001}
