name: evaluate
world: /work/wt/fidelity/worlds/line.yaml
set: {arena.blemish.radius: 0.0, arena.field: worlds/fields/line-p1/field.png, arena.gamma: 2.2,
  arena.wall_offset: 0.01, camera.ccc.min_block_area: 5, camera.dropout: 0.0, camera.latency: 0.06,
  camera.lens.h_fov: 1.5708, camera.max_blocks_sent: 15, camera.mount.height: 0.1066666666666666,
  camera.mount.pitch: 0.698132, camera.puck_range: 0.35, camera.robot_range: 0.2576666666666666,
  physics.puck_friction: 0.3333333333333333, physics.restitution: 0.16957945996647603,
  physics.skirt_friction: 0.5, physics.skirt_skirt_friction: 0.4333333333333333, physics.wall_friction: 0.5112213968054212,
  pucks.count: 40, pucks.min_wall_distance: 0.05, pucks.urdf: urdf/lego_4x4_plate.urdf,
  robots.controller.black_from_current_right: true, robots.controller.black_threshold: 0.02,
  robots.controller.omega_max: 3.378978009475082, robots.controller.recovery_change: 0.03464133158512558,
  robots.controller.recovery_duration: 0.6666666666666667, robots.controller.recovery_encoders_gate: false,
  robots.controller.recovery_omega_max: 1.0, robots.controller.recovery_omega_min: -1.0,
  robots.controller.recovery_speed_max: 0.2594999999999999, robots.controller.recovery_stall_fraction: 0.32496025469335976,
  robots.controller.recovery_window: 1.0, robots.controller.slow_fraction: 0.1666666666666666,
  robots.controller.type: oc2, robots.controller.v_max: 0.2165, robots.drive.steering_efficiency: 0.845,
  robots.drive.track_friction: 1.2666666666666666, robots.marker.height: 0.05, robots.marker.length: 0.03,
  robots.marker.radius: 0.04, robots.motor.time_constant: 0.02, robots.phototransistors.half_angle: 0.9466666666666668,
  robots.phototransistors.noise: 4.166666666666668e-06, robots.phototransistors.queue_length: 3,
  trial.record_rate: 0}
grid:
  robots.count: [1, 2, 3, 4]
trials: 3
seed: 3000
duration: 240.0
plots: [pucks_in_goal]
