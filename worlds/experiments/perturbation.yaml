# Study 3 (paper §IV-A, Fig. "all pucks are randomly repositioned at time step 2500"): 4 robots, 40
# pucks, 30 trials; every puck moved to a fresh random place mid-trial. The paper moves them at its
# step 2500 (50 s, docs/peer-2d-simulator.md §1), once its robots have built part of the line. The
# twin's robots build slower: at 50 s its 4 robots have 0.11 of the pucks on the line, what a random
# placement leaves there, so moving them then tests nothing. The time is taken from the twin's own
# study-1 curve instead (docs/example-report/robots, 4 robots): it passes half of its 240 s level
# (0.52) at 120 s. Moving the pucks at 120 s of a 240 s trial leaves as long to recover as to build.
name: perturbation
report: perturbation
world: worlds/line.yaml
profile: worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  robots.count: 4
  pucks.count: 40
  trial.reposition_pucks_at: 120
  trial.record_rate: 0
trials: 30
seed: 3
duration: 240
plots: [proportion_in_goal]
