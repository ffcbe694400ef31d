#!/usr/bin/env bash
# The MPI checks (docs/scale.md), one case a ctest test: a run on two
# ranks against the same run in one process, byte for byte, and ranks that
# fail or die. Environment (from tests/scale/CMakeLists.txt): RBCVR (the
# binary), MPIRUN, SRC (the repository), WORK (a scratch directory).
set -uo pipefail
case_name=$1
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 2
# A root container: let OpenMPI run as root, more ranks than cores, no
# binding, shared memory without the single-copy mechanism ptrace forbids.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpi2() {
  "$MPIRUN" --allow-run-as-root --oversubscribe --bind-to none --mca btl self,vader \
    --mca btl_vader_single_copy_mechanism none -np 2 "$@"
}
fail() { echo "FAIL: $*" >&2; exit 1; }
same() { cmp "$1" "$2" || fail "$1 and $2 differ"; }
# golden_seconds is host time (informative, docs/sweep.md): the one field two runs may not share.
strip_time() { sed -E 's/"golden_seconds":[^,}]*,?//' "$1"; }

SUITE=$SRC/tests/scale/data/sweep_suite.json
SWEEP=(sweep --suite "$SUITE" --size 32 --rmax 0,3 --encoder btc,mse --threads 1)
REGRESS=$SRC/tests/scale/data/regress_suite.json

case $case_name in
  sweep_same)
    "$RBCVR" "${SWEEP[@]}" -o one.jsonl > one.out || fail "one process"
    mpi2 "$RBCVR" "${SWEEP[@]}" -o two.jsonl > two.out || fail "two ranks"
    [ "$(wc -l < one.jsonl)" -eq 8 ] || fail "one process wrote $(wc -l < one.jsonl) records, expected 8"
    same <(strip_time one.jsonl) <(strip_time two.jsonl)
    grep -q "on 2 ranks, 0 failed" two.out || fail "two ranks did not say so: $(cat two.out)"
    # Resuming under mpirun: nothing left to do, nothing appended.
    mpi2 "$RBCVR" "${SWEEP[@]}" -o two.jsonl > again.out || fail "resume"
    [ "$(wc -l < two.jsonl)" -eq 8 ] || fail "resume appended records"
    ;;
  sweep_point_fails)
    # Rank 1's first point throws: named with its rank and command, the rest written, exit 1.
    RBCVR_SCALE_TEST_FAULT=throw:1 mpi2 "$RBCVR" "${SWEEP[@]}" -o two.jsonl > two.out 2> two.err
    rc=$?
    [ $rc -ne 0 ] || fail "a failed point left exit status 0"
    grep -q "failed on rank 1: test fault" two.err || fail "the failure is not named: $(cat two.err)"
    grep -q "point [0-9]* (rbcvr sweep --suite" two.err || fail "no reproducing command: $(cat two.err)"
    [ "$(wc -l < two.jsonl)" -eq 7 ] || fail "expected the 7 other records, got $(wc -l < two.jsonl)"
    # Rerunning fills in the one point that failed.
    mpi2 "$RBCVR" "${SWEEP[@]}" -o two.jsonl > again.out || fail "rerun"
    [ "$(wc -l < two.jsonl)" -eq 8 ] || fail "the rerun did not add the missing point"
    ;;
  sweep_rank_dies)
    # Rank 1 exits at its first point, as a crash would: reported, not hung (the test's TIMEOUT).
    RBCVR_SCALE_TEST_FAULT=exit:1 mpi2 "$RBCVR" "${SWEEP[@]}" -o two.jsonl > two.out 2> two.err
    rc=$?
    [ $rc -ne 0 ] || fail "a dead rank left exit status 0"
    grep -q "rank 1: test fault: exiting" two.err || fail "rank 1's end is not reported: $(cat two.err)"
    grep -qi "exited\|abort\|terminated\|non-zero" two.err || fail "mpirun did not report the dead rank: $(cat two.err)"
    # Rank 0, stopped by mpirun, names the point the dead rank held.
    grep -q "tasks still out: \[rank 1: point [0-9]* (rbcvr sweep" two.err || fail "the lost point is not named: $(cat two.err)"
    ;;
  render_golden_same|render_hls_system_same)
    backend=golden
    [ "$case_name" = render_hls_system_same ] && backend="hls-system --vus 2"
    R=(render synthetic:spheres:48 --size 64 --block 8 --threads 1 --backend $backend)
    "$RBCVR" "${R[@]}" -o one.png --save-frames one.frames --export-vectors one_vec > one.out || fail "one process"
    mpi2 "$RBCVR" "${R[@]}" -o two.png --save-frames two.frames --export-vectors two_vec > two.out || fail "two ranks"
    same one.png two.png
    same one.frames two.frames
    same one_vec/results.bin two_vec/results.bin
    same one_vec/rays.bin two_vec/rays.bin
    [ "$(ls | grep -c rank)" -eq 0 ] || fail "a rank other than 0 wrote files: $(ls)"
    ;;
  render_rank_dies)
    RBCVR_SCALE_TEST_FAULT=exit:1 mpi2 "$RBCVR" render synthetic:spheres:32 --size 32 -o two.png > two.out 2> two.err
    [ $? -ne 0 ] || fail "a dead rank left exit status 0"
    [ ! -e two.png ] || fail "an image was written though a rank died"
    grep -q "rank 1: test fault: exiting" two.err || fail "rank 1's end is not reported: $(cat two.err)"
    ;;
  regress_same)
    # Without mpirun, then over two ranks: the same records in the same order.
    "$RBCVR" cosim --regress "$REGRESS" --seeds 2 --report one.json > one.out || fail "one process: $(cat one.out)"
    mpi2 "$RBCVR" cosim --regress "$REGRESS" --seeds 2 --report two.json > two.out || fail "two ranks: $(cat two.out)"
    same one.json two.json
    [ "$(grep -c '^PASS' two.out)" -eq 8 ] || fail "expected 8 PASS lines: $(cat two.out)"
    grep -q '"memory_retries": [1-9]' one.json || fail "the fault seeds injected no faults"
    ;;
  regress_failure_named)
    # A frame rendered from the wrong scene must fail, named with frame, seed and the rerun line.
    cat > bad.json <<JSON
{"vus": 1, "frames": [{"name": "good", "vectors": "$SRC/tests/data/vectors/surface"},
 {"name": "wrong-scene", "vectors": "$SRC/tests/data/vectors/mip", "scene": "$WORK/other.rbc"}]}
JSON
    "$RBCVR" encode synthetic:spheres:24 -o other.rbc > /dev/null || fail "encode"
    mpi2 "$RBCVR" cosim --regress bad.json --seeds 1 --report two.json > two.out 2> two.err
    [ $? -ne 0 ] || fail "a failing frame left exit status 0"
    grep -q "^PASS good" two.out || fail "the good frame did not pass: $(cat two.out)"
    grep -q "^FAIL wrong-scene  seed 1" two.out || fail "the failure is not named: $(cat two.out) $(cat two.err)"
    grep -q "rerun: rbcvr cosim $SRC/tests/data/vectors/mip --vus 1 --faults --seed 1 --scene $WORK/other.rbc" two.out \
      || fail "no rerun line: $(cat two.out)"
    grep -q '"pass": false' two.json || fail "the report does not record the failure"
    ;;
  *) echo "unknown case $case_name" >&2; exit 2 ;;
esac
echo "ok: $case_name"
