# Test fixture: a puck placed beyond the 0.8 m x 0.5 m test screen.
arena: {tv: ../urdf/arena.urdf}
robots: {urdf: ../urdf/robot.urdf, count: 0}
pucks:
  urdf: ../urdf/puck.urdf
  count: 2
  poses: [[0.1, 0.1], [0.9, 0.1]]
