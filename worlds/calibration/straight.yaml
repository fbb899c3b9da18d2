# One robot, setSpeeds(200, 200) for 5 s: checks the forward speed against duty x free speed.
robots:
  count: 1
  poses: [[0.3, 0.464, 0.0]]
  controller: {type: constant, left: 200, right: 200}
pucks:
  count: 0
trial:
  duration: 5
