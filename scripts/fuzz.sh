#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz, one after another (under nice:
# the machine is shared), under ASan + UBSan (float-cast-overflow included, no
# recovery), starting from the committed seed corpora; new inputs go to
# build-fuzz/corpus, not to the repository. Each target stops after SECONDS
# (default 60) or, when RUNS is given, after RUNS executions, whichever comes
# first. Prints each target's runs, exec/s and coverage; exits non-zero on a
# crash, a sanitizer report, or fewer than RUNS runs.
# Usage: scripts/fuzz.sh [SECONDS [RUNS]]      e.g. scripts/fuzz.sh 900 1000000
#        RBCVR_FUZZ_TARGETS="rbc frames" scripts/fuzz.sh ...   only those targets
set -euo pipefail
seconds=${1:-60}
min_runs=${2:-}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${RBCVR_FUZZ_BUILD:-$root/build-fuzz}
cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
nice cmake --build "$build" -j2 >/dev/null
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
limit=(-max_total_time="$seconds")
[ -n "$min_runs" ] && limit+=(-runs="$min_runs")
status=0
for t in ${RBCVR_FUZZ_TARGETS:-nifti rbc frames vectors material_spec}; do
  work=$build/corpus/$t
  mkdir -p "$work" "$build/crashes/$t"
  log=$build/fuzz_$t.log
  start=$(date +%s)
  if nice "$build/fuzz_$t" "${limit[@]}" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$build/crashes/$t/" "$work" "$root/tests/fuzz/corpus/$t" >"$log" 2>&1; then
    runs=$(grep -oE 'Done [0-9]+ runs' "$log" | grep -oE '[0-9]+' || echo 0)
    final=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 | grep -oE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+' || true)
    secs=$(( $(date +%s) - start ))
    echo "fuzz_$t: $runs runs in ${secs}s ($(( runs / (secs > 0 ? secs : 1) )) exec/s), $final, no crash"
    if [ -n "$min_runs" ] && [ "$runs" -lt "$min_runs" ]; then
      echo "fuzz_$t: only $runs of $min_runs runs within ${seconds}s"
      status=1
    fi
  else
    echo "fuzz_$t: FAILED, see $log and $build/crashes/$t/"
    tail -30 "$log"
    status=1
  fi
done
exit $status
