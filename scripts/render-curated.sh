#!/usr/bin/env bash
# Regenerates the curated frames in renders/ (listed in renders/README.md) with a built zumotwin
# (default build/zumotwin; set ZUMOTWIN to use another). Deterministic: same binary, same bytes.
set -euo pipefail
cd "$(dirname "$0")/.."
ZT=${ZUMOTWIN:-build/zumotwin}

rm -rf renders/line renders/teach
# The default trial (worlds/line.yaml): the whole arena and robot 0's Pixy at the start, after a
# minute and at the end of the 4-minute trial.
"$ZT" render worlds/line.yaml --robot 0 --time 0 --time 60 --time 240 --out renders/line
# What the signatures in worlds/pixy/signatures.json were taught from, with the drawn rectangles.
"$ZT" teach worlds/line.yaml --out renders/teach/signatures.json --frames renders/teach
