name: evaluate
world: /work/main/worlds/line.yaml
set: {arena.blemish.radius: 0.0, arena.field: worlds/fields/line-p1/field.png, arena.gamma: 2.3333333333333335,
  arena.wall_offset: 0.019999999999999997, camera.ccc.min_block_area: 35, camera.dropout: 0.19999999999999998,
  camera.latency: 0.06, camera.lens.h_fov: 1.5708, camera.max_blocks_sent: 4, camera.mount.height: 0.10666666666666666,
  camera.mount.pitch: 0.46542133333333335, camera.puck_range: 0.65, camera.robot_range: 0.3,
  physics.puck_friction: 0.33333333333333337, physics.restitution: 0.13333333333333336,
  physics.skirt_friction: 0.43333333333333335, physics.skirt_skirt_friction: 0.6,
  physics.wall_friction: 0.1, pucks.count: 40, pucks.min_wall_distance: 0.05, pucks.urdf: urdf/lego_4x4_plate.urdf,
  robots.controller.black_from_current_right: false, robots.controller.black_threshold: 0.2,
  robots.controller.omega_max: 4.833333333333333, robots.controller.recovery_change: 0.035,
  robots.controller.recovery_duration: 1.5, robots.controller.recovery_encoders_gate: false,
  robots.controller.recovery_omega_max: 1.0, robots.controller.recovery_omega_min: -1.0,
  robots.controller.recovery_speed_max: 0.346, robots.controller.recovery_stall_fraction: 0.6,
  robots.controller.recovery_window: 1.0, robots.controller.slow_fraction: 0.3333333333333333,
  robots.controller.type: oc2, robots.controller.v_max: 0.12, robots.drive.steering_efficiency: 0.66,
  robots.drive.track_friction: 1.0333333333333334, robots.marker.height: 0.05, robots.marker.length: 0.030000000000000002,
  robots.marker.radius: 0.04, robots.motor.time_constant: 0.1, robots.phototransistors.half_angle: 1.0,
  robots.phototransistors.noise: 2.0e-05, robots.phototransistors.queue_length: 8,
  trial.record_rate: 0}
grid:
  robots.count: [2, 3, 4]
trials: 1
seed: 101
duration: 240.0
plots: [pucks_in_goal]
