//! Snapshot tests of the ground text form: one program per construct of the language.
//!
//! Each snapshot holds the program, the ground program as `program::text` prints it
//! (in emission order, which is deterministic) and the diagnostics. Answer-set
//! correctness is checked against clingo elsewhere (`tests/clingo.rs` and the
//! conformance corpus); these pin down what the grounder emits.

mod support;

use support::ground_text;

macro_rules! snap {
    ($name:ident, $program:expr) => {
        #[test]
        fn $name() {
            insta::assert_snapshot!(stringify!($name), ground_text($program));
        }
    };
}

// Facts, rules and stratified programs (everything becomes facts).
snap!(facts_and_rules, "p(1). p(2). q(X) :- p(X). r :- q(2).");
snap!(
    transitive_closure,
    "e(1,2). e(2,3). e(3,1). t(X,Y) :- e(X,Y). t(X,Y) :- t(X,Z), e(Z,Y)."
);
snap!(
    stratified_negation,
    "p(1..4). q(2). r(X) :- p(X), not q(X). s :- not r(1)."
);
snap!(
    nonlinear_recursion,
    "e(1,2). e(2,3). e(3,4). p(X,Y) :- e(X,Y). p(X,Y) :- p(X,Z), p(Z,Y)."
);

// Terms and arithmetic.
snap!(
    arithmetic,
    "v(7/2, -7/2, 7\\2, -7\\2, 2**10, 2**-1, 6&3, 6?3, 6^3, ~5, |-4|, 2147483647+1)."
);
snap!(
    undefined_arithmetic,
    "p(1;a). q(X+1) :- p(X). r(X) :- p(X), X/0 = 1. s(0**-1)."
);
snap!(
    linear_patterns,
    "q(1..6). p(X) :- q(X+1). r(X) :- q(2*X). s(X) :- q(3-X). t(X) :- q(-X)."
);
snap!(
    symbols_and_order,
    "x(1;a;\"s\";f(1);(1,2);#inf;#sup;-b). lt(X,Y) :- x(X), x(Y), X < Y, Y = a."
);
snap!(
    functions_and_tuples,
    "p(f(1,g(2))). p((1,2)). p((3,)). q(X) :- p(f(X,_)). r(A,B) :- p((A,B))."
);
snap!(
    intervals,
    "p(1..3). q(X,Y) :- X = 1..2, Y = X..X+1. r(1..0)."
);
snap!(
    pools,
    "p(1;2). q(X) :- p(X;X+1). r(f(1;2,3)). s :- p(3;1). t(X,Y) :- p(X), Y = (X;X+1)."
);
snap!(
    anonymous_variables,
    "p(1,a). p(2,b). q(X) :- p(X,_). r :- p(_,_)."
);
snap!(strings, "p(\"a\\\"b\"). q(X) :- p(X). r :- q(\"a\\\"b\").");
snap!(constants, "#const n = 3. #const m = n * 2. p(1..n). q(m).");

// Choice rules, disjunction, constraints.
snap!(choice_plain, "{ a; b }. c :- a. :- a, b.");
snap!(choice_bounds, "1 { p(X) : q(X) } 2 :- r. q(1..3). r.");
snap!(choice_equal, "{ p(1..3) } = 1.");
snap!(choice_fact_atom, "a. { a; b }.");
snap!(disjunction, "a ; b. c ; d :- a. a :- c.");
snap!(disjunction_conditional, "{ q(1..2) }. p(X) : q(X) ; r.");
snap!(disjunction_pool_conjunction, "p(1;2) ; q.");
snap!(disjunction_true_condition, "{ c }. a ; #true : c.");
snap!(
    disjunction_comparisons,
    "n(1..3). { p(X) } :- n(X). q(X) ; X < 2 :- n(X). r ; X > 2 : p(X)."
);
snap!(
    choice_atoms_once,
    "q(1,1..3). { p(X) : q(X,Y) }. s(1..2). r: t :+ s(X)."
);
snap!(
    integrity_constraints,
    "{ a; b }. :- a, not b. :- #false. :- not a, not b."
);

// Negation.
snap!(
    unstratified_negation,
    "a :- not b. b :- not a. c :- a. c :- b."
);
snap!(
    underived_atoms_simplified,
    "dom(a;b). t :- not q(b), u(b). q(Y) :- not t, dom(Y). r :- q(a), not t."
);
snap!(double_negation, "{ a }. b :- not not a. c :- not not d.");
snap!(
    classical_negation,
    "{ p(1..2) }. -p(X) :- q(X), not p(X). q(1..2). -r. r :- -r."
);
snap!(
    boolean_constants,
    "a :- #true. b :- #false. c :- not #false."
);

