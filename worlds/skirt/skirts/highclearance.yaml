# The default wedge lifted 12 mm off the floor: higher than a 4x4 brick puck (9.6 mm) or plate
# (4.9 mm with studs), so pucks slip under it. The bench's clearance scenario must show it.
name: highclearance
style: tangent
clearance: 0.012  # m
