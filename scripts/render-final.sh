#!/usr/bin/env bash
# Overhead renders of an experiment's final states (study 2 asks for one per puck-sensing range):
# for trial N (default 0) of every condition, re-runs that run's exact command (its folder's
# `command`, bit-identical to the run) through `zumotwin render` at the trial's end, and keeps the
# overhead view in DIR/renders/<run-id>/. `zumotwin report` embeds every PNG under DIR/renders/.
# Usage: scripts/render-final.sh DIR [N]   (ZUMOTWIN=path/to/zumotwin, default build/zumotwin)
set -euo pipefail
if [[ $# -lt 1 || $# -gt 2 || ! -d $1/runs ]]; then
  echo "usage: $0 EXPERIMENT_DIR [TRIAL]  (EXPERIMENT_DIR/runs/ must exist)" >&2
  exit 2
fi
dir=$1
trial=$(printf 't%02d' "${2:-0}")
zt=${ZUMOTWIN:-$(dirname "$0")/../build/zumotwin}
shopt -s nullglob
found=0
for cmdfile in "$dir"/runs/c*-"$trial"/command; do
  found=1
  run=$(basename "$(dirname "$cmdfile")")
  eval "argv=($(cat "$cmdfile"))"  # written by zumotwin experiment, shell-quoted
  world=${argv[2]}
  args=()
  end=""
  for ((i = 3; i < ${#argv[@]}; i++)); do
    case ${argv[i]} in
      --out) ((++i)) ;;
      --set)
        args+=(--set "${argv[i + 1]}")
        [[ ${argv[i + 1]} == trial.duration=* ]] && end=${argv[i + 1]#trial.duration=}
        ((++i))
        ;;
      *) args+=("${argv[i]}") ;;
    esac
  done
  if [[ -z $end ]]; then
    echo "$0: $cmdfile: trial.duration: expected a --set trial.duration=S in the command" >&2
    exit 2
  fi
  part="$dir/renders/.$run.part"
  rm -rf "$part"
  "$zt" render "$world" "${args[@]}" --robot 0 --time "$end" --out "$part"
  rm -f "$part"/robot*.png
  rm -rf "${dir:?}/renders/$run"
  mv "$part" "$dir/renders/$run"
  echo "$dir/renders/$run"
done
if [[ $found == 0 ]]; then
  echo "$0: $dir/runs: no run folder c*-$trial with a command file" >&2
  exit 2
fi
