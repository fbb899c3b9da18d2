# The pseudo-reality check on the real design (docs/calibration.md, docs/example-calibration-pseudo/):
# worlds/calibration/table1-fit.yaml unchanged but for its data, the pseudo-hardware's Table I
# (table1.yaml here, made by the twin with the hidden truth.yaml), and a budget of 20 evaluations
# (the real fit's 32 did not beat its start; 20 is what fits a 2-core machine beside the rest).
# Passes when the winner predicts every pseudo-hardware mean inside its 95 % interval and finds
# the three unknowns stage 2 ranks first within a tenth of their register ranges, stated before
# the run: the field exactly, physics.wall_friction within 0.05 of truth.yaml's (range 0.1-0.6),
# robots.controller.recovery_stall_fraction within 0.09 (range 0-0.9).
name: pseudo-fit
world: worlds/line.yaml
hardware: worlds/calibration/pseudo/table1.yaml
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
budget: 20
sampler: {type: tpe, seed: 0, startup: 8}
confirm: {candidates: 3, trials: 6, seed: 3001}
