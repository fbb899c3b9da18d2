# Test fixture: every section with values that differ from the defaults.
arena:
  tv: ../urdf/arena.urdf
robots:
  count: 2
  urdf: ../urdf/robot.urdf
  poses:
    - [0.2, 0.2, 0.0]
    - [0.6, 0.3, 1.5]
  min_wall_distance: 0.08
  control_rate: 25
  controller:
    type: scripted
    steps:
      - [0.0, 200, 200]
      - [1.5, -100, 100]
      - [3, 0, 0]
  motor:
    gear_ratio: 100
    free_speed: 0.3
    stall_force: 2.5
    time_constant: 0.04
  drive:
    track_friction: 0.9
    steering_efficiency: 0.8
    sprocket_radius: 0.019
pucks:
  count: 3
  urdf: ../urdf/puck.urdf
  poses:
    - [0.1, 0.1]
    - [0.4, 0.25, 0.7]
    - [0.7, 0.4]
  min_wall_distance: 0.06
trial:
  duration: 30
  seed: 42
  index: 7
  record_rate: 0
physics:
  rate: 500
  solver_iterations: 20
  puck_friction: 0.3
  puck_puck_friction: 0.45
  skirt_friction: 0.5
  skirt_skirt_friction: 0.25
  wall_friction: 0.2
  restitution: 0.05
  contact_breaking_threshold: 0.001
  broadphase_margin: 0.004
  collision_margin: 0.0004
  sleeping: false
