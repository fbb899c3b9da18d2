# The goal is the whole screen but a 0.15 m frame along the walls: a puck placed at least
# 0.15 m - (its half-width, 0.016 m) from the walls touches the goal, whatever its place.
size: [1.649, 0.928]
resolution: 960
shapes:
  - {type: polygon, points: [[0.15, 0.15], [1.499, 0.15], [1.499, 0.778], [0.15, 0.778]]}
