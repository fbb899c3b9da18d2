# The circle alone (r 69 mm): a round skirt, the control for what the wedge adds.
name: nowedge
style: none
