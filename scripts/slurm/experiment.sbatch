#!/bin/bash
# A zumotwin experiment as a Slurm job array: one array task per shard, each running every N-th run
# (`--shard I/N`) into one shared output folder, then a merge job (runs.csv, aggregate.csv, plots).
#
#   sbatch --array=0-63 scripts/slurm/experiment.sbatch worlds/experiments/masks.yaml out/masks
#   (submits the shards and, from the first task, the merge job that waits for all of them)
#
# Run from the source root on a shared filesystem, with zumotwin built in build/ (or set ZUMOTWIN).
# Every task is one process (-j 1 per CPU asked for); a task that dies (node failure, time limit)
# leaves its unfinished runs as runs/<id>.part; resubmitting the same array with --resume redoes
# exactly those. The merge step can also be run by hand: zumotwin aggregate out/masks.
#SBATCH --job-name=zumotwin-exp
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=1G
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

EXP=${1:?usage: sbatch --array=0-(N-1) experiment.sbatch EXP.yaml OUT_DIR}
OUT=${2:?usage: sbatch --array=0-(N-1) experiment.sbatch EXP.yaml OUT_DIR}
ZUMOTWIN=${ZUMOTWIN:-build/zumotwin}

: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-(N-1) ...}"
: "${SLURM_ARRAY_TASK_COUNT:?submit as a job array: sbatch --array=0-(N-1) ...}"

# The first task submits the merge, to start once every task of this array has ended (afterany: a
# failed shard still merges what finished; its runs are listed as failed or missing).
if [[ "$SLURM_ARRAY_TASK_ID" == "${SLURM_ARRAY_TASK_MIN:-0}" ]]; then
  # --wrap, not "$0": Slurm runs a spooled copy of this script that may be gone by then.
  sbatch --dependency="afterany:${SLURM_ARRAY_JOB_ID}" --job-name=zumotwin-merge --time=00:30:00 \
    --chdir="${SLURM_SUBMIT_DIR:-$PWD}" --wrap="$(printf '%q aggregate %q' "$ZUMOTWIN" "$OUT")"
fi

export LP_NUM_THREADS=1
exec "$ZUMOTWIN" experiment "$EXP" --out "$OUT" -j "${SLURM_CPUS_PER_TASK:-1}" --resume -q \
  --shard "$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))/$SLURM_ARRAY_TASK_COUNT"
