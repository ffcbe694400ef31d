#!/usr/bin/env bash
# The browser test of `rbcvr view` (ctest view_browser, label view): renders a
# small synthetic scene with saved frames and its float reference, composes it
# with other weights, runs a small sweep and an orbit, writes the page and
# checks it in Debian's chromium (tests/view/view_test.mjs).
#
# scripts/setup.sh installs chromium, node and web/node_modules, so a missing
# one is a failure, not a skip; only RBCVR_VIEW_TEST=0 skips (exit 77).
# usage: run_view_test.sh RBCVR SOURCE_DIR WORK_DIR [SCREENSHOT]
set -euo pipefail
B=$1
SRC=$2
W=$3
SHOT=${4:-$W/view.png}

if [ "${RBCVR_VIEW_TEST:-1}" = 0 ]; then
  echo "view_browser: skipped (RBCVR_VIEW_TEST=0)"
  exit 77
fi
fail() { echo "view_browser: FAIL: $*; run scripts/setup.sh (it installs chromium, nodejs and runs npm ci in web/)" >&2; exit 1; }
command -v node >/dev/null || fail "node is not installed"
CHROMIUM=${RBCVR_CHROMIUM:-/usr/bin/chromium}
[ -x "$CHROMIUM" ] || fail "$CHROMIUM is missing"
[ -f "$SRC/web/node_modules/playwright-core/package.json" ] || fail "$SRC/web/node_modules/playwright-core is missing"
[ -f "$SRC/web/node_modules/uplot/dist/uPlot.iife.min.js" ] || fail "$SRC/web/node_modules/uplot is missing"

rm -rf "$W"
mkdir -p "$W/runs"
# Translucent spheres: the opaque register and an accumulator both carry the image.
"$B" render synthetic:spheres:48 --mode translucent --size 48 --compare-ref \
  --save-frames "$W/runs/spheres.frames" --stats "$W/runs/spheres.json" -o "$W/runs/spheres.png" | tee "$W/spheres.log"
"$B" render synthetic:marschner-lobb:32 --size 40 --compare-ref \
  --save-frames "$W/runs/ml.frames" --stats "$W/runs/ml.json" -o "$W/runs/ml.png"
weights=0.5,1.75,0.35,2,0
percentile=97.5
upscale=3
"$B" compose "$W/runs/spheres.frames" --weights $weights --percentile $percentile --upscale $upscale -o "$W/compose.png"
"$B" sweep --suite "$SRC/tests/data/suite/suite.json" --scenes ml-far --size 24 --rmax 0,3 --step 0.95,1.5 -o "$W/sweep.jsonl"
"$B" render synthetic:spheres:48 --size 48 --orbit 6 -o "$W/orbit"
"$B" view "$W/runs" -o "$W/view" --results "$W/sweep.jsonl" --plan ml-far --target-psnr 20 \
  --timeline "$SRC/tests/data/timeline_small.json" --walk "$W/orbit" --volume "$SRC/tests/data/vectors/shaded.nii.gz"

RBCVR_CHROMIUM=$CHROMIUM node "$SRC/tests/view/view_test.mjs" --page "$W/view/index.html" --web "$SRC/web" \
  --render-png "$W/runs/spheres.png" --compose-png "$W/compose.png" \
  --weights $weights --percentile $percentile --upscale $upscale \
  --render-log "$W/spheres.log" --sweep "$W/sweep.jsonl" --vus 2 --walk-frames 6 --volume-dims 27,22,19 \
  --screenshot "$SHOT"
