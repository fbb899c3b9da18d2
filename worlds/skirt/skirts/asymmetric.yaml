# The default wedge with its apex moved 25 mm to the left: a long right side and a short left side.
name: asymmetric
style: asymmetric
apex_distance: 0.119  # m
apex_offset: 0.025    # m
