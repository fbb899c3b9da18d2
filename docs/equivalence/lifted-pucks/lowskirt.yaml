name: lowskirt
style: tangent
clearance: 0.0005
friction: 0.5
