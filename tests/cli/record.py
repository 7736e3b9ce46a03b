#!/usr/bin/env python3
"""Records clingo 5.8.3's behaviour on the invocations of tests/cli/cases.txt.

    python3 tests/cli/record.py [CLINGO_MAIN]
    ASPIRE_RECORD_ONLY=output/threads python3 tests/cli/record.py

With ASPIRE_RECORD_ONLY=PREFIX only the cases whose name starts with PREFIX are run
again; the others keep their record from clingo.json.

CLINGO_MAIN is a script that runs clingo's real main (program name `clingo`, clingo's
exit codes), by default $ASPIRE_SHARED/conformance/clingo_main.py with ASPIRE_SHARED
defaulting to ../shared beside the repository. Each case runs from the repository's
root with an empty standard input (or the file after `<`); `@term=S` sends SIGTERM
after S seconds. The output, tests/cli/clingo.json, holds per case its arguments, what
clingo printed on standard output and standard error, and its exit code; the test
crates/cli/tests/clingo.rs compares aspire with it. For `text-program` cases the record
is clingo's `--outf=2 0 --opt-mode=enum` on the program files (all answer sets with
their costs), which the test compares with aspire's answer sets of aspire's `--text`.
"""

import json
import os
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def cases(path):
    for line in open(path, encoding="utf-8"):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        name, mode, args = (part.strip() for part in line.split("|", 2))
        yield name, mode, args.split()


def run(main, mode, args):
    stdin, term, argv = None, None, []
    for a in args:
        if a.startswith("<"):
            stdin = a[1:]
        elif a.startswith("@term="):
            term = float(a[len("@term="):])
        else:
            argv.append(a)
    if mode == "text-program":
        files = [a for a in argv if not a.startswith("-")]
        argv = ["--outf=2", "0", "--opt-mode=enum"] + files
    inp = open(os.path.join(ROOT, stdin), "rb") if stdin else subprocess.DEVNULL
    p = subprocess.Popen(
        [sys.executable, main] + argv,
        cwd=ROOT,
        stdin=inp,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    if term is not None:
        time.sleep(term)
        p.send_signal(signal.SIGTERM)
    try:
        out, err = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
    return {
        "code": p.returncode,
        "stdout": out.decode("utf-8", "replace"),
        "stderr": err.decode("utf-8", "replace"),
    }


def main():
    shared = os.environ.get("ASPIRE_SHARED", os.path.join(ROOT, "..", "shared"))
    clingo_main = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
        shared, "conformance", "clingo_main.py"
    )
    if not os.path.isfile(clingo_main):
        sys.exit(f"no clingo main at {clingo_main} (give its path or set ASPIRE_SHARED)")
    path = os.path.join(ROOT, "tests", "cli", "clingo.json")
    only = os.environ.get("ASPIRE_RECORD_ONLY")
    old = {}
    if only is not None:
        with open(path, encoding="utf-8") as f:
            old = {r["name"]: r for r in json.load(f)}
    records = []
    for name, mode, args in cases(os.path.join(ROOT, "tests", "cli", "cases.txt")):
        kept = old.get(name)
        if only is not None and not name.startswith(only) and kept and kept["args"] == args:
            records.append({**kept, "compare": mode})
            continue
        r = run(clingo_main, mode, args)
        records.append({"name": name, "compare": mode, "args": args, **r})
        print(f"{name}: exit {r['code']}", file=sys.stderr)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(records, f, indent=1, ensure_ascii=False)
        f.write("\n")
    print(f"{len(records)} cases recorded", file=sys.stderr)


if __name__ == "__main__":
    main()
