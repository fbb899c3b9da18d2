# Health target world (physics issue): 16 wandering robots and 100 pucks for 10 minutes.
# Targets: 0 escaped pucks, 0 NaN, penetration <= 2 mm in 99.9 % of steps.
#
# The robots wander at full speed (0.65 m/s, 2.6 mm a step), faster than OC2 ever drives, and in
# a crowd. With the physics defaults (tuned on the OC2 trial) 0.25-0.29 % of its steps have a
# contact deeper than 2 mm (seeds 7-10): most are first impacts on resting pucks and squeezes
# between robots. These two settings meet the target on seeds 7-10 (0.034-0.056 % of steps,
# p99.9 1.55-1.71 mm) at 1.35x the CPU time (README "Health"). Use them for any world of fast,
# crowded robots.
robots:
  count: 16
  controller: {type: wander}
pucks:
  count: 100
physics:
  speculative_steps: 1.5   # time steps of approach covered by speculative contacts (default 0)
  solver_iterations: 30    # solver sweeps per step (default 20)
trial:
  duration: 600
  seed: 7
  record_rate: 2
