"""From Yosys results to numbers: one design's flat metrics, and its
breakdown per sub-module from the hierarchical runs."""
from __future__ import annotations

import os
import re

import estimate
import flow
import netlist
import pins
import timing


_LOADED = {}


def _load(path):
    """Netlists by path, read once: the same run is analysed for several uses."""
    key = (path, os.path.getmtime(path))
    if key not in _LOADED:
        _LOADED[key] = netlist.load(path)
    return _LOADED[key]


def _top(path):
    return netlist.top_module(_load(path))


def clock(t):
    """The clock period a timing result asks for: its worst path into a register."""
    vals = [t[k]["ns"] for k in ("reg2reg", "in2reg") if k in t]
    return round(max(vals), 1) if vals else None


def best_xc4000(carry, nocarry):
    """The smaller of the two legal XC4000 mappings (carry chains / LUTs only)."""
    if nocarry is None or carry["clb"] <= nocarry["clb"]:
        return {**carry, "mapping": "carry chains"}
    return {**nocarry, "mapping": "LUTs only (-nocarry)"}


def _xc3000_mapping(nl, res, delays, in_arrival, iob_of, name):
    """The XC3000 estimate, timing and LUT levels of one mapped netlist."""
    i3 = iob_of(nl)
    t3 = timing.analyse(nl, delays["xc3000"], in_arrival, iob=i3)
    lv = timing.analyse(nl, delays["xc3000"], levels=True)
    return {"estimate": {**estimate.xc3000(nl, i3), "mapping": name}, "timing": t3, "levels": lv,
            "clock": clock(t3), "res": res}


def best_xc3000(lut4, lut45):
    """The better of the two legal XC3000 mappings (LUT4 only / four- and
    five-input LUTs): the shorter clock, then the fewer CLBs. ABC's result
    for either depends on the netlist's order as much as on its logic, and
    neither is better every time."""
    if lut45 is None:
        return lut4
    key = lambda m: (m["clock"] if m["clock"] is not None else 0.0, m["estimate"]["clb"])  # noqa: E731
    return lut45 if key(lut45) < key(lut4) else lut4


def flat_metrics(gen_res, xcv_res, delays, in_arrival, nocarry_res=None, xc3000_res=None):
    """Every number of one design from its generic and xcv flat runs (and the
    -nocarry run when there is one). With an xc3000 run (a unit on an XC3000
    part: four- and five-input LUTs) the XC3000 estimate, clock and LUT
    levels are those of the better of it and the generic LUT4 netlist
    (best_xc3000); else of the generic netlist."""
    gen = _top(gen_res.path("netlist.json"))
    coarse = _top(gen_res.path("coarse.json"))
    xcv = _top(xcv_res.path("netlist.json"))
    mems = estimate.memories(coarse)
    # A device's top (off-chip inputs) has pads: registers at its pins go into
    # the IOBs. A unit's ports are nets inside a device, so none do.
    device = in_arrival == "offchip"

    def iob(nl, fam):
        rules = delays[fam].get("_iob")
        return estimate.iob_flipflops(nl, rules) if device and rules else {}

    i4 = iob(xcv, "xc4000")
    e4 = estimate.xc4000(xcv, i4)
    e4n, t4n = None, None
    if nocarry_res is not None and nocarry_res.ok:
        xn = _top(nocarry_res.path("netlist.json"))
        i4n = iob(xn, "xc4000")
        e4n = estimate.xc4000(xn, i4n)
        t4n = timing.analyse(xn, delays["xc4000"], in_arrival, iob=i4n)
    t4 = timing.analyse(xcv, delays["xc4000"], in_arrival, iob=i4)
    m4 = _xc3000_mapping(gen, gen_res, delays, in_arrival, lambda nl: iob(nl, "xc3000"), "LUT4 pairs")
    m45 = None
    if xc3000_res is not None and xc3000_res.ok:
        m45 = _xc3000_mapping(_top(xc3000_res.path("netlist.json")), xc3000_res, delays, in_arrival,
                              lambda nl: iob(nl, "xc3000"), "LUT4 pairs and LUT5s (abc -lut 4:5)")
    m3 = best_xc3000(m4, m45)
    lv = m3["levels"]
    # Every path between flip-flops and ports, as `ltp -noff` counts them.
    levels = max([v["levels"] for v in lv.values() if isinstance(v, dict)] or [0])
    return {
        "mux_bits": estimate.mux_bits(coarse),
        "lut4": len(estimate.generic_luts(gen)),
        "generic_ffs": sum(1 for c in gen.cells.values() if estimate.is_generic_ff(c.type)),
        "ltp_levels": flow.ltp_length(m3["res"].log()),
        "lut_levels": int(levels),
        "lut_levels_detail": {k: v["levels"] for k, v in lv.items() if isinstance(v, dict)},
        "memories": mems,
        "ram_bits": sum(m["bits"] for m in mems),
        "xc4000_carry": e4,
        "xc4000_nocarry": e4n,
        "xc4000": best_xc4000(e4, e4n),
        "xc3000": m3["estimate"],
        "xc3000_lut4": m4["estimate"] if m45 is not None else None,
        "xc3000_lut45": m45["estimate"] if m45 is not None else None,
        "clock_ns": {"xc4000": clock(t4), "xc3000": m3["clock"],
                     "xc4000_nocarry": clock(t4n) if t4n else None,
                     "xc3000_lut4": m4["clock"] if m45 is not None else None,
                     "xc3000_lut45": m45["clock"] if m45 is not None else None},
        "timing": {"xc4000": t4, "xc3000": m3["timing"]},
        "io": pins.count(xcv),
        "in_arrival": in_arrival,
    }


