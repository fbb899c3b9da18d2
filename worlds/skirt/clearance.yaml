# Skirt bench (clearance test): a thin puck, a 4x4 Lego plate (3.2 mm body), in the open. The
# robot drives at it from 0.3 m, pushes it 0.2 m further and backs out. Pass: the puck's centre is
# never inside the skirt outline: with a clearance at or above the plate's height it slips under.
robots:
  count: 1
  poses: [[0.5, 0.464, 0.0]]
  controller:
    type: scripted
    steps: [[0, 250, 250], [1.34, -250, -250], [1.94, 0, 0]]
pucks:
  count: 1
  urdf: ../../urdf/lego_4x4_plate.urdf
  poses: [[0.8, 0.464]]
trial:
  duration: 2.5
