"""CLB estimates for the XC4000 (XC4013E) and the XC3000 (XC3195A).

The packing rules (docs/area.md, "The CLB estimate", says why each holds and
which way it errs):

XC4000, from the Virtex (xcv) netlist: a CLB has two 4-input function
generators F and G, a 3-input H that combines them, two flip-flops and the
dedicated carry logic of two adder bits.
  - carry chains: every chain of MUXCY/XORCY bits takes ceil(bits / 2) CLBs;
    the LUT that forms a bit's propagate signal is part of that bit's F/G
    (the XC4000 adds the operands in the function generator) when it has at
    most 3 inputs (A, B and the add/subtract control F3);
  - distributed RAM: RAM32X1S = 1 CLB, RAM16X1D = 1 CLB (XC4000E dual
    port), RAM16X1S cells that share address, write enable and clock pair
    into one CLB (16x2 mode);
  - other LUTs: one function generator each, two per CLB; an inverter or
    buffer is free when every load can absorb it (a LUT input, a carry
    input, a flip-flop clock, enable or reset);
  - flip-flops: two per CLB among flip-flops sharing clock, enable and
    set/reset (the CLB's EC, SR and K are shared);
  - CLBs = max(function-generator CLBs, flip-flop CLBs).

Both families: a TBUF multiplexer (rtl/lib/rbcvr_tbuf_mux, a black box in
the flow) costs no CLB, Ways x Width TBUFs and Width horizontal longlines;
and at a device's top (its ports are pads) a flip-flop whose D comes straight
from an input pin, or whose Q drives output pins only, sits in that pin's IOB
(iob_flipflops: the family's IOB rules are delays.json's _iob) and costs no
CLB either.

XC3000, from the xc3000 netlist of four- and five-input LUTs (abc -lut 4:5;
the generic LUT4 netlist for a unit not on an XC3000 part; memories already
mapped to flip-flops, the XC3000 has no RAM and no carry logic): a CLB has
five logic inputs and either one function of five (F mode) or two functions
of four of them (FG mode), and two flip-flops. A five-input LUT takes a CLB
of its own; two LUTs of at most four inputs share a CLB when their inputs
together number at most five (greedy pairing, sharing the most inputs
first); flip-flops pair as above.
"""
from __future__ import annotations

import math
from collections import defaultdict

from netlist import is_const

# ---------------------------------------------------------------- cell classes
XCV_LUTS = {"LUT1": 1, "LUT2": 2, "LUT3": 3, "LUT4": 4, "INV": 1, "BUF": 1}
XCV_CARRY = {"MUXCY", "XORCY"}
XCV_RAM_BITS = {"RAM16X1S": 16, "RAM32X1S": 32, "RAM16X1D": 16}
XCV_CONST = {"GND", "VCC"}
FF_CONTROL_PINS = {"C", "CE", "R", "S", "CLR", "PRE", "E", "G", "GE"}
CARRY_OPERAND_PINS = {("MUXCY", "S"), ("MUXCY", "DI"), ("XORCY", "LI")}
RAM_CONTROL_PINS = {"WE", "WCLK"}
MAX_PROPAGATE_INPUTS = 3   # A, B and the add/subtract input F3 of an XC4000 carry bit
# The wide multiplexer on TBUF longlines (rtl/lib/rbcvr_tbuf_mux.v), read as a
# black box: its cells keep this type and their sel_i, data_i, data_o ports.
TBUF_MUX = "rbcvr_tbuf_mux"


def is_xcv_ff(t):
    return t.startswith("FD") or t.startswith("LD")


def is_generic_ff(t):
    return t.startswith(("$_DFF", "$_SDFF", "$_DLATCH", "$_ALDFF", "$_SR_", "$_DFFSR", "$_FF_"))


def is_latch(t):
    return t.startswith(("LD", "$_DLATCH"))


def _through_inverters(nl, bit):
    """The net behind any chain of inverters/buffers, and whether it is inverted."""
    inverted = False
    for _ in range(16):
        d = nl.driver.get(bit) if not is_const(bit) else None
        if d is None or d[0] is None:
            break
        c = nl.cells[d[0]]
        ins = [b for _, _, b in c.inputs() if not is_const(b)]
        if c.type in ("INV", "BUF", "LUT1") or (c.type == "$lut" and len(ins) == 1):
            if len(ins) != 1:
                break
            inverted ^= c.type != "BUF"
            bit = ins[0]
        else:
            break
    return bit, inverted


