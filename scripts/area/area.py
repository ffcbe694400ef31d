#!/usr/bin/python3
"""rbcvr area and clock flow (docs/area.md): Yosys on every device of the
board (partition.json, docs/board.md) whose module exists, CLB, I/O, TBUF and
IOB estimates, logic depth and a clock estimate, checked against the parts'
budgets, the board's gate (30 ns, 80 % of the CLBs, every device built) and
the committed baseline.

  scripts/area/area.py -o out/area/area          # report: area.md, area.json, area.png
  scripts/area/area.py --check                   # exit 1 if a device fails the gate or grew > 10 %
  scripts/area/area.py --update-baseline         # accept the current numbers (docs/area_baseline.json)
  scripts/area/area.py --partition scripts/area/variants/k1_card.json   # the study partition

Devices whose module does not exist yet are named "not built yet".
Method and the meaning of every number: docs/area.md.
"""
from __future__ import annotations

import argparse
import copy
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import analyse  # noqa: E402
import checks  # noqa: E402
import flow  # noqa: E402
import report  # noqa: E402

REPO = os.path.dirname(os.path.dirname(HERE))


def load_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--output", metavar="PREFIX", help="write PREFIX.md, PREFIX.json and PREFIX.png")
    ap.add_argument("--root", default=REPO, help="repository root the partition's paths are relative to")
    ap.add_argument("--partition", default=os.path.join(HERE, "partition.json"))
    ap.add_argument("--delays", default=os.path.join(HERE, "delays.json"))
    ap.add_argument("--baseline", default=os.path.join(REPO, "docs", "area_baseline.json"))
    ap.add_argument("--work", help="Yosys work and cache directory (default: next to PREFIX, else /tmp)")
    ap.add_argument("--check", action="store_true", help="exit 1 when a device exceeds its budget, a unit that "
                                                          "exists does not synthesize, or a unit grew over the baseline")
    ap.add_argument("--check-growth", action="store_true", help="exit 1 only when a unit grew over the baseline "
                                                                 "(or does not synthesize), not for the budgets")
    ap.add_argument("--update-baseline", action="store_true", help="write the current numbers to --baseline")
    ap.add_argument("--units", help="comma-separated subset of the partition's units")
    ap.add_argument("--jobs", type=int, default=2, help="Yosys processes at once")
    ap.add_argument("--route-ns", type=float, help="override T_ROUTE, the routing delay of one net")
    ap.add_argument("--no-breakdown", action="store_true", help="skip the hierarchical runs (the breakdown per "
                                                                 "sub-module): quicker, for the ctest")
    ap.add_argument("--no-board", action="store_true", help="skip the board unit (the whole top, not a device: "
                                                             "its parts are checked in the devices)")
    ap.add_argument("--without", default="", metavar="MODELS",
                    help="comma-separated models to leave out, for comparison: tbuf (rbcvr_tbuf_mux synthesized "
                         "from its RTL, as LUTs), iob (no IOB flip-flops)")
    ap.add_argument("--chart", help="bar chart path (default PREFIX.png)")
    ap.add_argument("--no-chart", action="store_true")
    ap.add_argument("--yosys", default="yosys")
    ap.add_argument("--quiet", action="store_true", help="do not print the report")
    return ap.parse_args(argv)


def unit_design(root, name, spec):
    files = flow.expand_sources(root, spec["sources"])
    incs = [os.path.join(root, d) for d in spec.get("include", []) if os.path.isdir(os.path.join(root, d))]
    return flow.Design(name, spec["top"], files, incs)


def device_design(root, dev, udesign):
    w = dev["wrapper"]
    wfile = os.path.join(root, w["file"])
    return flow.Design(f"{udesign.name}_in_{w['top']}", w["top"], udesign.files + [wfile], udesign.include_dirs)


def unit_flows(spec, family):
    """Flat flows for the numbers, hierarchical ones for the breakdown. A unit
    on an XC3000 part also gets the xc3000 mapping (four- and five-input
    LUTs), which its CLB estimate and clock use, and its breakdown's."""
    flows = ["generic", "xcv"]
    if family == "xc3000":
        flows.append("xc3000")
    if spec.get("breakdown"):
        flows.append("xcv_hier")
        if family == "xc3000":
            flows.append("xc3000_hier")
    return flows



