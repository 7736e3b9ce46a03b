#!/usr/bin/env python3
"""Run aspire and clingo side by side on the real-world instances.

    python3 benches/realworld/run.py [--solver target/release/aspire] [--timeout 60]
                                     [--filter REGEX] [--category CAT[,CAT]] [--verify]
                                     [--cache DIR] [--csv FILE] [--only clingo|solver]

The files come from the cache that `prepare.py` fills (nothing is downloaded here).
For every instance, clingo runs first and aspire right after it, with the same
options and files, each with the time limit:

- clingo: `python3 /work/shared/conformance/clingo_main.py` (clingo's real main, from
  the clingo Python module; `python3 -m clingo` if that file is absent); its time is
  the `CPU Time` clingo reports itself, which leaves out the start-up of the Python
  interpreter that a native clingo binary does not pay;
- aspire: its process time (user + system) as the kernel reports it.

The answers must agree: the status (SATISFIABLE / UNSATISFIABLE / OPTIMUM FOUND), the
optimum cost vector, the number of models when all are enumerated (`-n 0`), the
number of optimal models under `--opt-mode=optN`, the consequences under
`--enum-mode=brave|cautious`.  With `--verify`, aspire's last printed model of a
single-shot program is also checked with the clingo API to be (the projection of) an
answer set of the program with the claimed cost.

Ratio = aspire / clingo (below 1: aspire is faster), both floored at `--floor`
seconds.  Per category the geometric mean is printed twice: over the instances that
both answered (`geo`), and with every aspire time-out counted at the time limit
(`geo+to`).  Instances on which clingo itself times out are left out of both.

Exit status: 0 if no answer disagreed, 1 otherwise (time-outs are not failures).
"""
import argparse
import csv
import json
import math
import os
import re
import resource
import signal
import subprocess
import sys
import tempfile
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import prepare  # noqa: E402

# Counters of aspire's `--stats` summary that the CSV keeps (with --solver-args=--stats):
# deterministic evidence of what a change did, beside the times.
STATS = {"Choices": "choices", "Conflicts": "conflicts", "UFS sets": "ufs_sets",
         "Loop nogoods": "loop_nogoods", "Minimality tests": "minimality_tests",
         "Cores": "cores", "Opt calls": "opt_calls", "BB finishes": "bb_finishes"}
STATUS = {"OPTIMUM FOUND": "OPTIMUM", "UNSATISFIABLE": "UNSAT", "SATISFIABLE": "SAT",
          "UNKNOWN": "UNKNOWN", "INTERRUPTED": "UNKNOWN"}


def run_process(cmd, timeout):
    """Runs `cmd` with a limit of `timeout` seconds of process time (the kernel's
    RLIMIT_CPU, so that a busy machine does not shorten the limit; a wall-clock
    watchdog of ten times the limit stops a process that waits instead of computing).
    Returns stdout, stderr, rc, process time (user+sys), wall, timed_out."""
    out = tempfile.TemporaryFile()
    err = tempfile.TemporaryFile()
    limit = max(1, int(math.ceil(timeout)))

    def cpu_limit():
        resource.setrlimit(resource.RLIMIT_CPU, (limit, limit + 5))

    t0 = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=out, stderr=err, start_new_session=True,
                         preexec_fn=cpu_limit)
    timed_out = [False]

    def kill():
        timed_out[0] = True
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    timer = threading.Timer(10 * timeout, kill)
    timer.start()
    try:
        _, status, ru = os.wait4(p.pid, 0)
    finally:
        timer.cancel()
    wall = time.perf_counter() - t0
    out.seek(0)
    err.seek(0)
    cpu = ru.ru_utime + ru.ru_stime
    rc = os.waitstatus_to_exitcode(status)
    stdout = out.read().decode(errors="replace")
    # clingo catches SIGXCPU and ends as interrupted (UNKNOWN / INTERRUPTED, exit code
    # 1 added to the result's), a little below the limit; aspire is killed by it.
    interrupted = re.search(r"^(UNKNOWN|INTERRUPTED)$|^INTERRUPTED\s*:\s*1", stdout,
                            re.M) is not None or rc in (1, 11, 21, 31)
    if rc in (-signal.SIGXCPU, -signal.SIGKILL) or cpu >= limit or interrupted:
        timed_out[0] = True
    res = dict(stdout=stdout, stderr=err.read().decode(errors="replace"),
               rc=rc, cpu=cpu, wall=wall, timed_out=timed_out[0])
    out.close()
    err.close()
    return res


