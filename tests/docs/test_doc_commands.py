#!/usr/bin/env python3
"""The docs' commands run: every command line of README.md and docs/*.md.

Fenced blocks are read as shell (variables set in a block, such as
B=./build/rbcvr, are substituted; continuation lines joined; pipes, `&&` and
redirections split off). Each command is checked by what it invokes:

- rbcvr SUB ...: run with RBCVR_PARSE_ONLY=1, so the tool parses the whole
  line (subcommand, every option, every value and range) and stops before
  any work. A synopsis line (placeholders in [brackets] or (a | b)) instead
  has each of its --options looked up in `rbcvr SUB --help`.
- a script (bash scripts/x.sh, /usr/bin/python3 scripts/x.py, sbatch FILE):
  the file exists; a Python script's --options are in its --help.
- cmake --build DIR --target T ... and build dirs' test binaries: every
  target named is one of the build's targets.
- `rbcvr ...` in inline code spans of prose: the subcommand exists and every
  --option it spells is in its --help.

With --run, the README walk-through's rbcvr lines also run for real, in
order, in a scratch directory, and must exit 0: all but those EXPENSIVE
names below (with the reason), which are parsed only.

Usage: test_doc_commands.py --source DIR --cli PATH [--build DIR] [--run]
"""
import argparse
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile

SEPARATORS = {"|", "||", "&&", ";", "&"}
REDIRECTS = {">", ">>", "<", "2>", "2>&1", "&>"}
WRAPPERS = {"time", "env", "nice", "sudo"}


