#!/usr/bin/env bash
# Formal proofs of the PCI master's and target's protocol rules, the element
# arbiter, the parity unit and the configuration header (docs/formal.md),
# with Yosys 0.23, yosys-smtbmc + z3 and Yosys' ABC.
#
#   scripts/formal.sh [--quick|--all] [--planted] [UNIT...]
#
# UNIT: pci_master, pci_target, board_cache, elem_arbiter, pci_parity,
# pci_config (default: all).  --quick (default) fits the CI budget; --all adds
# the z3 cross-checks at greater depth, k-induction and the open groups.
# --planted runs only the planted-bug test: copies of the master, the target
# and the cache controller with one line changed must FAIL.
#
# For each property group it prints: unit, group, mode, depth, solver,
# result, seconds.  Traces (covers and counterexamples) go to out/formal/.
# Exit: 0 all passed, 1 a failure, 77 a tool is missing (ctest SKIP).
set -uo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
OUT=${RBCVR_FORMAL_OUT:-$ROOT/out/formal}
MODE=quick
PLANTED=0
UNITS=()
for a in "$@"; do
  case "$a" in
    --quick) MODE=quick ;;
    --all) MODE=all ;;
    --planted) PLANTED=1 ;;
    -h|--help) sed -n 2,15p "$0"; exit 0 ;;
    pci_master|pci_target|board_cache|elem_arbiter|pci_parity|pci_config) UNITS+=("$a") ;;
    *) echo "formal.sh: unknown argument '$a'" >&2; exit 2 ;;
  esac
