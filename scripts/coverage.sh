#!/usr/bin/env bash
# RTL coverage (docs/formal.md, "Coverage"): the RTL suites run on models
# verilated with line and user coverage, and the functional cover points of
# rtl/formal/rbcvr_*_cover.v checked.
#
#   scripts/coverage.sh [--quick] [--no-build] [--check-only]
#
# Configures build-cov (RBCVR_COVERAGE=ON, ccache), builds the RTL test
# binaries, runs the RTL suites with RBCVR_COVERAGE_DIR set (every model's
# context writes its own .dat when it is destroyed: sim/rtl/coverage_dump.hpp),
# merges them with verilator_coverage, writes out/coverage/merged.dat, an lcov
# file coverage.info, an HTML report (genhtml) in out/coverage/html, and
# prints the line coverage per rtl/ directory and overall, then every
# functional cover point with its count. Exit 1 if a cover point has no hit.
#
# --quick: the subset of the suites listed in QUICK_SUITES below (a few
# minutes on 2 cores once built); default: every RTL suite but the lint gate.
# --no-build: use build-cov as it is.  --check-only: no run, only the
# report and check of an existing out/coverage/merged.dat.
# RBCVR_COVERAGE_OUT: the output directory (default <repo>/out/coverage);
# RBCVR_COVERAGE_BUILD: the build directory (default <repo>/build-cov).
# Exit 77 (ctest: skipped) if verilator_coverage is missing.
set -uo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
OUT=${RBCVR_COVERAGE_OUT:-$ROOT/out/coverage}
BUILD=${RBCVR_COVERAGE_BUILD:-$ROOT/build-cov}
QUICK=0
DO_BUILD=1
DO_RUN=1
for a in "$@"; do
  case "$a" in
    --quick) QUICK=1 ;;
    --no-build) DO_BUILD=0 ;;
    --check-only) DO_BUILD=0; DO_RUN=0 ;;
    -h|--help) sed -n 2,22p "$0"; exit 0 ;;
    *) echo "coverage.sh: unknown argument '$a'" >&2; exit 2 ;;
  esac
done

for t in verilator_coverage python3; do
  if ! command -v "$t" >/dev/null 2>&1; then
    echo "coverage.sh: SKIP: missing $t (scripts/setup.sh installs it)"
    exit 77
  fi
done

# The suites, as binary[:gtest filter]. The quick set reaches every listed
# cover point: the PCI target and master under their bus models (Retry,
# disconnects, aborts, parity errors, wait states), the board's cache device
# alone in its four variants, the two VUs under random stimulus, and the whole
# board and the k+1 card on a few frames.
QUICK_SUITES=(
  test_rtl_pci_target
  test_rtl_pci_master
  test_rtl_pci_device
  test_rtl_cache_device
  test_rtl_cache
  "test_rtl_vu_random:*latency1:*stalling"
  "test_rtl_vu_fit:*VuFitRandom*"
  "test_rtl_system:*surface_board_2vu_skips:*surface_k1_2vu_hum_skips:*surface_board_2vu_fillq_skips"
)
ALL_SUITES=(
  test_rtl_pci_target test_rtl_pci_master test_rtl_pci_device test_rtl_pci_monitor
  test_rtl_cache test_rtl_cache_device
  test_rtl_vu_random test_rtl_vu_reset test_rtl_vu_vectors test_rtl_vu_lockstep
  test_rtl_vu_fit test_rtl_vu_fit_lockstep test_rtl_xinit
  test_rtl_system test_rtl_system_cli test_rtl_system_faults test_rtl_system_scenes
  test_rtl_system_timing test_rtl_vectors_conformance test_rtl_soak
)
if [ $QUICK -eq 1 ]; then SUITES=("${QUICK_SUITES[@]}"); else SUITES=("${ALL_SUITES[@]}"); fi

now() { date +%s; }
T0=$(now)
mkdir -p "$OUT"

if [ $DO_BUILD -eq 1 ]; then
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DRBCVR_COVERAGE=ON \
    -DRBCVR_BUILD_BENCHMARKS=OFF \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache >"$OUT/configure.log" 2>&1 ||
    { echo "coverage.sh: configure failed ($OUT/configure.log)"; exit 1; }
  targets=()
  for s in "${SUITES[@]}"; do targets+=("${s%%:*}"); done
  echo "coverage.sh: building ${targets[*]} in $BUILD"
  make -C "$BUILD" -j2 "${targets[@]}" >"$OUT/build.log" 2>&1 ||
    { echo "coverage.sh: build failed ($OUT/build.log)"; tail -20 "$OUT/build.log"; exit 1; }
fi

