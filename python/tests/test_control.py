"""Control: adding, grounding and solving, as clingo's documentation describes them."""

import pytest


def models(ctl, **kwargs):
    """The models of a solve call, each as its sorted shown symbols (strings)."""
    out = []
    ctl.solve(on_model=lambda m: out.append(sorted(str(s) for s in m.symbols(shown=True))),
              **kwargs)
    return sorted(out)


def test_add_ground_solve(clingo):
    ctl = clingo.Control(["0"])
    ctl.add("base", [], "{ a ; b }. :- a, b.")
    ctl.ground([("base", [])])
    assert models(ctl) == [[], ["a"], ["b"]]


def test_add_program_only_goes_to_base_and_ground_defaults_to_base(clingo):
    ctl = clingo.Control()
    ctl.add("p. q :- p.")
    ctl.ground()
    assert models(ctl) == [["p", "q"]]


def test_parts_with_parameters(clingo):
    ctl = clingo.Control()
    ctl.add("step", ["t", "u"], "p(t, u).")
    ctl.add("base", [], "b.")
    ctl.ground([("step", [clingo.Number(1), clingo.String("x")]),
                ("step", [clingo.Number(2), clingo.Function("y")])])
    assert models(ctl) == [['p(1,"x")', "p(2,y)"]]


def test_one_model_by_default_and_all_with_zero(clingo):
    ctl = clingo.Control()
    ctl.add("{ a ; b ; c }.")
    ctl.ground()
    assert len(models(ctl)) == 1
    ctl.configuration.solve.models = 0
    assert len(models(ctl)) == 8
    assert len(models(_control(clingo, ["-n", "3"]))) == 3
    assert len(models(_control(clingo, ["--models=2"]))) == 2


def _control(clingo, args):
    ctl = clingo.Control(args)
    ctl.add("{ a ; b ; c }.")
    ctl.ground()
    return ctl


def test_constants_from_arguments(clingo):
    ctl = clingo.Control(["-c", "n=3"])
    ctl.add("#const n = 1. p(1..n).")
    ctl.ground()
    assert models(ctl) == [["p(1)", "p(2)", "p(3)"]]
    assert ctl.get_const("n") == clingo.Number(3)


def test_on_model_returning_false_stops(clingo):
    ctl = _control(clingo, ["0"])
    seen = []
    r = ctl.solve(on_model=lambda m: seen.append(m.number) or False)
    assert seen == [1]
    assert r.satisfiable and not r.exhausted


def test_on_finish_and_the_result(clingo):
    ctl = _control(clingo, ["0"])
    finished = []
    r = ctl.solve(on_finish=finished.append)
    assert str(r) == "SAT" and r.satisfiable is True and r.unsatisfiable is False
    assert r.exhausted and not r.interrupted and not r.unknown
    assert len(finished) == 1 and str(finished[0]) == "SAT"
    ctl.add("u", [], ":- a. :- not a.")
    ctl.ground([("u", [])])
    r = ctl.solve()
    assert str(r) == "UNSAT" and r.unsatisfiable is True and r.satisfiable is False


def test_exceptions_in_on_model_propagate(clingo):
    ctl = _control(clingo, ["0"])

    def boom(m):
        raise ValueError("from the callback")

    with pytest.raises(ValueError, match="from the callback"):
        ctl.solve(on_model=boom)
    # The control still solves.
    assert len(models(ctl)) == 8


def test_model_accessors(clingo):
    ctl = clingo.Control(["0"])
    ctl.add("a. { b }. c :- b. #show a/0. #show b/0. #show t : c.")
    ctl.ground()
    seen = []

    def on_model(m):
        seen.append((
            sorted(map(str, m.symbols(atoms=True))),
            sorted(map(str, m.symbols(shown=True))),
            sorted(map(str, m.symbols(terms=True))),
            m.contains(clingo.Function("a")),
            m.contains(clingo.Function("b")),
            m.contains(clingo.Function("nope")),
            m.type == clingo.ModelType.StableModel, m.cost, m.optimality_proven,
        ))
        numbers.append(m.number)
    numbers = []
    ctl.solve(on_model=on_model)
    assert numbers == [1, 2]
    assert sorted(seen) == [
        (["a"], ["a"], [], True, False, False, True, [], False),
        (["a", "b", "c"], ["a", "b", "t"], ["t"], True, True, False, True, [], False),
    ]


