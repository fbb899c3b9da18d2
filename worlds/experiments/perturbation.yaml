# Study 3 (paper §IV-A, Fig. "all pucks are randomly repositioned at time step 2500"): 4 robots, 40
# pucks, 30 trials; every puck moved to a fresh random place mid-trial. Step 2500 of the paper's
# simulator = 2500 x 0.02 s = 50 s (one step per 50 Hz tick at v_max = 0.173 m/s,
# docs/peer-2d-simulator.md §1). 150 s in all (7500 of its steps) leaves 100 s to recover.
name: perturbation
report: perturbation
world: worlds/line.yaml
set:
  robots.controller.type: oc2
  robots.count: 4
  pucks.count: 40
  trial.reposition_pucks_at: 50
  trial.record_rate: 0
trials: 30
seed: 3
duration: 150
plots: [proportion_in_goal]