if [ $DO_RUN -eq 1 ]; then
  rm -rf "$OUT/raw" "$OUT/suites"
  mkdir -p "$OUT/raw" "$OUT/suites"
  failed=0
  for s in "${SUITES[@]}"; do
    bin=${s%%:*}
    filter="*"
    [ "$bin" != "$s" ] && filter=${s#*:}
    exe=$BUILD/tests/rtl/$bin
    if [ ! -x "$exe" ]; then echo "coverage.sh: no $exe (build it, or drop --no-build)"; exit 1; fi
    raw=$OUT/raw/$bin
    mkdir -p "$raw"
    t=$(now)
    # The suites' own outputs (traces, images) go to a scratch directory.
    (cd "$raw" && RBCVR_COVERAGE_DIR=$raw "$exe" --gtest_filter="$filter" >"$OUT/suites/$bin.log" 2>&1)
    rc=$?
    n=$(find "$raw" -name '*.dat' | wc -l)
    if [ "$n" -gt 0 ]; then
      # One file a suite; the contexts' files are merged and removed as they go.
      find "$raw" -name '*.dat' -print0 | xargs -0 verilator_coverage --write "$OUT/suites/$bin.dat" >/dev/null
    fi
    rm -rf "$raw"
    printf 'coverage.sh: %-30s %-22s rc %d  %5d contexts  %4ds\n' "$bin" "$filter" "$rc" "$n" "$(($(now) - t))"
    [ $rc -ne 0 ] && failed=1
  done
  rmdir "$OUT/raw" 2>/dev/null
  if [ $failed -ne 0 ]; then echo "coverage.sh: a suite failed (logs in $OUT/suites)"; fi
  verilator_coverage --write "$OUT/merged.dat" "$OUT"/suites/*.dat >/dev/null ||
    { echo "coverage.sh: merge failed"; exit 1; }
fi

[ -f "$OUT/merged.dat" ] || { echo "coverage.sh: no $OUT/merged.dat"; exit 1; }
verilator_coverage --write-info "$OUT/coverage.info" "$OUT/merged.dat" >/dev/null ||
  { echo "coverage.sh: --write-info failed"; exit 1; }
if command -v genhtml >/dev/null 2>&1; then
  rm -rf "$OUT/html"
  (cd "$ROOT" && genhtml -q --ignore-errors source -o "$OUT/html" "$OUT/coverage.info") >"$OUT/genhtml.log" 2>&1 ||
    echo "coverage.sh: genhtml failed ($OUT/genhtml.log)"
else
  echo "coverage.sh: no genhtml (apt-get install lcov): no HTML report"
fi

# The report: line coverage per rtl/ directory (rtl/formal, the cover modules
# themselves, left out), the lines never reached, and every cover point of
# rtl/formal/*_cover.v with its count summed over the instances of its unit.
python3 - "$ROOT" "$OUT/coverage.info" "$OUT/merged.dat" "$OUT/summary.txt" <<'PY'
import collections, glob, os, re, sys
root, info, dat, summary = sys.argv[1:5]
out = open(summary, "w")
def say(s=""):
    print(s)
    out.write(s + "\n")

# Line coverage from the lcov file: a line is reached if any point on it is.
lines = collections.defaultdict(dict)  # file -> line -> hits
cur = None
for ln in open(info):
    ln = ln.strip()
    if ln.startswith("SF:"):
        f = os.path.normpath(os.path.join(root, ln[3:]))
        cur = os.path.relpath(f, root)
    elif ln.startswith("DA:") and cur:
        n, c = ln[3:].split(",")[:2]
        lines[cur][int(n)] = lines[cur].get(int(n), 0) + int(c)
rtl = {f: d for f, d in lines.items() if f.startswith("rtl/") and not f.startswith("rtl/formal/")}
per_dir = collections.defaultdict(lambda: [0, 0])
for f, d in rtl.items():
    k = os.path.dirname(f)
    per_dir[k][0] += sum(1 for c in d.values() if c > 0)
    per_dir[k][1] += len(d)
say("line coverage of rtl/ (lines with a coverage point that were reached):")
tot_hit = tot = 0
for k in sorted(per_dir):
    h, n = per_dir[k]
    tot_hit += h
    tot += n
    say("  %-14s %5d / %5d  %5.1f %%" % (k, h, n, 100.0 * h / n if n else 0))
say("  %-14s %5d / %5d  %5.1f %%" % ("overall", tot_hit, tot, 100.0 * tot_hit / tot if tot else 0))
unused = sorted(os.path.relpath(f, root) for f in glob.glob(os.path.join(root, "rtl", "*", "*.v"))
                if "/rtl/formal/" not in f and os.path.relpath(f, root) not in rtl)
if unused:
    # Only wiring (continuous assigns, instances): no line point of its own.
    say("files without a line coverage point (wiring only, or in no model): " + " ".join(unused))
say("lines never reached (file: lines):")
for f in sorted(rtl):
    miss = sorted(n for n, c in rtl[f].items() if c == 0)
    if miss:
        say("  %s: %s" % (f, " ".join(map(str, miss))))

# Functional cover points: every labelled cover of the cover modules.
listed = []
for f in sorted(glob.glob(os.path.join(root, "rtl", "formal", "*_cover.v"))):
    mod = None
    for ln in open(f):
        m = re.match(r"\s*module\s+(\w+)", ln)
        if m:
            mod = m.group(1)
        m = re.match(r"\s*(c_\w+)\s*:\s*cover\b", ln)
        if m and mod:
            listed.append((mod, m.group(1)))
counts = collections.Counter()
insts = collections.Counter()
for ln in open(dat, errors="replace"):
    if not ln.startswith("C '"):
        continue
    key, cnt = ln[3:].rsplit("' ", 1)
    fields = dict(p.split("\x02", 1) for p in key.split("\x01") if "\x02" in p)
    page = fields.get("page", "")
    if not page.startswith("v_user/"):
        continue
    k = (page[len("v_user/"):], fields.get("o", ""))
    counts[k] += int(cnt)
    insts[k] += 1
say("functional cover points (module label: hits over all instances, instances):")
zero = 0
for k in listed:
    c = counts.get(k, 0)
    flag = "" if c > 0 else ("   <-- NOT HIT" if k in counts else "   <-- in no model run")
    if c == 0:
        zero += 1
    say("  %-30s %-20s %12d  %3d%s" % (k[0], k[1], c, insts.get(k, 0), flag))
say("cover points: %d listed, %d hit, %d not hit" % (len(listed), len(listed) - zero, zero))
sys.exit(1 if zero else 0)
PY
rc=$?
echo "coverage.sh: $(($(now) - T0)) s; report in $OUT (summary.txt, html/index.html)"
[ $DO_RUN -eq 1 ] && [ "${failed:-0}" -ne 0 ] && exit 1
exit $rc
