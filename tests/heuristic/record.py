#!/usr/bin/env python3
"""Records clingo 5.8.3's behaviour on the domain heuristic cases of tests/heuristic/cases.txt.

    python3 tests/heuristic/record.py [CLINGO_MAIN]

CLINGO_MAIN is a script that runs clingo's real main (program name `clingo`, clingo's
exit codes), by default $ASPIRE_SHARED/conformance/clingo_main.py with ASPIRE_SHARED
defaulting to ../shared beside the repository. Each case runs from the repository's
root; tests/heuristic/clingo.json holds per case its arguments, clingo's exit code, its
warnings (the `*** Warn` lines of standard error), its first model and, for `models`
cases, every model (each a sorted list of atoms; the list sorted). The test
crates/cli/tests/heuristic.rs compares aspire with it.
"""

import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def cases(path):
    for line in open(path, encoding="utf-8"):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        name, mode, args = (part.strip() for part in line.split("|", 2))
        yield name, mode, args.split()


def models(stdout):
    """The models of clingo's text output, in order, each a sorted list of atoms."""
    out, lines = [], stdout.splitlines()
    for i, line in enumerate(lines):
        if line.startswith("Answer:") and i + 1 < len(lines):
            out.append(sorted(lines[i + 1].split()))
    return out


def main():
    shared = os.environ.get("ASPIRE_SHARED", os.path.join(ROOT, "..", "shared"))
    main_py = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        shared, "conformance", "clingo_main.py")
    records = []
    for name, mode, args in cases(os.path.join(ROOT, "tests", "heuristic", "cases.txt")):
        p = subprocess.run([sys.executable, main_py] + args, cwd=ROOT,
                           stdin=subprocess.DEVNULL, capture_output=True, text=True,
                           timeout=120)
        found = models(p.stdout)
        record = {
            "name": name,
            "compare": mode,
            "args": args,
            "code": p.returncode,
            "warnings": [l for l in p.stderr.splitlines() if l.startswith("*** Warn")],
            "first": found[0] if found else None,
        }
        if mode == "models":
            record["models"] = sorted(found)
        records.append(record)
    path = os.path.join(ROOT, "tests", "heuristic", "clingo.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(records, f, indent=1)
        f.write("\n")
    print(f"{len(records)} cases recorded in {path}")


if __name__ == "__main__":
    main()
