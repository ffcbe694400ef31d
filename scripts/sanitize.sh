#!/usr/bin/env bash
# The test suite under AddressSanitizer and UndefinedBehaviorSanitizer,
# float-cast-overflow included (GCC's -fsanitize=undefined leaves it out),
# with no recovery: any report fails the test that triggered it. Then every
# fuzz target, built as a plain replay binary under the same sanitizers
# (tests/fuzz/replay_main.cpp), runs every file of its corpus once: the
# committed seeds in tests/fuzz/corpus and whatever scripts/fuzz.sh has found
# in build-fuzz/corpus. -O1 keeps the build and the run short; no RTL suites
# (Verilator's models are not ours to instrument), no benchmarks.
# Usage: scripts/sanitize.sh --all   every suite through ctest (tens of minutes)
#        scripts/sanitize.sh --ci    the CI's subset (below), a few minutes
#        RBCVR_SANITIZE_SUITES="test_bad_input ..." scripts/sanitize.sh   those suites
# Build dir: build-san (RBCVR_SANITIZE_BUILD); compiler: $CXX or c++.
# If the compiler cannot build and run a sanitized program (no libasan or
# libubsan, or no ptrace for LeakSanitizer) it says so and exits 0: skipped.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${RBCVR_SANITIZE_BUILD:-$root/build-san}
fuzz=${RBCVR_FUZZ_BUILD:-$root/build-fuzz}
jobs=${RBCVR_JOBS:-2}
cxx=${CXX:-c++}
# The CI's subset: every reader of untrusted input and every refusal
# (bad_input, outputs, vector_files, encode_cli, render_cli), the models
# against their known answers (golden_fast, vectors_conformance, hls_vectors,
# hls_system) and the compositing path (compose).
ci_suites="test_bad_input test_outputs test_vector_files test_encode_cli test_render_cli
  test_golden_fast test_vectors_conformance test_hls_vectors test_hls_system test_compose"
case "${1:-}" in
  --ci) suites=$ci_suites ;;
  --all) suites="" ;;
  "") suites=${RBCVR_SANITIZE_SUITES:-} ;;
  *) echo "sanitize: unknown option '$1' (use --ci or --all)" >&2; exit 2 ;;
esac
san="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
flags="-O1 -g -fno-omit-frame-pointer $san"
# A sanitizer report exits with 86, so a test expecting the CLI's exit 1 cannot mistake it for a clean refusal.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:exitcode=86
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=86

# Can this compiler build and run a sanitized program here?
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf '#include <vector>\nint main(){std::vector<int> v(3); return v[1];}\n' >"$probe/p.cpp"
if ! "$cxx" $flags "$probe/p.cpp" -o "$probe/p" >"$probe/log" 2>&1 || ! "$probe/p" >>"$probe/log" 2>&1; then
  echo "sanitize: SKIPPED: $cxx cannot build and run an ASan+UBSan program here: $(head -1 "$probe/log")"
  exit 0
fi

t0=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Debug \
  -DRBCVR_BUILD_RTL=OFF -DRBCVR_BUILD_BENCHMARKS=OFF -DRBCVR_WERROR=OFF \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$san" >/dev/null
if [ -n "$suites" ]; then
  cmake --build "$build" -j"$jobs" --target rbcvr $suites >/dev/null
else
  cmake --build "$build" -j"$jobs" >/dev/null
fi
# The replay binaries: the fuzz targets without libFuzzer, same compiler and flags.
cmake -S "$root/tests/fuzz" -B "$build/fuzz-replay" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Debug \
  -DRBCVR_FUZZ_ENGINE=replay -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$san" >/dev/null
cmake --build "$build/fuzz-replay" -j"$jobs" >/dev/null
t1=$(date +%s)
echo "sanitize: build $((t1 - t0)) s ($cxx)"

if [ -n "$suites" ]; then
  for s in $suites; do
    s0=$(date +%s)
    (cd "$build" && "./tests/$s" --gtest_brief=1 >"$build/$s.log" 2>&1) ||
      { echo "sanitize: $s FAILED"; tail -40 "$build/$s.log"; exit 1; }
    echo "sanitize: $s clean ($(( $(date +%s) - s0 )) s)"
  done
else
  (cd "$build" && ctest -j"$jobs" --output-on-failure --timeout 1800) || { echo "sanitize: ctest FAILED"; exit 1; }
fi
t2=$(date +%s)
echo "sanitize: test suites $((t2 - t1)) s"

for t in nifti rbc frames vectors material_spec; do
  dirs=("$root/tests/fuzz/corpus/$t")
  [ -d "$fuzz/corpus/$t" ] && dirs+=("$fuzz/corpus/$t")
  log=$build/replay_$t.log
  "$build/fuzz-replay/fuzz_$t" "${dirs[@]}" >"$log" 2>&1 ||
    { echo "sanitize: fuzz_$t corpus replay FAILED"; tail -40 "$log"; exit 1; }
  echo "sanitize: fuzz_$t $(tail -1 "$log")"
done
echo "sanitize: all clean in $(( $(date +%s) - t0 )) s"