def parse_output(text):
    """The result of clingo-style output: status, models, optimum, optimal count, the
    last answer, clingo's own CPU time."""
    status = models = optimal = optimum = last = cpu = None
    more = False
    stats = {}
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i].rstrip()
        if line.startswith("Answer:"):
            last = sorted(lines[i + 1].split()) if i + 1 < len(lines) else []
            i += 2
            continue
        if line.startswith("Optimization:"):
            optimum = [int(x) for x in line.split(":", 1)[1].split()]
        elif line in STATUS:
            status = STATUS[line]
        else:
            m = re.match(r"^\s*([A-Za-z][A-Za-z \-]*?)\s*:\s*(\S+)(.*)$", line)
            if m:
                key, val = m.group(1).strip(), m.group(2)
                if key == "Models":
                    more = val.endswith("+")
                    models = int(val.rstrip("+"))
                elif key == "Optimal":
                    optimal = int(val)
                elif key == "CPU Time":
                    cpu = float(val.rstrip("s"))
                elif key in STATS and val.isdigit():
                    stats.setdefault(STATS[key], int(val))
        i += 1
    return dict(status=status, models=models, more=more, optimal=optimal, optimum=optimum,
                last=last, cpu=cpu, stats=stats)


def instances(data, cache, pattern=None, category=None):
    out = []
    for fam in data["families"]:
        for inst in fam["instances"]:
            cat = inst.get("category", fam["category"])
            if pattern and not re.search(pattern, inst["name"]):
                continue
            if category and cat not in category.split(","):
                continue
            refs = prepare.instance_refs(data, fam, inst)
            files = [prepare.resolve(cache, data, r, fam["source"]) for r in refs]
            args = list(fam.get("args", [])) + list(inst.get("args", []))
            out.append(dict(name=inst["name"], family=fam["family"], category=cat,
                            files=files, args=args, multishot=fam.get("multishot", False),
                            expect=inst.get("expect")))
    return out


def agree(inst, c, s):
    """Whether aspire's answer `s` agrees with clingo's `c`. Returns (ok, message)."""
    if s["status"] is None:
        return False, "no result line"
    if s["status"] != c["status"]:
        return False, "status %s, clingo %s" % (s["status"], c["status"])
    args = inst["args"]
    if c["status"] == "OPTIMUM" and s["optimum"] != c["optimum"]:
        return False, "optimum %s, clingo %s" % (s["optimum"], c["optimum"])
    enum_all = any(a in ("-n0", "0") for a in args) or "-n 0" in " ".join(args) or \
        "--models=0" in args
    if any(a.startswith("--enum-mode=") and a.split("=")[1] in ("brave", "cautious")
           for a in args):
        if s["last"] != c["last"]:
            return False, "consequences differ"
    elif "--opt-mode=optN" in args:
        if s["optimal"] != c["optimal"]:
            return False, "optimal models %s, clingo %s" % (s["optimal"], c["optimal"])
    elif enum_all and c["status"] != "UNSAT" and (s["models"], s["more"]) != (c["models"], c["more"]):
        return False, "models %s, clingo %s" % (s["models"], c["models"])
    return True, ""


_SHOW = re.compile(r"^\s*#show\s+(-?)([a-z_][A-Za-z0-9_']*)\s*/\s*(\d+)\s*\.", re.M)


