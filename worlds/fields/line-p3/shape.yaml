# The goal of worlds/fields/line (the paper's line segment and its black band; that folder's
# shape.yaml gives the geometry's source) with fall-off exponent 3, f = 1 - (d / d_max)^3, instead
# of 2: one of the register's alternatives for the unpublished field image
# (worlds/calibration/unknowns.yaml, arena.field).
tv: urdf/lg_75uk6190.urdf
resolution: 960
exponent: 3
shapes:
  - {type: segment, from: [0.5497, 0.464], to: [1.0993, 0.464], width: 0.1007}