def run(args):
    part = load_json(args.partition)
    delays = load_json(args.delays)
    if args.route_ns is not None:
        for fam in ("xc4000", "xc3000"):
            delays[fam]["T_ROUTE"]["ns"] = args.route_ns
    without = {w for w in args.without.split(",") if w}
    if without - {"tbuf", "iob"}:
        raise SystemExit(f"--without: unknown model(s) {', '.join(sorted(without - {'tbuf', 'iob'}))}")
    if "iob" in without:
        for fam in ("xc4000", "xc3000"):
            delays[fam]["_iob"] = None
    if "tbuf" in without:
        flow.READ_DEFINES = ""
    wanted = set(args.units.split(",")) if args.units else None
    if args.no_board and "board" in part:
        wanted = (wanted or set(part["units"])) - {part["board"]["unit"]}
    work = args.work or (os.path.join(os.path.dirname(os.path.abspath(args.output)), "yosys") if args.output
                         else os.path.join("/tmp", f"rbcvr-area-{os.getuid()}"))

    # Which units exist. A unit placed on a device with a wrapper is
    # synthesized inside it (its numbers are the unit as the board holds it);
    # should the wrapper not elaborate, the bare unit is used instead.
    units, designs, bare = {}, {}, {}
    family_of = {dev["unit"]: part["parts"][dev["part"]]["family"] for dev in part["devices"]}
    wrapper_of = {dev["unit"]: dev for dev in part["devices"] if dev.get("wrapper")}
    for name, spec in part["units"].items():
        if wanted is not None and name not in wanted:
            continue
        d = unit_design(args.root, name, spec)
        units[name] = {"top": spec["top"], "what": spec.get("what", ""), "status": "ok"}
        if not flow.defines_module(d.files, spec["top"]):
            units[name]["status"] = "not built yet"
            continue
        bare[name] = d
        designs[name] = device_design(args.root, wrapper_of[name], d) if name in wrapper_of else d

    def flows_of(name):
        spec = dict(part["units"][name])
        if args.no_breakdown:
            spec["breakdown"] = False
        fl = unit_flows(spec, family_of.get(name, "xc4000"))
        return fl + ["xcv_nocarry"] if name in family_of else fl

    res = flow.run_all([(designs[n], fl) for n in designs for fl in flows_of(n)], work, args.yosys, args.jobs)
    wrapper_error = {}
    for n in list(designs):
        if designs[n] is not bare[n] and not all(res[(designs[n].name, fl)].ok for fl in ("generic", "xcv")):
            bad = res[(designs[n].name, "generic")]
            wrapper_error[n] = bad.error or res[(designs[n].name, "xcv")].error
            designs[n] = bare[n]
    if wrapper_error:
        res.update(flow.run_all([(designs[n], fl) for n in wrapper_error for fl in flows_of(n)], work,
                                args.yosys, args.jobs))

    # Units.
    metrics = {}
    for name, d in designs.items():
        u = units[name]
        g, x = res[(d.name, "generic")], res[(d.name, "xcv")]
        u["design"] = d.top
        if not (g.ok and x.ok):
            u["status"] = "error"
            u["error"] = g.error or x.error
            continue
        nc = res.get((d.name, "xcv_nocarry"))
        x3 = res.get((d.name, "xc3000"))
        if x3 is not None and not x3.ok:
            u["status"] = "error"
            u["error"] = x3.error
            continue
        u.update(analyse.flat_metrics(g, x, delays, "onchip", nc, x3))
        metrics[name] = analyse.flat_metrics(g, x, delays, "offchip", nc, x3)
        if (d.name, "xcv_hier") in res:
            u["breakdown"] = analyse.breakdown(res.get((d.name, "xc3000_hier")), res[(d.name, "xcv_hier")], delays)

    # Devices.
    devices = []
    for dev in part["devices"]:
        if wanted is not None and dev["unit"] not in wanted:
            continue
        p = part["parts"][dev["part"]]
        fam = p["family"]
        e = {"name": dev["name"], "part": dev["part"], "family": fam, "unit": dev["unit"],
             "top": part["units"][dev["unit"]]["top"],
             "what": dev.get("what", ""), "status": units[dev["unit"]]["status"]}
        if dev.get("same_as"):
            src = next((x for x in devices if x["name"] == dev["same_as"]), None)
            if src is not None:
                e = {**copy.deepcopy(src), "name": dev["name"], "what": dev.get("what", ""),
                     "same_as": dev["same_as"]}
            devices.append(e)
            continue
        if e["status"] == "error":
            e["error"] = units[dev["unit"]].get("error", "")
        if e["status"] != "ok":
            devices.append(e)
            continue
        m = metrics[dev["unit"]]
        source = "wrapper" if designs[dev["unit"]] is not bare[dev["unit"]] else \
            "device" if dev.get("top_is_device") else "bare unit"
        if dev["unit"] in wrapper_error:
            e["wrapper_error"] = wrapper_error[dev["unit"]]
        est = m[fam]
        e.update({"source": source, "clb": est["clb"], "ffs": est["ffs"], "lut4": m["lut4"],
                  "tbuf": {**est["tbuf"], **tbuf_resources(part, dev["part"], delays)},
                  "iob_ffs": est["iob_ffs"],
                  "mapping": est.get("mapping", "LUT4 pairs"),
                  "clb_carry": m["xc4000_carry"]["clb"],
                  "clb_nocarry": m["xc4000_nocarry"]["clb"] if m["xc4000_nocarry"] else None,
                  "clock_nocarry_ns": m["clock_ns"].get("xc4000_nocarry"),
                  "ram_bits": m["ram_bits"], "io": m["io"]["pins"], "io_detail": m["io"],
                  "lut_levels": m["lut_levels"], "ltp_levels": m["ltp_levels"],
                  "clock_ns": m["clock_ns"][fam], "timing": m["timing"][fam], "estimate": est})
        if fam == "xc3000" and m.get("xc3000_lut45"):
            # Both legal XC3000 mappings, for the report (the better one counts).
            e["xc3000_mappings"] = [{"mapping": m[k]["mapping"], "clb": m[k]["clb"], "clock_ns": m["clock_ns"][k]}
                                    for k in ("xc3000_lut4", "xc3000_lut45")]
        over = []
        if e["clb"] > part["target_fraction"] * p["clbs"]:
            over.append("CLBs")
        if e["io"] > part["target_fraction"] * p["user_io"]:
            over.append("I/O")
        if e["clock_ns"] and e["clock_ns"] > part["clock_ns"]:
            over.append("clock")
        e["over_target"] = over
        e["fits"] = e["clb"] <= p["clbs"] and e["io"] <= p["user_io"] and \
            (not p.get("ram_bits") or e["ram_bits"] <= p["ram_bits"]) and not checks.tbuf_excess(e)
        devices.append(e)

    # The board: the whole top, for information.
    board = None
    if "board" in part and (wanted is None or part["board"]["unit"] in wanted):
        bu = part["board"]["unit"]
        board = {"unit": bu, "status": units.get(bu, {}).get("status", "not built yet")}
        if board["status"] == "ok":
            u = units[bu]
            board.update({"clb": u["xc4000"]["clb"], "ffs": u["xc4000"]["ffs"], "lut4": u["lut4"],
                          "ram_bits": u["ram_bits"], "io": u["io"]["pins"], "lut_levels": u["lut_levels"],
                          "clock_ns": u["clock_ns"]["xc4000"],
                          "clb_budget": sum(part["parts"][d["part"]]["clbs"] for d in part["devices"])})

    results = {"yosys": flow.yosys_version(args.yosys), "clock_ns": part["clock_ns"],
               "target_fraction": part["target_fraction"],
               "delays": {f: {k: v["ns"] for k, v in delays[f].items() if isinstance(v, dict) and "ns" in v}
                          for f in ("xc4000", "xc3000")},
               "gate": part.get("gate", {}), "without": sorted(without),
               "units": units, "devices": devices, "board": board}
    results["advice"] = advice(results, part)
    bf, warns = checks.budgets(results, part)
    baseline = checks.read_baseline(args.baseline)
    gf, notes = checks.growth(results, baseline, part["growth_limit"]) if baseline else \
        ([], [f"no baseline at {args.baseline}"])
    results["checks"] = {"budget_fail": bf, "growth_fail": gf, "warnings": warns, "notes": notes}
    return results, part


