# Study 5 (paper §III): every PUCK_MASK x ALIGN_MASK pair (64 x 64 = 4096 conditions) on the line
# field with the geometric camera, 3 trials each; heatmap of the final proportion in the goal and
# the rank of (13, 18) in report.md. 4 robots, 120 s (6000 of the paper's steps) keeps the sweep at
# 12 288 runs of 2 minutes: a cluster job (scripts/slurm/experiment.sbatch), not a laptop run.
# Needs camera.mode (the Pixy camera branch).
name: masks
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
trials: 3
seed: 5
duration: 120
heatmap: {x: robots.controller.puck_mask, y: robots.controller.align_mask, metric: proportion_in_goal}
