# The small example calibration shipped in docs/example-calibration/ (docs/calibration.md): three
# controller and camera unknowns that docs/oc2-diagnosis.md §7-9 found to move the swarm's result
# (the turn rate, the recovery's reverse, how far a robot sees another), fitted to Table I on the
# default trial. Small on purpose: it ran beside six other jobs on a shared 2-core machine, so its
# budget is 2 evaluations of 2 trials per robot count and 1 candidate confirmed on 3 fresh trials
# per count. That is a demonstration of the machinery on the real design, not a fit: a calibration
# of the question needs the register's influential keys, 4 trials per count and some 60-100
# evaluations (docs/calibration.md, "What the full calibration takes"). Raise `budget` and run it
# again with --resume to extend the same study (budget and confirm do not enter the study's hash).
name: example
world: worlds/line.yaml
hardware: worlds/calibration/table1.yaml
unknowns:
  robots.controller.omega_max: {}
  robots.controller.recovery_duration: {}
  camera.robot_range: {}
objective: nll
trials: 2
seed: 1000
budget: 2
sampler: {type: tpe, seed: 0, startup: 3}
confirm: {candidates: 1, trials: 3, seed: 1001}
