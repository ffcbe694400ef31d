#!/usr/bin/python3
"""The scale benchmark (docs/scale.md).

Times three jobs with 1 and 2 MPI ranks (medians of --repeats runs, each run's
outputs fresh): a small sweep, a small RTL regression and a 1024x1024 frame
through the clocked system model (hls-system). From the measured per-task
times and gather sizes it models the speed-up on 8, 64 and 512 ranks and says
where rank 0's work queue or the gather becomes the limit. Writes JSON.

  /usr/bin/python3 scripts/scale_bench.py --rbcvr build/rbcvr -o out/scale/scale_bench.json
"""
import argparse
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_rmaps_base_oversubscribe": "1"}
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "--bind-to", "none",
          "--mca", "btl", "self,vader", "--mca", "btl_vader_single_copy_mechanism", "none"]
# The split render's gather: per ray a 4-byte index and one RayResult (44 bytes).
BYTES_PER_RAY = 48
# Assumed for the model (not measured here): rank 0's receive bandwidth on a
# cluster interconnect, and the launcher's cost per rank beyond the first.
ROOT_BANDWIDTH = 5e9      # bytes/s (EDR InfiniBand is ~12 GB/s; shared memory here is faster)
LAUNCH_PER_RANK = 2e-3    # s: srun/mpirun start-up grows with the job


RANK_CPU = []  # per run: CPU seconds of each rank (bash's `time` around each)


