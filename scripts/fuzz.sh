#!/usr/bin/env bash
# Fuzzes every loader and the command line with libFuzzer + ASan + UBSan (fuzz/README.md).
#   scripts/fuzz.sh SECONDS [TARGET...]   each target (default: all) for SECONDS, one after another
#                                         (one core); clang build in build-fuzz/
# Seeds: the files fuzz/CMakeLists.txt lists (worlds/, urdf/, models/, test fixtures) and the
# regression corpus tests/data/fuzz-regressions/<target>/. A finding (crash, sanitizer report,
# uncaught exception, hang over 10 s) is left in build-fuzz/findings/<target>/ and the script exits
# 1; add the input to tests/data/fuzz-regressions/<target>/ once it is fixed. Warnings are not
# errors here: gcc (scripts/test.sh) is the -Werror compiler, and clang warns on other things.
# The summary gives, per target: executions, exec/s, CPU seconds spent, corpus files at the end.
# Environment: FUZZ_JOBS=N builds with N jobs (default 2); FUZZ_NICE=N runs the fuzzers at nice N
# (default 19); FUZZ_TIMEOUT=S reports an input that runs longer than S s of wall time as a hang
# (default 10; raise it on a machine shared so heavily that a valid world takes longer to load).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:?usage: scripts/fuzz.sh SECONDS [TARGET...]}
shift
root=$PWD
dir=build-fuzz

CC=${CC:-clang} CXX=${CXX:-clang++} cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DZUMOTWIN_FUZZ=ON -DZUMOTWIN_TESTS=OFF -DZUMOTWIN_WERROR=OFF >/dev/null
targets=("$@")
if ((${#targets[@]} == 0)); then
  mapfile -t targets < <(cut -d' ' -f1 "$dir/fuzz-seeds.txt" | uniq)
fi
cmake --build "$dir" -j "${FUZZ_JOBS:-2}" --target "${targets[@]/%/_fuzz}"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export LP_NUM_THREADS=1

# A target's corpus: its seed files, mesh seeds for urdf (models/ with the mesh header), the
# regression corpus; what libFuzzer adds stays in build-fuzz/corpus/<target>/ between runs.
corpus() {
  local t=$1 c=$dir/corpus/$1 s f
  mkdir -p "$c"
  while read -r name s; do
    [[ $name == "$t" ]] || continue
    find "$s" -type f ! -name README.md -print0 | while IFS= read -r -d '' f; do
      cp -f "$f" "$c/seed-$(echo "$f" | tr / _)"
    done
  done <"$dir/fuzz-seeds.txt"
  if [[ $t == urdf ]]; then
    for f in models/*.obj models/*.stl models/*.dae tests/data/description/meshes/*; do
      [[ -f $f ]] || continue
      { printf 'mesh.%s\n---8<---\n' "${f##*.}"; cat "$f"; } >"$c/seed-$(echo "$f" | tr / _)"
    done
  fi
  cp -f tests/data/fuzz-regressions/"$t"/* "$c"/ 2>/dev/null || true
  echo "$c"
}

status=0
summary=()
for t in "${targets[@]}"; do
  c=$(corpus "$t")
  mkdir -p "$dir/findings/$t" "$dir/logs"
  log=$dir/logs/$t.log
  echo "fuzz: $t for ${seconds} s" >&2
  # -close_fd_mask=1: the commands' stdout is noise; reports go to stderr.
  # /usr/bin/time: the CPU seconds the fuzzer got (user + system), which on a shared machine are
  # fewer than the wall seconds asked for.
  if ! nice -n "${FUZZ_NICE:-19}" /usr/bin/time -f '%U %S' -o "$dir/logs/$t.cpu" \
    "$dir/fuzz/${t}_fuzz" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" \
    -rss_limit_mb=4096 -max_len=65536 -close_fd_mask=1 -print_final_stats=1 \
    ${FUZZ_SEED:+-seed="$FUZZ_SEED"} -artifact_prefix="$dir/findings/$t/" "$c" >"$log" 2>&1; then
    status=1
    echo "fuzz: $t: FINDING (see $log and $dir/findings/$t/)" >&2
    tail -n 30 "$log" >&2
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n1)
  cpu=$(tail -n1 "$dir/logs/$t.cpu" 2>/dev/null | awk '{ printf "%.0f", $1 + $2 }')
  size=$(find "$c" -type f | wc -l)
  summary+=("$(printf '%-10s %8s runs %6s exec/s %6s s CPU %6s corpus files' "$t" "${execs:-?}" \
    "${rate:-?}" "${cpu:-?}" "$size")")
done
printf 'fuzz: %s\n' "${summary[@]}" >&2
exit $status
