"""A clingo-style command line driven through the Python API, so that the benchmark
suite can run the module as it runs a solver binary:

    python3 python/tools/solve.py [-n N] [-q] [--opt-mode=M] [--enum-mode=M] FILE...
    python3 /work/shared/bench/compare.py --solver 'python3 python/tools/solve.py' ...

It loads the files into ``Control(arguments)``, grounds ``base``, solves with an
``on_model`` that prints each model as clingo does (``Answer: N``, the shown symbols,
``Optimization: …``), and prints the result and the ``Models``/``Optimal`` summary.
``ASPIRE_API=clingo`` runs clingo's own module instead (a check of this script).
A measurement tool, not a replacement for the ``aspire`` binary.
"""

import importlib
import os
import sys


def main(argv):
    api = importlib.import_module(os.environ.get("ASPIRE_API", "aspire"))
    files = [a for a in argv if not a.startswith("-") and not a.isdigit()]
    options = [a for a in argv if a not in files and a != "-q"]
    quiet = "-q" in argv
    # clingo's "-n 0" is two arguments; the number stays with the options.
    ctl = api.Control(options)
    for f in files:
        ctl.load(f)
    ctl.ground([("base", [])])
    out = sys.stdout
    state = {"cost": None, "optimal": 0}

    def on_model(m):
        if not quiet:
            out.write(f"Answer: {m.number}\n")
            out.write(" ".join(str(s) for s in m.symbols(shown=True)) + "\n")
        if m.cost:
            state["cost"] = m.cost
            out.write("Optimization: " + " ".join(str(c) for c in m.cost) + "\n")
        if m.optimality_proven:
            state["optimal"] += 1

    result = ctl.solve(on_model=on_model)
    if result.unsatisfiable:
        out.write("UNSATISFIABLE\n")
    elif result.unknown:
        out.write("UNKNOWN\n")
    elif state["cost"] is not None and result.exhausted:
        out.write("OPTIMUM FOUND\n")
    else:
        out.write("SATISFIABLE\n")
    models = ctl.statistics["summary"]["models"]
    out.write(f"\nModels       : {int(models['enumerated'])}{'' if result.exhausted else '+'}\n")
    if "--opt-mode=optN" in options:
        out.write(f"  Optimal    : {state['optimal']}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
