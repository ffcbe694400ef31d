#!/usr/bin/env bash
# The board's verilated models compiled with a profile of their own eval
# (RBCVR_VERILATED_PGO, sim/rtl/CMakeLists.txt; docs/rtl.md "Co-simulation
# speed"): an instrumented build, one short co-simulation of each board
# configuration (the mip frame: 1 VU, 2 VUs, the fill queue) writing the
# profile into BUILD/pgo, then the build with the profile. The results are
# the same bit for bit; only the co-simulation is faster.
#   bash scripts/pgo_board.sh [BUILD_DIR]    # default: build
# Back to the plain models: cmake -S . -B build -DRBCVR_VERILATED_PGO=
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
jobs=$(nproc 2>/dev/null || echo 2)
[ "$jobs" -gt 2 ] && jobs=2
cmake -S . -B "$build" -DRBCVR_VERILATED_PGO=generate >/dev/null
rm -rf "$build/pgo"
cmake --build "$build" -j"$jobs" --target rbcvr
for flags in "--vus 1" "--vus 2" "--vus 2 --fill-queue"; do
  # shellcheck disable=SC2086
  "$build/rbcvr" cosim tests/data/vectors/mip $flags -q >/dev/null
done
cmake -S . -B "$build" -DRBCVR_VERILATED_PGO=use >/dev/null
cmake --build "$build" -j"$jobs"
echo "pgo_board: $build built with the board models' profile ($build/pgo)"
