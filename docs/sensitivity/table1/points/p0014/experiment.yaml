name: evaluate
world: /work/main/worlds/line.yaml
set: {arena.blemish.radius: 0.05, arena.field: worlds/fields/line-p3/field.png, arena.gamma: 2.6,
  arena.wall_offset: 0.009999999999999998, camera.ccc.min_block_area: 35, camera.dropout: 0.0,
  camera.latency: 0.04666666666666666, camera.lens.h_fov: 1.7453333333333332, camera.max_blocks_sent: 15,
  camera.mount.height: 0.12, camera.mount.pitch: 0.349066, camera.puck_range: 0.8,
  camera.robot_range: 0.25766666666666665, physics.puck_friction: 0.5, physics.restitution: 0.21666666666666667,
  physics.skirt_friction: 0.3, physics.skirt_skirt_friction: 0.1, physics.wall_friction: 0.1,
  pucks.count: 40, pucks.min_wall_distance: 0.05, pucks.urdf: urdf/lego_2x2_brick.urdf,
  robots.controller.black_from_current_right: false, robots.controller.black_threshold: 0.2,
  robots.controller.omega_max: 3.4166666666666665, robots.controller.recovery_change: 0.05,
  robots.controller.recovery_duration: 0.6666666666666666, robots.controller.recovery_encoders_gate: false,
  robots.controller.recovery_omega_max: 2.75, robots.controller.recovery_omega_min: -2.75,
  robots.controller.recovery_speed_max: 0.173, robots.controller.recovery_stall_fraction: 0.6,
  robots.controller.recovery_window: 3.0, robots.controller.slow_fraction: 0.0, robots.controller.type: oc2,
  robots.controller.v_max: 0.21333333333333332, robots.drive.steering_efficiency: 0.91,
  robots.drive.track_friction: 0.8, robots.marker.height: 0.09, robots.marker.length: 0.02,
  robots.marker.radius: 0.03166666666666666, robots.motor.time_constant: 0.07333333333333333,
  robots.phototransistors.half_angle: 0.7999999999999999, robots.phototransistors.noise: 6.666666666666668e-06,
  robots.phototransistors.queue_length: 8, trial.record_rate: 0}
grid:
  robots.count: [2, 3, 4]
trials: 1
seed: 100
duration: 240.0
plots: [pucks_in_goal]
