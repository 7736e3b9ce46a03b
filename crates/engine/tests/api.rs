//! The embedding surface of `Control` (clingo's `Control` API in Rust): `add` with
//! parts, symbolic atoms, reading models, the backend, and pulling models one at a
//! time. Each backend check compares the answer sets with those of the same program
//! written as text and grounded, so the backend is judged by the grounder's reading of
//! a program, not by its own.

use aspire_engine::{
    Atom, Control, Error, ExternalValue, Options, Part, Satisfiability, Select, Symbol, WeightedLit,
};

fn options(models: u64) -> Options {
    let mut o = Options {
        models,
        ..Options::default()
    };
    o.ground.emit_all_facts = true;
    o
}

/// All answer sets, each as its sorted shown symbols.
fn answers(ctl: &mut Control) -> Vec<String> {
    let mut out = Vec::new();
    ctl.solve(&[], &mut |ctl, m| {
        let mut v = ctl.shown_strings(m);
        v.sort();
        out.push(v.join(" "));
        true
    })
    .expect("solves");
    out.sort();
    out
}

fn text_answers(text: &str) -> Vec<String> {
    let mut ctl = Control::new(options(0));
    ctl.add("base", &[], text).expect("parses");
    ctl.ground().expect("grounds");
    answers(&mut ctl)
}

fn sym(ctl: &mut Control, text: &str) -> Symbol {
    ctl.symbols_mut().parse(text).expect("a symbol")
}

#[test]
fn add_puts_text_in_its_part_until_the_text_opens_another() {
    let mut ctl = Control::new(options(0));
    ctl.add("step", &["t"], "p(t). #program base. q.")
        .expect("parses");
    ctl.ground().expect("grounds base");
    assert_eq!(answers(&mut ctl), ["q"]);
    let step = ctl.symbols_mut().strings_mut().intern("step");
    ctl.ground_parts(&[Part {
        name: step,
        args: vec![Symbol::int(7)],
    }])
    .expect("grounds step(7)");
    assert_eq!(answers(&mut ctl), ["p(7) q"]);
}

#[test]
fn a_text_with_syntax_errors_is_not_added() {
    let mut ctl = Control::new(options(0));
    assert_eq!(ctl.add("base", &[], "p(. q."), Err(Error::Parse));
    assert!(ctl.has_errors());
    ctl.take_diagnostics();
    ctl.add("base", &[], "r.").expect("parses");
    ctl.ground().expect("the control is still usable");
    assert_eq!(answers(&mut ctl), ["r"]);
}

#[test]
fn symbolic_atoms_list_facts_externals_and_choices() {
    let mut ctl = Control::new(options(0));
    ctl.add("base", &[], "f(1..2). { c }. #external e. d :- e.")
        .expect("parses");
    ctl.ground().expect("grounds");
    let mut listed: Vec<String> = ctl
        .symbolic_atoms()
        .iter()
        .map(|a| {
            format!(
                "{}{}{}",
                ctl.symbols().to_string(a.symbol),
                if a.is_fact { " fact" } else { "" },
                if a.is_external { " external" } else { "" }
            )
        })
        .collect();
    listed.sort();
    assert_eq!(listed, ["c", "d", "e external", "f(1) fact", "f(2) fact"]);
    let sigs = ctl.symbolic_atoms().signatures();
    assert_eq!(sigs.len(), 4);
    assert!(sigs.contains(&("f".to_string(), 1, true)));
    assert_eq!(ctl.symbolic_atoms().by_signature("f", 1, true).count(), 2);
    assert_eq!(ctl.symbolic_atoms().by_signature("f", 2, true).count(), 0);
    assert_eq!(
        ctl.symbolic_atoms().by_signature("nope", 0, true).count(),
        0
    );
    let e = sym(&mut ctl, "e");
    ctl.release_external(e).expect("a solver");
    assert!(
        !ctl.symbolic_atoms()
            .get(e)
            .expect("e is an atom")
            .is_external
    );
    let absent = sym(&mut ctl, "absent");
    assert!(ctl.symbolic_atoms().get(absent).is_none());
}

