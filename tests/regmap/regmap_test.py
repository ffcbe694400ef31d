#!/usr/bin/env python3
"""The one register map reaches both languages.

    regmap_test.py REPO CXX

1. The committed generated files are those the spec gives (regmap.py --check).
2. A changed spec (a register moved, a width widened) reaches the C++ and the
   Verilog outputs: the C++ header compiles with static_asserts of the new
   values, and Verilator lints a module whose ports and an elaboration-time
   check use the new Verilog constants.
3. A bad spec (two registers at one address, an address beyond RegAddr) is
   refused with an error that names the registers, and writes nothing.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

repo, cxx = sys.argv[1], sys.argv[2]
gen = os.path.join(repo, "scripts", "regmap.py")
spec_path = os.path.join(repo, "rtl", "regmap", "rbcvr_regmap.json")
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(args, **kw):
    return subprocess.run([sys.executable, gen] + args, capture_output=True, text=True, **kw)


# 1. Up to date.
r = run(["--check"])
check(r.returncode == 0, f"committed files up to date with the spec: {r.stderr.strip()}")

tmp = tempfile.mkdtemp(prefix="rbcvr_test_regmap_")
try:
    spec = json.load(open(spec_path))
    for reg in spec["vu"]["registers"]:
        if reg["name"] == "Landing":
            reg["addr"] = 6
    for w in spec["vu"]["widths"]:
        if w["name"] == "Acc":
            w["bits"] = 21
    changed = os.path.join(tmp, "changed.json")
    json.dump(spec, open(changed, "w"))
    out = os.path.join(tmp, "out")
    r = run(["--spec", changed, "--out", out])
    check(r.returncode == 0, f"generator on the changed spec: {r.stderr.strip()}")

    # 2a. C++: the changed values, as the compiler sees them.
    probe = os.path.join(tmp, "probe.cpp")
    with open(probe, "w") as f:
        f.write('#include "hls/vu_regmap.hpp"\n#include "sim/pci/pci_card_regmap.hpp"\n'
                "static_assert(hls::kRegLanding == 6);\nstatic_assert(hls::kAccW == 21);\n"
                "static_assert(hls::kResAccW == 4 * 21);\nstatic_assert(hls::kRegThreshold == 2);\n"
                "static_assert(rbcvr::pci::card::kRegionWords == 128);\nint main() { return 0; }\n")
    r = subprocess.run([cxx, "-std=c++17", "-fsyntax-only", "-I", out, probe], capture_output=True, text=True)
    check(r.returncode == 0, f"C++ sees the changed map: {r.stderr.strip()}")

    # 2b. Verilog: ports from the macros, body constants from the package; a
    # wrong value makes an undriven/unused width mismatch that -Wall reports.
    vmod = os.path.join(tmp, "probe.v")
    with open(vmod, "w") as f:
        f.write('`include "rbcvr_vu_defs.vh"\n'
                "module probe (input wire [`RBCVR_ACC_W-1:0] a_i, output wire [20:0] a_o,\n"
                "              input wire [`RBCVR_RES_ACC_W-1:0] r_i, output wire [83:0] r_o,\n"
                "              output wire [6:0] landing_o, output wire [6:0] card_landing_o);\n"
                '  `include "rbcvr_vu_pkg.vh"\n  `include "rbcvr_card_pkg.vh"\n'
                "  assign a_o = a_i;\n  assign r_o = r_i;\n"
                "  assign landing_o = RegLanding;\n  assign card_landing_o = VuRegLanding;\n"
                "  generate\n    if (RegLanding != 7'd6 || VuRegLanding != 7'd6 || AccW != 21) begin : g_wrong\n"
                "      wrong_constant_in_generated_verilog u_wrong ();\n    end\n  endgenerate\nendmodule\n")
    r = subprocess.run(["verilator", "--lint-only", "-Wall", "-I" + os.path.join(out, "rtl", "vu"),
                        "-I" + os.path.join(out, "rtl", "pci"), vmod], capture_output=True, text=True)
    check(r.returncode == 0, f"Verilog sees the changed map: {r.stderr.strip()}")
    # The same probe against the committed (unchanged) files must fail: the
    # check above can fail.
    r = subprocess.run(["verilator", "--lint-only", "-Wall", "-I" + os.path.join(repo, "rtl", "vu"),
                        "-I" + os.path.join(repo, "rtl", "pci"), vmod], capture_output=True, text=True)
    check(r.returncode != 0, "the Verilog probe fails on the unchanged map")

    # 3. Bad specs.
    for mutate, words in (
        (lambda s: [reg.update(addr=2) for reg in s["vu"]["registers"] if reg["name"] == "Landing"],
         ["Threshold", "Landing", "address 2"]),
        (lambda s: [reg.update(addr=200) for reg in s["vu"]["registers"] if reg["name"] == "Start"],
         ["Start", "200", "RegAddr"]),
    ):
        spec = json.load(open(spec_path))
        mutate(spec)
        bad = os.path.join(tmp, "bad.json")
        json.dump(spec, open(bad, "w"))
        badout = os.path.join(tmp, "badout")
        r = run(["--spec", bad, "--out", badout])
        check(r.returncode != 0, f"bad spec refused ({words})")
        check(all(w in r.stderr for w in words), f"error names {words}: {r.stderr.strip()}")
        check(not os.path.exists(badout), "a refused spec writes nothing")
finally:
    shutil.rmtree(tmp)

if failures:
    sys.exit(1)
print("regmap: all checks passed")
