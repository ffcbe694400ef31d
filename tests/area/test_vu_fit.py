#!/usr/bin/python3
"""ctest area_vu_fit: the 30 ns VU (rtl/vu_fit, device vu_fit of
scripts/area/variants/partition.json) holds what docs/area.md ("Beside the
paper") says of it: it fits one XC4013 (CLBs, user I/O, RAM bits), its
register-to-register and pin-to-register paths are within the 30 ns clock,
and it has not grown over its entries in docs/area_baseline.json (the area
flow's --check, which fails on either)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
AREA = os.path.join(REPO, "scripts", "area", "area.py")
PARTITION = os.path.join(REPO, "scripts", "area", "variants", "partition.json")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", default=os.path.join("/tmp", f"rbcvr-area-vu-fit-{os.getuid()}"))
    ap.add_argument("--baseline", default=os.path.join(REPO, "docs", "area_baseline.json"))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        prefix = os.path.join(tmp, "area")
        cmd = [sys.executable, AREA, "--partition", PARTITION, "--units", "vu_fit", "--check", "--no-breakdown",
               "--no-chart", "--quiet", "--jobs", "2", "--work", args.work, "--baseline", args.baseline, "-o", prefix]
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=900)
        sys.stdout.write(p.stdout)
        sys.stderr.write(p.stderr)
        with open(prefix + ".json", encoding="utf-8") as f:
            results = json.load(f)
    part = json.load(open(PARTITION, encoding="utf-8"))
    fails = []
    if p.returncode != 0:
        fails.append(f"area.py --check exited {p.returncode} (over a budget, or grown over the baseline)")
    devs = [d for d in results["devices"] if d["name"] == "vu_fit"]
    if len(devs) != 1 or devs[0]["status"] != "ok":
        fails.append(f"device vu_fit not measured: {devs}")
    else:
        d = devs[0]
        xc = part["parts"][d["part"]]
        print(f"vu_fit: {d['clb']} CLBs of {xc['clbs']}, {d['io']} pins of {xc['user_io']}, "
              f"clock {d['clock_ns']} ns, source {d['source']}")
        if d["source"] != "wrapper":
            fails.append("vu_fit was counted bare: its device wrapper does not elaborate")
        if d["clb"] > xc["clbs"]:
            fails.append(f"vu_fit: {d['clb']} CLBs over the XC4013's {xc['clbs']}")
        if d["io"] > xc["user_io"]:
            fails.append(f"vu_fit: {d['io']} pins over the XC4013's {xc['user_io']}")
        for kind in ("reg2reg", "in2reg"):
            t = d["timing"].get(kind)
            if t is None or t["ns"] > part["clock_ns"]:
                fails.append(f"vu_fit: {kind} path {t and t['ns']} ns, longer than the {part['clock_ns']} ns clock")
    for f in fails:
        print("FAIL:", f)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
