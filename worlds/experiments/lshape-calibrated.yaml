# Study 2 (lshape.yaml) with the calibrated profile. The profile's field is the line with fall-off
# exponent 1 (worlds/fields/line-p1); the L study shows the L with that fall-off instead
# (worlds/fields/L-p1, the same goal mask as worlds/fields/L). `set:` applies after the profile.
name: lshape-calibrated
report: lshape
world: worlds/lshape.yaml
profile: worlds/profiles/calibrated.yaml
set:
  robots.controller.type: oc2
  robots.count: 4
  pucks.count: 40
  arena.field: worlds/fields/L-p1/field.png
  trial.record_rate: 1   # a coarse trace for overhead renders of the final state
grid:
  camera.puck_range: [0.72618, 0.1729, 0.13832]
trials: 30
seed: 2
duration: 240
plots: [proportion_in_goal]