def test_str_of_a_model_and_of_its_symbols(clingo):
    ctl = clingo.Control()
    ctl.add("p(1). q(\"s\").")
    ctl.ground()
    texts = []
    ctl.solve(on_model=lambda m: texts.append((str(m), str(m.symbols(shown=True)))))
    (text, seq), = texts
    assert sorted(text.split()) == ['p(1)', 'q("s")']
    assert seq in ('[p(1), q("s")]', '[q("s"), p(1)]')


def test_yield_handle_iterates_and_returns_the_result(clingo):
    ctl = _control(clingo, ["0"])
    got = []
    with ctl.solve(yield_=True) as handle:
        for m in handle:
            got.append(sorted(map(str, m.symbols(shown=True))))
        result = handle.get()
    assert len(got) == 8 and result.satisfiable and result.exhausted


def test_yield_handle_stops_early_and_the_control_solves_again(clingo):
    ctl = _control(clingo, ["0"])
    with ctl.solve(yield_=True) as handle:
        for m in handle:
            break
    assert len(models(ctl)) == 8
    with ctl.solve(yield_=True) as handle:
        first = handle.model()
        assert first is not None and first.number == 1
        handle.resume()
        second = handle.model()
        assert second.number == 2


def test_yield_handle_calls_on_model_too(clingo):
    ctl = _control(clingo, ["0"])
    seen = []
    with ctl.solve(yield_=True, on_model=lambda m: seen.append(m.number)) as handle:
        numbers = [m.number for m in handle]
    assert numbers == list(range(1, 9)) and seen == numbers


def test_assumptions(clingo):
    ctl = _control(clingo, ["0"])
    a = clingo.Function("a")
    assert all("a" in m for m in models(ctl, assumptions=[(a, True)]))
    assert len(models(ctl, assumptions=[(a, True)])) == 4
    assert len(models(ctl, assumptions=[(a, False), (clingo.Function("b"), False)])) == 2
    lit = ctl.symbolic_atoms[a].literal
    assert len(models(ctl, assumptions=[lit])) == 4
    assert len(models(ctl, assumptions=[-lit])) == 4
    # An atom that does not exist cannot be true, and is false anyway.
    assert str(ctl.solve(assumptions=[(clingo.Function("zz"), True)])) == "UNSAT"
    assert len(models(ctl, assumptions=[(clingo.Function("zz"), False)])) == 8
    # Assumptions hold for one call only.
    assert len(models(ctl)) == 8


def test_on_core_names_failed_assumptions(clingo):
    ctl = clingo.Control()
    ctl.add("base", [], "{ a; b; c }. :- a, b.")
    ctl.ground([("base", [])])
    lit = {n: ctl.symbolic_atoms[clingo.Function(n)].literal for n in "abc"}
    cores = []
    assumptions = [lit["c"], lit["a"], lit["b"]]
    assert ctl.solve(assumptions=assumptions, on_core=cores.append).unsatisfiable
    assert len(cores) == 1 and set(cores[0]) <= set(assumptions)
    # The core alone is unsatisfiable; a satisfiable call reports no core.
    assert ctl.solve(assumptions=cores[0]).unsatisfiable
    assert {lit["a"], lit["b"]} <= set(cores[0])
    assert ctl.solve(assumptions=[lit["c"]], on_core=cores.append).satisfiable
    assert len(cores) == 1


def test_core_of_a_yielding_call(clingo):
    ctl = clingo.Control()
    ctl.add("base", [], "{ a; b; c }. :- a, b.")
    ctl.ground([("base", [])])
    lit = {n: ctl.symbolic_atoms[clingo.Function(n)].literal for n in "abc"}
    cores = []
    assumptions = [lit["c"], lit["a"], lit["b"]]
    with ctl.solve(assumptions=assumptions, on_core=cores.append, yield_=True) as h:
        assert list(h) == []
        assert h.get().unsatisfiable
        core = set(h.core())
    # A core is a subset of the assumptions that is unsatisfiable (not always minimal).
    assert {lit["a"], lit["b"]} <= core <= set(assumptions)
    # As clingo, a yielding call leaves the core to `core()` and never calls `on_core`.
    assert cores == []
    with ctl.solve(assumptions=[lit["c"]], yield_=True) as h:
        assert h.get().satisfiable
        assert h.core() == []


