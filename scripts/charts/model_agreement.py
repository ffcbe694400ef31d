#!/usr/bin/env python3
"""How well the performance models agree with the board: for every point of a
sweep run with --clocked --rtl, the clocked system model's frame time and the
transaction-level model's against the board's co-simulated time (the judge),
as a Markdown table and a bar chart of the two ratios with the +-5 % band.

  rbcvr sweep --scenes ch2-far,ch2-magnified,ch2-walk,ch2-mip --vus 1,2 --clocked --rtl \\
      --size 256 -o out/agree/board256.jsonl
  /usr/bin/python3 scripts/charts/model_agreement.py out/agree/board256.jsonl \\
      --md out/agree/agreement.md --png docs/figures/model_agreement.png

Exit status 1 if a point lacks the RTL or clocked time (the sweep ran without
--rtl or --clocked); with --within F also if the clocked model misses the
board by more than F (e.g. 0.05) on any point.
"""
import argparse
import json
import sys

BAND = 0.05


def load(path):
    points = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            d = json.loads(line)
            key = d.get("key", "").split("|")
            vus = next((int(k[1:]) for k in key if k.startswith("v") and k[1:].isdigit()), 0)
            name = key[0] + (" hilbert" if "hilbert" in key else "")
            if not d.get("rtl_ns") or not d.get("clocked_ns"):
                raise SystemExit(f"{path}:{n}: point {d.get('key')} has no rtl_ns or clocked_ns "
                                 "(run the sweep with --clocked --rtl)")
            points.append({"scene": name, "vus": vus, "rtl": d["rtl_ns"] * 1e-6, "clocked": d["clocked_ns"] * 1e-6,
                           "model": d["modeled_ns"] * 1e-6, "hit_rtl": d.get("rtl_hit_ratio", 0.0),
                           "hit_clocked": d.get("clocked_hit_ratio", 0.0), "same": d.get("rtl_same", False)})
    if not points:
        raise SystemExit(f"{path}: no points")
    return points


def markdown(points):
    rows = ["| scene | VUs | board RTL [ms] | clocked model [ms] | clocked / RTL | transaction model [ms] | "
            "model / RTL | hit RTL | hit clocked | RTL = golden |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for p in points:
        rows.append(f"| {p['scene']} | {p['vus']} | {p['rtl']:.1f} | {p['clocked']:.1f} | {p['clocked'] / p['rtl']:.3f} | "
                    f"{p['model']:.1f} | {p['model'] / p['rtl']:.3f} | {100 * p['hit_rtl']:.1f}% | "
                    f"{100 * p['hit_clocked']:.1f}% | {'yes' if p['same'] else 'NO'} |")
    c = [p["clocked"] / p["rtl"] for p in points]
    m = [p["model"] / p["rtl"] for p in points]
    rows.append("")
    rows.append(f"clocked / RTL {min(c):.3f} to {max(c):.3f} ({sum(abs(x - 1) <= BAND for x in c)} of {len(c)} "
                f"within 5 %); transaction model / RTL {min(m):.3f} to {max(m):.3f} "
                f"({sum(abs(x - 1) <= BAND for x in m)} of {len(m)} within 5 %)")
    return "\n".join(rows) + "\n"


def chart(points, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = [f"{p['scene']}\n{p['vus']} VU{'s' if p['vus'] > 1 else ''}" for p in points]
    x = range(len(points))
    fig, ax = plt.subplots(figsize=(max(7, 1.1 * len(points) + 2), 4.2))
    w = 0.38
    ax.bar([i - w / 2 for i in x], [p["clocked"] / p["rtl"] for p in points], w, label="clocked system model / RTL")
    ax.bar([i + w / 2 for i in x], [p["model"] / p["rtl"] for p in points], w, label="transaction-level model / RTL")
    ax.axhspan(1 - BAND, 1 + BAND, color="0.85", zorder=0, label="within 5 %")
    ax.axhline(1.0, color="k", linewidth=0.8)
    ax.set_xticks(list(x))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("modelled / co-simulated frame time")
    ax.set_title("Performance models against the board (co-simulated RTL, 450 ns fills)", fontsize=10)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("points", help="sweep JSON lines with clocked_ns and rtl_ns")
    ap.add_argument("--md", help="write the table here (default: stdout only)")
    ap.add_argument("--png", help="write the chart here")
    ap.add_argument("--within", type=float, default=0.0, help="fail if |clocked/RTL - 1| exceeds this anywhere")
    a = ap.parse_args()
    points = load(a.points)
    md = markdown(points)
    sys.stdout.write(md)
    if a.md:
        with open(a.md, "w") as f:
            f.write(md)
    if a.png:
        chart(points, a.png)
    if a.within > 0:
        worst = max(points, key=lambda p: abs(p["clocked"] / p["rtl"] - 1))
        if abs(worst["clocked"] / worst["rtl"] - 1) > a.within:
            print(f"the clocked model misses the board by {100 * (worst['clocked'] / worst['rtl'] - 1):+.1f} % "
                  f"on {worst['scene']} with {worst['vus']} VUs (limit {100 * a.within:.0f} %)")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
