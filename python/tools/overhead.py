"""What the Python bindings cost: time per solve call and per model, for aspire and
(when installed) clingo's own module, from one run of each measurement.

    python3 python/tools/overhead.py [--calls N] [--models N]

Measured, per engine:
- a solve call of a one-fact program (the fixed cost of `Control.solve`);
- per model, enumerating `{ p(1..20) }` up to N models: without a callback (the
  search alone), with an empty `on_model`, with `on_model` reading
  `m.symbols(shown=True)`, and with `yield_=True` iteration;
the differences between the rows are what a model costs from Python. A measurement,
not a test: nothing here asserts a time.
"""

import argparse
import importlib
import time


def per_call(api, calls):
    ctl = api.Control()
    ctl.add("base", [], "a.")
    ctl.ground([("base", [])])
    ctl.solve()
    start = time.perf_counter()
    for _ in range(calls):
        ctl.solve()
    return (time.perf_counter() - start) / calls


def per_model(api, models, mode):
    ctl = api.Control([str(models)])
    ctl.add("base", [], "{ p(1..20) }.")
    ctl.ground([("base", [])])
    count = [0]

    def empty(m):
        count[0] += 1

    def reading(m):
        count[0] += len(m.symbols(shown=True))

    start = time.perf_counter()
    if mode == "no callback":
        ctl.solve()
    elif mode == "on_model":
        ctl.solve(on_model=empty)
    elif mode == "on_model + symbols":
        ctl.solve(on_model=reading)
    else:
        with ctl.solve(yield_=True) as handle:
            for m in handle:
                count[0] += 1
    return (time.perf_counter() - start) / models


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=2000)
    parser.add_argument("--models", type=int, default=20000)
    args = parser.parse_args()
    for name in ["aspire", "clingo"]:
        try:
            api = importlib.import_module(name)
        except ImportError:
            print(f"{name}: not installed")
            continue
        print(f"{name}: solve call of a one-fact program: {per_call(api, args.calls) * 1e6:.1f} us")
        for mode in ["no callback", "on_model", "on_model + symbols", "yield_"]:
            t = per_model(api, args.models, mode)
            print(f"{name}: per model, {mode}: {t * 1e6:.2f} us")


if __name__ == "__main__":
    main()
