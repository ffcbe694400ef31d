"""The two gates of the area flow: every built device within its budget, and
no unit or device grown more than growth_limit (10 %) over the committed
baseline (docs/area_baseline.json). Also the softer targets (80 % of CLBs
and I/O, 30 ns), which are reported but do not fail."""
from __future__ import annotations

import json
import os


def budgets(results, partition):
    fails, warns = [], []
    target = partition["target_fraction"]
    for d in results["devices"]:
        if d["status"] == "error":
            fails.append(f"{d['name']}: the unit exists but does not synthesize: {d.get('error', '')}")
            continue
        if d["status"] != "ok":
            continue
        part = partition["parts"][d["part"]]
        checks = [("CLBs", d["clb"], part["clbs"]), ("user I/O", d["io"], part["user_io"])]
        if part.get("ram_bits"):
            checks.append(("RAM bits", d["ram_bits"], part["ram_bits"]))
        for what, have, budget in checks:
            if have > budget:
                fails.append(f"{d['name']} ({d['part']}): {have} {what} over the budget of {budget} "
                             f"({100.0 * have / budget:.0f} %)")
            elif what != "RAM bits" and have > target * budget:
                warns.append(f"{d['name']} ({d['part']}): {have} {what} above the {target:.0%} target "
                             f"({100.0 * have / budget:.0f} % of {budget})")
        if d.get("clock_ns") and d["clock_ns"] > partition["clock_ns"]:
            warns.append(f"{d['name']}: estimated clock {d['clock_ns']} ns, longer than the {partition['clock_ns']} ns "
                         f"target")
        if d.get("wrapper_error"):
            warns.append(f"{d['name']}: device wrapper does not elaborate ({d['wrapper_error']}); counted from the bare unit")
    for u, r in results["units"].items():
        if r["status"] == "error" and not any(d["unit"] == u for d in results["devices"]):
            fails.append(f"unit {u}: exists but does not synthesize: {r.get('error', '')}")
    return fails, warns


def baseline_entries(results):
    """The numbers a baseline records: CLB estimates of every built unit and device."""
    out = {"units": {}, "devices": {}}
    for u, r in results["units"].items():
        if r["status"] == "ok":
            out["units"][u] = {"xc4000_clb": r["xc4000"]["clb"], "xc3000_clb": r["xc3000"]["clb"]}
    for d in results["devices"]:
        if d["status"] == "ok":
            out["devices"][d["name"]] = {"part": d["part"], "clb": d["clb"], "io": d["io"]}
    return out


def growth(results, baseline, limit):
    fails, notes = [], []
    cur = baseline_entries(results)
    for group in ("units", "devices"):
        for name, now in cur[group].items():
            base = baseline.get(group, {}).get(name)
            if base is None:
                notes.append(f"{group[:-1]} {name}: not in the baseline yet (scripts/area/area.py --update-baseline)")
                continue
            for key in ("xc4000_clb", "xc3000_clb", "clb"):
                if key in now and key in base and base[key] > 0 and now[key] > limit * base[key]:
                    fails.append(f"{group[:-1]} {name}: {key} {now[key]} is {100.0 * now[key] / base[key] - 100:.0f} % "
                                 f"over the baseline {base[key]} (limit {100 * (limit - 1):.0f} %); "
                                 f"accept it with scripts/area/area.py --update-baseline in the same change")
    return fails, notes


def read_baseline(path):
    if not os.path.exists(path):
        return {}
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def write_baseline(path, results, partition):
    # Entries of units and devices this run did not build (another partition's,
    # or left out by --units) are kept: accepting one unit's numbers must not
    # drop the others'.
    entries = baseline_entries(results)
    old = read_baseline(path)
    for group in ("units", "devices"):
        for name, e in old.get(group, {}).items():
            entries[group].setdefault(name, e)
    doc = {"_comment": "Committed area baseline (CLB estimates) of scripts/area/area.py. A unit or device more than "
                       f"{100 * (partition['growth_limit'] - 1):.0f} % over these numbers fails the area_budget test; "
                       "accept growth by running scripts/area/area.py --update-baseline in the same change.",
           "yosys": results.get("yosys", ""),
           **entries}
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=2, sort_keys=True)
        f.write("\n")