#[test]
fn model_views_select_atoms_terms_and_shown_symbols() {
    let mut ctl = Control::new(options(0));
    ctl.add(
        "base",
        &[],
        "a. { b }. #show a/0. #show t(X) : b, X = 1..2.",
    )
    .expect("parses");
    ctl.ground().expect("grounds");
    let b = sym(&mut ctl, "b");
    let mut seen = Vec::new();
    ctl.solve(&[], &mut |ctl, m| {
        let v = ctl.view(m);
        let print = |sel| -> String {
            let mut s: Vec<String> = v
                .symbols(sel)
                .iter()
                .map(|&s| ctl.symbols().to_string(s))
                .collect();
            s.sort();
            s.join(" ")
        };
        seen.push(format!(
            "atoms=[{}] terms=[{}] shown=[{}] b={}",
            print(Select::ATOMS),
            print(Select::TERMS),
            print(Select::SHOWN),
            v.contains(b)
        ));
        true
    })
    .expect("solves");
    seen.sort();
    assert_eq!(
        seen,
        [
            "atoms=[a b] terms=[t(1) t(2)] shown=[a t(1) t(2)] b=true",
            "atoms=[a] terms=[] shown=[a] b=false",
        ]
    );
}

#[test]
fn backend_rules_mean_what_the_same_text_means() {
    // { a ; b }. c :- a, not b. :- c, b.  d :- 2 <= { a = 1 ; b = 1 ; c = 1 }.
    // e :- 1 <= { a = 2 ; b = -1 }  (a negative weight).
    let mut ctl = Control::new(options(0));
    let names = ["a", "b", "c", "d", "e"];
    let syms: Vec<Symbol> = names.iter().map(|n| sym(&mut ctl, n)).collect();
    let mut backend = ctl.backend();
    let at: Vec<Atom> = syms
        .iter()
        .map(|&s| backend.add_atom(Some(s)).expect("an atom"))
        .collect();
    let [a, b, c, d, e] = [at[0], at[1], at[2], at[3], at[4]];
    backend.add_rule(&[a, b], &[], true);
    backend.add_rule(&[c], &[a.pos(), b.neg()], false);
    backend.add_rule(&[], &[c.pos(), b.pos()], false);
    let w = |l, w| WeightedLit::new(l, w);
    backend.add_weight_rule(
        &[d],
        2,
        &[w(a.pos(), 1), w(b.pos(), 1), w(c.pos(), 1)],
        false,
    );
    backend.add_weight_rule(&[e], 1, &[w(a.pos(), 2), w(b.pos(), -1)], false);
    backend.close().expect("valid statements");
    let expected = text_answers(
        "{ a ; b }. c :- a, not b. :- c, b.
         d :- 2 <= #sum { 1,a : a ; 1,b : b ; 1,c : c }.
         e :- 1 <= #sum { 2 : a ; -1 : b }.",
    );
    assert_eq!(answers(&mut ctl), expected);
}

#[test]
fn backend_atoms_are_seen_by_later_grounding() {
    let mut ctl = Control::new(options(0));
    let p1 = sym(&mut ctl, "p(1)");
    let mut backend = ctl.backend();
    let atom = backend.add_atom(Some(p1)).expect("an atom");
    backend.add_rule(&[atom], &[], true);
    backend.close().expect("valid");
    ctl.add("base", &[], "q(X) :- p(X).").expect("parses");
    ctl.ground().expect("grounds");
    assert_eq!(answers(&mut ctl), text_answers("{ p(1) }. q(X) :- p(X)."));
    // The declared atom is not external.
    assert!(!ctl.is_external(atom));
}

