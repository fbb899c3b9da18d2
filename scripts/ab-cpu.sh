#!/usr/bin/env bash
# Compares the CPU time of two zumotwin builds on the same trial, both running at once, one per
# core, swapping cores every pair. This machine's speed drifts by 10-25 % within minutes (a VM on
# a shared host), so runs taken one after the other disagree by more than most changes gain; two
# runs side by side see the same drift.
#
#   scripts/ab-cpu.sh OLD_BINARY NEW_BINARY PAIRS [WORLD.yaml] [zumotwin run options...]
#   scripts/ab-cpu.sh /tmp/zumotwin.old build/zumotwin 12 worlds/line.yaml --set trial.duration=60
#
# Prints each pair's user CPU seconds, then the mean change of NEW against OLD with its standard
# error over the pairs, and in how many pairs NEW was faster. Needs two idle cores and taskset.
set -euo pipefail
if (($# < 3)); then
  sed -n 2,11p "$0" >&2
  exit 2
fi
old=$1 new=$2 pairs=$3
shift 3
world=worlds/line.yaml
if (($# > 0)) && [[ $1 != -* ]]; then
  world=$1
  shift
fi
for bin in "$old" "$new"; do
  [[ -x $bin ]] || { echo "ab-cpu.sh: $bin: not an executable zumotwin binary" >&2; exit 2; }
done
[[ $pairs =~ ^[1-9][0-9]*$ ]] || { echo "ab-cpu.sh: PAIRS: expected a positive integer, got '$pairs'" >&2; exit 2; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

for ((i = 1; i <= pairs; ++i)); do
  core_old=$((i % 2)) core_new=$(((i + 1) % 2))
  /usr/bin/time -f %U -o "$scratch/old.t" taskset -c $core_old "$old" run "$world" \
    --out "$scratch/old" "$@" >/dev/null 2>"$scratch/old.err" &
  pid_old=$!
  /usr/bin/time -f %U -o "$scratch/new.t" taskset -c $core_new "$new" run "$world" \
    --out "$scratch/new" "$@" >/dev/null 2>"$scratch/new.err" &
  pid_new=$!
  status=0
  wait "$pid_old" || status=$?
  wait "$pid_new" || status=$?
  if ((status != 0)); then
    echo "ab-cpu.sh: a run failed (exit $status):" >&2
    cat "$scratch/old.err" "$scratch/new.err" >&2
    echo FAILED  # tells awk to print no summary of the pairs before it
    exit 2
  fi
  echo "$(tail -n 1 "$scratch/old.t") $(tail -n 1 "$scratch/new.t")"
done | awk '
  /^FAILED$/ { failed = 1; exit 2 }
  { printf "pair %d: old %.2f s, new %.2f s\n", NR, $1, $2
    d = ($2 - $1) / $1; s += d; ss += d * d; if ($2 < $1) faster++ }
  END { if (failed || NR == 0) exit 2
        m = s / NR; se = NR > 1 ? sqrt((ss / NR - m * m) / (NR - 1)) : 0
        printf "new against old: %+.1f %% CPU (standard error %.1f %%), faster in %d of %d pairs\n",
               100 * m, 100 * se, faster + 0, NR }'
