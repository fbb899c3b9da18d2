# Planted "hardware": 6 of 8 pucks in every trial. The known optimum: pucks.count 6 with
# pucks.min_wall_distance >= 0.134 m (every puck touches the goal).
pucks: 8
duration: 0.2
counts:
  1: [6, 6, 6]
  2: [6, 6, 6]