def run(cmd, ranks, work):
    if ranks:
        # Each rank's own CPU seconds, so the slowest rank's work is known even
        # when the loaded machine's scheduler hides it in the wall clock.
        inner = "TIMEFORMAT='SCALE_BENCH_CPU %U %S'; time " + " ".join("'" + c + "'" for c in cmd)
        full = MPIRUN + ["-np", str(ranks), "bash", "-c", inner]
    else:
        full = cmd
    env = dict(os.environ, **MPI_ENV)
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(full, cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit("scale_bench: %s failed (%d): %s" % (" ".join(full), p.returncode, p.stderr[-2000:]))
    # CPU seconds of every rank together (and mpirun's): on a loaded machine
    # the wall clock measures the scheduler's share; this measures the work.
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    CPU_LOG.append(cpu)
    RANK_CPU.append([float(u) + float(v) for u, v in re.findall(r"SCALE_BENCH_CPU ([0-9.]+) ([0-9.]+)", p.stderr)])
    return wall, p.stdout


CPU_LOG = []


def timed(cmd_for_run, ranks, repeats, work):
    """Median wall seconds, the walls, the outputs, median CPU seconds (all ranks)."""
    walls, outs, cpus, slowest = [], [], [], []
    for i in range(repeats):
        cmd = cmd_for_run(i)
        w, out = run(cmd, ranks, work)
        walls.append(w)
        outs.append(out)
        cpus.append(CPU_LOG[-1])
        slowest.append(max(RANK_CPU[-1]) if RANK_CPU[-1] else CPU_LOG[-1])
    return statistics.median(walls), walls, outs, statistics.median(cpus), statistics.median(slowest)


def queue_model(name, tasks, t_task, t_serve, t_fixed, launch, groups=0, t_prep=0.0, ranks=(1, 2, 8, 64, 512)):
    """Dynamic queue: rank 0 serves one request in t_serve (serially); every
    rank runs whole tasks; a rank preprocesses each group (scene) it touches."""
    def total(k):
        compute = -(-tasks // k) * t_task                       # the last wave of whole tasks
        prep = (groups / k + 1) * t_prep if groups else 0.0       # scenes a rank touches
        serve = tasks * t_serve                                   # rank 0's queue, one request at a time
        return launch + LAUNCH_PER_RANK * (k - 1) + t_fixed + max(compute + prep, serve), compute, serve
    base = total(1)[0]
    out = []
    for k in ranks:
        t, compute, serve = total(k)
        limit = "work" if compute >= serve else "rank 0's queue"
        if -(-tasks // k) == 1 and k > tasks:
            limit = "tasks (%d tasks, %d ranks idle)" % (tasks, k - tasks)
        out.append({"ranks": k, "seconds": t, "speedup": base / t, "limit": limit})
    return {"job": name, "tasks": tasks, "t_task": t_task, "t_serve": t_serve, "points": out}


def render_model(t_serial, t_vu, rays, launch, ranks=(1, 2, 8, 64, 512)):
    """Screen blocks over ranks: the VU time divides, ray set-up, loading and
    compose stay serial (every rank sets up every ray), rank 0 receives
    every result."""
    gather_bytes = rays * BYTES_PER_RAY
    def total(k):
        gather = gather_bytes * (k - 1) / k / ROOT_BANDWIDTH
        return launch + LAUNCH_PER_RANK * (k - 1) + t_serial + t_vu / k + gather, gather
    base = total(1)[0]
    out = []
    for k in ranks:
        t, gather = total(k)
        limit = "VU work" if t_vu / k > max(gather, t_serial) else ("gather" if gather > t_serial else "serial set-up")
        out.append({"ranks": k, "seconds": t, "speedup": base / t, "limit": limit, "gather_seconds": gather})
    return {"job": "render 1024x1024 hls-system", "rays": rays, "gather_bytes": gather_bytes, "t_serial": t_serial,
            "t_vu": t_vu, "points": out}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rbcvr", default=os.path.join(ROOT, "build", "rbcvr"))
    ap.add_argument("-o", "--output", default=os.path.join(ROOT, "out", "scale", "scale_bench.json"))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--frame-size", type=int, default=1024)
    ap.add_argument("--frame-source", default="synthetic:marschner-lobb:64",
                    help="scene of the big frame (ch2 takes ~4x longer through hls-system)")
    ap.add_argument("--skip-frame", action="store_true", help="no 1024x1024 frame (minutes on a loaded machine)")
    a = ap.parse_args()
    rbcvr = os.path.abspath(a.rbcvr)
    work = os.path.join(os.path.dirname(os.path.abspath(a.output)), "work")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    result = {"machine": {"cores": os.cpu_count(), "load_average": os.getloadavg(),
                          "note": "2 cores shared with other jobs: 2 ranks cannot reach 2x here"},
              "repeats": a.repeats, "measured": {}, "model": []}

    # mpirun's own start-up, to separate it from the work.
    launch = {}
    launch_cpu1 = 0.0
    for k in (1, 2):
        t = timed(lambda i: [rbcvr, "--version"], k, a.repeats, work)
        launch[k] = t[0]
        if k == 1:
            launch_cpu1 = t[3]
    result["measured"]["launch_seconds"] = launch

    suite = os.path.join(ROOT, "tests", "scale", "data", "sweep_suite.json")
    sweep_points = 2 * 3 * 2

    def sweep_cmd(tag):
        return lambda i: [rbcvr, "sweep", "--suite", suite, "--size", "64", "--rmax", "0,3,7", "--encoder", "btc,mse",
                          "--threads", "1", "-o", "sweep_%s_%d.jsonl" % (tag, i)]
    sw = {}
    for k in (1, 2):
        sw[k] = timed(sweep_cmd("np%d" % k), k, a.repeats, work)
    record = os.path.getsize(os.path.join(work, "sweep_np1_0.jsonl")) / sweep_points
    result["measured"]["sweep"] = {"points": sweep_points, "median_seconds": {k: sw[k][0] for k in sw},
                                   "runs": {k: sw[k][1] for k in sw}, "speedup_2": sw[1][0] / sw[2][0],
                                   "cpu_seconds": {k: sw[k][3] for k in sw},
                                   "slowest_rank_cpu_seconds": {k: sw[k][4] for k in sw},
                                   "cpu_speedup_2": sw[1][4] / sw[2][4],
                                   "record_bytes": record}

    regress_suite = os.path.join(ROOT, "tests", "scale", "data", "regress_suite.json")
    runs_n = 4 * 3
    rg = {}
    for k in (1, 2):
        rg[k] = timed(lambda i: [rbcvr, "cosim", "--regress", regress_suite, "--seeds", "3", "--threads", "1"], k,
                      a.repeats, work)
    result["measured"]["regress"] = {"runs": runs_n, "median_seconds": {k: rg[k][0] for k in rg},
                                     "cpu_seconds": {k: rg[k][3] for k in rg},
                                     "slowest_rank_cpu_seconds": {k: rg[k][4] for k in rg},
                                     "cpu_speedup_2": rg[1][4] / rg[2][4],
                                     "speedup_2": rg[1][0] / rg[2][0]}

    # Per task, from the one-rank runs (launch taken off); rank 0's service
    # time per request: its poll interval plus a record's handling.
    t_serve = 0.5e-3 + 20e-6
    # CPU seconds per task (launch's CPU taken off): what a task costs on a
    # node of its own, which the loaded machine's wall clock does not show.
    launch_cpu = launch_cpu1
    sweep_task = max(sw[1][3] - launch_cpu, 1e-3) / sweep_points
    regress_task = max(rg[1][3] - launch_cpu, 1e-3) / runs_n
    result["measured"]["per_task_cpu_seconds"] = {"sweep": sweep_task, "regress": regress_task}
    # A realistic study: the 19-scene suite times 72 configurations; a
    # regression of 4 frames times 1000 seeds.
    result["model"].append(queue_model("sweep (19 scenes x 72 configurations, tasks as measured)", 19 * 72,
                                       sweep_task, t_serve, 0.0, launch[1], groups=19, t_prep=sweep_task))
    result["model"].append(queue_model("regression (4 frames x 1000 seeds, tasks as measured)", 4 * 1000,
                                       regress_task, t_serve, 0.0, launch[1]))

    if not a.skip_frame:
        rbc = os.path.join(work, "frame.rbc")
        run([rbcvr, "encode", a.frame_source, "-o", rbc], 0, work)
        fr = {}
        vu = {}
        for k in (1, 2):
            def cmd(i, k=k):
                return [rbcvr, "render", rbc, "--size", str(a.frame_size), "--backend", "hls-system", "--vus", "2",
                        "--threads", "1", "-o", "frame_np%d_%d.png" % (k, i), "--stats", "frame_np%d_%d.json" % (k, i)]
            fr[k] = timed(cmd, k, a.repeats, work)
            vu[k] = statistics.median(float(re.search(r"raypoints in ([0-9.]+) ms", o).group(1)) / 1e3 for o in fr[k][2])
        same = all(open(os.path.join(work, "frame_np1_0.png"), "rb").read() ==
                   open(os.path.join(work, "frame_np2_%d.png" % i), "rb").read() for i in range(a.repeats))
        stats = json.load(open(os.path.join(work, "frame_np1_0.json")))
        rays = stats["rays"]
        result["measured"]["frame"] = {"size": a.frame_size, "source": a.frame_source, "rays": rays, "median_seconds": {k: fr[k][0] for k in fr},
                                       "runs": {k: fr[k][1] for k in fr}, "vu_seconds": vu,
                                       "cpu_seconds": {k: fr[k][3] for k in fr},
                                       "slowest_rank_cpu_seconds": {k: fr[k][4] for k in fr},
                                       "cpu_speedup_2": fr[1][4] / fr[2][4],
                                       "speedup_2": fr[1][0] / fr[2][0], "images_identical": same,
                                       "gather_bytes": rays * BYTES_PER_RAY}
        # The VU's share of the frame's CPU, as the wall clock split it in one rank.
        cpu1 = fr[1][3] - launch_cpu1
        vu_cpu = cpu1 * vu[1] / max(fr[1][0] - launch[1], 1e-9)
        result["model"].append(render_model(cpu1 - vu_cpu, vu_cpu, rays, launch[1]))

    result["model_assumptions"] = {"root_bandwidth_bytes_per_s": ROOT_BANDWIDTH,
                                   "launch_per_extra_rank_s": LAUNCH_PER_RANK, "queue_service_s": t_serve}
    os.makedirs(os.path.dirname(os.path.abspath(a.output)), exist_ok=True)
    with open(a.output, "w") as f:
        json.dump(result, f, indent=1)
    m = result["measured"]
    for job in ("sweep", "regress", "frame"):
        if job in m:
            print("%-7s CPU seconds, all ranks: 1 rank %.2f, 2 ranks %.2f; slowest rank %.2f -> %.2f (x%.2f)" % (
                job, m[job]["cpu_seconds"][1], m[job]["cpu_seconds"][2], m[job]["slowest_rank_cpu_seconds"][1],
                m[job]["slowest_rank_cpu_seconds"][2], m[job]["cpu_speedup_2"]))
    print("sweep   %d points: 1 rank %.2f s, 2 ranks %.2f s (x%.2f)" % (sweep_points, m["sweep"]["median_seconds"][1],
          m["sweep"]["median_seconds"][2], m["sweep"]["speedup_2"]))
    print("regress %d runs:   1 rank %.2f s, 2 ranks %.2f s (x%.2f)" % (runs_n, m["regress"]["median_seconds"][1],
          m["regress"]["median_seconds"][2], m["regress"]["speedup_2"]))
    if "frame" in m:
        print("frame   %d^2:      1 rank %.2f s, 2 ranks %.2f s (x%.2f), identical %s" % (
            a.frame_size, m["frame"]["median_seconds"][1], m["frame"]["median_seconds"][2], m["frame"]["speedup_2"],
            m["frame"]["images_identical"]))
    for job in result["model"]:
        print(job["job"] + ": " + ", ".join("%d ranks x%.1f (%s)" % (p["ranks"], p["speedup"], p["limit"])
                                            for p in job["points"]))
    print("->", a.output)


if __name__ == "__main__":
    main()
