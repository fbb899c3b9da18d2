# Health target world (physics issue): 16 wandering robots and 100 pucks for 10 minutes.
# Targets: 0 escaped pucks, 0 NaN, penetration <= 2 mm in 99.9 % of steps.
robots:
  count: 16
  controller: {type: wander}
pucks:
  count: 100
trial:
  duration: 600
  seed: 7
  record_rate: 2
