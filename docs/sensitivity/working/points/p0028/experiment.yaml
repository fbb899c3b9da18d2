name: evaluate
world: /work/wt/unknowns/worlds/line.yaml
set: {arena.blemish.radius: 0.05, arena.field: worlds/fields/line-p3/field.png, arena.gamma: 2.4,
  arena.wall_offset: 0.03, camera.ccc.min_block_area: 5, camera.dropout: 0.19999999999999998,
  camera.latency: 0.04666666666666666, camera.lens.h_fov: 1.7453333333333332, camera.max_blocks_sent: 4,
  camera.mount.height: 0.10666666666666667, camera.mount.pitch: 0.349066, camera.puck_range: 0.8,
  camera.robot_range: 0.25766666666666665, physics.puck_friction: 0.5, physics.restitution: 0.21666666666666667,
  physics.skirt_friction: 0.3, physics.skirt_skirt_friction: 0.1, physics.wall_friction: 0.43333333333333335,
  pucks.count: 40, pucks.min_wall_distance: 0.05, pucks.urdf: urdf/lego_4x4_brick.urdf,
  robots.controller.black_from_current_right: false, robots.controller.black_threshold: 0.2,
  robots.controller.omega_max: 3.5, robots.controller.recovery_change: 0.05, robots.controller.recovery_duration: 1.5,
  robots.controller.recovery_encoders_gate: false, robots.controller.recovery_omega_max: 2.75,
  robots.controller.recovery_omega_min: -2.75, robots.controller.recovery_speed_max: 0.173,
  robots.controller.recovery_stall_fraction: 0.3, robots.controller.recovery_window: 3.0,
  robots.controller.slow_fraction: 0.0, robots.controller.type: oc2, robots.controller.v_max: 0.12,
  robots.drive.steering_efficiency: 0.78, robots.drive.track_friction: 1.2666666666666666,
  robots.marker.height: 0.0775, robots.marker.length: 0.02, robots.marker.radius: 0.015,
  robots.motor.time_constant: 0.02, robots.phototransistors.half_angle: 0.9466666666666665,
  robots.phototransistors.noise: 4.166666666666668e-06, robots.phototransistors.queue_length: 6,
  trial.record_rate: 0}
grid:
  robots.count: [2, 3, 4]
trials: 1
seed: 100
duration: 240.0
plots: [pucks_in_goal]
