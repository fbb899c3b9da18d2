#!/usr/bin/env bash
# Rewrites tests/data/golden/results.json from this build: the default trial's state hash and final
# counts, and the state hashes of the example-report runs tests/scenarios/golden_test.cpp lists.
# Run it only for a deliberate change of behaviour; the diff of results.json is then reviewed with
# it (and the example report rerun, since golden_test also checks the report shows the same hashes).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build --target golden_test
ZT_GOLDEN_WRITE=1 build/tests/scenarios/golden_test
git --no-pager diff --stat -- tests/data/golden/results.json || true
