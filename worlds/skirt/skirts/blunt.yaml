# The default wedge with its tip cut by a 20 mm flat (foam tips crumple; a blunt nose is what a
# worn skirt looks like).
name: blunt
style: blunt
apex_distance: 0.119  # m
nose_width: 0.02      # m
