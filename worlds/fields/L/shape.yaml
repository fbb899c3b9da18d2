# The paper's 'L' (§IV-A, Fig. "L shape"): its dimensions are not published; here a stroke of the
# line's width (0.1007 m) down a 0.5 m upright and along a 0.4 m foot, centred on the screen.
tv: urdf/lg_75uk6190.urdf
resolution: 960
shapes:
  - {type: polyline, points: [[0.62, 0.72], [0.62, 0.22], [1.02, 0.22]], width: 0.1007}
