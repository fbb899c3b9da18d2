# The calibrated profile: the default trial's unknowns fitted to the paper's Table I
# (`zumotwin calibrate worlds/calibration/table1-fit.yaml`, docs/example-calibration/,
# docs/calibration.md). Every value lies inside its range in worlds/calibration/unknowns.yaml.
# worlds/line.yaml names it (its profile: key), so `zumotwin run worlds/line.yaml` runs with it; the
# studies name the published profile, so: zumotwin experiment worlds/experiments/hardware.yaml
# --profile worlds/profiles/calibrated.yaml
# docs/validation.md sets it beside the published profile on data the fit did not see.

# --- fitted: 32 evaluations of 3 trials per robot count on seed 3000, the winner of the best 3
# --- re-run on 6 fresh trials per count (seed 3001): trial 16 of docs/example-calibration
physics.wall_friction: 0.16166737412602938
arena.field: worlds/fields/line-p1/field.png
robots.controller.recovery_stall_fraction: 0.018777978723771134
robots.controller.recovery_change: 0.015203114769744305
physics.restitution: 0.07806489589858662
robots.controller.omega_max: 3.254476244203187

# --- not fitted: the best point of the stage-2 sensitivity design (p0166, docs/sensitivity.md;
# --- docs/sensitivity/working/best-points/p0166/profile.yaml), the fit's base and start
arena.blemish.radius: 0.0
arena.gamma: 2.2
arena.wall_offset: 0.01
camera.ccc.min_block_area: 5
camera.dropout: 0.0
camera.latency: 0.06
camera.lens.h_fov: 1.5708
camera.max_blocks_sent: 15
camera.mount.height: 0.1066666666666666
camera.mount.pitch: 0.698132
camera.puck_range: 0.35
camera.robot_range: 0.2576666666666666
physics.puck_friction: 0.3333333333333333
physics.skirt_friction: 0.5
physics.skirt_skirt_friction: 0.4333333333333333
pucks.urdf: urdf/lego_4x4_plate.urdf
robots.controller.black_from_current_right: true
robots.controller.black_threshold: 0.02
robots.controller.recovery_duration: 0.6666666666666667
robots.controller.recovery_encoders_gate: false
robots.controller.recovery_omega_max: 1.0
robots.controller.recovery_omega_min: -1.0
robots.controller.recovery_speed_max: 0.2594999999999999
robots.controller.recovery_window: 1.0
robots.controller.slow_fraction: 0.1666666666666666
robots.controller.v_max: 0.2165
robots.drive.steering_efficiency: 0.845
robots.drive.track_friction: 1.2666666666666666
robots.marker.height: 0.05
robots.marker.length: 0.03
robots.marker.radius: 0.04
robots.motor.time_constant: 0.02
robots.phototransistors.half_angle: 0.9466666666666668
robots.phototransistors.noise: 4.166666666666668e-06
robots.phototransistors.queue_length: 3
