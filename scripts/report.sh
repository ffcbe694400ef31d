#!/bin/sh
# The study: the sweeps over the scene suite (resumable: rerun to
# continue), the Table 1 distance sweeps, the stability suite, then the charts
# and docs/REPORT.md. Usage: scripts/report.sh [BUILD_DIR] [RESULTS_DIR]
# SIZE (rays a side of the encoder, walk-through and truth tables, default
# 256) and GRID_SIZE (the speed grid, budget, clocked and clipping runs,
# default 128) keep the whole run under 40 minutes on a loaded 2-core machine.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
res=${2:-$build/report}
threads=${THREADS:-0}
size=${SIZE:-256}
gsize=${GRID_SIZE:-128}
mkdir -p "$res"
cmake -S "$root" -B "$build" -DRBCVR_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" --target rbcvr test_stability -j2
cd "$root"
rb="$build/rbcvr"
sw() { "$rb" sweep --threads "$threads" "$@"; }
# 1. Every encoder on every scene at the paper's configuration.
sw --encoder btc,mse,threshold,interp,interp-search --size "$size" -o "$res/encoders.jsonl"
# 2. The speed grid on one scene of each kind (two VUs, the paper's card).
sw --scenes ch2-far,ch2-magnified,ch2-grazing,ml-far,ch2-mip,ch2-aal-translucent \
  --encoder btc,interp --rmax 0,3,7 --step 0.5,0.95,1.5 --vus 2 --size "$gsize" -o "$res/grid.jsonl"
# 3. The error budget: one source off at a time, and the PROM at 3/4/5 offset bits.
bs=ch2-far,ch2-magnified,ch2-grazing,inia19-far,ml-far
for axis in "--encoder btc" "--encoder interp" "--step 0.5" "--step 0.5 --landing-run scaled" "--cue off" \
  "--offset-bits 3,4,5" "--weight-bits 6,7,8" "--ref-cue-8bit" "--landing-run 0" "--threshold 30" "--ramp 40" \
  "--smooth 2,14"; do
  sw --scenes $bs $axis --size "$gsize" -o "$res/budget.jsonl"
done
# 4. The two performance models, and rays clipped to the data's box.
sw --scenes ch2-far,ch2-magnified,ch2-walk,inia19-far,ml-far --vus 1,2 --clocked --clip off,on --size "$gsize" \
  -o "$res/clocked.jsonl"
# 4b. The RTL card as the judge of the two models (the paper's card, 450 ns fills, host traffic on the bus).
sw --scenes ch2-far,ch2-magnified,ch2-walk,inia19-far,ml-far --vus 1,2 --clocked --rtl --size "$gsize" \
  -o "$res/models.jsonl"
# 5. Marschner-Lobb against its analytic truth.
sw --scenes ml-far,ml-magnified --encoder btc,interp --truth --size "$size" -o "$res/truth.jsonl"
# 6. The walk-through taken apart: encoder, threshold, landing run, step.
sw --scenes ch2-walk --encoder btc,mse,interp --threshold 20,30,40 --landing-run 2,4,8 --size "$gsize" \
  -o "$res/walk.jsonl"
sw --scenes ch2-walk --encoder btc,interp --step 0.5,0.75,1.25 --landing-run scaled --size "$gsize" -o "$res/walk.jsonl"
sw --scenes ch2-walk,ch2-far --encoder btc --threshold 36,37,38,39,41 --landing-run 4 --size "$gsize" -o "$res/walk.jsonl"
sw --scenes ch2-walk,ch2-far --encoder btc,interp --ambient 0.05,0.1,0.2,0.25,0.3 --size "$gsize" -o "$res/walk.jsonl"
# 6b. The shading's ambient floor lifted above T (20%: 51 grey levels > T = 40) over the suite.
sw --encoder btc,interp --ambient 0.2 --size "$size" -o "$res/ambient.jsonl"
# 6c. And a wider smoothing before the gradient with it: the configurations that meet both targets.
sw --encoder btc,interp,interp-search --smooth 10,14 --ambient 0.2 --size "$size" -o "$res/accurate.jsonl"
# 6d. The least model a scene needs, with clipping on the menu.
sw --scenes ch2-far,inia19-far,ml-far --encoder btc,interp --rmax 3,7 --vus 2 --clip off,on --size "$gsize" \
  -o "$res/grid_clip.jsonl"
cat "$res/grid.jsonl" "$res/grid_clip.jsonl" > "$res/plan_input.jsonl"
for p in "ch2-far 39" "inia19-far 43" "ml-far 34" "ch2-mip 41"; do
  set -- $p
  "$rb" plan "$1" --target-psnr "$2" -i "$res/plan_input.jsonl" > "$res/plan_$1.txt" || true
done
# 7. Hit ratio from a far view to a walk-through, on several volumes.
for v in ch2 ch2bet inia19-t1-brain; do
  [ -f "$res/table1_$v.json" ] || "$rb" table1 /usr/share/mricron/templates/$v.nii.gz --sweep 10 \
    --threads "$threads" -o "$res/table1_$v" >/dev/null
done
# 8. The stability cases' measured outcomes.
"$build/tests/test_stability" > "$res/stability.txt" || echo "report.sh: stability suite FAILED (see $res/stability.txt)"
/usr/bin/python3 "$root/scripts/charts/report.py" "$res" "$root"
