#!/usr/bin/env bash
# A long soak of the whole RTL card (tests/rtl/test_rtl_soak.cpp): N known-answer
# frames back to back under random PCI faults, resets between and in the middle
# of frames and volume reloads, in three card configurations (two VUs, two with
# hit-under-miss, one VU); every result byte-identical to results.bin, no ray
# lost or repeated, the protocol monitor clean. Prints the soak's totals.
# Usage: scripts/soak.sh [N [SEED]]    (N default 400; build dir: build-rel, or RBCVR_SOAK_BUILD)
set -euo pipefail
frames=${1:-400}
seed=${2:-20961}
case "$frames$seed" in
  *[!0-9]*) echo "soak: N '$frames' and SEED '$seed' must be whole numbers" >&2; exit 2 ;;
esac
root=$(cd "$(dirname "$0")/.." && pwd)
build=${RBCVR_SOAK_BUILD:-$root/build-rel}
[ -f "$build/CMakeCache.txt" ] ||
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DRBCVR_BUILD_BENCHMARKS=OFF >/dev/null
nice cmake --build "$build" -j2 --target test_rtl_soak >/dev/null
start=$(date +%s)
RBCVR_SOAK_FRAMES=$frames RBCVR_SOAK_SEED=$seed nice "$build/tests/rtl/test_rtl_soak" --gtest_brief=1
echo "soak: $frames frames passed in $(( $(date +%s) - start )) s"
