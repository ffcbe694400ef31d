#!/usr/bin/env bash
# The README's pictures: docs/figures/ch2_frame.png (the default scene, ch2,
# rendered as scripts/demo.sh renders it) and docs/figures/view.png (the page
# of `rbcvr view` over that render, a small sweep, a timeline, the area, an
# orbit and the volume, screenshot in Debian's chromium).
# Usage: web/figures.sh [BUILD_DIR] [WORK_DIR]   (a few minutes on 2 cores)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
work=${2:-$root/out/figures}
B=$build/rbcvr
T=/usr/share/mricron/templates
cd "$root"
mkdir -p "$work/runs" docs/figures
# The default scene, as the demo renders it (ch2, golden, 256x256 rays, x2).
"$B" render $T/ch2.nii.gz --compare-ref --save-frames "$work/runs/ch2.frames" --stats "$work/runs/ch2.json" \
  -o "$work/runs/ch2.png"
cp "$work/runs/ch2.png" docs/figures/ch2_frame.png
# A walk around it, a small sweep (resumable: points already there are kept).
"$B" render $T/ch2.nii.gz --orbit 24 --size 128 -o "$work/orbit"
"$B" sweep --scenes ch2-far,ml-far --encoder btc,interp --rmax 0,3,7 --size 64 -o "$work/sweep.jsonl"
# The bus over time: co-simulated when this build's cosim has --timeline, else
# the hand-written sample of the format.
timeline=tests/data/timeline_small.json
if "$B" cosim --help 2>/dev/null | grep -q -- --timeline; then
  "$B" cosim tests/data/vectors/surface --timeline "$work/timeline.json" >/dev/null
  timeline=$work/timeline.json
fi
"$B" view "$work/runs" -o "$work/view" --results "$work/sweep.jsonl" --plan ch2-far --target-psnr 30 \
  --timeline "$timeline" --walk "$work/orbit" --volume $T/ch2.nii.gz
node web/screenshot.mjs "$work/view/index.html" docs/figures/view.png
echo "figures: docs/figures/ch2_frame.png, docs/figures/view.png (page: $work/view/index.html)"
