#!/usr/bin/python3
"""ctest area_hand_counted: the area flow's estimates on small modules whose
CLB count, pins and critical path are known by hand (tests/area/hand/, the
counts in expected.json, the reasoning in docs/area.md).

Also proves the checks can fail: wrong expectations are reported, and a
planted fault in the estimator (a carry bit costing a whole CLB) is caught.
"""
import argparse
import copy
import glob
import json
import os
import sys
import unittest
from unittest import mock

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "scripts", "area"))

import analyse  # noqa: E402
import estimate  # noqa: E402
import flow  # noqa: E402

WORK = os.path.join("/tmp", f"rbcvr-area-hand-{os.getuid()}")
# xc3000: the XC3000 mapping (four- and five-input LUTs) that the flow uses
# for a unit on an XC3000 part; the hand counts' xc3000_clb hold for it.
FLOWS = ("generic", "xcv", "xc3000")


def hand_designs():
    out = []
    for f in sorted(glob.glob(os.path.join(HERE, "hand", "*.v"))):
        top = os.path.splitext(os.path.basename(f))[0]
        out.append(flow.Design(top, top, [f], []))
    return out


def measure(work, delays):
    designs = hand_designs()
    res = flow.run_all([(d, fl) for d in designs for fl in FLOWS], work, jobs=2)
    bad = [f"{k}: {r.error}" for k, r in res.items() if not r.ok]
    if bad:
        raise RuntimeError("yosys failed: " + "; ".join(bad))
    return {d.name: analyse.flat_metrics(res[(d.name, "generic")], res[(d.name, "xcv")], delays, "onchip",
                                         xc3000_res=res[(d.name, "xc3000")])
            for d in designs}, res


def compare(measured, expected):
    """Mismatches between the flow's numbers and the hand counts, one line each."""
    out = []
    for name, exp in expected.items():
        if name.startswith("_"):
            continue
        m = measured.get(name)
        if m is None:
            out.append(f"{name}: not measured")
            continue
        got = {"xc4000_clb": m["xc4000_carry"]["clb"], "xc3000_clb": m["xc3000"]["clb"],
               "pins": m["io"]["pins"], "ram_bits": m["ram_bits"], "mux_bits": m["mux_bits"]}
        for key, want in exp.items():
            if key == "why":
                continue
            have = got[key]
            ok = want[0] <= have <= want[1] if isinstance(want, list) else have == want
            if not ok:
                out.append(f"{name}: {key} is {have}, the hand count is {want}")
    return out


