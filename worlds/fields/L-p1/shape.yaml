# The goal of worlds/fields/L (the paper's L; that folder's shape.yaml gives the geometry's source)
# with fall-off exponent 1, f = 1 - (d / d_max)^1, instead of 2: the L study's field for a profile
# that shows the line with exponent 1 (worlds/fields/line-p1; worlds/profiles/calibrated.yaml).
tv: urdf/lg_75uk6190.urdf
resolution: 960
exponent: 1
shapes:
  - {type: polyline, points: [[0.62, 0.72], [0.62, 0.22], [1.02, 0.22]], width: 0.1007}
