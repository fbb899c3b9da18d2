# Study 5, the laptop-sized slice: the PUCK_MASK x ALIGN_MASK sweep of masks.yaml cut to the cross
# through the paper's (13, 18): every PUCK_MASK with ALIGN_MASK 18 and every ALIGN_MASK with
# PUCK_MASK 13, 1 + 63 + 63 = 127 conditions instead of 4096, 3 trials each, the same world,
# camera and 120 s as masks.yaml. It answers "is 13 the best puck mask given 18, and 18 the best
# align mask given 13", not whether a pair far from both is better: that needs masks.yaml (a
# cluster job). About 35 min with -j 2 on this 2-core machine (docs/experiments.md).
name: masks-cross
report: masks
world: worlds/line.yaml
profile: worlds/profiles/published.yaml  # the published values (worlds/line.yaml names the calibrated ones)
set:
  robots.controller.type: oc2
  robots.count: 4
  pucks.count: 40
  camera.mode: geometric
  trial.record_rate: 0
grid:
  robots.controller.puck_mask: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63]
  robots.controller.align_mask: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63]
cross: {robots.controller.puck_mask: 13, robots.controller.align_mask: 18}
trials: 3
seed: 5
duration: 120
plots: [proportion_in_goal]
heatmap: {x: robots.controller.puck_mask, y: robots.controller.align_mask, metric: proportion_in_goal}
