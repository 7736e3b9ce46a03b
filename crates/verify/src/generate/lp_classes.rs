//! The generator's optional classes of constructs (`LpConfig::negated_conditions`,
//! `nested_terms`, `show_conditions`): the shapes where a grounder is most easily
//! wrong, each switched on separately so that a class whose bugs are being fixed can
//! be left out of a run.
//!
//! - **Negated conditions.** A conditional literal `l : c` means "for every instance
//!   of `c` true in the answer set, `l` is true"; with `not` in `l` or in `c` it is
//!   not monotone, and reading it at grounding time as if it were turns it into a
//!   fact or drops it (`u. q :- not p : u. p :- q.` has no answer set). Generated:
//!   `not`/`not not` in the literal and in the condition, propositional and with
//!   variables, in bodies, in disjunctive and choice heads and in aggregate elements,
//!   and anonymous variables in negated literals of conditions (`not r(_,Z)`: no
//!   `r(…,Z)` at all).
//! - **Nested terms.** Functions and tuples inside functions (`v(f(g(X),(X,a)))`),
//!   absolute values inside absolute values (`| |X| - Y |`, and `||X||`, which
//!   clingo reads as `|(|X|)|`), arithmetic inside arithmetic, in facts, rule heads,
//!   comparisons.
//! - **Show conditions.** `#show t : body.` whose body has negative literals and
//!   conjunctions, so that the shown output of an answer set is not a set of atoms;
//!   under `--enum-mode=brave|cautious` and `--project` the consequences and the
//!   projection are over these shown terms.
//!
//! Every generated rule stays safe (each variable bound by `dom/1` or by the
//! condition) and the programs stay small.

use super::lp::Gen;

impl Gen {
    /// A body conditional literal with `not` inside.
    pub(super) fn negated_conditional(&mut self, vars: &[&str]) -> String {
        self.feature("negated-condition");
        self.feature("conditional-literal");
        let x = self.simple(vars);
        match self.rng.below(9) {
            0 => format!("not p(Z) : dom(Z), Z != {x}"),
            1 => "p(Z) : dom(Z), not q(Z)".to_string(),
            2 => "not not q(Z) : dom(Z)".to_string(),
            3 => {
                self.feature("anonymous-variable");
                "q(Z) : dom(Z), not r(_,Z)".to_string()
            }
            4 => format!("not {} : t", self.rng.pick(&["s", "p(1)", "-q(1)"])),
            5 => format!("t : not {}", self.rng.pick(&["s", "q(2)", "-p(1)"])),
            6 => "not s : not t".to_string(),
            7 => format!("not r(Z,{x}) : q(Z), not p(Z)"),
            _ => {
                self.feature("anonymous-variable");
                "not r(_,Z) : p(Z)".to_string()
            }
        }
    }

    /// Two rules with a loop through a conditional literal with `not` inside: the
    /// head of the first is the body of the second, whose head is under the `not`
    /// (`s :- not p(Z) : dom(Z). p(1) :- s.`), the shape that a grounder reading the
    /// conditional literal once, before its atoms are known, gets wrong.
    pub(super) fn negated_loop(&mut self) -> String {
        self.feature("negated-condition");
        self.feature("conditional-literal");
        let x = self.constant();
        let body = if self.rng.chance(50) {
            " :- dom(X)"
        } else {
            ""
        };
        match self.rng.below(6) {
            0 => format!("s :- not p(Z) : dom(Z), Z != {x}. p({x}) :- s."),
            1 => format!(
                "s :- not p({x}) : t. p({x}) :- s{}.",
                if body.is_empty() { "" } else { ", t" }
            ),
            2 => format!("t :- not not q({x}) : s. q({x}) :- t. {{ s }}{body}."),
            3 => format!("q({x}) :- p(Z) : dom(Z), not r(Z,{x}). r({x},{x}) :- q({x})."),
            4 => {
                self.feature("anonymous-variable");
                format!("s :- not r(_,Z) : p(Z). r({x},{x}) :- s. {{ p({x}) }}{body}.")
            }
            _ => {
                format!("v(f({x})) :- #count {{ Z : dom(Z), not q(Z) }} >= 1. q({x}) :- v(f({x})).")
            }
        }
    }

