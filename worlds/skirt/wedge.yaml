# Skirt bench: two robots 0.45 m apart drive wedge to wedge, keep pushing 1.5 s after contact and
# back out (both randomised per trial). Pass: neither robot is stuck (moves < 5 mm and turns
# < 0.05 rad for 1 s while commanded): wedges that meet should glance off, not lock.
robots:
  count: 2
  poses: [[0.6, 0.464, 0.0], [1.05, 0.464, 3.1415926536]]
  controller:
    type: scripted
    steps: [[0, 200, 200], [1.95, -200, -200], [2.55, 0, 0]]
pucks:
  count: 0
trial:
  duration: 3.1
