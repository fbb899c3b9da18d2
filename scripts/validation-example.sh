#!/usr/bin/env bash
# docs/example-validation/: 12 pseudo-hardware records of the paper's trial (worlds/line.yaml:
# 4 robots, 40 pucks, 240 s) made with a planted profile (planted.yaml), validated against the
# twin's published defaults and against the planted profile, N replicas each.
#   scripts/validation-example.sh run [N] [JOBS]   make the records if missing, run both
#                                                  validations (resuming), then collect
#   scripts/validation-example.sh collect [N]      reports over the replicas that are in (records
#                                                  still running judged on what they have), copied
#                                                  into docs/example-validation/<profile>/
# The replicas' folders stay in $WORK (default out/example-validation); rerunning resumes them.
set -euo pipefail
cd "$(dirname "$0")/.."
MODE=${1:-run}
N=${2:-30}
JOBS=${3:-1}
BIN=${ZUMOTWIN:-./build/zumotwin}
DOC=docs/example-validation
WORK=${WORK:-out/example-validation}

make_records() {
  if [[ ! -f $DOC/records-published.yaml ]]; then
    "$BIN" pseudo-records worlds/line.yaml --out $DOC/records-published.yaml --count 12 \
      --truth-profile $DOC/planted.yaml --goal-times 60,120,180,240 --end --paths 1 --seed 34 \
      -j "$JOBS"
  fi
  # the same trials, naming the planted profile as the one to validate against
  if [[ ! -f $DOC/records-planted.yaml ]]; then
    sed 's|^defaults:|defaults:\n  profile: planted.yaml|' $DOC/records-published.yaml \
      > $DOC/records-planted.yaml
  fi
}

collect() {
  for against in published planted; do
    [[ -f $WORK/$against/validation.json ]] || continue
    "$BIN" validate $DOC/records-$against.yaml --out "$WORK/$against" --replicas "$N" \
      --report-only --partial -q || true
    local dst=$DOC/$against
    rm -rf "$dst" && mkdir -p "$dst/records"
    for f in report.md results.csv summary.csv validation.json plots; do
      [[ -e $WORK/$against/$f ]] && cp -r "$WORK/$against/$f" "$dst/"
    done
    for r in "$WORK/$against"/records/*/; do
      [[ -f $r/verdict.csv ]] || continue
      mkdir -p "$dst/records/$(basename "$r")"
      cp "$r/outcomes.csv" "$r/verdict.csv" "$dst/records/$(basename "$r")/"
    done
  done
}

case $MODE in
  run)
    make_records
    for against in published planted; do
      "$BIN" validate $DOC/records-$against.yaml --out "$WORK/$against" --replicas "$N" \
        -j "$JOBS" --resume -q &
    done
    wait
    collect ;;
  collect) collect ;;
  *) echo "usage: $0 run|collect [N] [JOBS]" >&2; exit 2 ;;
esac
