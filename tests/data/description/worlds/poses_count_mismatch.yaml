# Test fixture: two robots, three poses.
robots:
  count: 2
  poses: [[0.1, 0.1, 0], [0.2, 0.2, 0], [0.3, 0.3, 0]]
