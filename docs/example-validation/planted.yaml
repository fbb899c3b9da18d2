# The planted profile of the shipped validation example: one unknown far from the twin's value.
# robots.controller.v_max (m/s, the firmware's cruise speed; not published) at 0.26, the top of
# its range in the register of unknowns, where the twin's default is 0.173.
robots.controller.v_max: 0.26
