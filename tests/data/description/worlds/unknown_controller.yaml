# Test fixture: a controller type that does not exist.
robots:
  controller:
    type: spiral
