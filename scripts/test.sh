#!/usr/bin/env bash
# The project's test command: set up, build, run every GoogleTest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir build --output-on-failure -j"$jobs" "$@"
# ASan+UBSan on a subset of the suites and the fuzz corpora (skips itself without the runtime; docs/fuzz.md).
[ "${RBCVR_SANITIZE:-1}" = 0 ] || bash scripts/sanitize.sh --ci
