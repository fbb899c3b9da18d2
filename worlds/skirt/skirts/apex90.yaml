# A blunter, shorter wedge: apex angle 90 deg (half-angle 45 deg), apex r / sin(45 deg) = 97.6 mm ahead.
name: apex90
style: wide
apex_half_angle: 0.785398163  # rad, 45 deg
