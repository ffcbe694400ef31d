#!/usr/bin/env bash
# The scale benchmark: see scripts/scale_bench.py and docs/scale.md.
set -euo pipefail
cd "$(dirname "$0")/.."
exec /usr/bin/python3 scripts/scale_bench.py "$@"
