name: evaluate
world: /work/wt/unknowns/worlds/line.yaml
set: {arena.blemish.radius: 0.0, arena.field: worlds/fields/line-p1/field.png, arena.gamma: 2.2,
  arena.wall_offset: 0.009999999999999998, camera.ccc.min_block_area: 20, camera.dropout: 0.19999999999999998,
  camera.latency: 0.03333333333333333, camera.lens.h_fov: 2.0944, camera.max_blocks_sent: 15,
  camera.mount.height: 0.12, camera.mount.pitch: 0.5817766666666666, camera.puck_range: 0.35,
  camera.robot_range: 0.21533333333333332, physics.puck_friction: 0.5, physics.restitution: 0.3,
  physics.skirt_friction: 0.43333333333333335, physics.skirt_skirt_friction: 0.1,
  physics.wall_friction: 0.43333333333333335, pucks.count: 40, pucks.min_wall_distance: 0.05,
  pucks.urdf: urdf/lego_4x4_plate.urdf, robots.controller.black_from_current_right: true,
  robots.controller.black_threshold: 0.02, robots.controller.omega_max: 3.1666666666666665,
  robots.controller.recovery_change: 0.0125, robots.controller.recovery_duration: 1.0833333333333333,
  robots.controller.recovery_encoders_gate: false, robots.controller.recovery_omega_max: 4.5,
  robots.controller.recovery_omega_min: -4.5, robots.controller.recovery_speed_max: 0.173,
  robots.controller.recovery_stall_fraction: 0.45, robots.controller.recovery_window: 3.0,
  robots.controller.slow_fraction: 0.0, robots.controller.type: oc2, robots.controller.v_max: 0.15216666666666667,
  robots.drive.steering_efficiency: 0.715, robots.drive.track_friction: 1.5, robots.marker.height: 0.05916666666666667,
  robots.marker.length: 0.05, robots.marker.radius: 0.015, robots.motor.time_constant: 0.03833333333333333,
  robots.phototransistors.half_angle: 1.2, robots.phototransistors.noise: 1.25e-05,
  robots.phototransistors.queue_length: 6, trial.record_rate: 0}
grid:
  robots.count: [2, 3, 4]
trials: 1
seed: 101
duration: 240.0
plots: [pucks_in_goal]
