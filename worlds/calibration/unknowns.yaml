# The register of unknowns: every world key whose value neither the paper (Vardy & Ibrahim, "A
# Swarm of Simple Robots Constructing Planar Shapes") nor a datasheet fixes, with the range a real
# Zumo swarm could plausibly have, today's default, and where the range comes from. The sensitivity
# study (`zumotwin sensitivity`), domain randomisation (`--randomize`), profile range checks and
# the calibration read this file; docs/unknowns.md shows it as a table.
#
# Entry fields:
#   key     a dotted world key (`zumotwin list`)
#   unit    its SI unit, or "-"
#   kind    real | int | choice
#   range   [lo, hi] for real and int (inclusive); choices: [...] for choice
#   value   the published default (worlds/profiles/published.yaml)
#   source  why this range
#   group   controller | camera | field | physics | noise | geometry
#   mirror  (optional) another key set to minus this value, for symmetric pairs
#
# Sources named here: docs/hardware.md (the project's hardware reference: datasheets, vendor
# firmware, the paper's photos), the authors' 2D simulator cwaggle `orbital_av` @ c37c73a
# (docs/oc2-diagnosis.md cites its figures) and docs/oc2-diagnosis.md's measurements.
unknowns:
  # --- the firmware's choices (Algorithm 1 is published, its constants are not) ---
  - key: robots.controller.omega_max
    unit: rad/s
    kind: real
    range: [2.0, 6.25]
    value: 3.0
    source: "not published; 6.25 is the 2D simulator's 0.125 rad per step on a 50 Hz tick, 2.5-3.5
      orbit clockwise in the kinematic model (docs/oc2-diagnosis.md §6-7); below 2 a robot cannot
      turn away from a wall within its recovery"
    group: controller
  - key: robots.controller.v_max
    unit: m/s
    kind: real
    range: [0.12, 0.26]
    value: 0.173
    source: "not published; 0.173 is the 2D simulator's 2 px per step at 50 Hz; +-30 % and up to
      40 % of the 75:1 drive's 0.65 m/s full speed (docs/hardware.md §3)"
    group: controller
  - key: robots.controller.slow_fraction
    unit: "-"
    kind: real
    range: [0.0, 0.5]
    value: 0.25
    source: "not published for the robots; the 2D simulator's slowStraight is 0.25 of forward;
      0 = stop instead of creeping (docs/oc2-diagnosis.md §9)"
    group: controller
  - key: robots.controller.black_threshold
    unit: "-"
    kind: real
    range: [0.02, 0.2]
    value: 0.05
    source: "not published ('R indicates black'); above calibration noise and the 8-bit field step,
      below the field outside the band except near the far corners"
    group: controller
  - key: robots.controller.black_from_current_right
    unit: "-"
    kind: choice
    choices: [true, false]
    value: true
    source: "which reading line 17 tests is not published: the queued R (the paper's text) or the
      right sensor as read now (docs/oc2-diagnosis.md §5-7)"
    group: controller
  - key: robots.phototransistors.queue_length
    unit: ticks
    kind: int
    range: [0, 12]
    value: 6
    source: "the paper says L and R pass through a fixed-length queue, not its length; 6 ticks is
      ~20 mm at v_max, the 2D simulator's L/R 21 mm behind C; 0-12 spans 0-40 mm"
    group: controller
  - key: robots.controller.recovery_window
    unit: s
    kind: real
    range: [1.0, 4.0]
    value: 2.0
    source: "recovery (lines 1-4) is published, its window is not; the controller keeps 5.1 s of
      history; under 1 s a robot turning in place would trigger it"
    group: controller
  - key: robots.controller.recovery_change
    unit: "-"
    kind: real
    range: [0.005, 0.05]
    value: 0.02
    source: "not published; from 5 readCalibrated steps above the sensor noise to 2.5x today's
      (docs/oc2-diagnosis.md §4)"
    group: controller
  - key: robots.controller.recovery_duration
    unit: s
    kind: real
    range: [0.25, 1.5]
    value: 0.5
    source: "not published; the 2D simulator's disabled backup was 20 steps (0.4 s at 50 Hz);
      1.5 s frees a wedged robot (docs/oc2-diagnosis.md §8)"
    group: controller
  - key: robots.controller.recovery_speed_max
    unit: m/s
    kind: real
    range: [0.0865, 0.346]
    value: 0.173
    source: "not published; the reverse speed is drawn in [recovery_speed_min 0.0865, this]; up to
      2 v_max (docs/oc2-diagnosis.md §9 tried doubled speeds)"
    group: controller
  - key: robots.controller.recovery_omega_max
    unit: rad/s
    kind: real
    range: [1.0, 6.25]
    value: 3.125
    mirror: robots.controller.recovery_omega_min
    source: "not published; the recovery's turn is drawn in [-this, this]; up to the 2D simulator's
      turn rate"
    group: controller
  - key: robots.controller.recovery_stall_fraction
    unit: "-"
    kind: real
    range: [0.0, 0.9]
    value: 0.0
    source: "a recovery that also reads the encoders is not in the paper (which names the field
      sensors only); 0 = encoders unused, up to 0.9 of the commanded belt travel counting as
      stalled (docs/oc2-diagnosis.md §4, 'what to try next' 3)"
    group: controller
  - key: robots.controller.recovery_encoders_gate
    unit: "-"
    kind: choice
    choices: [false, true]
    value: false
    source: "with the encoders read: stalled tracks start a recovery as a frozen field does
      (false), or a recovery needs both (true); no effect while recovery_stall_fraction is 0"
    group: controller
  # --- what the Pixy reports ---
  - key: camera.robot_range
    unit: m
    kind: real
    range: [0.173, 0.30]
    value: 0.24206
    source: "not published for the robots; 0.173 m is the 2D simulator's robotViewRadius,
      0.242 m its region reaching the other robot's centre (docs/oc2-diagnosis.md §8)"
    group: camera
  - key: camera.puck_range
    unit: m
    kind: real
    range: [0.35, 0.80]
    value: 0.72618
    source: "not published for the robots; the 2D simulator's puckViewRadius 420 px = 0.726 m;
      the paper's L-shape study also used 100 and 80 px; 0.80 m is about the farthest a 320 x 200
      Pixy resolves a 32 mm brick at 20 px"
    group: camera
  - key: camera.lens.h_fov
    unit: rad
    kind: real
    range: [1.5708, 2.0944]
    value: 1.9198621771937625
    source: "the paper names a wide-angle lens, not its model: 90-120 deg horizontal (pinhole
      f 1.8 mm gives 94 deg, f 1.2 mm 116 deg on the OV9715; docs/hardware.md §8)"
    group: camera
  - key: camera.latency
    unit: s
    kind: real
    range: [0.02, 0.06]
    value: 0.03
    source: "frame time 20 ms plus processing and the I2C read: 25-45 ms estimated
      (docs/hardware.md §10), widened"
    group: camera
  - key: camera.max_blocks_sent
    unit: "-"
    kind: int
    range: [4, 20]
    value: 8
    source: "blocks per 20 ms frame over I2C at 100 kHz: 8-10 estimated (docs/hardware.md §10);
      fewer if the firmware reads slowly, more at 400 kHz"
    group: camera
  - key: camera.ccc.min_block_area
    unit: px
    kind: int
    range: [5, 50]
    value: 20
    source: "the Pixy's 'Min block area' default is 20 px; the paper does not say whether it was
      changed"
    group: camera
  - key: camera.mount.height
    unit: m
    kind: real
    range: [0.08, 0.12]
    value: 0.12
    source: "the paper shows the Pixy on a post but gives no height: 80-120 mm is plausible for
      the post on the Zumo's plate (docs/hardware.md §8); below about 0.10 m the skirt's 27 mm wall
      can hide a puck at the wedge's apex (docs/oc2-diagnosis.md §3). camera.mount.forward stays
      0.05 m, the twin's choice"
    group: camera
  - key: camera.mount.pitch
    unit: rad
    kind: real
    range: [0.349066, 0.698132]
    value: 0.523598776
    source: "the Pixy's tilt down from level is not published: 20-40 deg is plausible for a lens
      that must see the wedge's apex and pucks up to 0.7 m ahead (docs/hardware.md §8)"
    group: camera
  - key: camera.dropout
    unit: "-"
    kind: real
    range: [0.0, 0.3]
    value: 0.0
    source: "detection drop-outs of a real Pixy (flicker of the TV's backlight, motion blur, hue
      at the signature's edge) are not published; up to 30 % of blocks missed per frame"
    group: noise
  # --- the TV and its field ---
  - key: arena.field
    unit: "-"
    kind: choice
    choices: [worlds/fields/line/field.png, worlds/fields/line-p1/field.png,
      worlds/fields/line-p3/field.png]
    value: worlds/fields/line/field.png
    source: "the paper's field image is not published; fall-off exponent 2 (today), 1 (the 2D
      simulator's f = 1 - d/d_max) or 3 (the twin's earlier default) (worlds/fields/README.md)"
    group: field
  - key: arena.gamma
    unit: "-"
    kind: real
    range: [1.8, 2.6]
    value: 2.2
    source: "display gamma of the LG set in its picture mode: 2.2 nominal, 1.8-2.6 across modes"
    group: field
  - key: arena.blemish.radius
    unit: m
    kind: real
    range: [0.0, 0.05]
    value: 0.0
    source: "the paper puts 9 pucks gathered just outside the goal down to a blemish in the
      picture; its size is not given: a black disc up to 0.05 m across, 0.074 m from the line
      (arena.blemish.x, y, grey)"
    group: noise
  - key: arena.wall_offset
    unit: m
    kind: real
    range: [0.0, 0.03]
    value: 0.0
    source: "where the walls stand against the lit area is not published; the TV's bezel is
      10-15 mm wide (estimate), so walls on its outer edge leave up to ~30 mm of unlit strip
      (docs/oc2-diagnosis.md §9 tried 15 mm)"
    group: geometry
  - key: robots.marker.radius
    unit: m
    kind: real
    range: [0.015, 0.04]
    value: 0.025
    source: "the robot marker is not described in the paper (its colour neither); a collar round
      the camera post 30-80 mm across"
    group: geometry
  - key: robots.marker.length
    unit: m
    kind: real
    range: [0.02, 0.05]
    value: 0.035
    source: "not published; 20-50 mm tall, within the camera post"
    group: geometry
  - key: robots.marker.height
    unit: m
    kind: real
    range: [0.05, 0.09]
    value: 0.065
    source: "not published; the marker's centre on the camera post between the plate and the
      Pixy (post 0.043-0.105 m, Pixy from 0.095 m)"
    group: geometry
  # --- contact and drive physics (estimates, docs/hardware.md §2, §13) ---
  - key: robots.drive.track_friction
    unit: "-"
    kind: real
    range: [0.8, 1.5]
    value: 1.0
    source: "silicone track on LCD film: 0.8-1.5 estimated (docs/hardware.md §13)"
    group: physics
  - key: robots.drive.steering_efficiency
    unit: "-"
    kind: real
    range: [0.66, 0.91]
    value: 0.77
    source: "skid-steer effective gauge 1.1-1.5x the geometric one (docs/hardware.md §2)"
    group: physics
  - key: physics.puck_friction
    unit: "-"
    kind: real
    range: [0.25, 0.5]
    value: 0.35
    source: "ABS on LCD film: mu 0.25-0.5 estimated (docs/hardware.md §13)"
    group: physics
  - key: physics.skirt_friction
    unit: "-"
    kind: real
    range: [0.3, 0.5]
    value: 0.4
    source: "ABS on foam board: 0.3-0.5 estimated (docs/hardware.md §13)"
    group: physics
  - key: physics.skirt_skirt_friction
    unit: "-"
    kind: real
    range: [0.1, 0.6]
    value: 0.4
    source: "paper-faced foam board on itself: not measured; 0.1-0.6 brackets smooth to rough
      board (docs/oc2-diagnosis.md §9 tried 0.1 and 0.2)"
    group: physics
  - key: physics.wall_friction
    unit: "-"
    kind: real
    range: [0.1, 0.6]
    value: 0.4
    source: "the walls' material is not published (tape, wood, foam); 0.1-0.6"
    group: physics
  - key: physics.restitution
    unit: "-"
    kind: real
    range: [0.05, 0.3]
    value: 0.1
    source: "ABS-ABS and ABS-foam: 0.1-0.3 estimated (docs/hardware.md §13)"
    group: physics
  - key: robots.motor.time_constant
    unit: s
    kind: real
    range: [0.02, 0.1]
    value: 0.05
    source: "mechanical time constant of a micro metal gearmotor with a tracked robot's load:
      20-100 ms estimated"
    group: physics
  # --- noise ---
  - key: robots.phototransistors.noise
    unit: s
    kind: real
    range: [0.0, 2.0e-5]
    value: 5.0e-6
    source: "RC read-time jitter is not published; the paper calls the phototransistors sensitive
      to noise; 0-20 us (1 % of the 2 ms timeout)"
    group: noise
  # --- geometry ---
  - key: pucks.urdf
    unit: "-"
    kind: choice
    choices: [urdf/lego_4x4_brick.urdf, urdf/lego_4x4_plate.urdf, urdf/lego_2x2_brick.urdf]
    value: urdf/lego_4x4_brick.urdf
    source: "the paper says square red Lego pieces; the 2D simulator's puck radius matches a 4x4
      footprint, the part (brick, plate) is not named (docs/hardware.md §13)"
    group: geometry
  - key: robots.phototransistors.half_angle
    unit: rad
    kind: real
    range: [0.6, 1.2]
    value: 1.0471975511965976
    source: "the RPM-075PT's acceptance half-angle is not in the paper: flat SMD light sensors
      +-60 deg, domed parts +-36 deg (docs/hardware.md §12)"
    group: geometry
