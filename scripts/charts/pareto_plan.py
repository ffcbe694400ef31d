#!/usr/bin/env python3
"""The plan's Pareto fronts of accuracy, frame time and CLBs, one panel a
scene: each point of a front (no other point measured by the plan's search is
at least as accurate, as fast and as small, and better in one) at its modeled
frame time and PSNR, coloured by the board's CLBs; the targets as lines and
each target's chosen configuration as a star. Reads the JSON `rbcvr plan -o`
writes (several targets of a scene share a panel: their fronts are merged).

  /usr/bin/python3 scripts/charts/pareto_plan.py docs/figures/plan_front.png out/plan/*.json
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    out, paths = argv[1], argv[2:]
    scenes = {}
    for p in paths:
        with open(p) as f:
            j = json.load(f)
        s = scenes.setdefault(j["scene"], {"front": {}, "chosen": [], "targets": set()})
        for c in j["front"]:
            s["front"][c["key"]] = c
        s["targets"].add(j["target_psnr"])
        if "chosen" in j:
            s["chosen"].append((j["target_psnr"], j["chosen"]))
    names = sorted(scenes)
    cols = min(4, len(names))
    rows = math.ceil(len(names) / cols)
    clbs = [c["clbs"] for s in scenes.values() for c in s["front"].values()]
    lo, hi = min(clbs), max(clbs)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.3 * rows), squeeze=False,
                             constrained_layout=True)
    for i, name in enumerate(names):
        ax = axes[i // cols][i % cols]
        s = scenes[name]
        front = sorted(s["front"].values(), key=lambda c: c["ns"])
        sc = ax.scatter([c["ns"] * 1e-6 for c in front], [c["psnr"] for c in front], c=[c["clbs"] for c in front],
                        cmap="viridis", vmin=lo, vmax=hi, s=18)
        for t in sorted(s["targets"]):
            ax.axhline(t, color="grey", lw=0.8, ls="--")
        for t, c in s["chosen"]:
            ax.scatter([c["ns"] * 1e-6], [c["psnr"]], marker="*", s=160, facecolor="none", edgecolor="red", lw=1.2)
            ax.annotate(f"{t:g} dB: {c['clbs']} CLBs", (c["ns"] * 1e-6, c["psnr"]), fontsize=7,
                        xytext=(4, -10), textcoords="offset points")
        ax.set_title(name, fontsize=9)
        ax.tick_params(labelsize=7)
        if i % cols == 0:
            ax.set_ylabel("PSNR golden vs ref [dB]", fontsize=8)
        if i // cols == rows - 1:
            ax.set_xlabel("modeled frame time [ms]", fontsize=8)
    for k in range(len(names), rows * cols):
        axes[k // cols][k % cols].axis("off")
    fig.colorbar(sc, ax=axes, shrink=0.6, label="board CLBs (PCI + cache + VUs)")
    fig.suptitle("rbcvr plan: Pareto fronts of PSNR, frame time and CLBs (64x64 rays); stars: the plans", fontsize=11)
    fig.savefig(out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
