name: evaluate
world: /work/main/worlds/line.yaml
set: {arena.blemish.radius: 0.01666666666666667, arena.field: worlds/fields/line-p3/field.png,
  arena.gamma: 1.8, arena.wall_offset: 0.019999999999999997, camera.ccc.min_block_area: 35,
  camera.dropout: 0.1, camera.latency: 0.03333333333333333, camera.lens.h_fov: 1.7453333333333332,
  camera.max_blocks_sent: 20, camera.mount.height: 0.1, camera.mount.pitch: 0.46542133333333335,
  camera.puck_range: 0.8, camera.robot_range: 0.173, physics.puck_friction: 0.25,
  physics.restitution: 0.13333333333333336, physics.skirt_friction: 0.3666666666666667,
  physics.skirt_skirt_friction: 0.6, physics.wall_friction: 0.1, pucks.count: 40,
  pucks.min_wall_distance: 0.05, pucks.urdf: urdf/lego_4x4_brick.urdf, robots.controller.black_from_current_right: true,
  robots.controller.black_threshold: 0.2, robots.controller.omega_max: 3.5, robots.controller.recovery_change: 0.037500000000000006,
  robots.controller.recovery_duration: 1.0833333333333333, robots.controller.recovery_encoders_gate: false,
  robots.controller.recovery_omega_max: 2.75, robots.controller.recovery_omega_min: -2.75,
  robots.controller.recovery_speed_max: 0.25949999999999995, robots.controller.recovery_stall_fraction: 0.0,
  robots.controller.recovery_window: 3.0, robots.controller.slow_fraction: 0.16666666666666669,
  robots.controller.type: oc2, robots.controller.v_max: 0.15216666666666667, robots.drive.steering_efficiency: 0.78,
  robots.drive.track_friction: 0.8, robots.marker.height: 0.05916666666666667, robots.marker.length: 0.04,
  robots.marker.radius: 0.03166666666666666, robots.motor.time_constant: 0.075, robots.phototransistors.half_angle: 0.82,
  robots.phototransistors.noise: 8.333333333333334e-06, robots.phototransistors.queue_length: 6,
  trial.record_rate: 0}
grid:
  robots.count: [2, 3, 4]
trials: 1
seed: 103
duration: 240.0
plots: [pucks_in_goal]