def fenced_blocks(path):
    """(first line number, [(line number, text)]) of each shell-like fence."""
    blocks, cur, start, lang = [], None, 0, ""
    with open(path, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if line.startswith("```"):
                if cur is None:
                    cur, start, lang = [], n, line[3:].strip()
                else:
                    if lang in ("", "sh", "bash", "shell", "console"):
                        blocks.append((start, cur))
                    cur = None
                continue
            if cur is not None:
                cur.append((n, line))
    return blocks


def logical_lines(block):
    """Join backslash continuations: [(line number, text)]."""
    out, acc, first = [], "", 0
    for n, text in block:
        if not acc:
            first = n
        if text.rstrip().endswith("\\"):
            acc += text.rstrip()[:-1] + " "
            continue
        out.append((first, acc + text))
        acc = ""
    if acc:
        out.append((first, acc))
    return out


def segments(tokens):
    """Split a tokenised line into commands; drop redirections and their targets."""
    segs, cur, skip = [], [], False
    for t in tokens:
        if skip:
            skip = False
            continue
        if t in SEPARATORS:
            if cur:
                segs.append(cur)
            cur = []
        elif t in REDIRECTS:
            skip = t not in ("2>&1",)
        elif re.match(r"^[0-9]?>>?\S+$", t) or t.startswith("2>"):
            continue
        else:
            cur.append(t)
    if cur:
        segs.append(cur)
    return segs


def strip_wrappers(seg):
    """mpirun -np 8 X, srun X, time X, FOO=bar X -> X."""
    i = 0
    while i < len(seg):
        t = seg[i]
        if t in ("mpirun", "mpiexec", "srun"):
            i += 1
            while i < len(seg) and seg[i].startswith("-"):
                i += 2 if seg[i] in ("-np", "-n", "--np", "-N", "--nodes") else 1
            continue
        if t in WRAPPERS or re.match(r"^[A-Za-z_][A-Za-z0-9_]*=", t):
            i += 1
            continue
        break
    return seg[i:]


def is_synopsis(words):
    return any(re.search(r"[\[\]()]|^\|$|^[A-Z][A-Z0-9_]*(\.[a-z.]+)?$", w) for w in words[2:])


def long_options(words):
    """The --options a line spells, also inside a synopsis's [brackets] and (a | b)."""
    return sorted({m.group(1) for w in words for m in [re.match(r"^[\[(|]*(--[a-z][a-z0-9-]*)", w)] if m})


class Checker:
    def __init__(self, source, cli, build):
        self.source, self.cli, self.build = source, cli, build
        self.failures, self.checked, self.help_cache, self.targets = [], 0, {}, None
        self.runs = []

    def fail(self, where, msg):
        self.failures.append(f"{where}: {msg}")

    def help_text(self, argv):
        key = tuple(argv)
        if key not in self.help_cache:
            r = subprocess.run(argv + ["--help"], capture_output=True, text=True, cwd=self.source)
            self.help_cache[key] = (r.returncode, r.stdout + r.stderr)
        return self.help_cache[key]

    def subcommands(self):
        code, text = self.help_text([self.cli])
        sub = set()
        in_sub = False
        for line in text.splitlines():
            if line.strip().lower().startswith("subcommands"):
                in_sub = True
                continue
            if in_sub:
                m = re.match(r"^\s+([a-z0-9]+)\s", line)
                if m:
                    sub.add(m.group(1))
        return sub

    def check_options(self, where, sub, opts):
        code, text = self.help_text([self.cli, sub])
        if code != 0:
            self.fail(where, f"`rbcvr {sub}` is no subcommand ({text.strip().splitlines()[-1:]})")
            return
        for o in opts:
            if not re.search(r"(^|[\s,])" + re.escape(o) + r"(?![a-z0-9-])", text):
                self.fail(where, f"`rbcvr {sub}` has no option {o}")

    def check_rbcvr(self, where, words, line):
        self.checked += 1
        if len(words) < 2:
            return
        if is_synopsis(words):
            self.check_options(where, words[1], long_options(words[2:]))
            return
        env = dict(os.environ, RBCVR_PARSE_ONLY="1")
        r = subprocess.run([self.cli] + words[1:], capture_output=True, text=True, cwd=self.source, env=env)
        if r.returncode != 0:
            self.fail(where, f"`{line.strip()}` does not parse: {(r.stderr or r.stdout).strip()}")

    def build_targets(self):
        if self.targets is None:
            self.targets = set()
            if self.build:
                r = subprocess.run(["cmake", "--build", self.build, "--target", "help"],
                                   capture_output=True, text=True)
                for line in r.stdout.splitlines():
                    m = re.match(r"^\.\.\. (\S+)", line)
                    if m:
                        self.targets.add(m.group(1))
        return self.targets

    def check_target(self, where, name):
        targets = self.build_targets()
        if targets and name not in targets:
            self.fail(where, f"no build target {name}")

    def check_script(self, where, path, args):
        self.checked += 1
        full = os.path.join(self.source, path)
        if not os.path.isfile(full):
            self.fail(where, f"no file {path}")
            return
        if path.endswith(".py") and args is not None:
            code, text = self.help_text(["/usr/bin/python3", full])
            for o in long_options(args):
                if o not in text:
                    self.fail(where, f"{path} has no option {o}")

    def check_segment(self, where, seg, line):
        seg = strip_wrappers(seg)
        if not seg:
            return
        head = seg[0]
        if os.path.basename(head) == "rbcvr":
            self.check_rbcvr(where, ["rbcvr"] + seg[1:], line)
        elif head in ("bash", "sh") and len(seg) > 1:
            self.check_script(where, seg[1], None)
        elif head in ("python3", "/usr/bin/python3") and len(seg) > 1 and seg[1].endswith(".py"):
            self.check_script(where, seg[1], seg[2:])
        elif head == "sbatch":
            files = [w for w in seg[1:] if not w.startswith("-")]
            if files:
                self.check_script(where, files[0], None)
        elif (head.startswith("scripts/") or head.startswith("./scripts/")) and not head.endswith("/"):
            self.check_script(where, head.lstrip("./"), seg[1:])
        elif head == "cmake" and "--target" in seg:
            self.checked += 1
            for t in seg[seg.index("--target") + 1:]:
                if t.startswith("-"):
                    break
                self.check_target(where, t)
        elif re.match(r"^(\./)?build[-\w]*/tests/", head):
            self.checked += 1
            for name in expand_braces(os.path.basename(head)):
                self.check_target(where, name)

    def check_file(self, path):
        rel = os.path.relpath(path, self.source)
        for start, block in fenced_blocks(path):
            variables = {}
            for n, text in logical_lines(block):
                where = f"{rel}:{n}"
                stripped = text.strip()
                if not stripped or stripped.startswith("#"):
                    continue
                m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*)=(\S*)$", stripped)
                if m:
                    variables[m.group(1)] = m.group(2)
                    continue
                for k, v in variables.items():
                    stripped = stripped.replace("${" + k + "}", v).replace("$" + k, v)
                if stripped.startswith("for ") or stripped.startswith("gtkwave"):
                    # for t in build-d/tests/rtl/test_rtl_{a,b}; do $t; done
                    m = re.search(r"in (\S+); do", stripped)
                    if m:
                        self.check_segment(where, [m.group(1)], stripped)
                    continue
                try:
                    tokens = shlex.split(stripped, comments=True)
                except ValueError:
                    continue
                for seg in segments(tokens):
                    self.check_segment(where, seg, stripped)
                    if seg and os.path.basename(strip_wrappers(seg)[0] if strip_wrappers(seg) else "") == "rbcvr":
                        self.runs.append((where, strip_wrappers(seg)))
        self.check_inline(path, rel)

    def check_inline(self, path, rel):
        subs = self.subcommands()
        in_fence = False
        with open(path, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                if line.startswith("```"):
                    in_fence = not in_fence
                    continue
                if in_fence:
                    continue
                for span in re.findall(r"`(rbcvr [^`]+)`", line):
                    words = span.split()
                    if len(words) < 2 or words[1] not in subs:
                        if len(words) >= 2 and re.match(r"^[a-z0-9]+$", words[1]) and words[1] not in ("tool",):
                            self.fail(f"{rel}:{n}", f"`{span}`: no subcommand {words[1]}")
                        continue
                    self.checked += 1
                    self.check_options(f"{rel}:{n}", words[1], long_options(words[2:]))


def expand_braces(name):
    m = re.match(r"^(.*)\{([^}]*)\}(.*)$", name)
    if not m:
        return [name]
    return [m.group(1) + alt + m.group(3) for alt in m.group(2).split(",")]


# The README walk-through's commands run for real, in order, in a scratch
# directory, except these, which are parsed only (the reason beside each).
EXPENSIVE = [
    (r" --repeat ", "times 30 frames"),
    (r"--backend hls-system", "the clocked system model on 256x256 rays: half a minute"),
    (r"--compare-ref", "the float reference on a NIfTI input: preprocessing twice"),
    (r"^rbcvr cosim out/ch2_vectors", "a whole ch2 frame through the board with an FST trace"),
    (r"^rbcvr area", "the Yosys flow: minutes cold (tests/area runs it)"),
    (r"^rbcvr (sweep|plan)", "a sweep over scenes: minutes (tests/test_sweep runs small ones)"),
    (r"--encoder interp-search", "the searching encoder on ch2: minutes"),
    (r"^rbcvr table1", "the Table 1 sweep: minutes (tests/test_table1 runs a small one)"),
]


def run_cheap(checker):
    """Run the README's documented lines that are cheap, in a scratch tree."""
    scratch = tempfile.mkdtemp(prefix="rbcvr_doc_")
    os.makedirs(os.path.join(scratch, "out"), exist_ok=True)
    os.symlink(os.path.join(checker.source, "tests"), os.path.join(scratch, "tests"))
    ran = 0
    try:
        for where, words in checker.runs:
            if not where.startswith("README.md:"):
                continue
            line = " ".join(["rbcvr"] + words[1:])
            if any(re.search(p, line) for p, _ in EXPENSIVE):
                continue
            r = subprocess.run([checker.cli] + words[1:], capture_output=True, text=True, cwd=scratch)
            ran += 1
            if r.returncode != 0:
                checker.fail(where, f"`{line}` exits {r.returncode}: {(r.stderr or r.stdout).strip()[-400:]}")
    finally:
        subprocess.run(["rm", "-rf", scratch])
    return ran


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--source", required=True)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--build", default="")
    ap.add_argument("--run", action="store_true", help="also run the cheap commands for real")
    ap.add_argument("files", nargs="*", help="Markdown files (default: README.md and docs/*.md)")
    a = ap.parse_args()
    checker = Checker(os.path.abspath(a.source), os.path.abspath(a.cli), a.build)
    files = a.files or [os.path.join(a.source, "README.md")] + sorted(glob.glob(os.path.join(a.source, "docs", "*.md")))
    for f in files:
        checker.check_file(f)
    ran = run_cheap(checker) if a.run else 0
    print(f"{checker.checked} documented commands checked in {len(files)} files, {ran} run for real")
    if checker.checked == 0:
        checker.fail("docs", "no command found: the extraction is broken")
    for f in checker.failures:
        print("FAIL " + f)
    return 1 if checker.failures else 0


if __name__ == "__main__":
    sys.exit(main())
