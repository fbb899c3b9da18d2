# Test fixture: a negative puck count.
pucks:
  count: -1
