#!/bin/bash
# A zumotwin calibration as a Slurm job array: every array task is one worker on the same study
# (optuna's journal file in the shared output folder), taking candidates until the budget is spent;
# the last worker to finish writes the outputs (evaluations.csv, best_profile.yaml, plots, report).
#
#   sbatch --array=0-15 scripts/slurm/calibrate.sbatch worlds/calibration/table1-fit.yaml out/cal
#
# Run from the source root on a shared filesystem (the workers' locks are flocks in OUT_DIR), with
# zumotwin built in build/ (or set ZUMOTWIN). A task that dies leaves its trial RUNNING; the next
# worker to look fails it and enqueues its values again, and the retry keeps the runs it finished.
# Resubmitting the same array continues the study (--join), never repeating an evaluation.
#SBATCH --job-name=zumotwin-cal
#SBATCH --cpus-per-task=1
#SBATCH --mem-per-cpu=1G
#SBATCH --time=08:00:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

CAL=${1:?usage: sbatch --array=0-(N-1) calibrate.sbatch CAL.yaml OUT_DIR}
OUT=${2:?usage: sbatch --array=0-(N-1) calibrate.sbatch CAL.yaml OUT_DIR}
ZUMOTWIN=${ZUMOTWIN:-build/zumotwin}

export LP_NUM_THREADS=1
exec "$ZUMOTWIN" calibrate "$CAL" --out "$OUT" --join --storage "journal:$OUT/study.journal" \
  -j "${SLURM_CPUS_PER_TASK:-1}"
