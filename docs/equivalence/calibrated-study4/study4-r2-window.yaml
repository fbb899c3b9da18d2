# Study 4's condition of 2 OC2 robots with the calibrated profile but the published profile's stuck
# test (recovery_window 2 s, recovery_change 0.02): asks whether the calibrated profile's shorter,
# finer stuck test is what makes fast gather more than full with it (study4-r2.yaml, the same
# seeds, gives +2.11; the published profile −1.41).
name: study4-cal-r2-window
world: worlds/line.yaml
profile: worlds/profiles/calibrated.yaml
set:
  robots.controller.type: oc2
  robots.count: 2
  pucks.count: 40
  pucks.min_wall_distance: 0.05
  robots.controller.recovery_window: 2.0
  robots.controller.recovery_change: 0.02
  trial.record_rate: 0
trials: 150
seed: 4
duration: 240