def control_set(nl, cell):
    """Clock, enable and set/reset nets, seen through inverters (a CLB inverts
    its own control inputs), and the cell type, for the pin polarities."""
    key = [cell.type]
    for pin in sorted(cell.conns):
        if pin in FF_CONTROL_PINS:
            key.append((pin, tuple(_through_inverters(nl, b) for b in cell.conns[pin])))
    return tuple(key)


def tbuf_muxes(nl):
    """The TBUF multiplexers of a netlist: each takes Ways x Width TBUFs and
    Width horizontal longlines (one a bit, Ways TBUFs on it), no CLB."""
    out = []
    for c in sorted(nl.cells.values(), key=lambda c: c.name):
        if c.type != TBUF_MUX:
            continue
        width, ways = len(c.conns.get("data_o", [])), len(c.conns.get("sel_i", []))
        out.append({"name": c.name, "ways": ways, "width": width, "tbufs": ways * width, "longlines": width})
    return out


def tbuf_summary(nl):
    m = tbuf_muxes(nl)
    return {"instances": m, "tbufs": sum(x["tbufs"] for x in m), "longlines": sum(x["longlines"] for x in m),
            "max_ways": max([x["ways"] for x in m] or [0])}


# ------------------------------------------------------------ IOB flip-flops
# Pins of each flip-flop type: the clock enable, a synchronous set/reset (which
# an IOB has not), an asynchronous one (an IOB has only the global reset).
def _ff_pins(t):
    """(clock-enable pins, synchronous set/reset pins, asynchronous set/reset pins, is a latch)."""
    if t.startswith(("FD", "LD")):
        latch = t.startswith("LD")
        ce = {"CE"} if not latch else set()
        sync = {p for p in ("R", "S") if t.startswith(("FDR", "FDS"))}
        return ce, sync, {"CLR", "PRE"}, latch
    if t.startswith("$_DLATCH"):
        return set(), set(), {"R", "S"}, True
    if t.startswith(("$_SDFF", "$_SDFFE", "$_SDFFCE")):
        return {"E"}, {"R"}, set(), False
    if t.startswith(("$_DFFSR", "$_DFFSRE", "$_ALDFF")):
        return {"E"}, {"S", "R", "AD", "L"}, set(), False  # both set and reset, or a load: no IOB
    return {"E"}, set(), {"R", "S"}, False


def _const_inactive(bits):
    return all(is_const(b) for b in bits)


