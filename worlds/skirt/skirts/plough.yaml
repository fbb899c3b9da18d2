# A straight plough: a 100 mm blade 90 mm ahead of the centre, its ends tangent to the circle.
name: plough
style: plough
blade_distance: 0.09  # m
blade_width: 0.10     # m
