"""clingo's side of the large differential (tests/tests/clingo_diff.rs), in batches.

Reads one JSON request per line, {"programs": [{"text": ..., "modes": [...]}, ...]},
and answers one JSON line, {"results": [{mode: result, ...}, ...]}, one entry per
program in order. A mode is one run of clingo's own command line (`clingo_main`, as
the clingo binary runs it, in this process, with JSON output), on the program:

    enum      2001 --opt-mode=ignore
    brave     0 --enum-mode=brave --opt-mode=ignore
    cautious  0 --enum-mode=cautious --opt-mode=ignore
    project   2001 --project --opt-mode=ignore
    optN      2001 --opt-mode=optN

each with `--eq=0 -Wnone --outf=2` (`--eq=0`: clasp's equivalence preprocessing loses
answer sets of some disjunctive programs, see tests/regressions/README.md). The command
line, not the Python API, is the reference: they differ in what a consequence shows
under `#project`. A result is {"models": [[printed symbols, sorted], ...] in the order
printed, "costs": [[...], ...], "truncated": bool} (truncated: 2001 models printed) or
{"error": message}. Many programs per request keep the cost of starting Python out of
the measurement.
"""
import json
import os
import sys
import tempfile

import clingo
from clingo.application import clingo_main

LIMIT = 2001

ARGS = {
    "enum": [str(LIMIT), "--opt-mode=ignore"],
    "brave": ["0", "--enum-mode=brave", "--opt-mode=ignore"],
    "cautious": ["0", "--enum-mode=cautious", "--opt-mode=ignore"],
    "project": [str(LIMIT), "--project", "--opt-mode=ignore"],
    "optN": [str(LIMIT), "--opt-mode=optN"],
}


class _Clingo:
    program_name = "clingo"

    def __init__(self):
        self.version = clingo.__version__


def cli(path, args):
    """Runs clingo's main on `path`; its exit code and standard output."""
    with tempfile.TemporaryFile("w+") as out:
        sys.stdout.flush()
        saved = os.dup(1)
        os.dup2(out.fileno(), 1)
        try:
            code = clingo_main(_Clingo(), [*args, "--eq=0", "-Wnone", "--outf=2", path])
        finally:
            sys.stdout.flush()
            os.dup2(saved, 1)
            os.close(saved)
        out.seek(0)
        return code, out.read()


def run(path, mode):
    code, text = cli(path, ARGS[mode])
    try:
        j = json.loads(text)
    except ValueError:
        return {"error": "exit %d: %s" % (code, text[-300:])}
    if j.get("Result") == "UNKNOWN" or code in (1, 65, 128):
        return {"error": "exit %d: %s" % (code, j.get("Result"))}
    witnesses = [w for call in j.get("Call", []) for w in call.get("Witnesses", [])]
    return {
        "models": [sorted(w.get("Value", [])) for w in witnesses],
        "costs": [w.get("Costs", []) for w in witnesses],
        "truncated": mode in ("enum", "project", "optN") and len(witnesses) >= LIMIT,
    }


def program(p):
    with tempfile.NamedTemporaryFile("w", suffix=".lp", delete=False) as f:
        f.write(p["text"])
        path = f.name
    try:
        return {mode: run(path, mode) for mode in p["modes"]}
    finally:
        os.unlink(path)


for line in sys.stdin:
    req = json.loads(line)
    sys.stdout.write(json.dumps({"results": [program(p) for p in req["programs"]]}) + "\n")
    sys.stdout.flush()
