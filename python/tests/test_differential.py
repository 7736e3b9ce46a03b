"""The same scripts under ``import clingo`` and ``import aspire as clingo`` print the
same output. clingo is the oracle only: without its Python module the tests skip
with the reason. Scripts print what does not depend on an engine's enumeration order
(models sorted, symbols sorted), as a script comparing two engines must."""

import importlib.util
import subprocess
import sys
import textwrap

import pytest

SCRIPTS = {
    "enumerate": """
        ctl = clingo.Control(["0"])
        ctl.add("base", [], "{ a ; b ; c }. :- a, b. d :- c, not a.")
        ctl.ground([("base", [])])
        out = []
        r = ctl.solve(on_model=lambda m: out.append(" ".join(sorted(map(str, m.symbols(shown=True))))))
        print(sorted(out), r, r.exhausted)
    """,
    "queens": """
        ctl = clingo.Control(["0"])
        ctl.add("base", [], '''
            #const n = 6.
            q(1..n, 1..n) :- false.
            { q(R, C) : C = 1..n } = 1 :- R = 1..n.
            :- q(R, C), q(R2, C), R < R2.
            :- q(R, C), q(R2, C2), R < R2, R2 - R = |C2 - C|.
            #show q/2.
        ''')
        ctl.ground()
        out = []
        ctl.solve(on_model=lambda m: out.append(sorted(m.symbols(shown=True))))
        print(len(out))
        for m in sorted(out):
            print(" ".join(map(str, m)))
    """,
    "optimise": """
        ctl = clingo.Control(["--opt-mode=optN"])
        ctl.add("base", [], '''
            item(1..5). w(1,4). w(2,3). w(3,2). w(4,5). w(5,1).
            { in(I) : item(I) }.
            :- #sum { W,I : in(I), w(I,W) } > 7.
            #maximize { W,I : in(I), w(I,W) }.
            #minimize { 1,I : in(I) }.
        ''')
        ctl.ground()
        best = []
        def on_model(m):
            if m.optimality_proven:
                best.append((m.cost, sorted(map(str, m.symbols(shown=True)))))
        r = ctl.solve(on_model=on_model)
        print(r, sorted(best))
    """,
    "incremental": """
        ctl = clingo.Control()
        ctl.add("base", [], "at(0, a). edge(a,b). edge(b,c). edge(c,d). edge(b,d).")
        ctl.add("step", ["t"], '''
            1 { go(t, Y) : edge(X, Y), at(t - 1, X) } 1.
            at(t, Y) :- go(t, Y).
            #external goal(t).
            :- goal(t), not at(t, d).
            #show go/2.
        ''')
        ctl.ground([("base", [])])
        t = 0
        while True:
            t += 1
            ctl.ground([("step", [clingo.Number(t)])])
            if t > 1:
                ctl.release_external(clingo.Function("goal", [clingo.Number(t - 1)]))
            ctl.assign_external(clingo.Function("goal", [clingo.Number(t)]), True)
            ctl.configuration.solve.models = 0
            plans = []
            r = ctl.solve(on_model=lambda m: plans.append(sorted(map(str, m.symbols(shown=True)))))
            if r.satisfiable:
                print(t, sorted(plans))
                break
        go = clingo.Function("go", [clingo.Number(1), clingo.Function("b")])
        r = ctl.solve(assumptions=[(go, False)])
        print("without go(1,b):", r)
    """,
    "yield": """
        ctl = clingo.Control(["0"])
        ctl.add("base", [], "p(1..3). { q(X) : p(X) } 2.")
        ctl.ground()
        seen = []
        with ctl.solve(yield_=True) as h:
            for m in h:
                seen.append(sorted(str(s) for s in m.symbols(atoms=True)))
            print(h.get(), len(seen))
        print(sorted(seen))
        with ctl.solve(yield_=True) as h:
            for m in h:
                print("first has", len(m.symbols(atoms=True)) >= 3)
                break
        print(ctl.solve())
    """,
    "symbolic_atoms": """
        ctl = clingo.Control()
        ctl.add("base", [], "f(1..3). { g(X) : f(X), X > 1 }. #external e(1). -f(4). h :- g(2).")
        ctl.ground()
        sa = ctl.symbolic_atoms
        print(sorted((str(a.symbol), a.is_fact, a.is_external) for a in sa))
        print(sorted(sa.signatures), len(sa))
        print(sorted(str(a.symbol) for a in sa.by_signature("g", 1)))
        print(clingo.Function("h") in sa, clingo.Function("zz") in sa)
    """,
    "backend": """
        ctl = clingo.Control(["0"])
        with ctl.backend() as b:
            atoms = {n: b.add_atom(clingo.Function(n)) for n in "abcd"}
            b.add_rule([atoms["a"], atoms["b"]], [], True)
            b.add_rule([atoms["c"]], [atoms["a"], -atoms["b"]])
            b.add_weight_rule([atoms["d"]], 2, [(atoms["a"], 1), (atoms["b"], 1), (atoms["c"], 1)])
        ctl.add("base", [], "e :- a. f :- d.")
        ctl.ground()
        out = []
        ctl.solve(on_model=lambda m: out.append(sorted(map(str, m.symbols(shown=True)))))
        print(sorted(out))
    """,
    "consequences": """
        for mode in ["brave", "cautious"]:
            ctl = clingo.Control(["--enum-mode=" + mode])
            ctl.add("base", [], "{ a ; b ; c }. :- a, b. d :- not a. x.")
            ctl.ground()
            last = []
            ctl.solve(on_model=lambda m: last.append(sorted(map(str, m.symbols(shown=True)))))
            print(mode, last[-1], ctl.configuration.solve.enum_mode)
    """,
    "symbols": """
        F, N, S = clingo.Function, clingo.Number, clingo.String
        syms = [F("b"), N(3), S("z"), F("a", [N(1)]), F("a", [N(1)], False), clingo.Infimum,
                clingo.Supremum, clingo.Tuple_([N(1), S("x")]), F("a"), N(-2),
                clingo.parse_term('f(1+1,"q",(a,))')]
        print([str(s) for s in sorted(syms)])
        print([repr(s) for s in sorted(syms)])
        print(sorted({s: str(s.type) for s in syms}.items()))
    """,
    "terms_and_str": """
        ctl = clingo.Control(["0"])
        ctl.add("base", [], "p(1). { q }. #show p/1. #show r(X) : q, X = 1..2.")
        ctl.ground()
        out = []
        ctl.solve(on_model=lambda m: out.append((sorted(str(m).split()),
                                                 sorted(map(str, m.symbols(terms=True))))))
        print(sorted(out))
    """,
}


def run(prelude, script):
    code = prelude + textwrap.dedent(script)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


@pytest.mark.skipif(importlib.util.find_spec("clingo") is None,
                    reason="the clingo Python module (the oracle) is not installed")
@pytest.mark.parametrize("name", sorted(SCRIPTS))
def test_same_output_as_clingo(name):
    expected = run("import clingo\n", SCRIPTS[name])
    got = run("import aspire as clingo\n", SCRIPTS[name])
    assert expected[0] == 0, expected[2]
    assert got[0] == 0, got[2]
    assert got[1] == expected[1]