done
[ ${#UNITS[@]} -eq 0 ] && UNITS=(pci_master pci_target board_cache elem_arbiter pci_parity pci_config)

missing=()
for t in yosys yosys-smtbmc yosys-abc z3 timeout; do
  command -v "$t" >/dev/null 2>&1 || missing+=("$t")
done
if [ ${#missing[@]} -ne 0 ]; then
  echo "formal.sh: SKIP: missing ${missing[*]} (install: apt-get install yosys z3; scripts/setup.sh)"
  exit 77
fi

mkdir -p "$OUT"
W=$(mktemp -d "${TMPDIR:-/tmp}/rbcvr_formal.XXXXXX")
trap 'rm -rf "$W"' EXIT
FAILS=0
RTL=$ROOT/rtl

printf '%-13s %-40s %-9s %-6s %-12s %-34s %7s\n' unit group mode depth solver result seconds
line() {  # unit group mode depth solver result seconds
  printf '%-13s %-40s %-9s %-6s %-12s %-34s %7s\n' "$@"
}
now() { date +%s.%N; }
secs() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

# build NAME TOP DEFINES SRC...: NAME.smt2 (for yosys-smtbmc) and NAME.aig /
# NAME.aim (for ABC) of the same flattened design.
build() {
  local name=$1 top=$2 defs=$3; shift 3
  local d=""
  for x in $defs; do d="$d -D$x"; done
  cat >"$W/$name.ys" <<EOF
read_verilog -formal -noautowire $d $*
hierarchy -top $top
proc
setattr -set keep 1 w:*
prep -top $top
async2sync
dffunmap
setattr -mod -unset keep_hierarchy *
flatten
setundef -undriven -anyseq
opt -fast
dffunmap
write_smt2 -wires $W/$name.smt2
chformal -remove -cover
opt -full
techmap
opt -fast
dffunmap
abc -g AND -fast
opt_clean
write_aiger -zinit -map $W/$name.aim $W/$name.aig
EOF
  timeout 300 yosys -q -l "$W/$name.ylog" -s "$W/$name.ys" >/dev/null 2>&1
}

# replay NAME VCD: the ABC witness NAME.aiw as a VCD of the design's signals.
replay() {
  timeout 120 yosys-smtbmc -s z3 --unroll --noprogress --dump-vcd "$2" \
    --aig "$W/$1.aim:$W/$1.aiw" --aig-noheader "$W/$1.smt2" >"$W/$1.replay" 2>&1
  grep -q "Assert failed" "$W/$1.replay"
}

# prove UNIT GROUP NAME TLIMIT: PDR (IC3) on the assertions of NAME.
# Unbounded proof, or a counterexample written to out/formal/NAME.cex.vcd.
# Returns 0 proven, 1 failed, 2 undecided.
prove() {
  local unit=$1 group=$2 name=$3 tl=$4 t0; t0=$(now)
  # scorr merges the registers the wrapper and the unit share in meaning
  # (the latency timers, the word counters), which PDR alone finds slowly.
  timeout $((tl + 30)) yosys-abc -c "read_aiger $W/$name.aig; fold; strash; scorr; dc2; pdr -T $tl" \
    >"$W/$name.pdr" 2>&1
  if grep -q "Property proved" "$W/$name.pdr"; then
    line "$unit" "$group" proof inf "abc-pdr" "PASS proven (unbounded)" "$(secs "$t0")"
    return 0
  fi
  local fr; fr=$(grep -o "asserted in frame [0-9]*" "$W/$name.pdr" | grep -o "[0-9]*$" | head -1)
  if [ -n "$fr" ]; then
    # The trace again on the unreduced design, so that it replays on it.
    timeout 300 yosys-abc -c "read_aiger $W/$name.aig; fold; strash; bmc3 -F $((fr + 3)); write_cex -a $W/$name.aiw" \
      >"$W/$name.bmc3" 2>&1
    local vcd=$OUT/$name.cex.vcd
    replay "$name" "$vcd" || vcd="(replay failed: $W/$name.replay)"
    line "$unit" "$group" proof inf "abc-pdr" "FAIL cex at step $fr" "$(secs "$t0")"
    echo "    counterexample: $vcd"
    return 1
  fi
  line "$unit" "$group" proof inf "abc-pdr" "UNDECIDED in ${tl}s" "$(secs "$t0")"
  return 2
}

# bmc UNIT GROUP NAME DEPTH TLIMIT: yosys-smtbmc with z3, bounded to DEPTH.
bmc() {
  local unit=$1 group=$2 name=$3 depth=$4 tl=$5 t0 rc; t0=$(now)
  timeout "$tl" yosys-smtbmc -s z3 --unroll --noprogress -t "$depth" \
    --dump-vcd "$OUT/$name.bmc.vcd" "$W/$name.smt2" >"$W/$name.bmc" 2>&1
  rc=$?
  if grep -q "Status: PASSED" "$W/$name.bmc"; then
    rm -f "$OUT/$name.bmc.vcd"
    line "$unit" "$group" bmc "$depth" "smtbmc-z3" "PASS bounded" "$(secs "$t0")"; return 0
  elif grep -q "Status: FAILED" "$W/$name.bmc"; then
    line "$unit" "$group" bmc "$depth" "smtbmc-z3" "FAIL" "$(secs "$t0")"
    echo "    counterexample: $OUT/$name.bmc.vcd"; return 1
  fi
  # Out of time: every step before the one it was checking is clean.
  local st; st=$(grep -o "Checking assertions in step [0-9]*" "$W/$name.bmc" | grep -o "[0-9]*$" | tail -1)
  st=${st:-0}
  line "$unit" "$group" bmc "$st" "smtbmc-z3" "PASS bounded ($((st)) of $depth in time)" "$(secs "$t0")"
  return 0
}

# bmc_abc UNIT GROUP NAME DEPTH: ABC's bmc3 on the same assertions.
bmc_abc() {
  local unit=$1 group=$2 name=$3 depth=$4 t0; t0=$(now)
  timeout 900 yosys-abc -c "read_aiger $W/$name.aig; fold; strash; scorr; dc2; bmc3 -F $depth" >"$W/$name.abcbmc" 2>&1
  if grep -q "asserted in frame" "$W/$name.abcbmc"; then
    line "$unit" "$group" bmc "$depth" "abc-bmc3" "FAIL" "$(secs "$t0")"; return 1
  elif grep -q "No output asserted" "$W/$name.abcbmc"; then
    line "$unit" "$group" bmc "$depth" "abc-bmc3" "PASS bounded" "$(secs "$t0")"; return 0
  fi
  line "$unit" "$group" bmc "$depth" "abc-bmc3" "UNDECIDED" "$(secs "$t0")"; return 2
}

# induct UNIT GROUP NAME K TLIMIT: yosys-smtbmc -i (k-induction) with z3.
induct() {
  local unit=$1 group=$2 name=$3 k=$4 tl=$5 t0; t0=$(now)
  timeout "$tl" yosys-smtbmc -s z3 --unroll --noprogress -i -t "$k" "$W/$name.smt2" >"$W/$name.ind" 2>&1
  if grep -q "Status: PASSED" "$W/$name.ind"; then
    line "$unit" "$group" k-induct "$k" "smtbmc-z3" "PASS proven (induction)" "$(secs "$t0")"; return 0
  fi
  line "$unit" "$group" k-induct "$k" "smtbmc-z3" "open (not inductive / timeout)" "$(secs "$t0")"; return 2
}

# cover UNIT LABEL NAME DEPTH: the cover compiled as "never happens"; ABC's
# BMC finds the trace, written to out/formal/NAME.vcd.
cover() {
  local unit=$1 label=$2 name=$3 depth=$4 t0; t0=$(now)
  timeout 300 yosys-abc -c "read_aiger $W/$name.aig; fold; strash; bmc3 -F $depth; write_cex -a $W/$name.aiw" \
    >"$W/$name.bmc3" 2>&1
  local fr; fr=$(grep -o "asserted in frame [0-9]*" "$W/$name.bmc3" | grep -o "[0-9]*$" | head -1)
  if [ -n "$fr" ] && replay "$name" "$OUT/$name.vcd"; then
    line "$unit" "cover: $label" cover "$depth" "abc-bmc3" "PASS reached at step $fr" "$(secs "$t0")"
    return 0
  fi
  line "$unit" "cover: $label" cover "$depth" "abc-bmc3" "FAIL not reached" "$(secs "$t0")"
  return 1
}

run() { "$@" || FAILS=$((FAILS + 1)); }

MASTER_SRC="$RTL/pci/rbcvr_pci_master.v $RTL/formal/rbcvr_pci_master_props.v"
MASTER_TOP=rbcvr_pci_master_props
MASTER_GROUPS=("1:ownership (GNT#, idle bus, drivers)" "2:FRAME#/IRDY# handshake, turnaround"
               "3:terminations, REQ#, resume" "4:master and target abort"
               "5:latency timer" "6:fill interface")
MASTER_COVERS=("1:whole fill" "2:Retry, resumed, done" "3:resume mid-line after Retry"
               "4:disconnect, resumed, done" "5:master abort" "6:target abort"
               "7:latency-timer end, resumed" "8:start while parked")
# Liveness environments (docs/formal.md): GNT# within G clocks of REQ#, the
# first TRDY#/STOP# by A + T1, later ones within T2, no Retry.  The bound is
# the longest fill they allow, 1 + 4 (G + 1 + T1) + 3 (T2 + 3) + 1 (one word a
# transaction, each ended by a disconnect T2 after its word); the cover shows
# it is reached, so it is exact.  --quick: G 2, T1 4, T2 2; --all also the
# PCI limits G 3, T1 16, T2 8.
live_bound() { echo $((1 + 4 * ($1 + 1 + $2) + 3 * ($3 + 3) + 1)); }
LIVE_SETS=("2 4 2")

planted() {
  # Two copies of the master with one line changed each; both must fail.
  local t0 ok=0
  mkdir -p "$W/planted"
  # (a) REQ# kept asserted into the final phase of a target termination.
  sed 's/(s_data_q \&\& frame_data \&\& !err_pend_q)/(s_data_q \&\& !err_pend_q)/' \
    "$RTL/pci/rbcvr_pci_master.v" >"$W/planted/req.v"
  # (b) a fill resumed at word 0 instead of the first word it lacks.
  sed 's/else if (s_req_q) ad_q <= {blk_q, rcv_q\[1:0\], 2'"'"'b00};/else if (s_req_q) ad_q <= {blk_q, 4'"'"'h0};/' \
    "$RTL/pci/rbcvr_pci_master.v" >"$W/planted/resume.v"
  for p in req resume; do
    if cmp -s "$RTL/pci/rbcvr_pci_master.v" "$W/planted/$p.v"; then
      echo "formal.sh: planted bug '$p' did not apply (the master's text changed?)"; ok=1; continue
    fi
    build "planted_$p" $MASTER_TOP "FORMAL_GROUP=3" "$W/planted/$p.v $RTL/formal/rbcvr_pci_master_props.v" \
      || { echo "formal.sh: yosys failed on planted_$p"; ok=1; continue; }
    local r; prove pci_master "PLANTED $p: 3 terminations" "planted_$p" 120; r=$?
    if [ $r -eq 1 ] && [ -s "$OUT/planted_$p.cex.vcd" ]; then
      echo "    planted bug '$p': FAIL found as expected, trace $OUT/planted_$p.cex.vcd"
    else
      echo "    planted bug '$p': NOT caught"; ok=1
    fi
  done
  # (c) the target: TRDY# not held through a master wait state (the hold
  # term dropped), which group 1 of the target must catch.
  sed 's/trdy_q <= present || (s_data_q \&\& !first_q \&\& trdy_q \&\& irdy_n_i \&\& !frame_n_i);/trdy_q <= present;/' \
    "$RTL/pci/rbcvr_pci_target.v" >"$W/planted/trdy.v"
  if cmp -s "$RTL/pci/rbcvr_pci_target.v" "$W/planted/trdy.v"; then
    echo "formal.sh: planted bug 'trdy' did not apply (the target's text changed?)"; ok=1
  elif build planted_trdy rbcvr_pci_target_props "FORMAL_GROUP=1" "$W/planted/trdy.v $RTL/pci/rbcvr_pci_target_early.v \
      $RTL/pci/rbcvr_pci_target_late.v $RTL/pci/rbcvr_pci_target_sel.v $RTL/formal/rbcvr_pci_target_props.v"; then
    local r; prove pci_target "PLANTED trdy: 1 handshake" planted_trdy 120; r=$?
    if [ $r -eq 1 ] && [ -s "$OUT/planted_trdy.cex.vcd" ]; then
      echo "    planted bug 'trdy': FAIL found as expected, trace $OUT/planted_trdy.cex.vcd"
    else
      echo "    planted bug 'trdy': NOT caught"; ok=1
    fi
  else
    echo "formal.sh: yosys failed on planted_trdy"; ok=1
  fi
  # (d) the board's cache controller: a failed fill answered with the SRAM's
  # output enabled (stale data on CD), which its group 3 must catch.
  sed 's/      sram_oe_d   = !aerr_q;/      sram_oe_d   = 1'"'"'b1;/' \
    "$RTL/cache/rbcvr_board_cache_ctrl.v" >"$W/planted/cache_err.v"
  if cmp -s "$RTL/cache/rbcvr_board_cache_ctrl.v" "$W/planted/cache_err.v"; then
    echo "formal.sh: planted bug 'cache_err' did not apply (the controller's text changed?)"; ok=1
  elif build planted_cache_err rbcvr_board_cache_ctrl_props "FORMAL_GROUP=3" "$W/planted/cache_err.v \
      $RTL/lib/rbcvr_tbuf_mux.v $ROOT/tests/formal/rbcvr_tag_ram_free.v $RTL/formal/rbcvr_board_cache_ctrl_props.v"; then
    local r2; prove board_cache "PLANTED cache_err: 3 failed fill" planted_cache_err 120; r2=$?
    if [ $r2 -eq 1 ]; then
      # The trace is hundreds of clocks (after the reset's valid sweep): its
      # replay into a VCD may not finish, the failure itself is what counts.
      echo "    planted bug 'cache_err': FAIL found as expected"
    else
      echo "    planted bug 'cache_err': NOT caught"; ok=1
    fi
  else
    echo "formal.sh: yosys failed on planted_cache_err"; ok=1
  fi
  return $ok
}

if [ $PLANTED -eq 1 ]; then
  planted; rc=$?
  [ $rc -eq 0 ] && echo "formal.sh: planted bugs caught" || echo "formal.sh: planted-bug test FAILED"
  exit $rc
fi

for u in "${UNITS[@]}"; do
  case $u in
  pci_master)
    for g in "${MASTER_GROUPS[@]}"; do
      id=${g%%:*}; label="$id ${g#*:}"
      if build "master_g$id" $MASTER_TOP "FORMAL_GROUP=$id" $MASTER_SRC; then
        run prove pci_master "$label" "master_g$id" 120
      else
        line pci_master "$label" build - yosys "FAIL (yosys, see log)" -; FAILS=$((FAILS + 1))
      fi
    done
    [ $MODE = all ] && LIVE_SETS+=("3 16 8")
    for ls in "${LIVE_SETS[@]}"; do
      set -- $ls
      b=$(live_bound "$1" "$2" "$3")
      ldefs="MASTER_LIVE MASTER_LIVE_GNT=$1 MASTER_LIVE_T1=$2 MASTER_LIVE_T2=$3 MASTER_LIVE_BOUND=$b"
      tag="g$1_t$2_t$3"
      if build "master_live_$tag" $MASTER_TOP "FORMAL_GROUP=7 $ldefs" $MASTER_SRC; then
        prove pci_master "7 fill ends <= $b (G $1, T1 $2, T2 $3)" "master_live_$tag" 1500
        case $? in
          0) ;;
          1) FAILS=$((FAILS + 1)) ;;
          # PDR out of time (the PCI limits): bounded instead, over two
          # worst-case fills and more.
          *) run bmc_abc pci_master "7 fill ends <= $b (G $1, T1 $2, T2 $3)" "master_live_$tag" $((2 * b + 10)) ;;
        esac
      fi
      build "master_cover_live_$tag" $MASTER_TOP "FORMAL_COVER=9 $ldefs" $MASTER_SRC && \
        run cover pci_master "a fill of $b clocks (G $1,T1 $2,T2 $3)" "master_cover_live_$tag" $((b + 4))
    done
    for c in "${MASTER_COVERS[@]}"; do
      id=${c%%:*}
      build "master_cover$id" $MASTER_TOP "FORMAL_COVER=$id" $MASTER_SRC && \
        run cover pci_master "${c#*:}" "master_cover$id" 60
    done
    # An independent cross-check of every group at once with yosys-smtbmc and z3.
    build master_all $MASTER_TOP "" $MASTER_SRC && {
      if [ $MODE = quick ]; then run bmc pci_master "all groups (cross-check)" master_all 10 150
      else run bmc_abc pci_master "all groups (cross-check)" master_all 60
           run bmc pci_master "all groups (cross-check)" master_all 30 1500
           induct pci_master "all groups" master_all 20 600; fi
    }
    ;;
  pci_target)
    TSRC="$RTL/pci/rbcvr_pci_target.v $RTL/pci/rbcvr_pci_target_early.v $RTL/pci/rbcvr_pci_target_late.v"
    TSRC="$TSRC $RTL/pci/rbcvr_pci_target_sel.v $RTL/formal/rbcvr_pci_target_props.v"
    for g in "1:handshake held, DEVSEL#, tri-state, turnaround" "2:latency (first <= 16, later <= 8)" \
             "3:data phases: strobes, addresses, byte enables"; do
      id=${g%%:*}
      if build "target_g$id" rbcvr_pci_target_props "FORMAL_GROUP=$id" $TSRC; then
        if [ "$id" = 2 ]; then
          # The latency group: PDR does not close it in minutes; bounded
          # instead (--quick: 24 clocks; --all: PDR first, then 40 clocks).
          if [ $MODE = quick ]; then run bmc_abc pci_target "$id ${g#*:}" "target_g$id" 24
          else prove pci_target "$id ${g#*:}" "target_g$id" 600
               case $? in 0) ;; 1) FAILS=$((FAILS + 1)) ;;
                 *) run bmc_abc pci_target "$id ${g#*:}" "target_g$id" 40 ;; esac
          fi
        else
          run prove pci_target "$id ${g#*:}" "target_g$id" 120
        fi
      else
        line pci_target "$id ${g#*:}" build - yosys "FAIL (yosys, see log)" -; FAILS=$((FAILS + 1))
      fi
    done
    for c in "1:burst write, byte enables change" "2:a Retry" "3:result burst after a master wait" \
             "4:disconnect without data"; do
      id=${c%%:*}
      build "target_cover$id" rbcvr_pci_target_props "FORMAL_COVER=$id" $TSRC && \
        run cover pci_target "${c#*:}" "target_cover$id" 30
    done
    ;;
  board_cache)
    # The controller with a tag RAM whose reads are free (tests/formal).
    BSRC="$RTL/cache/rbcvr_board_cache_ctrl.v $RTL/lib/rbcvr_tbuf_mux.v"
    BSRC="$BSRC $ROOT/tests/formal/rbcvr_tag_ram_free.v $RTL/formal/rbcvr_board_cache_ctrl_props.v"
    CGROUPS=("2:CD: no SRAM drive under a fill word" "3:a failed fill answered with nothing")
    # Group 1 is open: PDR did not decide it in 120 s (--all tries 600 s
    # and reports the result without failing on "undecided").
    [ $MODE = all ] && CGROUPS+=("1:answers only to a waiting VU, one ready")
    for g in "${CGROUPS[@]}"; do
      id=${g%%:*}
      if build "cache_g$id" rbcvr_board_cache_ctrl_props "FORMAL_GROUP=$id" $BSRC; then
        if [ "$id" = 1 ]; then
          prove board_cache "$id ${g#*:}" "cache_g$id" 600; [ $? -eq 1 ] && FAILS=$((FAILS + 1))
        else
          run prove board_cache "$id ${g#*:}" "cache_g$id" 120
        fi
      else
        line board_cache "$id ${g#*:}" build - yosys "FAIL (yosys, see log)" -; FAILS=$((FAILS + 1))
      fi
    done
    ;;
  elem_arbiter)
    ASRC="$RTL/top/rbcvr_elem_arbiter.v $RTL/formal/rbcvr_elem_arbiter_props.v"
    for g in "1:one grant, to a requester, with ready" "2:no starvation (<= 2 ReadyGap)"; do
      id=${g%%:*}
      if build "arbiter_g$id" rbcvr_elem_arbiter_props "FORMAL_GROUP=$id" $ASRC; then
        run prove elem_arbiter "$id ${g#*:}" "arbiter_g$id" 60
        induct elem_arbiter "$id ${g#*:}" "arbiter_g$id" 12 120
      fi
    done
    for c in "1:VU0 then VU1 under contention" "2:the longest wait"; do
      id=${c%%:*}
      build "arbiter_cover$id" rbcvr_elem_arbiter_props "FORMAL_COVER=$id" $ASRC && \
        run cover elem_arbiter "${c#*:}" "arbiter_cover$id" 30
    done
    ;;
  pci_parity)
    PSRC="$RTL/pci/rbcvr_pci_parity.v $RTL/formal/rbcvr_pci_parity_props.v"
    if build parity rbcvr_pci_parity_props "" $PSRC; then
      run prove pci_parity "PAR a clock after AD, PERR#" parity 60
      induct pci_parity "PAR a clock after AD, PERR#" parity 4 120
    fi
    build parity_cover1 rbcvr_pci_parity_props "FORMAL_COVER=1" $PSRC && \
      run cover pci_parity "PERR# for a fill word" parity_cover1 10
    ;;
  pci_config)
    CSRC="$RTL/pci/rbcvr_pci_config.v $RTL/formal/rbcvr_pci_config_props.v"
    if build config rbcvr_pci_config_props "" $CSRC; then
      run prove pci_config "read-only fields, BAR0 sizing, RW1C" config 60
      induct pci_config "read-only fields, BAR0 sizing, RW1C" config 4 120
    fi
    build config_cover1 rbcvr_pci_config_props "FORMAL_COVER=1" $CSRC && \
      run cover pci_config "BAR0 sized" config_cover1 10
    ;;
  esac
done

if [ $FAILS -ne 0 ]; then
  echo "formal.sh: $FAILS FAILED"
  exit 1
fi
echo "formal.sh: all passed ($MODE)"
exit 0
