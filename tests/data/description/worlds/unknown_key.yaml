# Test fixture: a misspelt key (robots.cuont).
arena: {tv: ../urdf/arena.urdf}
robots:
  cuont: 4
