# Test fixture: robots run the constant controller.
arena: {tv: ../urdf/arena.urdf}
robots:
  urdf: ../urdf/robot.urdf
  controller: {type: constant, left: 150, right: 120}
pucks: {urdf: ../urdf/puck.urdf}