def iob_flipflops(nl, rules):
    """Flip-flops of a device top placed in its IOBs, {cell name: {'dir', 'pads'}}.

    rules (delays.json's _iob of the family): input_ce / output_ce, whether
    the IOB's flip-flop has a clock enable; shared_ce, whether the input and
    output flip-flop of one pad share it; input_latch, whether the input
    element may be a latch. A flip-flop qualifies as an input register when
    its D is an input pin's bit itself (no logic between), as an output
    register when its Q drives output pins and nothing else (not an x_oe_o
    enable: the 3-state control has no register); in both cases without a
    synchronous set/reset and with an asynchronous one only from an input
    pin (the device's reset as the global reset). One input and one output
    register a pad; an output register driving k pins is duplicated into each
    (k IOB flip-flops, one CLB flip-flop saved)."""
    from pins import _pad_groups
    groups = _pad_groups(nl.ports)
    enables = {n for n in nl.ports if n.endswith("_oe_o") and n in groups}

    def pad(port, idx):
        return (groups.get(port, port), idx)

    def from_input_port(bit):
        b, _ = _through_inverters(nl, bit)
        d = nl.driver.get(b) if not is_const(b) else None
        return d is not None and d[0] is None

    cands_in, cands_out = [], []
    for c in sorted(nl.cells.values(), key=lambda c: c.name):
        if not (is_xcv_ff(c.type) or is_generic_ff(c.type)):
            continue
        ce_pins, sync_pins, async_pins, latch = _ff_pins(c.type)
        if any(not _const_inactive(c.conns.get(p, [])) for p in sync_pins):
            continue
        if any(not _const_inactive(c.conns.get(p, [])) and not all(from_input_port(b) for b in c.conns[p])
               for p in async_pins):
            continue
        ce = None
        for p in ce_pins:
            bits = c.conns.get(p, [])
            if bits and not (is_const(bits[0]) and bits[0] == "1"):
                ce = bits[0]
        d = c.conns.get("D", [None])[0]
        q = c.conns.get("Q", [None])[0]
        drv = nl.driver.get(d) if d is not None and not is_const(d) else None
        if drv is not None and drv[0] is None and (not latch or rules.get("input_latch")) and \
                (ce is None or rules.get("input_ce")):
            cands_in.append((c.name, pad(drv[1], drv[2]), ce))
        if not latch and q is not None and not is_const(q) and (ce is None or rules.get("output_ce")):
            sinks = nl.sinks.get(q, [])
            if sinks and all(s[0] is None and s[1] not in enables for s in sinks):
                cands_out.append((c.name, [pad(s[1], s[2]) for s in sinks], ce))

    placed, used, pad_ce = {}, set(), {}

    def ce_fits(p, ce):
        if not rules.get("shared_ce") or ce is None:
            return True
        return pad_ce.get(p) in (None, ce)

    for name, p, ce in cands_in:
        if (p, "in") in used or not ce_fits(p, ce):
            continue
        used.add((p, "in"))
        if ce is not None:
            pad_ce[p] = ce
        placed[name] = {"dir": "in", "pads": [p]}
    for name, ps, ce in cands_out:
        if name in placed or any((p, "out") in used or not ce_fits(p, ce) for p in ps):
            continue
        for p in ps:
            used.add((p, "out"))
            if ce is not None:
                pad_ce[p] = ce
        placed[name] = {"dir": "out", "pads": ps}
    return placed


def iob_summary(placed):
    return {"in": sum(1 for v in placed.values() if v["dir"] == "in"),
            "out": sum(len(v["pads"]) for v in placed.values() if v["dir"] == "out"),
            "ffs_saved": len(placed)}


def ff_clbs(nl, ffs):
    groups = defaultdict(int)
    for c in ffs:
        groups[control_set(nl, c)] += 1
    return sum(math.ceil(n / 2) for n in groups.values()), len(groups)


def signal_inputs(cell, pins=None):
    return {b for p, _, b in cell.inputs() if not is_const(b) and (pins is None or p in pins)}


def _free_inverter(nl, cell, lut_pred, carry_types):
    """An inverter/buffer whose every load can take the inversion for free."""
    out = cell.conns.get("O", cell.conns.get("Y", []))
    for b in out:
        if is_const(b) or nl.drives_port(b):
            return False
        for sname, spin, _ in nl.sinks.get(b, []):
            s = nl.cells[sname]
            if lut_pred(s) or s.type in carry_types:
                continue
            if (is_xcv_ff(s.type) or is_generic_ff(s.type)) and spin in FF_CONTROL_PINS:
                continue
            if s.type in XCV_RAM_BITS and spin in RAM_CONTROL_PINS:
                continue
            return False
    return True


# ------------------------------------------------------------------- XC4000
def carry_chains(nl):
    """Lists of carry cells, one list a chain (linked through CI <- O and S == LI)."""
    carry = [c for c in nl.cells.values() if c.type in XCV_CARRY]
    parent = {c.name: c.name for c in carry}

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    def union(a, b):
        parent[find(a)] = find(b)

    muxcy_by_s = {}
    for c in carry:
        if c.type == "MUXCY":
            s = c.conns.get("S", [None])[0]
            if not is_const(s):
                muxcy_by_s[s] = c.name
    for c in carry:
        ci = c.conns.get("CI", [None])[0]
        if not is_const(ci) and ci in nl.driver:
            d = nl.driver[ci][0]
            if d is not None and nl.cells[d].type == "MUXCY":
                union(c.name, d)
        if c.type == "XORCY":
            li = c.conns.get("LI", [None])[0]
            if li in muxcy_by_s:
                union(c.name, muxcy_by_s[li])
    chains = defaultdict(list)
    for c in carry:
        chains[find(c.name)].append(c)
    return list(chains.values())


