# Study 4's condition of 1 OC2 robot(s), 150 trials, with the calibrated profile, for the
# equivalence of physics fidelities under the profile a calibration starts from. Same world, set,
# seed and duration as ../full-study4/study4-r1.yaml; only the profile differs.
name: study4-cal-r1
world: worlds/line.yaml
profile: worlds/profiles/calibrated.yaml
set:
  robots.controller.type: oc2
  robots.count: 1
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  trial.record_rate: 0
trials: 150
seed: 4
duration: 240