def test_callbacks_after_the_search_in_clingos_order(clingo):
    ctl = clingo.Control(["0"])
    ctl.add("base", [], "{ a; b }. :- a, b.")
    ctl.ground([("base", [])])
    a = ctl.symbolic_atoms[clingo.Function("a")].literal
    b = ctl.symbolic_atoms[clingo.Function("b")].literal
    events = []
    ctl.solve(
        on_model=lambda m: events.append(("model", m.number)),
        on_finish=lambda r: events.append(("finish", str(r))),
        on_core=lambda c: events.append(("core", sorted(c))),
        on_last=lambda m: events.append(("last", m.number)),
    )
    assert events == [("model", 1), ("model", 2), ("model", 3), ("finish", "SAT"), ("last", 3)]
    events.clear()
    ctl.solve(
        assumptions=[a, b],
        on_finish=lambda r: events.append(("finish", str(r))),
        on_core=lambda c: events.append(("core", sorted(c))),
        on_last=lambda m: events.append(("last", m.number)),
    )
    assert events == [("finish", "UNSAT"), ("core", sorted([a, b]))]


def test_externals(clingo):
    ctl = clingo.Control(["0"])
    ctl.add("#external e(1..2). p(X) :- e(X).")
    ctl.ground()
    e1, e2 = clingo.Function("e", [clingo.Number(1)]), clingo.Function("e", [clingo.Number(2)])
    assert models(ctl) == [[]]
    ctl.assign_external(e1, True)
    assert models(ctl) == [["e(1)", "p(1)"]]
    ctl.assign_external(e2, None)
    assert models(ctl) == [["e(1)", "e(2)", "p(1)", "p(2)"], ["e(1)", "p(1)"]]
    ctl.assign_external(e2, False)
    ctl.release_external(e1)
    assert models(ctl) == [[]]
    assert not ctl.symbolic_atoms[e1].is_external
    assert ctl.symbolic_atoms[e2].is_external
    # A literal works as well as a symbol.
    ctl.assign_external(ctl.symbolic_atoms[e2].literal, True)
    assert models(ctl) == [["e(2)", "p(2)"]]
    # A symbol that is no atom is ignored.
    ctl.assign_external(clingo.Function("nope"), True)


def test_multi_shot_incremental(clingo):
    ctl = clingo.Control()
    ctl.add("base", [], "at(0, 0).")
    ctl.add("step", ["t"], """
        { move(t) }.
        at(t, P + 1) :- at(t - 1, P), move(t).
        at(t, P) :- at(t - 1, P), not move(t).
        #external query(t).
        :- query(t), not at(t, 3).
    """)
    ctl.ground([("base", [])])
    t = 0
    while True:
        t += 1
        ctl.ground([("step", [clingo.Number(t)])])
        if t > 1:
            ctl.release_external(clingo.Function("query", [clingo.Number(t - 1)]))
        ctl.assign_external(clingo.Function("query", [clingo.Number(t)]), True)
        if ctl.solve().satisfiable:
            break
    assert t == 3


def test_symbolic_atoms(clingo):
    ctl = clingo.Control()
    ctl.add("f(1..2). { g(a) }. #external e. -f(3).")
    ctl.ground()
    sa = ctl.symbolic_atoms
    names = sorted(str(a.symbol) for a in sa)
    assert names == ["-f(3)", "e", "f(1)", "f(2)", "g(a)"]
    assert len(sa) == 5
    assert sorted(str(a.symbol) for a in sa.by_signature("f", 1)) == ["f(1)", "f(2)"]
    assert [str(a.symbol) for a in sa.by_signature("f", 1, False)] == ["-f(3)"]
    assert sorted(sa.signatures) == [("e", 0, True), ("f", 1, False), ("f", 1, True), ("g", 1, True)]
    f1 = clingo.Function("f", [clingo.Number(1)])
    assert f1 in sa and clingo.Function("h") not in sa
    assert sa[f1].is_fact and not sa[f1].is_external and sa[f1].symbol == f1
    assert sa[clingo.Function("h")] is None
    g = sa[clingo.Function("g", [clingo.Function("a")])]
    assert not g.is_fact and g.match("g", 1) and isinstance(g.literal, int)
    assert sa[clingo.Function("e")].is_external


