#!/usr/bin/env bash
# Regenerates the curated frames in renders/ (listed in renders/README.md) with a built zumotwin
# (default build/zumotwin; set ZUMOTWIN to use another). Deterministic: same binary, same bytes.
set -euo pipefail
cd "$(dirname "$0")/.."
ZT=${ZUMOTWIN:-build/zumotwin}

rm -rf renders/line renders/line-calibrated renders/teach renders/gradient
mkdir -p renders/gradient
# A field for the TV: grey rising from black (west) to white (east), 960 x 540 (the size of
# worlds/fields/line/eval.png, which line.yaml scores with), written as an
# 8-bit grey PNG by python3's zlib (no imaging library needed).
python3 - renders/gradient/field.png <<'PY'
import struct, sys, zlib
w, h = 960, 540
rows = b"".join(b"\0" + bytes(round(255 * x / (w - 1)) for x in range(w)) for _ in range(h))
def chunk(t, d):
    return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d) & 0xFFFFFFFF)
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")
open(sys.argv[1], "wb").write(png)
PY
# The paper's trial with the published profile: the whole arena and robot 0's Pixy at the start,
# after a minute and at the end of the 4-minute trial.
published=worlds/profiles/published.yaml
"$ZT" render worlds/line.yaml --profile "$published" --robot 0 --time 0 --time 60 --time 240 \
  --out renders/line
# The quick start's trial: worlds/line.yaml as shipped (the calibrated profile), at the end.
"$ZT" render worlds/line.yaml --robot 0 --time 240 --out renders/line-calibrated
# The published trial with the gradient on the TV: the screen is emissive, so the pucks and robots
# stay lit by the room while the floor shows the field.
"$ZT" render worlds/line.yaml --profile "$published" --robot 0 --time 30 \
  --set arena.field=renders/gradient/field.png --out renders/gradient
# What the signatures in worlds/pixy/signatures.json were taught from, with the drawn rectangles
# (the published world's Lego brick).
"$ZT" teach worlds/line.yaml --profile "$published" --out renders/teach/signatures.json \
  --frames renders/teach
