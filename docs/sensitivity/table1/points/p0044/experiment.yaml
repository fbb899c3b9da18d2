name: evaluate
world: /work/main/worlds/line.yaml
set: {arena.blemish.radius: 0.03333333333333333, arena.field: worlds/fields/line/field.png,
  arena.gamma: 2.066666666666667, arena.wall_offset: 0.0, camera.ccc.min_block_area: 20,
  camera.dropout: 0.09999999999999999, camera.latency: 0.02, camera.lens.h_fov: 1.9198666666666666,
  camera.max_blocks_sent: 4, camera.mount.height: 0.09333333333333334, camera.mount.pitch: 0.5817766666666666,
  camera.puck_range: 0.5, camera.robot_range: 0.25766666666666665, physics.puck_friction: 0.3333333333333333,
  physics.restitution: 0.3, physics.skirt_friction: 0.5, physics.skirt_skirt_friction: 0.26666666666666666,
  physics.wall_friction: 0.43333333333333335, pucks.count: 40, pucks.min_wall_distance: 0.05,
  pucks.urdf: urdf/lego_2x2_brick.urdf, robots.controller.black_from_current_right: false,
  robots.controller.black_threshold: 0.14, robots.controller.omega_max: 6.25, robots.controller.recovery_change: 0.02,
  robots.controller.recovery_duration: 1.0833333333333333, robots.controller.recovery_encoders_gate: true,
  robots.controller.recovery_omega_max: 2.75, robots.controller.recovery_omega_min: -2.75,
  robots.controller.recovery_speed_max: 0.0865, robots.controller.recovery_stall_fraction: 0.3,
  robots.controller.recovery_window: 3.0, robots.controller.slow_fraction: 0.5, robots.controller.type: oc2,
  robots.controller.v_max: 0.26, robots.drive.steering_efficiency: 0.8266666666666667,
  robots.drive.track_friction: 1.0333333333333334, robots.marker.height: 0.05, robots.marker.length: 0.04,
  robots.marker.radius: 0.03166666666666666, robots.motor.time_constant: 0.04666666666666666,
  robots.phototransistors.half_angle: 1.2, robots.phototransistors.noise: 2.0e-05,
  robots.phototransistors.queue_length: 0, trial.record_rate: 0}
grid:
  robots.count: [2, 3, 4]
trials: 1
seed: 100
duration: 240.0
plots: [pucks_in_goal]
