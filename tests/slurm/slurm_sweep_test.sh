#!/usr/bin/env bash
# scripts/slurm/experiment.sbatch on a real single-node Slurm cluster (scripts/slurm/local-cluster.sh)
# against the same experiment run locally with -j 2.
#
#   slurm_sweep_test.sh ZUMOTWIN SOURCE_ROOT array    4 array tasks + the merge job give runs.csv
#                                                     and aggregate.csv equal to the local run's,
#                                                     column for column except wall times
#   slurm_sweep_test.sh ZUMOTWIN SOURCE_ROOT resume   one task cancelled (scancel) and another's
#                                                     runner SIGKILLed mid-run; the array
#                                                     resubmitted (the script passes --resume):
#                                                     12 runs, none lost or twice, hashes as local
#
# Exit 77 (CTest: skipped) only when Slurm is not installed; a cluster that does not start fails.
set -euo pipefail

ZUMOTWIN=$(realpath "$1")
ROOT=$(realpath "$2")
CASE=$3
export ZUMOTWIN

if ! PATH=$PATH:/usr/sbin command -v slurmd >/dev/null || ! PATH=$PATH:/usr/sbin command -v munged >/dev/null; then
  echo "SKIP: slurm-wlm or munge is not installed (scripts/install-deps.sh installs them)"
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/zt_slurm_XXXXXX")
cluster=$work/cluster
cleanup() {
  "$ROOT/scripts/slurm/local-cluster.sh" stop "$cluster" || true
  if [[ ${ZT_KEEP:-0} == 1 ]]; then echo "kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT

fail() {
  echo "FAIL: $*" >&2
  for f in "$cluster"/log/slurmctld.log "$work"/slurm-*.out; do
    [[ -f $f ]] && { echo "--- $f" >&2; tail -n 20 "$f" >&2; }
  done
  exit 1
}

# 3 conditions x 4 trials of a 1-robot world: task I of 4 runs trial I of every condition (run
# index = 4 * condition + trial, shard = index mod 4). The rendered camera makes each run last about
# a second (the geometric one ran 3 s in 0.02 s, and on a loaded machine the resume case's poll
# loop could miss a run's whole life).
cat >"$work/world.yaml" <<'EOF'
arena: {tv: urdf/lg_75uk6190.urdf, field: worlds/fields/line/field.png, eval: worlds/fields/line/eval.png}
robots: {count: 1, urdf: urdf/zumo32u4.urdf, controller: {type: oc2}}
pucks: {count: 6, urdf: urdf/lego_4x4_brick.urdf}
trial: {duration: 2, seed: 1, record_rate: 0, metric_rate: 1}
EOF
cat >"$work/exp.yaml" <<'EOF'
name: slurm-test
world: world.yaml
set:
  camera.mode: rendered
grid:
  pucks.count: [4, 5, 6]
trials: 4
seed: 11
duration: 8
plots: []
EOF

# The world's URDF paths are relative to the source root, as for a user running from it.
cd "$ROOT"
t0=$SECONDS
LP_NUM_THREADS=1 "$ZUMOTWIN" experiment "$work/exp.yaml" --out "$work/local" -j 2 -q
echo "local -j 2 run: $((SECONDS - t0)) s"

start_ns=$(date +%s%N)
"$ROOT/scripts/slurm/local-cluster.sh" start "$cluster" >/dev/null || fail "the cluster did not start"
. "$cluster/env"
echo "cluster start-up: $((($(date +%s%N) - start_ns) / 1000000)) ms"

submit() {  # prints the array's job id
  sbatch --parsable --array=0-3 --output="$work/slurm-%A_%a.out" \
    "$ROOT/scripts/slurm/experiment.sbatch" "$work/exp.yaml" "$work/slurm"
}

# The runner of one shard: the oldest process with its exact command line (its runs are forked
# children with the same one).
shard_runner() {
  pgrep -o -f -x "$ZUMOTWIN experiment $work/exp.yaml --out $work/slurm -j 1 --resume -q --shard $1" || true
}

queue_empty() { [[ -z $(squeue -h -o %i) ]]; }

wait_queue_empty() {
  local deadline=$((SECONDS + 300))
  until queue_empty; do
    ((SECONDS < deadline)) || fail "jobs still queued after 300 s: $(squeue -h)"
    sleep 0.5
  done
}

# A job's state from the controller (jobs stay known for MinJobAge after they end).
job_state() { scontrol show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n1; }

# runs.csv / aggregate.csv equal, every column but wall times (and the real-time factor).
same_csv() {
  /usr/bin/python3 - "$1" "$2" <<'EOF' || fail "$1 differs from $2"
import csv, sys
def rows(path):
    with open(path, newline="") as f:
        r = list(csv.reader(f))
    # wall-clock columns and what is derived from them
    keep = [i for i, c in enumerate(r[0]) if "wall" not in c and c != "real_time_factor"]
    return [[row[i] for i in keep] for row in r]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
if a != b:
    for x, y in zip(a, b):
        if x != y: print("  ", x, "\n  ", y, file=sys.stderr)
    print(f"{len(a)} vs {len(b)} rows", file=sys.stderr)
    sys.exit(1)
EOF
}

# run_id -> state_hash of a runs.csv, one "id hash status" line per run, sorted.
run_hashes() {
  /usr/bin/python3 - "$1" <<'EOF'
import csv, sys
for r in sorted(csv.DictReader(open(sys.argv[1], newline="")), key=lambda r: r["run_id"]):
    print(r["run_id"], r.get("state_hash", ""), r["status"])
EOF
}

cd "$work"  # the merge job's output lands here (its --chdir is the submit folder)
case $CASE in
  array)
    jobid=$(submit)
    wait_queue_empty
    for t in 0 1 2 3; do
      [[ $(job_state "${jobid}_$t") == COMPLETED ]] || fail "task $t: $(job_state "${jobid}_$t")"
    done
    [[ -f $work/slurm/runs.csv ]] || fail "the merge job wrote no runs.csv"
    same_csv "$work/slurm/runs.csv" "$work/local/runs.csv"
    same_csv "$work/slurm/aggregate.csv" "$work/local/aggregate.csv"
    [[ $(grep -c ',ok,' "$work/slurm/runs.csv") == 12 ]] || fail "not 12 ok runs"
    ;;
  resume)
    jobid=$(submit)
    # Task 1 cancelled during its second run (c001-t01), task 2's runner SIGKILLed during its
    # second run (c001-t02): each has one complete run to keep and one to redo.
    deadline=$((SECONDS + 120))
    cancelled=0 killed=0
    while ((cancelled == 0 || killed == 0)); do
      ((SECONDS < deadline)) || fail "the second runs of tasks 1 and 2 never started" \
        "(cancelled $cancelled, killed $killed, runner ${runner:-none}): $(ls "$work/slurm/runs")"
      if ((cancelled == 0)) && [[ -d $work/slurm/runs/c001-t01.part ]]; then
        scancel "${jobid}_1"
        cancelled=1
      fi
      # The runner is looked up before its second run starts: looking it up after the .part
      # appears took long enough on a loaded machine for that run to finish first.
      if ((killed == 0)) && [[ -z ${runner:-} ]]; then runner=$(shard_runner 2/4); fi
      if ((killed == 0)) && [[ -n ${runner:-} && -d $work/slurm/runs/c001-t02.part ]]; then
        kill -KILL "$runner"
        killed=1
      fi
      sleep 0.05
    done
    wait_queue_empty
    [[ $(job_state "${jobid}_1") == CANCELLED ]] || fail "task 1: $(job_state "${jobid}_1")"
    [[ $(job_state "${jobid}_2") == FAILED ]] || fail "task 2: $(job_state "${jobid}_2")"
    # The runs the kills cut short: left as runs/<id>.part, never as a complete-looking runs/<id>.
    unfinished=$(find "$work/slurm/runs" -maxdepth 1 -name '*.part' -printf '%f\n' | sed 's/\.part$//' | sort)
    [[ -n $unfinished ]] || fail "the kills left no unfinished run"
    for id in $unfinished; do
      [[ ! -d $work/slurm/runs/$id ]] || fail "$id is both unfinished and complete"
    done
    first=$(grep -c ',ok,' "$work/slurm/runs.csv" || true)
    ((first < 12)) || fail "the first merge already lists 12 ok runs"
    [[ -d $work/slurm/runs/c001-t02.part ]] ||
      fail "c001-t02 finished before its runner's kill landed (runs: $(ls "$work/slurm/runs"))"
    # Files of the killed runs must not change once their runner is gone (no orphan writes).
    sleep 1
    before=$(find "$work/slurm/runs/c001-t02.part" -type f -printf '%p %s %T@\n' | sort)
    sleep 2
    after=$(find "$work/slurm/runs/c001-t02.part" -type f -printf '%p %s %T@\n' | sort)
    [[ $before == "$after" ]] || fail "something still writes into c001-t02.part"
    [[ -d $work/slurm/runs/c001-t02.part ]] || fail "c001-t02, its runner killed, is not unfinished"

    submit >/dev/null
    wait_queue_empty
    [[ -z $(find "$work/slurm/runs" -maxdepth 1 -name '*.part') ]] || fail ".part folders left"
    [[ $(ls "$work/slurm/runs" | wc -l) == 12 ]] || fail "not 12 run folders"
    run_hashes "$work/slurm/runs.csv" >"$work/slurm.hashes"
    run_hashes "$work/local/runs.csv" >"$work/local.hashes"
    [[ $(wc -l <"$work/slurm.hashes") == 12 ]] || fail "runs.csv does not list 12 runs"
    [[ $(cut -d' ' -f1 "$work/slurm.hashes" | sort -u | wc -l) == 12 ]] || fail "a run is listed twice"
    diff "$work/local.hashes" "$work/slurm.hashes" || fail "state hashes differ from the local run"
    for id in $unfinished; do  # each redone run, by name (the diff above covers them all)
      grep -q "^$id " "$work/slurm.hashes" && [[ $(grep "^$id " "$work/slurm.hashes") == $(grep "^$id " "$work/local.hashes") ]] ||
        fail "redone run $id differs from the local one"
    done
    same_csv "$work/slurm/aggregate.csv" "$work/local/aggregate.csv"
    echo "redone after the kills: $(echo $unfinished)"
    echo "first pass: $first of 12 runs complete; after --resume: 12, hashes equal the local run"
    ;;
  *) fail "unknown case $CASE" ;;
esac
echo "test time: $SECONDS s"
