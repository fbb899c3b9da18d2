name: evaluate
world: /work/main/worlds/line.yaml
set: {arena.blemish.radius: 0.05, arena.field: worlds/fields/line/field.png, arena.gamma: 2.2,
  arena.wall_offset: 0.0, camera.ccc.min_block_area: 35, camera.dropout: 0.3, camera.latency: 0.06,
  camera.lens.h_fov: 2.0944, camera.max_blocks_sent: 9, camera.mount.height: 0.1,
  camera.mount.pitch: 0.698132, camera.puck_range: 0.8, camera.robot_range: 0.25766666666666665,
  physics.puck_friction: 0.25, physics.restitution: 0.3, physics.skirt_friction: 0.5,
  physics.skirt_skirt_friction: 0.26666666666666666, physics.wall_friction: 0.1, pucks.count: 40,
  pucks.min_wall_distance: 0.05, pucks.urdf: urdf/lego_4x4_plate.urdf, robots.controller.black_from_current_right: false,
  robots.controller.black_threshold: 0.08, robots.controller.omega_max: 3.5, robots.controller.recovery_change: 0.0125,
  robots.controller.recovery_duration: 0.25, robots.controller.recovery_encoders_gate: true,
  robots.controller.recovery_omega_max: 2.75, robots.controller.recovery_omega_min: -2.75,
  robots.controller.recovery_speed_max: 0.0865, robots.controller.recovery_stall_fraction: 0.3,
  robots.controller.recovery_window: 1.0, robots.controller.slow_fraction: 0.5, robots.controller.type: oc2,
  robots.controller.v_max: 0.15216666666666667, robots.drive.steering_efficiency: 0.91,
  robots.drive.track_friction: 1.2666666666666666, robots.marker.height: 0.05916666666666667,
  robots.marker.length: 0.04, robots.marker.radius: 0.03166666666666666, robots.motor.time_constant: 0.03833333333333333,
  robots.phototransistors.half_angle: 1.0733333333333333, robots.phototransistors.noise: 0.0,
  robots.phototransistors.queue_length: 0, trial.record_rate: 0}
grid:
  robots.count: [2, 3, 4]
trials: 1
seed: 101
duration: 240.0
plots: [pucks_in_goal]
