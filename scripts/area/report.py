"""The area report: Markdown tables, and the bar chart of CLBs per device."""
from __future__ import annotations

import math


def _pct(have, budget):
    return f"{100.0 * have / budget:.0f} %" if budget else "-"


def _num(v, fmt="{}"):
    return "-" if v is None else fmt.format(v)


def _clock(ns):
    return "-" if not ns else f"{ns:.1f} ns ({1000.0 / ns:.1f} MHz)"


def _tbuf_cell(d):
    t = d.get("tbuf") or {}
    if not t.get("instances"):
        return "0"
    have = t.get("part_longlines")
    return f"{t['tbufs']} / {t['longlines']}" + (f" of {have}" if have is not None else "")


def _iob_cell(d):
    i = d.get("iob_ffs") or {}
    return f"{i.get('in', 0)} / {i.get('out', 0)}"


def device_table(results, partition):
    lines = ["| unit | device | LUT4 | FF | IOB FF in / out | RAM bits | TBUFs / longlines | CLB estimate | % CLBs | "
             "I/O | % I/O | LUT levels | est. clock | status |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for d in results["devices"]:
        part = partition["parts"][d["part"]]
        if d["status"] != "ok":
            lines.append(f"| {d['unit']} | {d['name']} ({d['part']}) | | | | | | | | | | | | {d['status']} |")
            continue
        status = "fits" if d["fits"] else "**over budget**"
        if d["fits"] and d["over_target"]:
            status = "fits, above target: " + ", ".join(d["over_target"])
        if d.get("source") not in ("wrapper", "device"):
            status += f" ({d.get('source')})"
        lines.append(
            f"| {d['unit']} | {d['name']} ({d['part']}) | {d['lut4']} | {d['ffs']} | {_iob_cell(d)} | "
            f"{d['ram_bits']} | {_tbuf_cell(d)} | "
            f"{d['clb']} | {_pct(d['clb'], part['clbs'])} | {d['io']} | {_pct(d['io'], part['user_io'])} | "
            f"{d['lut_levels']} | {_clock(d['clock_ns'])} | {status} |")
    b = results.get("board")
    if b:
        if b["status"] == "ok":
            lines.append(f"| {b['unit']} | board (all devices) | {b['lut4']} | {b['ffs']} | | {b['ram_bits']} | | "
                         f"{b['clb']} | {_pct(b['clb'], b['clb_budget'])} | {b['io']} | | {b['lut_levels']} | "
                         f"{_clock(b['clock_ns'])} | XC4000 estimate of the whole |")
        else:
            lines.append(f"| {b['unit']} | board (all devices) | | | | | | | | | | | | {b['status']} |")
    notes = [f"- {d['name']}: XC3000 mappings " + "; ".join(
        f"{x['mapping']}: {x['clb']} CLBs, {_clock(x['clock_ns'])}" for x in d["xc3000_mappings"]) +
        f" (counted: {d['mapping']})" for d in results["devices"] if d.get("xc3000_mappings")]
    return "\n".join(lines + ([""] + notes if notes else []))


def unit_table(results):
    lines = ["| unit | synthesized as | LUT4 | mux bits | LUT (xcv) | FF (xcv) | carry bits | RAM bits (cells) | "
             "XC4000 CLBs: carry / LUTs only | XC3000 CLBs | LUT levels (ltp) | clock XC4000E-3 | clock XC3100A | "
             "status |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for u, r in results["units"].items():
        if r["status"] != "ok":
            lines.append(f"| {u} | `{r['top']}` | | | | | | | | | | | | {r['status']} |")
            continue
        c, n = r["xc4000_carry"], r.get("xc4000_nocarry")
        cells = ", ".join(f"{v} {k}" for k, v in sorted(c["ram_cells"].items()))
        both = f"{c['clb']} / {n['clb']}" if n else f"{c['clb']} / -"
        design = f"`{r['top']}`" if r.get("design", r["top"]) == r["top"] else f"`{r['top']}` in `{r['design']}`"
        lines.append(f"| {u} | {design} | {r['lut4']} | {r['mux_bits']} | {c['luts'] - c['luts_absorbed']} | "
                     f"{c['ffs']} | {c['carry_bits']} | {r['ram_bits']}{' (' + cells + ')' if cells else ''} | {both} | {r['xc3000']['clb']} | {r['lut_levels']} "
                     f"({_num(r['ltp_levels'])}) | {_clock(r['clock_ns']['xc4000'])} | "
                     f"{_clock(r['clock_ns']['xc3000'])} | ok |")
    return "\n".join(lines)


def breakdown_table(rows):
    lines = ["| module | inst. | LUT4 | XC4000 FG | carry bits | FF | RAM bits | XC4000 CLBs | XC3000 CLBs | "
             "LUT levels | clock XC4000E-3 | worst endpoint |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    for r in rows:
        lines.append(f"| `{r['module']}` | {r['instances']} | {_num(r.get('lut4'))} | {r['fg_logic']} | "
                     f"{r['carry_bits']} | {r['ffs']} | {_num(r.get('ram_bits'))} | {r['xc4000_clb']} | "
                     f"{_num(r.get('xc3000_clb'))} | {_num(r.get('lut_levels'))} | {_clock(r['clock_ns'])} | "
                     f"{'`' + r['critical_end'] + '`' if r['critical_end'] else '-'} |")
    total = sum(r["xc4000_clb"] * r["instances"] for r in rows)
    lines.append(f"| sum of the modules | | | | | | | {total} | | | | |")
    return "\n".join(lines)


def pin_table(d):
    lines = ["| port | dir | pins |", "|---|---|---:|"]
    for p in d["io_detail"]["ports"]:
        lines.append(f"| `{p['name']}` | {p['dir']} | {p['pins']} |")
    lines.append(f"| **total** | | **{d['io']}** |")
    if d["io_detail"]["constant_outputs"]:
        lines.append("")
        lines.append("Constant outputs, no pin: " + ", ".join(f"`{n}`" for n in d["io_detail"]["constant_outputs"]))
    return "\n".join(lines)


def path_summary(d, family):
    t = d["timing"]
    out = []
    for kind, label in (("reg2reg", "register to register"), ("in2reg", "input pin to register")):
        if kind not in t:
            continue
        p = t[kind]["path"]
        short = p if len(p) <= 8 else p[:3] + [f"... {len(p) - 6} more ..."] + p[-3:]
        out.append(f"- {label}: **{t[kind]['ns']} ns**, {len(p) - 1} cells: " + " -> ".join(f"`{s}`" for s in short))
        ends = ", ".join(f"`{e['end']}` {e['ns']} ns" for e in t[kind]["worst_endpoints"])
        out.append(f"  - worst endpoints: {ends}")
    return "\n".join(out)


def markdown(results, partition):
    md = ["# Area and clock of the RTL (scripts/area/area.py)", "",
          f"{results['yosys']}; clock target {partition['clock_ns']} ns; target "
          f"{partition['target_fraction']:.0%} of each device's CLBs and I/O. Method: docs/area.md.", "",
          "## Devices", "", device_table(results, partition), ""]
    for line in results["advice"]:
        md.append(f"- {line}")
    md += ["", "## Units, both families", "", unit_table(results), ""]
    for u, r in results["units"].items():
        if r["status"] == "ok" and r.get("breakdown"):
            md += [f"## Breakdown of `{r['top']}` (hierarchical synthesis, each module's own cells)", "",
                   breakdown_table(r["breakdown"]), ""]
    for d in results["devices"]:
        if d["status"] == "ok" and not d.get("same_as"):
            md += [f"## Device {d['name']} ({d['part']}): pins and critical paths", "", pin_table(d), "",
                   path_summary(d, partition["parts"][d["part"]]["family"]), ""]
    checks = results["checks"]
    md += ["## Checks", ""]
    for f in checks["budget_fail"] + checks["growth_fail"]:
        md.append(f"- FAIL: {f}")
    for w in checks["warnings"]:
        md.append(f"- target: {w}")
    for n in checks["notes"]:
        md.append(f"- note: {n}")
    if not (checks["budget_fail"] or checks["growth_fail"] or checks["warnings"] or checks["notes"]):
        md.append("- all devices within budget and target, no growth over the baseline")
    return "\n".join(md) + "\n"


def chart(results, partition, path):
    """Bars of CLBs per device against its budget and the 80 % target."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    devs = results["devices"]
    if not devs:
        return
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, key, budget_key, title in ((axes[0], "clb", "clbs", "CLBs"), (axes[1], "io", "user_io", "user I/O")):
        names, vals, budgets, colors = [], [], [], []
        for d in devs:
            budget = partition["parts"][d["part"]][budget_key]
            names.append(f"{d['name']}\n{d['part']}")
            budgets.append(budget)
            if d["status"] == "ok":
                v = d[key]
                vals.append(v)
                colors.append("#c0392b" if v > budget else "#e67e22" if v > partition["target_fraction"] * budget
                              else "#27ae60")
            else:
                vals.append(0)
                colors.append("#bbbbbb")
        x = range(len(names))
        ax.bar(x, vals, color=colors, width=0.6, zorder=2)
        for i, (v, b, d) in enumerate(zip(vals, budgets, devs)):
            ax.hlines(b, i - 0.4, i + 0.4, colors="black", linewidth=2, zorder=3)
            ax.hlines(partition["target_fraction"] * b, i - 0.4, i + 0.4, colors="black", linestyles="dashed",
                      linewidth=1, zorder=3)
            label = f"{v}\n{100.0 * v / b:.0f} %" if d["status"] == "ok" else d["status"]
            ax.text(i, max(v, b) + 0.02 * max(max(budgets), max(vals) or 1), label, ha="center", va="bottom",
                    fontsize=8)
        ax.set_xticks(list(x))
        ax.set_xticklabels(names, fontsize=8)
        ax.set_ylim(0, 1.18 * max(max(budgets), max(vals) or 1))
        ax.set_title(f"{title} per device (solid: budget, dashed: {partition['target_fraction']:.0%} target)",
                     fontsize=9)
        ax.grid(axis="y", alpha=0.3, zorder=0)
    fig.suptitle("rbcvr area estimate (scripts/area/area.py, docs/area.md)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def smallest_part(clbs, larger_parts, target):
    """The smallest part that holds clbs at the target fraction, or None."""
    for name, n in sorted(larger_parts.items(), key=lambda kv: kv[1]):
        if clbs <= target * n:
            return name, n
    return None


def ceil_div(a, b):
    return int(math.ceil(a / b))
