# Test fixture: not YAML (an unclosed flow list).
robots:
  poses: [[0.1, 0.2, 0
trial: {duration: 3}
