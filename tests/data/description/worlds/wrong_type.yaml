# Test fixture: robots.count is not an integer.
robots:
  count: four
