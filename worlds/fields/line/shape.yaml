# The paper's trials (§IV): a horizontal line segment, the authors' 2D-simulator field
# line_div_4_bias_0_bhf_0.07 as reconstructed in docs/peer-2d-simulator.md §9.4: the segment spans the
# middle third of the screen (x 320..640 of 960 px), at mid-height (y 270 of 540 px), and its
# black band reaches 0.07 x d_max = 29.3 px = 0.0503 m either side: width 0.1007 m.
# 1.649 m / 960 px = 1.7177 mm/px.
tv: urdf/lg_75uk6190.urdf
resolution: 960
shapes:
  - {type: segment, from: [0.5497, 0.464], to: [1.0993, 0.464], width: 0.1007}
