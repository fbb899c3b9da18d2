# The authors' skirt as urdf/zumo32u4.urdf has it (docs/hardware.md §14-15): circle r 69 mm plus a wedge
# tangent to it with its apex 119 mm ahead (apex angle 2 asin(r/L) = 71 deg). Every key shown with
# its default; a SKIRT.yaml may leave any of them out.
name: default
style: tangent
radius: 0.069         # m
apex_distance: 0.119  # m
height: 0.025         # m
clearance: 0.002      # m
thickness: 0.005      # m
friction: 0.4
