#!/usr/bin/env python3
"""Where the PCI bus time goes, per card configuration: stacked bars of line
fills, ray writes, result reads, status reads, other and idle, from
bench_rtl_system's Google Benchmark JSON, with the paper's 568 ms, 2x and 4x
the paper's frame rate as lines, and per bar the frame's limits where the
benchmark measured them (the compulsory-miss bound, the bus bound of the
run's own traffic, the VU bound) as short marks.

  /usr/bin/python3 scripts/charts/bus_time.py out/bench/board.json docs/figures/board_bus.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PARTS = [("bus_fill_ms", "line fills"), ("bus_ray_ms", "ray writes"), ("bus_result_ms", "result reads"),
         ("bus_poll_ms", "status reads"), ("bus_other_ms", "other"), ("bus_idle_ms", "idle")]
PAPER_MS = 568.0
BOUNDS = [("compulsory_bound_ms", "bound: compulsory misses + host traffic", ("tab:purple", "solid")),
          ("bus_bound_ms", "bound: this run's bus traffic", ("c", "dashed")),
          ("vu_bound_ms", "bound: VUs, every fetch a hit", ("k", "solid"))]


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    with open(argv[1]) as f:
        runs = [b for b in json.load(f)["benchmarks"] if b.get("run_type", "iteration") == "iteration"
                and "bus_fill_ms" in b and not b.get("error_occurred")]
    if not runs:
        sys.stderr.write(f"{argv[1]}: no bench_rtl_system frames with bus counters\n")
        return 1
    labels = [b.get("label", b["name"]) for b in runs]
    fig, ax = plt.subplots(figsize=(max(7, 1.6 * len(runs) + 2), 4.5))
    bottom = [0.0] * len(runs)
    for key, name in PARTS:
        values = [float(b.get(key, 0.0)) for b in runs]
        ax.bar(range(len(runs)), values, bottom=bottom, label=name)
        bottom = [a + v for a, v in zip(bottom, values)]
    ax.axhline(PAPER_MS, color="k", linestyle="--", linewidth=1)
    ax.text(len(runs) - 0.5, PAPER_MS, " paper, 1 VU: 568 ms", va="bottom", ha="right", fontsize=8)
    ax.axhline(PAPER_MS / 2, color="k", linestyle=":", linewidth=1)
    ax.text(len(runs) - 0.5, PAPER_MS / 2, " 2x the paper: 284 ms", va="bottom", ha="right", fontsize=8)
    ax.axhline(PAPER_MS / 4, color="k", linestyle="-.", linewidth=1)
    ax.text(len(runs) - 0.5, PAPER_MS / 4, " 4x the paper: 142 ms", va="bottom", ha="right", fontsize=8)
    for key, name, style in BOUNDS:
        xs = [i for i, b in enumerate(runs) if key in b]
        if xs:
            ax.hlines([float(runs[i][key]) for i in xs], [i - 0.42 for i in xs], [i + 0.42 for i in xs],
                      colors=style[0], linestyles=style[1], linewidth=2, label=name)
    ax.set_xticks(range(len(runs)))
    ax.set_xticklabels(labels, rotation=20, ha="right", fontsize=8)
    ax.set_ylabel("frame time on the PCI bus [ms]")
    ax.set_title("Figure 14a frame: where the PCI bus time goes", fontsize=10)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