def module_label(name):
    """'$paramod$hash\\rbcvr_x' or '$paramod\\rbcvr_x\\W=8' -> 'rbcvr_x'."""
    if name.startswith("$paramod"):
        parts = [p for p in re.split(r"\\", name) if p and not p.startswith("$paramod")]
        return parts[0] if parts else name
    return name


def instance_counts(mods, top):
    """Modules under top in topological order (parents first) and how often each is instantiated."""
    post, seen = [], set()

    def visit(m):
        seen.add(m)
        for c in mods[m].cells.values():
            if c.type in mods and c.type not in seen:
                visit(c.type)
        post.append(m)

    visit(top)
    order = list(reversed(post))
    counts = {m: 0 for m in order}
    counts[top] = 1
    for m in order:
        for c in mods[m].cells.values():
            if c.type in mods:
                counts[c.type] += counts[m]
    return order, counts


def breakdown(gen_res, xcv_res, delays):
    """Per module of the hierarchy, its own cells (children excluded)."""
    if not xcv_res.ok:
        return []
    use_gen = gen_res is not None and gen_res.ok
    gmods = _load(gen_res.path("netlist.json")) if use_gen else {}
    xmods = _load(xcv_res.path("netlist.json"))
    top = netlist.top_module(xmods)
    if top is None:
        return []
    order, counts = instance_counts(xmods, top.name)
    gtop = netlist.top_module(gmods) if gmods else None
    gorder, _ = instance_counts(gmods, gtop.name) if gtop else ([], {})
    glabel = {module_label(m): m for m in gorder}
    rows = []
    for m in order:
        x = xmods[m]
        label = module_label(m)
        g = gmods.get(glabel.get(label, ""))
        e4 = estimate.xc4000(x)
        t4 = timing.analyse(x, delays["xc4000"], "onchip")
        row = {"module": label, "instances": counts[m], "xc4000_clb": e4["clb"], "luts": e4["luts"],
               "fg_logic": e4["fg_logic"], "carry_bits": e4["carry_bits"], "ffs": e4["ffs"],
               "ram_cells": e4["ram_cells"], "ram_bits": e4["ram_bits"], "clock_ns": clock(t4),
               "critical_end": (t4.get("reg2reg") or t4.get("in2reg") or {}).get("path", [""])[-1]}
        if g is not None:
            lv = timing.analyse(g, delays["xc3000"], levels=True)
            row["lut4"] = len(estimate.generic_luts(g))
            row["xc3000_clb"] = estimate.xc3000(g)["clb"]
            row["lut_levels"] = int(max([v["levels"] for v in lv.values() if isinstance(v, dict)] or [0]))
        rows.append(row)
    return rows


def io_pins(path):
    return pins.count(_top(path))


def exists(path):
    return os.path.exists(path)