def chain_bits(chain):
    """Bit positions of a chain: every MUXCY, plus each XORCY without a MUXCY on its S."""
    mux_s = {c.conns["S"][0] for c in chain if c.type == "MUXCY" and "S" in c.conns}
    extra = sum(1 for c in chain if c.type == "XORCY" and c.conns.get("LI", [None])[0] not in mux_s)
    return sum(1 for c in chain if c.type == "MUXCY") + extra


def xcv_absorbed(nl):
    """Names of LUT cells that cost no function generator on an XC4000."""
    absorbed = set()
    for c in nl.cells.values():
        if c.type not in XCV_LUTS:
            continue
        out = c.conns.get("O", [])
        if XCV_LUTS[c.type] == 1 and _free_inverter(nl, c, lambda s: s.type in XCV_LUTS, XCV_CARRY):
            absorbed.add(c.name)
            continue
        loads = [s for b in out if not is_const(b) for s in nl.sinks.get(b, [])]
        if loads and all(s[0] is not None and (nl.cells[s[0]].type, s[1]) in CARRY_OPERAND_PINS for s in loads) \
                and len(signal_inputs(c)) <= MAX_PROPAGATE_INPUTS:
            absorbed.add(c.name)
    return absorbed


def xc4000(nl, iob=None):
    """iob: flip-flops placed in IOBs (iob_flipflops), which take no CLB."""
    iob = iob or {}
    luts = [c for c in nl.cells.values() if c.type in XCV_LUTS]
    absorbed = xcv_absorbed(nl)
    fg_logic = len(luts) - len(absorbed)
    chains = carry_chains(nl)
    bits = [chain_bits(ch) for ch in chains]
    clb_carry = sum(math.ceil(b / 2) for b in bits)

    ram_cells = defaultdict(int)
    ram_bits = 0
    sp_groups = defaultdict(int)
    clb_ram = 0
    for c in nl.cells.values():
        if c.type in XCV_RAM_BITS:
            ram_cells[c.type] += 1
            ram_bits += XCV_RAM_BITS[c.type]
            if c.type == "RAM16X1S":
                key = tuple(tuple(c.conns.get(p, [])) for p in ("A0", "A1", "A2", "A3", "WE", "WCLK"))
                sp_groups[key] += 1
            else:
                clb_ram += 1
    clb_ram += sum(math.ceil(n / 2) for n in sp_groups.values())

    all_ffs = [c for c in nl.cells.values() if is_xcv_ff(c.type)]
    ffs = [c for c in all_ffs if c.name not in iob]
    clb_ff, sets = ff_clbs(nl, ffs)
    clb_fg = clb_carry + clb_ram + math.ceil(fg_logic / 2)
    known = set(XCV_LUTS) | XCV_CARRY | set(XCV_RAM_BITS) | XCV_CONST | {TBUF_MUX}
    unknown = sorted({c.type for c in nl.cells.values() if c.type not in known and not is_xcv_ff(c.type)})
    return {
        "luts": len(luts), "luts_absorbed": len(absorbed), "fg_logic": fg_logic,
        "carry_chains": len(chains), "carry_bits": sum(bits), "clb_carry": clb_carry,
        "ram_cells": dict(ram_cells), "ram_bits": ram_bits, "clb_ram": clb_ram,
        "ffs": len(all_ffs), "latches": sum(1 for c in all_ffs if is_latch(c.type)),
        "iob_ffs": iob_summary(iob), "tbuf": tbuf_summary(nl),
        "control_sets": sets, "clb_ff": clb_ff, "clb_fg": clb_fg,
        "clb": max(clb_fg, clb_ff), "bound_by": "flip-flops" if clb_ff > clb_fg else "function generators",
        "unknown_cells": unknown,
    }


# ------------------------------------------------------------------- XC3000
XC3000_INPUTS = 5


def generic_luts(nl):
    return [c for c in nl.cells.values() if c.type == "$lut"]


