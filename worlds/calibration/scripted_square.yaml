# One robot driving a rough square with a scripted command list ([t, left, right]).
robots:
  count: 1
  poses: [[0.5, 0.3, 0.0]]
  controller:
    type: scripted
    steps: [[0, 200, 200], [1.5, -150, 150], [2.0, 200, 200], [3.5, -150, 150], [4.0, 200, 200],
            [5.5, -150, 150], [6.0, 200, 200], [7.5, 0, 0]]
pucks:
  count: 4
  poses: [[0.75, 0.3], [0.9, 0.3, 0.4], [1.2, 0.6], [0.4, 0.7]]
trial:
  duration: 8
