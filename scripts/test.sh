#!/usr/bin/env bash
# Quick start, command 2: build and run the whole test suite (warnings are errors).
#   scripts/test.sh              Release build in build/
#   scripts/test.sh --sanitize   ASan + UBSan build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build
flags=(-DCMAKE_BUILD_TYPE=Release)
select=()
if [[ "${1:-}" == "--sanitize" ]]; then
  dir=build-asan
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DZUMOTWIN_SANITIZE=ON)
  # The 10-minute health-target trial (label long) would take most of an hour under ASan; the
  # 20 s crowded trial runs the same code.
  select=(-LE long)
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
fi
cmake -S . -B "$dir" -G Ninja -DZUMOTWIN_WERROR=ON "${flags[@]}" >/dev/null
cmake --build "$dir"
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 600 "${select[@]}"
