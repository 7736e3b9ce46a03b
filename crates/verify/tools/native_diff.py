"""Differential check of the aspire binary against clingo on generated .lp programs.

Usage (from the repository root, after `cargo build --release -p aspire-cli` and
`cargo build --release -p aspire-verify --example lp_seed`, with CARGO_TARGET_DIR=T):

    python3 crates/verify/tools/native_diff.py N [cr] [T]

For seeds 0..N-1, `generate::lp` makes a program (with CR-rules when `cr` is given:
aspire gets the CR text, clingo its translation); clingo (`0 --opt-mode=optN --eq=0`)
and `aspire 0 --opt-mode=optN --outf=2 --verify` must report the same optimal models.
Programs with `#edge` are skipped (aspire's solver does not implement acyclicity yet;
`--verify` reports its models as not answer sets). Differences in the cost vector's
length only (clingo leaves out priority levels without ground elements) are counted
apart. The three-way test of tests/tests/differential.rs (`cargo test`) supersedes this
script.
"""
import json, os, subprocess, sys
import clingo
N = int(sys.argv[1]); CR = len(sys.argv) > 2 and sys.argv[2] == "cr"
T = sys.argv[3] if len(sys.argv) > 3 else os.environ.get("CARGO_TARGET_DIR", "target")
ASPIRE = os.path.join(T, "release", "aspire")
LP_SEED = os.path.join(T, "release", "examples", "lp_seed")
def clingo_models(text):
    ctl = clingo.Control(["0", "--opt-mode=optN", "--eq=0"], logger=lambda c, m: None)
    ctl.add("base", [], text); ctl.ground([("base", [])])
    out = set(); opt = None
    with ctl.solve(yield_=True) as h:
        for m in h:
            if m.cost and not m.optimality_proven: continue
            out.add((tuple(sorted(str(s) for s in m.symbols(shown=True))), tuple(m.cost)))
    return sorted(out)
def aspire_models(text):
    p = subprocess.run([ASPIRE, "0", "--opt-mode=optN", "--outf=2", "--verify"], input=text, capture_output=True, text=True, timeout=60)
    try: j = json.loads(p.stdout)
    except Exception: return ("error", p.returncode, p.stdout[-300:], p.stderr[-500:])
    ws = []
    for call in j.get("Call", []): ws += call.get("Witnesses", [])
    opt = j.get("Models", {}).get("Optimal")
    pairs = [(tuple(sorted(w.get("Value", []))), tuple(w.get("Costs", []))) for w in ws]
    if pairs and pairs[0][1]:
        best = min(c for _, c in pairs); pairs = [x for x in pairs if x[1] == best]
    return sorted(set(pairs))
bad = 0
for seed in range(N):
    args = [LP_SEED, str(seed)] + (["cr"] if CR else [])
    out = subprocess.run(args, capture_output=True, text=True).stdout
    if CR:
        aspire_text, clingo_text = out.split("% clingo translation:\n")
    else:
        aspire_text = clingo_text = out
    c = clingo_models(clingo_text); a = aspire_models(aspire_text)
    if "#edge" in aspire_text: continue
    def same(x, y):
        if not isinstance(y, list): return False
        lx = {len(cost) for _, cost in x}; ly = {len(cost) for _, cost in y}
        if lx == ly: return x == y
        return sorted(m for m, _ in x) == sorted(m for m, _ in y)
    levels_only = c != a and same(c, a)
    if levels_only: lv = globals().get('lv', 0) + 1; globals()['lv'] = lv
    if not same(c, a):
        bad += 1
        if bad <= 5:
            print("seed", seed, "\n" + aspire_text, "\nclingo:", c, "\naspire:", a, "\n")
print(N, "programs,", bad, "disagreements,", globals().get('lv', 0), "differ only in cost-vector levels")