def verify_model(inst, s):
    """Is aspire's last model the projection of an answer set with the claimed cost?"""
    import clingo
    if inst["multishot"] or s["status"] not in ("SAT", "OPTIMUM") or s["last"] is None:
        return None, ""
    if any(a.startswith("--enum-mode=") for a in inst["args"]):
        return None, ""
    shows = set()
    plain_show = False
    # The #show directives of included files count too (asprilo keeps its output in one).
    todo, seen = list(inst["files"]), set()
    while todo:
        f = todo.pop(0)
        if f in seen or not os.path.isfile(f):
            continue
        seen.add(f)
        with open(f, errors="replace") as fh:
            text = fh.read()
        todo += [os.path.join(os.path.dirname(f), m.group(1))
                 for m in re.finditer(r'^\s*#include\s+"([^"]+)"\s*\.', text, re.M)]
        shows |= {(m.group(2), int(m.group(3)), m.group(1) != "-") for m in _SHOW.finditer(text)}
        if re.search(r"^\s*#show\s*[^./]*:", text, re.M) or re.search(r"^\s*#show\s+[^a-z-]", text, re.M):
            plain_show = True
    if plain_show:
        return None, ""
    consts = []
    a = inst["args"]
    for i, x in enumerate(a):
        if x == "-c" and i + 1 < len(a):
            consts += ["-c", a[i + 1]]
        elif x.startswith("--const="):
            consts.append(x)
    ctl = clingo.Control(["--opt-mode=opt", "-Wnone"] + consts)
    for f in inst["files"]:
        ctl.load(f)
    ctl.ground([("base", [])])
    try:
        model = set(clingo.parse_term(x) for x in s["last"])
    except RuntimeError as ex:
        return False, "cannot parse model: %s" % ex
    known = {}
    for sa in ctl.symbolic_atoms:
        sym = sa.symbol
        if not shows or (sym.type == clingo.SymbolType.Function and
                         (sym.name, len(sym.arguments), sym.positive) in shows):
            known[sym] = sa.literal
    missing = [x for x in model if x not in known]
    if missing:
        return False, "model atom %s is not in the ground program" % missing[0]
    cost = [None]

    def on_model(m):
        cost[0] = list(m.cost)
    res = ctl.solve(assumptions=[(x, x in model) for x in known], on_model=on_model)
    if not res.satisfiable:
        return False, "printed model is not (the projection of) an answer set"
    if s["optimum"] is not None and cost[0] != s["optimum"]:
        return False, "printed model has cost %s, claimed %s" % (cost[0], s["optimum"])
    return True, "verified"


def geomean(xs):
    xs = [x for x in xs if x is not None and x > 0]
    return math.exp(sum(math.log(x) for x in xs) / len(xs)) if xs else None


