"""Runs Yosys: the generic and the Virtex (xcv) flow of one design, flat and
hierarchical, in parallel, with results cached by the hash of their inputs.

Flows (the templates are the *.ys files beside this one):
  generic       synth -flatten; abc -lut 4; opt_clean; stat; ltp -noff
                (also writes the coarse netlist, where memories are still
                $mem_v2 cells, to count memory bits)
  xc3000        the same with abc -lut 4:5: the XC3000 CLB is two functions
                of four inputs or one of five, so the mapper may use a
                five-input LUT, at twice the cost of a four-input one (it
                takes the whole CLB); run for units on an XC3000 part only,
                whose CLB estimate and clock come from it
  xcv           synth_xilinx -family xcv -nobram -nowidelut -flatten
  xcv_nocarry   the same with -nocarry: every adder in LUTs, the second
                legal XC4000 mapping (docs/area.md says why both)
  generic_hier  and xcv_hier, xc3000_hier: without -flatten, for the
                breakdown per sub-module
"""
from __future__ import annotations

import glob
import hashlib
import json
import os
import re
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field

HERE = os.path.dirname(os.path.abspath(__file__))
# flow -> (template, flatten, extra synthesis options, LUT sizes for abc -lut)
FLOWS = {
    "generic": ("generic", True, "", "4"),
    "xcv": ("xcv", True, "", ""),
    "xcv_nocarry": ("xcv", True, "-nocarry", ""),
    "xc3000": ("generic", True, "", "4:5"),
    "generic_hier": ("generic", False, "", "4"),
    "xcv_hier": ("xcv", False, "", ""),
    "xc3000_hier": ("generic", False, "", "4:5"),
}
TIMEOUT_S = 900
# Every source is read with RBCVR_AREA defined: modules that stand for a
# resource the flow counts itself (rtl/lib/rbcvr_tbuf_mux.v, TBUF longlines)
# become black boxes instead of LUTs. Part of the cache key.
READ_DEFINES = "-DRBCVR_AREA"


@dataclass
class Design:
    """One thing to synthesize: a top module and the files that define it."""
    name: str
    top: str
    files: list
    include_dirs: list = field(default_factory=list)


def expand_sources(root, patterns):
    files = []
    for pat in patterns:
        for f in sorted(glob.glob(os.path.join(root, pat), recursive=True)):
            if f.endswith((".v", ".sv")) and f not in files:
                files.append(f)
    return files


def defines_module(files, module):
    pat = re.compile(r"^\s*module\s+" + re.escape(module) + r"\b", re.M)
    for f in files:
        try:
            with open(f, encoding="utf-8", errors="replace") as fh:
                if pat.search(fh.read()):
                    return True
        except OSError:
            pass
    return False


def yosys_version(yosys):
    try:
        return subprocess.run([yosys, "-V"], capture_output=True, text=True, timeout=30).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def _template(flow):
    base, flatten, extra, lut = FLOWS[flow]
    with open(os.path.join(HERE, f"{base}.ys"), encoding="utf-8") as f:
        text = f.read()
    return text, flatten, extra, lut


def _script(design, flow, outdir):
    text, flatten, extra, lut = _template(flow)
    reads = f"read_verilog {READ_DEFINES} " + " ".join(f"-I{d}" for d in design.include_dirs) + " " + \
        " ".join(design.files)
    # A flat flow maps modules marked keep_hierarchy on their own (a mapping
    # boundary, as a floorplanned macro would be) and then flattens the mapped
    # netlist, so that the counts and the timing see one netlist.
    unkeep = "setattr -mod -unset keep_hierarchy\nflatten\n" if flatten else ""
    return text.format(reads=reads, top=design.top, flatten="-flatten" if flatten else "", extra=extra, lut=lut,
                       coarse_pre="design -push-copy\n" + unkeep if flatten else "",
                       coarse_post="design -pop\n" if flatten else "",
                       post_abc=unkeep,
                       json=os.path.join(outdir, "netlist.json"),
                       coarse=os.path.join(outdir, "coarse.json"),
                       stat=os.path.join(outdir, "stat.json"))


