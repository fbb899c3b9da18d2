# Pseudo-hardware Table I: `pseudo-truth-table1` (6 trials a count, seed 5000), written by scripts/pseudo-table1.py from pseudo-truth/runs.csv.
pucks: 40
duration: 240
counts:
  1: [16, 36, 7, 27, 38, 32]
  2: [16, 37, 34, 11, 10, 40]
  3: [16, 30, 26, 9, 19, 22]
  4: [26, 30, 9, 34, 22, 18]