def fmt(x, nd=2):
    return "-" if x is None else ("%%.%df" % nd) % x


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--solver", default=os.path.join(ROOT, "target", "release", "aspire"))
    ap.add_argument("--timeout", type=float, default=60)
    ap.add_argument("--filter")
    ap.add_argument("--category", help="a category, or several separated by commas")
    ap.add_argument("--cache", default=prepare.default_cache())
    ap.add_argument("--floor", type=float, default=0.01)
    ap.add_argument("--verify", action="store_true")
    ap.add_argument("--only", choices=["clingo", "solver"],
                    help="run one side only (calibration, or a quick look at aspire)")
    ap.add_argument("--csv")
    ap.add_argument("--list", help="another instance list (default: instances.json)")
    ap.add_argument("--solver-args", default="", help="extra options for aspire only")
    args = ap.parse_args()
    data = prepare.load_list(args.list)
    chosen = instances(data, args.cache, args.filter, args.category)
    missing = [i["name"] for i in chosen if not all(os.path.exists(f) for f in i["files"])]
    if missing:
        sys.exit("files of %d instances are not in the cache %s (run prepare.py): %s" % (
            len(missing), args.cache, ", ".join(missing[:5])))
    clingo = prepare.clingo_cmd()
    solver = args.solver.split() + args.solver_args.split()
    print("aspire: %s   clingo: %s   timeout %.0f s   %d instances   load %s" % (
        " ".join(solver), " ".join(clingo), args.timeout, len(chosen),
        " ".join("%.1f" % x for x in os.getloadavg())))
    print("%-34s %-11s %-8s %8s %8s %7s  %s" % ("instance", "category", "status", "clingo_s",
                                                "aspire_s", "ratio", "check"))
    rows = []
    wrong = 0
    for inst in chosen:
        c = s = None
        crun = srun = None
        if args.only != "solver":
            crun = run_process(clingo + inst["args"] + inst["files"], args.timeout)
            c = parse_output(crun["stdout"])
        if args.only != "clingo":
            srun = run_process(solver + inst["args"] + inst["files"], args.timeout)
            s = parse_output(srun["stdout"])
        ctime = None if crun is None or crun["timed_out"] else c["cpu"]
        stime = None if srun is None or srun["timed_out"] else srun["cpu"]
        ok, msg = None, ""
        if crun is not None and crun["timed_out"]:
            msg = "clingo time-out"
        elif srun is not None and srun["timed_out"]:
            msg = "TIME-OUT"
        elif c is not None and s is not None:
            ok, msg = agree(inst, c, s)
        elif s is not None and inst.get("expect"):
            ex = inst["expect"]
            ok = s["status"] == ex["status"] and (
                "optimum" not in ex or s["optimum"] == ex["optimum"])
            msg = "" if ok else "differs from the recorded answer %s" % ex
        if ok and args.verify:
            vok, vmsg = verify_model(inst, s)
            if vok is False:
                ok, msg = False, "verify: " + vmsg
            elif vok:
                msg = vmsg
        if ok is False:
            wrong += 1
            tail = (srun["stdout"][-600:] + srun["stderr"][-600:]) if srun else ""
            msg += "\n    " + "\n    ".join(tail.splitlines())
        ratio = None
        if ctime is not None and stime is not None and ok:
            ratio = max(stime, args.floor) / max(ctime, args.floor)
        status = (s or c or {}).get("status") or "ERROR"
        if srun is not None and srun["timed_out"]:
            status = "TIMEOUT"
        print("%-34s %-11s %-8s %8s %8s %7s  %s" % (
            inst["name"], inst["category"], status, fmt(ctime), fmt(stime), fmt(ratio),
            ("ok " if ok else "") + msg), flush=True)
        rows.append(dict(name=inst["name"], family=inst["family"], category=inst["category"],
                         status=status, ok=ok, clingo_s=ctime, aspire_s=stime, ratio=ratio,
                         clingo_timeout=bool(crun and crun["timed_out"]),
                         aspire_timeout=bool(srun and srun["timed_out"]),
                         clingo_status=c["status"] if c else None,
                         clingo_optimum=c["optimum"] if c else None,
                         **{k: (s or {}).get("stats", {}).get(k) for k in STATS.values()}))
    if args.only is None:
        print("\n%-12s %4s %8s %8s %4s" % ("category", "n", "geo", "geo+to", "t/o"))
        cats = sorted(set(r["category"] for r in rows))
        for cat in cats + ["ALL"]:
            rs = [r for r in rows if (cat == "ALL" or r["category"] == cat)
                  and not r["clingo_timeout"]]
            answered = [r["ratio"] for r in rs if r["ratio"] is not None]
            tos = [r for r in rs if r["aspire_timeout"]]
            with_to = answered + [args.timeout / max(r["clingo_s"], args.floor) for r in tos]
            print("%-12s %4d %8s %8s %4d" % (cat, len(rs), fmt(geomean(answered), 3),
                                             fmt(geomean(with_to), 3), len(tos)))
        print("wrong answers: %d" % wrong)
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["name"])
            w.writeheader()
            for r in rows:
                w.writerow(r)
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