def test_backend(clingo):
    ctl = clingo.Control(["0"])
    with ctl.backend() as b:
        a = b.add_atom(clingo.Function("a"))
        x = b.add_atom()
        b.add_rule([a], [], True)
        b.add_rule([x], [-a])
        assert b.add_atom(clingo.Function("a")) == a
    ctl.add("q :- a.")
    ctl.ground()
    assert models(ctl) == [[], ["a", "q"]]


def test_backend_weight_rules_and_minimize(clingo):
    ctl = clingo.Control()
    with ctl.backend() as b:
        a, c, d = (b.add_atom(clingo.Function(n)) for n in "acd")
        b.add_rule([a, c], [], True)
        b.add_weight_rule([d], 2, [(a, 1), (c, 1)])
        b.add_minimize(0, [(a, 1), (c, 2), (-d, 5)])
    costs = []
    r = ctl.solve(on_model=lambda m: costs.append((m.cost, sorted(map(str, m.symbols(shown=True))))))
    assert r.satisfiable and costs[-1] == ([3], ["a", "c", "d"])


def test_backend_external(clingo):
    ctl = clingo.Control()
    with ctl.backend() as b:
        e = b.add_atom(clingo.Function("e"))
        p = b.add_atom(clingo.Function("p"))
        b.add_external(e, clingo.TruthValue.False_)
        b.add_rule([p], [e])
    assert models(ctl) == [[]]
    ctl.assign_external(clingo.Function("e"), True)
    assert models(ctl) == [["e", "p"]]


def test_optimisation(clingo):
    ctl = clingo.Control()
    ctl.add("{ a ; b ; c }. :- not a, not b. :~ a. [2@1] :~ b. [1@1] :~ c. [1@2]")
    ctl.ground()
    seen = []
    r = ctl.solve(on_model=lambda m: seen.append((m.cost, m.optimality_proven)))
    assert r.satisfiable and r.exhausted
    assert seen[-1][0] == [0, 1]
    assert ctl.statistics["summary"]["costs"] == [0.0, 1.0]


def test_opt_n_numbers_the_optimal_models_from_one(clingo):
    ctl = clingo.Control(["--opt-mode=optN"])
    ctl.add("{ a ; b }. :- not a, not b. #minimize { 1,a : a ; 1,b : b }.")
    ctl.ground()
    proven = []

    def on_model(m):
        if m.optimality_proven:
            proven.append((m.number, m.cost))
    ctl.solve(on_model=on_model)
    assert proven == [(1, [1]), (2, [1])]
    assert ctl.configuration.solve.opt_mode == "optN"


def test_brave_and_cautious_consequences(clingo):
    ctl = clingo.Control(["--enum-mode=brave"])
    ctl.add("{ a ; b }. c.")
    ctl.ground()
    last = []
    ctl.solve(on_model=lambda m: last.append((m.type, sorted(map(str, m.symbols(shown=True))))))
    assert last[-1] == (clingo.ModelType.BraveConsequences, ["a", "b", "c"])
    ctl = clingo.Control(["--enum-mode=cautious"])
    ctl.add("{ a ; b }. c.")
    ctl.ground()
    last = []
    ctl.solve(on_model=lambda m: last.append((m.type, sorted(map(str, m.symbols(shown=True))))))
    assert last[-1] == (clingo.ModelType.CautiousConsequences, ["c"])


def test_configuration(clingo):
    ctl = clingo.Control()
    conf = ctl.configuration
    assert conf.solve.models == "-1"
    conf.solve.models = 5
    assert conf.solve.models == "5"
    assert conf.solve.opt_mode == "opt" and conf.solve.enum_mode == "auto"
    assert "models" in conf.solve.keys and "solve" in conf.keys
    with pytest.raises(AttributeError):
        conf.solve.no_such_option
    with pytest.raises(RuntimeError):
        conf.solve.models = "many"


def test_statistics(clingo):
    ctl = _control(clingo, ["0"])
    ctl.solve()
    s = ctl.statistics
    assert s["summary"]["models"]["enumerated"] == 8.0
    assert s["summary"]["exhausted"] == 1.0
    assert "choices" in s["solving"]["solvers"]
    assert s["problem"]["lp"]["atoms"] >= 3
    assert s["problem"]["lp"]["rules"] >= 1
    assert s["summary"]["call"] == 0.0  # calls are numbered from 0
    assert s["summary"]["times"]["solve"] >= 0.0
    assert s["summary"]["concurrency"] >= 1.0
    assert s["summary"]["result"] == 1.0
    ctl.solve(assumptions=[(clingo.Function("zz"), True)])
    s = ctl.statistics
    assert s["summary"]["call"] == 1.0
    assert s["summary"]["result"] == 2.0


