# A filled 0.3 m square (polygon primitive) centred on the screen: a compact pile.
tv: urdf/lg_75uk6190.urdf
resolution: 960
shapes:
  - {type: polygon, points: [[0.6745, 0.314], [0.9745, 0.314], [0.9745, 0.614], [0.6745, 0.614]]}