// Body aggregates.
snap!(
    count_facts,
    "p(1..5). n(N) :- N = #count { X : p(X) }. m(N) :- N = #count { 1 : p(X) }."
);
snap!(
    count_choice,
    "{ p(1..3) }. n(N) :- N = #count { X : p(X) }. big :- 2 <= #count { X : p(X) }."
);
snap!(
    sum_negative_weights,
    "{ a; b }. s(N) :- N = #sum { 2 : a ; -3 : b ; 1 }. t :- #sum { 2 : a; -3 : b } > 0."
);
snap!(sum_plus, "p(1..3). s(N) :- N = #sum+ { X-2, X : p(X) }.");
snap!(
    min_max_empty,
    "m(N) :- N = #min { X : q(X) }. x(N) :- N = #max { X : q(X) }. lo :- #min { X : q(X) } > 1000."
);
snap!(
    min_max_symbols,
    "p(1;a;f(2)). mi(M) :- M = #min { X : p(X) }. ma(M) :- M = #max { X : p(X) }."
);
snap!(
    aggregate_guards_and_not,
    "{ p(1..4) }. a :- 1 < #count { X : p(X) } < 3. b :- not #count { X : p(X) } > 1. c :- #count { X : p(X) } != 2."
);
snap!(
    set_aggregate_body,
    "{ a; b; c }. x :- 2 { a; b; not c }. y :- { a; a } 1."
);
snap!(
    conditional_literal_body,
    "q(1..2). { p(1..2) }. a :- p(X) : q(X). b :- p(3) : q(3)."
);
snap!(
    conditional_literal_existential,
    "{ p(1..2) }. q. a :- p(X) : q."
);

// Aggregates and conditions in recursive components.
snap!(
    recursive_count,
    "e(1,2). e(2,3). e(1,3). r(1). r(Y) :- #count { X : r(X), e(X,Y) } >= 1, e(_,Y)."
);
snap!(
    recursive_nonmonotone,
    "a :- #min { 1:a; 2:b } != 2. b :- #max { 1:a; 2:b } != 1."
);
snap!(recursive_conditional, "a :- b : c. c :- a. b :- c.");

// Head aggregates.
snap!(
    head_aggregate_count,
    "q(1..3). #count { X : p(X) : q(X) } = 2."
);
snap!(
    head_aggregate_sum,
    "q(1..3). #sum { X,p : p(X) : q(X) } >= 4."
);

// Optimisation.
snap!(
    weak_constraints_dedup,
    "{ p(1..3) }. :~ p(X). [1@1] :~ p(X). [X@2, X] :~ p(1). [1@2, 1]"
);
snap!(
    minimize_maximize,
    "{ a; b }. #minimize { 2@1 : a; 1@1,x : b }. #maximize { 3 : a }."
);
snap!(weak_constraint_fact, "a. :~ a. [5]");

// Directives.
snap!(show_signatures, "p(1). q(2). { r }. #show p/1. #show r/0.");
snap!(
    show_nothing_and_terms,
    "{ a }. b. #show. #show 42. #show f(X) : X = 1..2, a. #show b : b."
);
snap!(project, "{ p(1..2) }. { q }. #project p/1.");
snap!(project_atoms, "{ p(1..2) }. #project p(X) : X > 1.");
snap!(
    external,
    "#external e(1..2). #external f. [true] a :- e(1). #external g : a. [free]"
);
snap!(defined, "#defined q/0. a :- q. b :- r.");
snap!(
    heuristic_and_edge,
    "{ a; b }. #heuristic a. [2@1, level] #heuristic b : a. [1, sign] #edge (1,2) : a. #edge (x,y)."
);
// gringo ignores a heuristic directive with a negative priority.
snap!(
    heuristic_negative_priority,
    "{ a }. #heuristic a. [1@-1, level] #heuristic a. [2@0, sign]"
);

// CR-rules.
snap!(
    cr_rules,
    "r(X): q(X) :+ p(X). [2@1] p(1..2). :- not q(2). s :+ . :- not s."
);

// Errors and messages.
snap!(unsafe_variables, "p(X) :- q. q. r(Y, Z) :- not s(Y). s(1).");
snap!(unsafe_in_aggregate, "a :- #count { X : p(Y) } > 1. p(1).");
snap!(
    atom_undefined,
    "a :- b, not c. d :- #count { X : e(X) } = 0."
);