def test_interrupt_from_on_model(clingo):
    ctl = clingo.Control(["0"])
    ctl.add("{ p(1..20) }.")
    ctl.ground()
    n = []

    def on_model(m):
        n.append(m.number)
        ctl.interrupt()
    r = ctl.solve(on_model=on_model)
    assert r.interrupted and len(n) < 10
    # The next call is not interrupted.
    ctl.configuration.solve.models = 3
    assert len(models(ctl)) == 3


def test_syntax_errors_raise_runtime_error(clingo):
    ctl = clingo.Control()
    with pytest.raises(RuntimeError):
        ctl.add("base", [], "p(.")


def test_grounding_errors_raise_runtime_error(clingo):
    ctl = clingo.Control()
    ctl.add("p(X) :- not q(X).")
    with pytest.raises(RuntimeError):
        ctl.ground()


def test_unknown_arguments_raise_runtime_error(clingo):
    with pytest.raises(RuntimeError):
        clingo.Control(["--no-such-option"])


def test_logger_receives_warnings(clingo):
    messages = []
    ctl = clingo.Control(logger=lambda code, msg: messages.append((code, msg)))
    ctl.add("p :- q.")
    ctl.ground()
    assert any(code == clingo.MessageCode.AtomUndefined and "q" in msg for code, msg in messages)


@pytest.mark.aspire_only
def test_unsupported_features_name_themselves(clingo):
    ctl = clingo.Control()
    ctl.add("a.")
    with pytest.raises(RuntimeError, match="context"):
        ctl.ground([("base", [])], context=object())
    ctl.ground()
    with pytest.raises(RuntimeError, match="async"):
        ctl.solve(async_=True)
    with pytest.raises(RuntimeError, match="propagator"):
        ctl.register_propagator(object())
    with pytest.raises(RuntimeError, match="theory"):
        ctl.theory_atoms
    with pytest.raises(RuntimeError, match="theory"):
        ctl.solve(on_model=lambda m: m.symbols(theory=True))
    with pytest.raises(RuntimeError, match="aspire does not have"):
        ctl.configuration.solve.parallel_mode = "2"
    with pytest.raises(RuntimeError, match="script"):
        clingo.Control().add('#script (python)\ndef f(): pass\n#end.')
    c = clingo.Control()
    c.add("p(@f(1)).")
    with pytest.raises(RuntimeError, match="@f"):
        c.ground()
    with pytest.raises(RuntimeError, match="theory"):
        clingo.Control().add("#theory t { }.")


@pytest.mark.aspire_only
def test_solving_twice_at_once_is_refused(clingo):
    ctl = _control(clingo, ["0"])
    with ctl.solve(yield_=True) as h:
        next(iter(h))
        with pytest.raises(RuntimeError, match="solving"):
            ctl.solve()
        with pytest.raises(RuntimeError, match="solving"):
            ctl.ground()
    assert len(models(ctl)) == 8


def test_deeply_nested_symbols_cross_between_tables(clingo):
    ctl = clingo.Control()
    ctl.add("d(0, z). d(N + 1, s(X)) :- d(N, X), N < 3000. #show d/2.")
    ctl.ground()
    deepest = []

    def on_model(m):
        deepest.extend(s for s in m.symbols(shown=True) if s.arguments[0].number == 3000)
    ctl.solve(on_model=on_model)
    (d,), t = deepest, deepest[0].arguments[1]
    depth = 0
    while t.arguments:
        t = t.arguments[0]
        depth += 1
    assert depth == 3000 and t == clingo.Function("z")
    text = str(d)
    assert text.startswith("d(3000,s(s(") and text.endswith("z" + ")" * 3001)
    assert clingo.parse_term(text) == d
    assert sorted([d, clingo.Function("d")]) == [clingo.Function("d"), d]


@pytest.mark.aspire_only
def test_unsupported_modules_say_so_when_imported():
    import importlib
    for name, what in [("ast", "AST"), ("propagator", "propagators"),
                       ("theory_atoms", "theory atoms"), ("application", "application")]:
        with pytest.raises(ImportError, match=what):
            importlib.import_module("aspire." + name)
    import aspire
    with pytest.raises(RuntimeError, match="application framework"):
        aspire.clingo_main(None)
