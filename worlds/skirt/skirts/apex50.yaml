# A narrower, longer wedge: apex angle 50 deg (half-angle 25 deg), sides tangent to the r 69 mm
# circle, so the apex sits r / sin(25 deg) = 163 mm ahead.
name: apex50
style: wide
apex_half_angle: 0.436332313  # rad, 25 deg