def _digest(design, flow, version):
    h = hashlib.sha256()
    h.update(version.encode())
    h.update(flow.encode())
    h.update(READ_DEFINES.encode())
    h.update(repr(_template(flow)).encode())
    h.update(design.top.encode())
    for d in design.include_dirs:
        for f in sorted(glob.glob(os.path.join(d, "*.vh")) + glob.glob(os.path.join(d, "*.svh"))):
            h.update(f.encode())
            with open(f, "rb") as fh:
                h.update(fh.read())
    for f in design.files:
        h.update(f.encode())
        with open(f, "rb") as fh:
            h.update(fh.read())
    return h.hexdigest()[:16]


@dataclass
class Result:
    design: str
    flow: str
    ok: bool
    outdir: str
    error: str = ""
    cached: bool = False

    def path(self, name):
        return os.path.join(self.outdir, name)

    def log(self):
        try:
            with open(self.path("yosys.log"), encoding="utf-8", errors="replace") as f:
                return f.read()
        except OSError:
            return ""


def _first_error(log):
    for line in log.splitlines():
        if "ERROR" in line:
            return line.strip()
    tail = [l for l in log.splitlines() if l.strip()][-3:]
    return " / ".join(tail) if tail else "yosys failed"


def run_one(design, flow, workdir, yosys, version):
    digest = _digest(design, flow, version)
    outdir = os.path.join(workdir, design.name, flow)
    stamp = os.path.join(outdir, f"ok-{digest}")
    if os.path.exists(stamp):
        return Result(design.name, flow, True, outdir, cached=True)
    if os.path.isdir(outdir):
        shutil.rmtree(outdir)
    os.makedirs(outdir)
    script = os.path.join(outdir, "flow.ys")
    with open(script, "w", encoding="utf-8") as f:
        f.write(_script(design, flow, outdir))
    log = os.path.join(outdir, "yosys.log")
    try:
        proc = subprocess.run([yosys, "-q", "-l", log, "-s", script], capture_output=True, text=True,
                              timeout=TIMEOUT_S)
        ok = proc.returncode == 0
    except subprocess.TimeoutExpired:
        return Result(design.name, flow, False, outdir, f"yosys timed out after {TIMEOUT_S} s")
    except OSError as e:
        return Result(design.name, flow, False, outdir, f"cannot run {yosys}: {e}")
    res = Result(design.name, flow, ok, outdir)
    if ok:
        _drop_library(res.path("netlist.json"))
        open(stamp, "w").close()
    else:
        res.error = _first_error(res.log() + "\n" + proc.stderr)
    return res


def _drop_library(path):
    """Remove the cell library's blackbox modules from a netlist (thousands of
    Xilinx primitives, 9 MB): each cell keeps its port directions."""
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    mods = data.get("modules", {})
    for name in [n for n, m in mods.items() if m.get("attributes", {}).get("blackbox")]:
        del mods[name]
    with open(path, "w", encoding="utf-8") as f:
        json.dump(data, f)


def run_all(jobs_list, workdir, yosys="yosys", jobs=2):
    """jobs_list: [(Design, flow)] -> {(design name, flow): Result}."""
    version = yosys_version(yosys)
    os.makedirs(workdir, exist_ok=True)
    # Longest first (flat flows of the biggest designs), so two workers finish together.
    ordered = sorted(jobs_list, key=lambda j: (-len(j[0].files), not FLOWS[j[1]][1]))
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {(d.name, fl): pool.submit(run_one, d, fl, workdir, yosys, version) for d, fl in ordered}
        return {k: f.result() for k, f in futures.items()}


def ltp_length(log):
    """LUT levels reported by `ltp -noff` in a generic-flow log."""
    m = re.findall(r"Longest topological path in \S+ \(length=(\d+)\)", log)
    return int(m[-1]) if m else None