class HandCounted(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(os.path.join(REPO, "scripts", "area", "delays.json"), encoding="utf-8") as f:
            cls.delays = json.load(f)
        with open(os.path.join(HERE, "hand", "expected.json"), encoding="utf-8") as f:
            cls.expected = json.load(f)
        cls.measured, cls.results = measure(WORK, cls.delays)

    def ns(self, key, fam="xc4000"):
        return self.delays[fam][key]["ns"]

    def test_estimates_match_the_hand_counts(self):
        self.assertEqual(compare(self.measured, self.expected), [])

    def test_every_hand_module_has_an_expectation(self):
        self.assertEqual(sorted(self.measured), sorted(k for k in self.expected if not k.startswith("_")))

    def test_a_wrong_hand_count_is_reported(self):
        planted = copy.deepcopy(self.expected)
        planted["area_counter16"]["xc4000_clb"] = 9
        planted["area_mux4"]["pins"] = 6
        planted["area_reg16"]["xc3000_clb"] = [1, 7]
        got = compare(self.measured, planted)
        self.assertEqual(len(got), 3, got)
        self.assertTrue(any("area_counter16: xc4000_clb is 8" in g for g in got), got)
        self.assertTrue(any("area_mux4: pins is 7" in g for g in got), got)
        self.assertTrue(any("area_reg16: xc3000_clb is 8" in g for g in got), got)

    def test_a_planted_estimator_fault_is_caught(self):
        # A carry chain costing one CLB a bit instead of two bits a CLB.
        with mock.patch.object(estimate, "chain_bits", lambda chain: 2 * len(
                [c for c in chain if c.type == "XORCY"])):
            broken, _ = measure(WORK, self.delays)
        got = compare(broken, self.expected)
        self.assertTrue(any(g.startswith("area_counter16: xc4000_clb is 16") for g in got), got)

    def test_a_five_input_lut_takes_a_whole_xc3000_clb(self):
        # One function of five inputs (the CLB's F mode) and one of two of the
        # same inputs: together five inputs, but F mode leaves no second
        # function generator, so two CLBs; two functions of four and two of
        # the same five inputs share one (FG mode).
        from netlist import Cell, Netlist

        def lut(name, ins, out):
            return Cell(name, "$lut", {}, {"A": ins, "Y": [out]}, {"A": "input", "Y": "output"})

        def netlist_of(*cells):
            nl = Netlist("t")
            for c in cells:
                nl.cells[c.name] = c
                for _, i, b in c.outputs():
                    nl.driver[b] = (c.name, "Y", i)
                for pin, i, b in c.inputs():
                    nl.sinks.setdefault(b, []).append((c.name, pin, i))
            for b in (20, 21):
                nl.sinks.setdefault(b, []).append((None, "y", 0))
            return nl

        wide = netlist_of(lut("f5", [1, 2, 3, 4, 5], 20), lut("f2", [1, 2], 21))
        self.assertEqual(estimate.xc3000(wide)["clb"], 2)
        self.assertEqual(estimate.xc3000(wide)["lut5"], 1)
        narrow = netlist_of(lut("f4", [1, 2, 3, 4], 20), lut("g2", [1, 5], 21))
        self.assertEqual(estimate.xc3000(narrow)["clb"], 1)

    def test_counter_clock_is_the_carry_chain_by_hand(self):
        # Q -> one net -> operand into the first CLB's carry -> 7 more CLBs of
        # carry -> sum of bit 15 -> its own CLB's flip-flop.
        want = self.ns("T_CKO") + self.ns("T_ROUTE") + self.ns("T_OPCY") + 7 * self.ns("T_BYP") + \
            self.ns("T_SUM") + (self.ns("T_ICK") - self.ns("T_ILO"))
        got = self.measured["area_counter16"]["timing"]["xc4000"]["reg2reg"]["ns"]
        self.assertAlmostEqual(got, want, places=2)

    def test_adder_clock_is_the_carry_chain_by_hand(self):
        want = self.ns("T_CKO") + self.ns("T_ROUTE") + self.ns("T_OPCY") + 3 * self.ns("T_BYP") + \
            self.ns("T_SUM") + (self.ns("T_ICK") - self.ns("T_ILO"))
        got = self.measured["area_add8"]["timing"]["xc4000"]["reg2reg"]["ns"]
        self.assertAlmostEqual(got, want, places=2)

    def test_xc3000_clock_is_levels_of_logic_and_routing(self):
        # No carry logic: each LUT level is a net and a function generator; the
        # last one feeds its own CLB's flip-flop.
        m = self.measured["area_counter16"]
        levels = m["lut_levels_detail"]["reg2reg"]
        want = self.ns("T_CKO", "xc3000") + levels * (self.ns("T_ROUTE", "xc3000") + self.ns("T_ILO", "xc3000")) + \
            (self.ns("T_ICK", "xc3000") - self.ns("T_ILO", "xc3000"))
        self.assertAlmostEqual(m["timing"]["xc3000"]["reg2reg"]["ns"], want, places=2)

    def test_lut_levels_agree_with_yosys_ltp(self):
        for name, m in self.measured.items():
            self.assertEqual(m["lut_levels"], m["ltp_levels"], name)

    def test_a_register_without_logic_has_no_lut_level(self):
        self.assertEqual(self.measured["area_reg16"]["lut_levels"], 0)
        self.assertIsNone(self.measured["area_mux4"]["clock_ns"]["xc4000"])  # no register at all


def main():
    global WORK
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", default=WORK)
    args, rest = ap.parse_known_args()
    WORK = args.work
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)


if __name__ == "__main__":
    main()