#[test]
fn backend_minimize_externals_and_fresh_atoms() {
    let mut ctl = Control::new(Options::default());
    let x = ctl.fresh_atom();
    let y = sym(&mut ctl, "y");
    let mut backend = ctl.backend();
    let ya = backend.add_atom(Some(y)).expect("an atom");
    backend.add_rule(&[x, ya], &[], true);
    backend.add_rule(&[], &[x.neg(), ya.neg()], false);
    backend.add_minimize(
        0,
        &[WeightedLit::new(ya.pos(), 2), WeightedLit::new(x.pos(), 1)],
    );
    let z = backend.add_atom(None).expect("a fresh atom");
    backend.add_external(z, ExternalValue::False);
    backend.add_rule(&[], &[z.pos()], false);
    backend.close().expect("valid");
    let mut last = None;
    let summary = ctl
        .solve(&[], &mut |ctl, m| {
            last = Some((ctl.shown_strings(m), m.costs.clone(), m.contains(x)));
            true
        })
        .expect("solves");
    assert!(summary.optimum_proven);
    assert_eq!(last, Some((Vec::new(), vec![1], true)));
    // Setting the external true makes the constraint on it fire.
    ctl.assign_external_atom(z, ExternalValue::True)
        .expect("a solver");
    let summary = ctl.solve(&[], &mut |_, _| true).expect("solves");
    assert_eq!(summary.result, Satisfiability::Unsat);
}

#[test]
fn a_backend_atom_out_of_range_is_an_error() {
    let mut ctl = Control::new(Options::default());
    let mut backend = ctl.backend();
    backend.add_rule(&[Atom::new(5)], &[], false);
    assert!(matches!(backend.close(), Err(Error::Solve(_))));
}

#[test]
fn models_are_pulled_one_at_a_time_and_the_solver_comes_back() {
    let mut ctl = Control::new(options(0));
    ctl.add("base", &[], "{ a ; b ; c }.").expect("parses");
    ctl.ground().expect("grounds");
    {
        let mut models = ctl.models(&[]).expect("solves");
        assert!(models.next().is_some());
        assert!(models.next().is_some());
        // Dropped after two of eight models: the search stops.
    }
    assert!(!ctl.solver_lent());
    let all: Vec<_> = ctl.models(&[]).expect("solves").collect();
    assert_eq!(all.len(), 8);
    let mut models = ctl.models(&[]).expect("solves");
    let first = models.next().expect("a model");
    assert_eq!(first.number, 1);
    let summary = models.finish();
    assert_eq!(summary.models, 1);
    assert!(!summary.exhausted);
    // The control solves as before.
    assert_eq!(answers(&mut ctl).len(), 8);
}

#[test]
fn a_lent_solver_blocks_solving_and_externals() {
    let mut ctl = Control::new(options(0));
    ctl.add("base", &[], "#external e. a :- e.")
        .expect("parses");
    ctl.ground().expect("grounds");
    let e = sym(&mut ctl, "e");
    let mut handle = ctl.solve_handle(&[]).expect("solves");
    assert_eq!(ctl.solve(&[], &mut |_, _| true).err(), Some(Error::Lent));
    assert_eq!(
        ctl.assign_external(e, ExternalValue::True).err(),
        Some(Error::Lent)
    );
    assert!(handle.next_model().is_some());
    let summary = ctl.finish_solve(handle);
    assert_eq!(summary.result, Satisfiability::Sat);
    assert_eq!(ctl.assign_external(e, ExternalValue::True), Ok(true));
    assert_eq!(answers(&mut ctl), ["a e"]);
}

#[test]
fn an_interrupted_handle_reports_it() {
    let mut ctl = Control::new(options(0));
    ctl.add("base", &[], "{ p(1..30) }.").expect("parses");
    ctl.ground().expect("grounds");
    let mut handle = ctl.solve_handle(&[]).expect("solves");
    assert!(handle.next_model().is_some());
    handle
        .interrupt_handle()
        .store(true, std::sync::atomic::Ordering::SeqCst);
    // The search sees the flag at the latest after the next model.
    let mut more = 0;
    while handle.next_model().is_some() {
        more += 1;
        assert!(more < 1000, "the interrupt flag was not seen");
    }
    let summary = ctl.finish_solve(handle);
    assert!(summary.interrupted);
    // A later call is not interrupted.
    let mut n = 0;
    ctl.solve(&[], &mut |_, _| {
        n += 1;
        n < 5
    })
    .expect("solves");
    assert_eq!(n, 5);
}
