# p0166 of the stage-2 design on 5 fresh trials a count (seed 2029, disjoint from the design's 100-105)
name: p0166-fresh
report: hardware
world: ../../../../worlds/line.yaml
profile: profile.yaml
set:
  robots.controller.type: oc2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
grid:
  robots.count: [1, 2, 3, 4]
trials: 5
seed: 2029
duration: 240
