#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build (Release), run the default trial.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target zumotwin
./build/zumotwin run worlds/line.yaml --out out/line
echo "Results: out/line/summary.json, out/line/trace.csv"