def tbuf_resources(part, part_name, delays):
    """The part's TBUF longlines and TBUFs a longline: the partition's part
    entry if it gives them, else delays.json's resources of that part name;
    None where neither does (then a TBUF multiplexer cannot be placed)."""
    p = part["parts"][part_name]
    r = delays.get("resources", {}).get(part_name, {})

    def get(key):
        if key in p:
            return p[key]
        return r[key]["n"] if key in r else None
    return {"part_longlines": get("tbuf_longlines"), "part_tbufs_per_longline": get("tbufs_per_longline")}


def stages(path_ns, period_ns, d):
    """Clocks a path needs when registers cut it: every stage pays T_CKO and
    the setup after a function generator again (cuts fall between cells, so
    this is a lower bound)."""
    overhead = d["T_CKO"] + max(0.0, d["T_ICK"] - d["T_ILO"])
    return report.ceil_div(path_ns - overhead, period_ns - overhead)


def advice(results, part):
    """What a device that does not fit, or misses a target, would need."""
    out = []
    t = part["target_fraction"]
    for d in results["devices"]:
        if d["status"] != "ok" or d.get("same_as"):
            continue
        p = part["parts"][d["part"]]
        if d["clb"] > t * p["clbs"]:
            need_fit = d["clb"] - p["clbs"]
            need_t = d["clb"] - int(t * p["clbs"])
            msg = f"{d['name']}: {d['clb']} CLBs is {100.0 * d['clb'] / p['clbs']:.0f} % of the {d['part']}'s {p['clbs']}"
            if need_fit > 0:
                msg += f"; it fits with {need_fit} CLBs ({100.0 * need_fit / d['clb']:.0f} %) fewer"
            msg += f", and meets the {t:.0%} target with {need_t} ({100.0 * need_t / d['clb']:.0f} %) fewer"
            if p["family"] == "xc4000":
                bigger = report.smallest_part(d["clb"], {k: v for k, v in part.get("larger_parts", {}).items()
                                                         if not k.startswith("_")}, t)
                if bigger:
                    msg += f"; the smallest XC4000E/EX that holds it at {t:.0%} is the {bigger[0]} ({bigger[1]} CLBs)"
            out.append(msg)
        if d["io"] > t * p["user_io"]:
            out.append(f"{d['name']}: {d['io']} pins is {100.0 * d['io'] / p['user_io']:.0f} % of {p['user_io']}: "
                       f"{max(0, d['io'] - p['user_io'])} fewer to fit, {d['io'] - int(t * p['user_io'])} fewer for "
                       f"the {t:.0%} target")
        if d.get("clock_ns") and d["clock_ns"] > part["clock_ns"]:
            n = stages(d["clock_ns"], part["clock_ns"], results["delays"][p["family"]])
            out.append(f"{d['name']}: the longest path is {d['clock_ns']} ns, {d['clock_ns'] / part['clock_ns']:.1f} "
                       f"clocks of {part['clock_ns']:.0f} ns: cut by registers it takes {n} clocks (each stage pays "
                       f"clock-to-out and setup again), or a {d['clock_ns']:.0f} ns clock")
    return out


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    results, part = run(args)
    md = report.markdown(results, part)
    if not args.quiet:
        sys.stdout.write(md)
    if args.output:
        os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
        with open(args.output + ".json", "w", encoding="utf-8") as f:
            json.dump(results, f, indent=1)
        with open(args.output + ".md", "w", encoding="utf-8") as f:
            f.write(md)
    chart = args.chart or (args.output + ".png" if args.output else None)
    if chart and not args.no_chart:
        report.chart(results, part, chart)
    if args.update_baseline:
        checks.write_baseline(args.baseline, results, part)
        print(f"wrote {args.baseline}")
    c = results["checks"]
    if args.check:
        failed = c["budget_fail"] + c["growth_fail"]
    elif args.check_growth:
        failed = [f for f in c["budget_fail"] if "does not synthesize" in f] + c["growth_fail"]
    else:
        failed = []
    if failed:
        for f in failed:
            print(f"area check FAILED: {f}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
