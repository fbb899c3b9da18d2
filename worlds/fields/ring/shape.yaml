# A ring (circle primitive) of centre-line radius 0.25 m and the line's width, centred on the
# screen: an enclosure, as in the first orbital construction paper's circular shapes.
tv: urdf/lg_75uk6190.urdf
resolution: 960
shapes:
  - {type: circle, center: [0.8245, 0.464], radius: 0.25, width: 0.1007}
