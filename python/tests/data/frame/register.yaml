# The tests' register: two world keys with ranges (the schema of worlds/calibration/unknowns.yaml).
unknowns:
  - {key: pucks.count, unit: "1", kind: int, range: [0, 8], value: 6, source: test, group: geometry}
  - {key: pucks.min_wall_distance, unit: m, kind: real, range: [0.02, 0.3], value: 0.05,
     source: test, group: geometry}
