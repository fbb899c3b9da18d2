#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build (Release), run the default trial
# (worlds/line.yaml, the paper's 4-robot hardware trial; it names the calibrated profile, the one
# the validation supports, docs/validation.md), plot it and render its start and end.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target zumotwin
./build/zumotwin run worlds/line.yaml --out out/line
/usr/bin/python3 scripts/plot_run.py out/line || echo "quickstart: no plot (python3-matplotlib missing)"
# The same world and seed replay bit for bit, so the renders show the trial that was just run.
./build/zumotwin render worlds/line.yaml --time 0 240 --robot 0 --out out/line/renders
echo "Results: out/line/{summary.json,metrics.csv,trace.csv,proportion_in_goal.png}, out/line/renders/"
