# A hardware trial record as a lab would write it (format: docs/validation-records.md). The numbers
# are made up to show the format; they are not a real trial. The start comes from an overhead photo
# (`zumotwin photo-to-arena`), the count in the goal is read off the TV at two times, then the end
# photo and the robots' tracked paths. Validate it with
#   zumotwin validate worlds/validation/example-record.yaml --out out/validate-example --replicas 30
defaults:
  world: ../line.yaml
  duration: 240          # s
  uncertainty: {position: 0.005, yaw: 0.1}   # m, rad: half-widths of the photo's error
records:
  - id: lab-2025-03-14-a
    notes: "robot 1 stuck against the top wall from about 150 s; pucks 4 and 5 touching at the end"
    set: {robots.controller.v_max: 0.173}    # this trial's firmware cruise speed, m/s
    start:
      robots: [[0.40, 0.30, 0.0], [1.25, 0.62, 3.1]]
      pucks: [[0.20, 0.20], [0.55, 0.75], [0.90, 0.15], [1.30, 0.30], [1.45, 0.80]]
    pucks_in_goal: {120: 1, 240: 3}
    end:
      robots: [[0.81, 0.52, 1.2], [1.10, 0.86, 1.6]]
      pucks: [[0.62, 0.47], [0.70, 0.50], [0.95, 0.40], [1.05, 0.44], [1.09, 0.45]]
    paths: example-record_paths.csv
