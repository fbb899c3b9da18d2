# Test fixture: only the three URDFs (test fixtures, relative to this file); everything else default.
arena:
  tv: ../urdf/arena.urdf
robots:
  urdf: ../urdf/robot.urdf
pucks:
  urdf: ../urdf/puck.urdf
