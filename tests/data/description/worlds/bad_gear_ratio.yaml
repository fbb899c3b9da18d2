# Test fixture: a gear ratio Pololu does not make for this motor line.
robots:
  motor:
    gear_ratio: 60
