# Study 2 (paper §IV-A, Fig. "L shape"): puck-sensing range 420, 100 and 80 units of the paper's
# simulator (its pixels: 1.729 mm each, 960 px across the 1.66 m screen, docs/peer-2d-simulator.md §1)
# = 0.726, 0.173 and 0.138 m; final proportion in the goal and the shape gathered.
# Needs camera.puck_range (the Pixy camera branch) and worlds/lshape.yaml's L field (fields branch).
# 240 s as study 1.
name: lshape
report: lshape
world: worlds/lshape.yaml
set:
  robots.controller.type: oc2
  robots.count: 4
  pucks.count: 40
  trial.record_rate: 1   # a coarse trace for overhead renders of the final state
grid:
  camera.puck_range: [0.72618, 0.1729, 0.13832]
trials: 30
seed: 2
duration: 240
plots: [proportion_in_goal]
