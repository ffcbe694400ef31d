#!/usr/bin/env python3
"""The bus over time: a frame's rbcvr-timeline-1 JSON (`rbcvr cosim --timeline`)
as a chart. Top: the PCI bus clocks of each bucket by kind (line fills, ray
writes, result reads, status reads, other, idle), stacked to 100 %. Below: one
strip per VU, its clocks busy, waiting for an element and idle, stacked to
100 % too. The x axis is the frame's time in ms at the timeline's clock.

  /usr/bin/python3 scripts/charts/timeline.py TIMELINE.json -o OUT.png
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

BUS = [("fill", "line fills", "tab:blue"), ("ray", "ray writes", "tab:orange"),
       ("result", "result reads", "tab:green"), ("status", "status reads", "tab:red"),
       ("other", "other", "tab:purple"), ("idle", "idle", "0.85")]
VU = [("busy", "busy", "tab:green"), ("wait", "waiting for an element", "tab:red"), ("idle", "idle (no ray)", "0.85")]


def fail(msg):
    sys.stderr.write(f"timeline.py: {msg}\n")
    sys.exit(1)


def load(path):
    try:
        with open(path) as f:
            t = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")
    if t.get("format") != "rbcvr-timeline-1":
        fail(f"{path}: format {t.get('format')!r}, expected 'rbcvr-timeline-1'")
    for key in ("clock_ns", "bucket_clocks", "clocks", "vus", "bus", "vu"):
        if key not in t:
            fail(f"{path}: no field '{key}'")
    n = len(t["bus"].get("fill", []))
    for key, _, _ in BUS:
        if len(t["bus"].get(key, [])) != n:
            fail(f"{path}: bus.{key} has {len(t['bus'].get(key, []))} buckets, bus.fill {n}")
    if len(t["vu"]) != t["vus"]:
        fail(f"{path}: {len(t['vu'])} VU strips for vus {t['vus']}")
    return t


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("timeline")
    ap.add_argument("-o", "--output", required=True)
    args = ap.parse_args(argv[1:])
    t = load(args.timeline)
    n = len(t["bus"]["fill"])
    if n == 0:
        fail(f"{args.timeline}: no buckets")
    ms = t["bucket_clocks"] * t["clock_ns"] * 1e-6
    # A bucket's own length (the last may be short), so each stack is 100 %.
    lengths = [sum(t["bus"][k][i] for k, _, _ in BUS) for i in range(n)]
    x = [i * ms for i in range(n)]
    vus = t["vus"]
    fig, axes = plt.subplots(1 + vus, 1, figsize=(10, 3.2 + 1.1 * vus), sharex=True,
                             gridspec_kw={"height_ratios": [3] + [1] * vus})
    if vus == 0:
        axes = [axes]

    def stack(ax, series):
        ys = [[100.0 * v / l if l else 0.0 for v, l in zip(vals, lengths)] for vals, _, _ in series]
        ax.stackplot(x, ys, labels=[name for _, name, _ in series], colors=[c for _, _, c in series],
                     step="post", linewidth=0)
        ax.set_ylim(0, 100)
        ax.set_xlim(0, n * ms)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))

    stack(axes[0], [(t["bus"][k], name, c) for k, name, c in BUS])
    axes[0].set_ylabel("bus clocks [%]")
    total_ms = t["clocks"] * t["clock_ns"] * 1e-6
    axes[0].set_title(f"The PCI bus and the VUs over the frame ({t['clocks']:,} clocks, {total_ms:.1f} ms; "
                      f"buckets of {t['bucket_clocks']} clocks)", fontsize=9)
    for u in range(vus):
        stack(axes[1 + u], [(t["vu"][u][k], name, c) for k, name, c in VU])
        axes[1 + u].set_ylabel(f"VU {u} [%]", fontsize=8)
    axes[-1].set_xlabel("frame time [ms]")
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
