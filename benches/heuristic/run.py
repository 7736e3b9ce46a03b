#!/usr/bin/env python3
"""The domain heuristic on blocks world planning: aspire and clingo side by side.

    cargo build --release -p aspire-cli
    python3 benches/heuristic/run.py [--aspire target/release/aspire]
                                     [--clingo-main PATH] [--runs 5]

Each instance of this folder (blocks-*.lp, made by gen.py) is solved for one plan
(blocks.lp) without a heuristic, and with --heuristic=Domain and each heuristic file
(occurs_false.lp: actions decided false first; inertia.lp: goal regression with
conditions that switch). Every configuration runs --runs times; the table gives the
median of the time the solver reports (`Time :`, grounding and solving), the median
wall-clock time of the process, and the choices of the first run. clingo runs through
CLINGO_MAIN (clingo's own main; by default $ASPIRE_SHARED/conformance/clingo_main.py,
ASPIRE_SHARED defaulting to ../shared beside the repository); its wall-clock time
includes starting Python. Without clingo only aspire runs. A run is stopped after
--timeout seconds.
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
HEURISTICS = [("none", []), ("occurs_false", ["occurs_false.lp"]), ("inertia", ["inertia.lp"])]


def solve(cmd, files, timeout):
    start = time.perf_counter()
    try:
        p = subprocess.run(cmd + ["--stats", "-q"] + files, cwd=HERE, capture_output=True,
                           text=True, timeout=timeout)
        out = p.stdout
    except subprocess.TimeoutExpired:
        return "TIMEOUT", None, time.perf_counter() - start, None
    wall = time.perf_counter() - start
    status = next((l for l in out.splitlines()
                   if l in ("SATISFIABLE", "UNSATISFIABLE", "UNKNOWN")), "?")
    reported = re.search(r"^Time\s*:\s*([0-9.]+)s", out, re.M)
    choices = re.search(r"^Choices\s*:\s*(\d+)", out, re.M)
    return (status, float(reported.group(1)) if reported else None, wall,
            int(choices.group(1)) if choices else None)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--aspire", default=os.path.join(ROOT, "target", "release", "aspire"))
    shared = os.environ.get("ASPIRE_SHARED", os.path.join(ROOT, "..", "shared"))
    ap.add_argument("--clingo-main",
                    default=os.path.join(shared, "conformance", "clingo_main.py"))
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--timeout", type=float, default=120)
    a = ap.parse_args()
    solvers = [("aspire", [os.path.abspath(a.aspire)])]
    if os.path.exists(a.clingo_main):
        solvers.append(("clingo", [sys.executable, os.path.abspath(a.clingo_main)]))
    else:
        print(f"clingo's main not found at {a.clingo_main}: aspire only")
    instances = sorted(f for f in os.listdir(HERE) if re.match(r"blocks-.*\.lp$", f))
    print(f"{'instance':16} {'heuristic':13} {'solver':7} {'status':14} "
          f"{'Time (median)':>14} {'wall (median)':>14} {'choices':>9}")
    for inst in instances:
        for hname, hfiles in HEURISTICS:
            for sname, cmd in solvers:
                flags = ["--heuristic=Domain"] if hfiles else []
                runs = [solve(cmd + flags, ["blocks.lp", inst] + hfiles, a.timeout)
                        for _ in range(a.runs)]
                status = runs[0][0]
                reported = [r[1] for r in runs if r[1] is not None]
                med = f"{statistics.median(reported):.3f}s" if reported else "-"
                wall = f"{statistics.median(r[2] for r in runs):.3f}s"
                choices = runs[0][3] if runs[0][3] is not None else "-"
                print(f"{inst:16} {hname:13} {sname:7} {status:14} {med:>14} {wall:>14} "
                      f"{choices:>9}", flush=True)


if __name__ == "__main__":
    main()
