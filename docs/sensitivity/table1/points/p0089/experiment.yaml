name: evaluate
world: /work/main/worlds/line.yaml
set: {arena.blemish.radius: 0.0, arena.field: worlds/fields/line-p1/field.png, arena.gamma: 1.8,
  arena.wall_offset: 0.0, camera.ccc.min_block_area: 5, camera.dropout: 0.0, camera.latency: 0.06,
  camera.lens.h_fov: 1.9198666666666666, camera.max_blocks_sent: 4, camera.mount.height: 0.08,
  camera.mount.pitch: 0.698132, camera.puck_range: 0.35, camera.robot_range: 0.21533333333333332,
  physics.puck_friction: 0.33333333333333337, physics.restitution: 0.3, physics.skirt_friction: 0.3,
  physics.skirt_skirt_friction: 0.26666666666666666, physics.wall_friction: 0.43333333333333335,
  pucks.count: 40, pucks.min_wall_distance: 0.05, pucks.urdf: urdf/lego_2x2_brick.urdf,
  robots.controller.black_from_current_right: true, robots.controller.black_threshold: 0.08,
  robots.controller.omega_max: 2.0, robots.controller.recovery_change: 0.035, robots.controller.recovery_duration: 1.5,
  robots.controller.recovery_encoders_gate: true, robots.controller.recovery_omega_max: 4.5,
  robots.controller.recovery_omega_min: -4.5, robots.controller.recovery_speed_max: 0.346,
  robots.controller.recovery_stall_fraction: 0.0, robots.controller.recovery_window: 3.0,
  robots.controller.slow_fraction: 0.0, robots.controller.type: oc2, robots.controller.v_max: 0.21333333333333332,
  robots.drive.steering_efficiency: 0.8266666666666667, robots.drive.track_friction: 1.0333333333333334,
  robots.marker.height: 0.07666666666666666, robots.marker.length: 0.05, robots.marker.radius: 0.04,
  robots.motor.time_constant: 0.04666666666666666, robots.phototransistors.half_angle: 0.6,
  robots.phototransistors.noise: 6.666666666666667e-06, robots.phototransistors.queue_length: 0,
  trial.record_rate: 0}
grid:
  robots.count: [2, 3, 4]
trials: 1
seed: 101
duration: 240.0
plots: [pucks_in_goal]