def pair_luts(input_sets, limit=XC3000_INPUTS):
    """Greedy pairing of LUTs whose inputs together number <= limit; returns pairs, singles."""
    order = sorted(range(len(input_sets)), key=lambda i: -len(input_sets[i]))
    free = set(order)
    by_net = defaultdict(set)
    by_size = defaultdict(set)
    for i in order:
        by_size[len(input_sets[i])].add(i)
        for n in input_sets[i]:
            by_net[n].add(i)

    def take(i):
        free.discard(i)
        by_size[len(input_sets[i])].discard(i)
        for n in input_sets[i]:
            by_net[n].discard(i)

    pairs = 0
    for i in order:
        if i not in free:
            continue
        take(i)
        a = input_sets[i]
        best, best_key = None, None
        seen = set()
        for n in a:
            for j in by_net[n]:
                if j in seen:
                    continue
                seen.add(j)
                u = len(a | input_sets[j])
                if u <= limit:
                    key = (len(a & input_sets[j]), len(input_sets[j]), -j)
                    if best_key is None or key > best_key:
                        best, best_key = j, key
        if best is None:
            for size in range(limit - len(a), 0, -1):
                if by_size[size]:
                    best = min(by_size[size])
                    break
        if best is not None:
            take(best)
            pairs += 1
    singles = len(input_sets) - 2 * pairs
    return pairs, singles


def xc3000(nl, iob=None):
    iob = iob or {}
    luts = generic_luts(nl)
    absorbed = {c.name for c in luts if len(signal_inputs(c)) <= 1 and
                _free_inverter(nl, c, lambda s: s.type == "$lut", set())}
    sets = [frozenset(signal_inputs(c)) for c in luts if c.name not in absorbed]
    # A function of five inputs is the whole CLB (F mode): it pairs with nothing.
    wide = sum(1 for x in sets if len(x) > XC3000_INPUTS - 1)
    pairs, singles = pair_luts([x for x in sets if len(x) <= XC3000_INPUTS - 1])
    singles += wide
    all_ffs = [c for c in nl.cells.values() if is_generic_ff(c.type)]
    ffs = [c for c in all_ffs if c.name not in iob]
    clb_ff, nsets = ff_clbs(nl, ffs)
    clb_fg = pairs + singles
    unknown = sorted({c.type for c in nl.cells.values()
                      if c.type not in ("$lut", TBUF_MUX) and not is_generic_ff(c.type)})
    return {
        "luts": len(luts), "luts_absorbed": len(absorbed), "lut5": wide, "lut_pairs": pairs, "lut_singles": singles,
        "ffs": len(all_ffs), "latches": sum(1 for c in all_ffs if is_latch(c.type)),
        "iob_ffs": iob_summary(iob), "tbuf": tbuf_summary(nl),
        "control_sets": nsets, "clb_ff": clb_ff, "clb_fg": clb_fg,
        "clb": max(clb_fg, clb_ff), "bound_by": "flip-flops" if clb_ff > clb_fg else "function generators",
        "unknown_cells": unknown,
    }


# ---------------------------------------------------------------- memories
def memories(nl):
    """Memories left as $mem_v2 after the coarse synthesis: name, depth, width, bits, ports."""
    out = []
    for c in nl.cells.values():
        if c.type not in ("$mem_v2", "$mem"):
            continue
        p = c.params

        def num(k, d=0):
            v = p.get(k, d)
            return int(v, 2) if isinstance(v, str) and set(v) <= {"0", "1"} and v else int(v)
        depth, width = num("SIZE"), num("WIDTH")
        out.append({"name": str(p.get("MEMID", c.name)).lstrip("\\"), "depth": depth, "width": width,
                    "bits": depth * width, "read_ports": num("RD_PORTS"), "write_ports": num("WR_PORTS")})
    return out


def mux_bits(nl):
    """2:1 multiplexer bits of the coarse netlist, the generic flow's "muxes"
    before ABC folds them into LUTs: $mux, $pmux (one a case and bit), and a
    variable part-select ($shiftx, $bmux: an n:1 mux is n-1 of them)."""
    def num(c, k):
        v = c.params.get(k, 0)
        return int(v, 2) if isinstance(v, str) and v and set(v) <= {"0", "1"} else int(v)
    total = 0
    for c in nl.cells.values():
        if c.type == "$mux":
            total += num(c, "WIDTH")
        elif c.type == "$pmux":
            total += num(c, "WIDTH") * num(c, "S_WIDTH")
        elif c.type == "$bmux":
            total += num(c, "WIDTH") * ((1 << num(c, "S_WIDTH")) - 1)
        elif c.type == "$shiftx":
            y, a = num(c, "Y_WIDTH"), num(c, "A_WIDTH")
            total += max(0, a - y)
    return total
