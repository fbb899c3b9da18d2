# One robot spinning in place, setSpeeds(-200, 200) for 5 s: checks the yaw rate against
# steering_efficiency x (v_r - v_l) / gauge.
robots:
  count: 1
  poses: [[0.8245, 0.464, 0.0]]
  controller: {type: constant, left: -200, right: 200}
pucks:
  count: 0
trial:
  duration: 5
