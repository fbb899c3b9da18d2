# Calibrated profile from `zumotwin calibrate example.yaml` (docs/calibration.md).
# Fitted: robots.controller.omega_max, robots.controller.recovery_duration, camera.robot_range to table1.yaml robot counts [1, 2, 3, 4],
# objective nll, 2 evaluations of 2 trials per count x 240 s (seed 1000),
# winner of 1 re-evaluated on 3 fresh trials per count (seed 1001): nll 50.646.
# Every other key keeps the world's value.
camera.robot_range: 0.2828041775291803
robots.controller.omega_max: 5.699237253942957
robots.controller.recovery_duration: 1.1448353677413357
