# The published profile: the twin's documented defaults for the Table I trial (the keys of
# worlds/line.yaml without its profile: line, with worlds/experiments/hardware.yaml), each marked
# with where it comes from:
#   paper      Vardy & Ibrahim, "A Swarm of Simple Robots Constructing Planar Shapes"
#   datasheet  a vendor's datasheet, library or firmware default (docs/hardware.md)
#   twin       the twin's choice where neither says: an unknown of the register
#              (worlds/calibration/unknowns.yaml, docs/unknowns.md), with its plausible range there
# It names every key the calibrated profile names, so it replaces that profile wholly; it is the
# baseline a calibrated profile is compared with, and the profile the studies in
# worlds/experiments/ name. Use: zumotwin run worlds/line.yaml --profile worlds/profiles/published.yaml

# --- from the paper ---
robots.controller.puck_mask: 13        # paper §III: PUCK_MASK, the best of the 64 x 64 sweep
robots.controller.align_mask: 18       # paper §III: ALIGN_MASK
robots.controller.recovery: true       # paper, Algorithm 1 lines 1-4
pucks.count: 40                        # paper §IV-B: 40 pucks
pucks.min_wall_distance: 0.05          # paper §IV-B: placed >= 5 cm from the boundary
robots.min_wall_distance: 0.05         # paper §IV-B
trial.duration: 240                    # paper §IV-B: 4 minutes

# --- from datasheets and vendor software ---
robots.phototransistors.timeout: 0.002     # datasheet: Zumo32U4LineSensors default 2000 us
camera.frame_rate: 50                      # datasheet: Pixy colour connected components, 50 fps
camera.ccc.min_brightness: 0.1             # datasheet: Pixy firmware default
camera.ccc.merge_distance: 7               # datasheet: Pixy firmware MAX_MERGE_DIST
robots.motor.gear_ratio: 75                # datasheet: Pololu's example tuning (75:1 HP); the
                                           # paper does not name the ratio

# --- the twin's choices (the register of unknowns) ---
robots.controller.omega_max: 3.0                     # twin: orbits clockwise (kinematic model)
robots.controller.v_max: 0.173                       # twin: 2D simulator's step at 50 Hz
robots.controller.slow_fraction: 0.25                # twin: 2D simulator's slowStraight
robots.controller.black_threshold: 0.05              # twin
robots.controller.black_from_current_right: true     # twin
robots.phototransistors.queue_length: 6              # twin: ~20 mm of travel
robots.controller.recovery_window: 2.0               # twin
robots.controller.recovery_change: 0.02              # twin
robots.controller.recovery_duration: 0.5             # twin
robots.controller.recovery_speed_max: 0.173          # twin
robots.controller.recovery_omega_max: 3.125          # twin
robots.controller.recovery_omega_min: -3.125         # twin (mirror of recovery_omega_max)
robots.controller.recovery_stall_fraction: 0.0       # twin: encoders unused, as the paper
robots.controller.recovery_encoders_gate: false      # twin
camera.robot_range: 0.24206                          # twin: 2D simulator's robot region
camera.puck_range: 0.72618                           # twin: 2D simulator's puckViewRadius
camera.lens.h_fov: 1.9198621771937625                # twin: 110 deg wide-angle lens
camera.latency: 0.03                                 # twin
camera.max_blocks_sent: 8                            # twin: I2C budget at 100 kHz
camera.ccc.min_block_area: 20                        # twin: the Pixy default, kept
camera.dropout: 0.0                                  # twin: no drop-outs
camera.mount.height: 0.12                            # twin: the lens sees the wedge's apex
camera.mount.pitch: 0.523598776                      # twin: 30 deg down
arena.field: worlds/fields/line/field.png            # twin: fall-off exponent 2
arena.gamma: 2.2                                     # twin
arena.blemish.radius: 0.0                            # twin: no blemish
arena.wall_offset: 0.0                               # twin: walls on the screen edge
robots.drive.track_friction: 1.0                     # twin
robots.drive.steering_efficiency: 0.77               # twin
physics.puck_friction: 0.35                          # twin
physics.skirt_friction: 0.4                          # twin
physics.skirt_skirt_friction: 0.4                    # twin
physics.wall_friction: 0.4                           # twin
physics.restitution: 0.1                             # twin
robots.motor.time_constant: 0.05                     # twin
robots.phototransistors.noise: 5.0e-6                # twin
pucks.urdf: urdf/lego_4x4_brick.urdf                 # twin: a 4x4 brick
robots.phototransistors.half_angle: 1.0471975511965976  # twin: +-60 deg
robots.marker.radius: 0.025                          # twin
robots.marker.length: 0.035                          # twin
robots.marker.height: 0.065                          # twin
