"""clingo as the oracle of the non-ground checker's tests (tests/nonground_clingo.rs).

Reads one JSON request per line, {"text": program, "args": [clingo options]}, and
answers one JSON line: {"ok": true, "universe": [every symbolic atom], "models":
[{"atoms": [...], "shown": [...], "cost": [...], "priority": [...]}], "truncated":
bool}, or {"ok": false, "error": message}. All models are enumerated with
--opt-mode=enum (so each carries its cost), at most MAX_MODELS of them.
"""
import json
import sys

import clingo

MAX_MODELS = 5000


def answer(req):
    msgs = []
    ctl = clingo.Control(["0", "--opt-mode=enum", *req.get("args", [])],
                         logger=lambda code, msg: msgs.append(msg))
    ctl.add("base", [], req["text"])
    ctl.ground([("base", [])])
    universe = [str(a.symbol) for a in ctl.symbolic_atoms]
    models = []
    truncated = False
    with ctl.solve(yield_=True) as h:
        for m in h:
            if len(models) >= MAX_MODELS:
                truncated = True
                break
            models.append({
                "atoms": [str(s) for s in m.symbols(atoms=True)],
                "shown": [str(s) for s in m.symbols(shown=True)],
                "cost": list(m.cost),
                "priority": list(m.priority),
            })
    return {"ok": True, "universe": universe, "models": models, "truncated": truncated}


for line in sys.stdin:
    req = json.loads(line)
    try:
        out = answer(req)
    except Exception as e:  # clingo's errors (syntax, grounding) are answers too
        out = {"ok": False, "error": str(e)}
    sys.stdout.write(json.dumps(out) + "\n")
    sys.stdout.flush()