    /// An element of a disjunctive or choice head whose condition has `not`.
    pub(super) fn negated_head_element(&mut self) -> String {
        self.feature("negated-condition");
        self.feature("conditional-literal");
        match self.rng.below(4) {
            0 => "q(Z) : dom(Z), not p(Z)".to_string(),
            1 => "p(Z) : dom(Z), not not q(Z)".to_string(),
            2 => {
                self.feature("anonymous-variable");
                "v(f(Z)) : dom(Z), not r(_,Z)".to_string()
            }
            _ => "t : not s".to_string(),
        }
    }

    /// A body aggregate whose elements' conditions have `not`.
    pub(super) fn negated_aggregate(&mut self, vars: &[&str]) -> String {
        self.feature("negated-condition");
        self.feature("aggregate");
        let x = self.simple(vars);
        let (name, elements) = match self.rng.below(4) {
            0 => ("#count", "Z : dom(Z), not p(Z)".to_string()),
            1 => {
                self.feature("anonymous-variable");
                (
                    "#sum",
                    format!("Z : q(Z), not r(_,Z); -1,s : s, not not t; {x},x : not s"),
                )
            }
            2 => ("#min", "Z : dom(Z), not q(Z); 3 : not t".to_string()),
            _ => ("#max", "Z : p(Z), not not q(Z)".to_string()),
        };
        self.feature(name);
        let op = *self.rng.pick(&["=", "!=", "<", "<=", ">", ">="]);
        let bound = self.rng.range(0, self.d + 1);
        format!("{name} {{ {elements} }} {op} {bound}")
    }

    /// An atom with a nested term.
    pub(super) fn nested_atom(&mut self, vars: &[&str]) -> String {
        self.feature("nested-term");
        let a = self.simple(vars);
        let b = self.simple(vars);
        match self.rng.below(4) {
            0 => format!("v(f(g({a}),({a},{b})))"),
            1 => format!("v(({a},f({b})))"),
            2 => format!("v(f(f({a})))"),
            _ => format!("v(g(({a},),h({b},a)))"),
        }
    }

    /// A fact with nested terms.
    pub(super) fn nested_fact(&mut self) -> String {
        self.feature("nested-term");
        let a = self.constant();
        let b = self.constant();
        match self.rng.below(3) {
            0 => format!("v(f(g({a}),({a},{b}))). p({b})."),
            1 => format!("v(({a},f({b}))). q(| |{a}-3| - {b} |)."),
            _ => format!("v(f(f({a}))). p(||{b}||)."),
        }
    }

    /// Arithmetic inside arithmetic, absolute values inside absolute values.
    pub(super) fn nested_arith(&mut self, vars: &[&str]) -> String {
        self.feature("nested-term");
        self.feature("arithmetic");
        let a = self.simple(vars);
        let b = self.simple(vars);
        match self.rng.below(7) {
            0 => format!("| |{a}| - {b} |"),
            1 => format!("||{a}-{b}||"),
            2 => format!("|{a} - |{b} - 3||"),
            3 => format!("({a}+{b})*({a}-{b})"),
            4 => format!("-(|{a}-{b}|)"),
            5 => format!("({a}**2)\\({b}+1)"),
            _ => format!("~(|{a}| ? {b})"),
        }
    }

    /// A comparison between nested terms.
    pub(super) fn nested_comparison(&mut self, vars: &[&str]) -> String {
        self.feature("nested-term");
        let a = self.simple(vars);
        let b = self.simple(vars);
        let op = *self.rng.pick(&["=", "!=", "<", "<=", ">", ">="]);
        match self.rng.below(3) {
            0 => format!("f({a},({b},1)) {op} f({b},({a},2))"),
            1 => format!("(g({a}),{b}) {op} (g({b}),|{a}-{b}|)"),
            _ => format!("| |{a}| - |{b}| | {op} |{a}-{b}|"),
        }
    }

    /// `#show` terms with negative and conjunctive conditions.
    pub(super) fn show_conditions(&mut self) -> String {
        self.feature("show-condition");
        let mut out = String::new();
        for _ in 0..self.rng.range(1, 3) {
            let s = match self.rng.below(6) {
                0 => "#show x : not t.",
                1 => "#show y(X) : p(X), not q(X).",
                2 => "#show z : s, not t.",
                3 => "#show (X,a) : q(X), not not p(X).",
                4 => "#show u : not s, not t.",
                _ => "#show x : not r(_,1).",
            };
            out.push_str(s);
            out.push(' ');
        }
        if self.rng.chance(40) {
            // Shown atoms next to shown terms: only p/1 and t/0 of the atoms.
            out.push_str("#show p/1. #show t/0.");
        }
        out.trim_end().to_string()
    }
}
