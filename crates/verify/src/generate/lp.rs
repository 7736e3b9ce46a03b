//! A seeded generator of small random non-ground `.lp` programs (text).
//!
//! Every construct of DESIGN.md §3 appears in some program: facts with intervals and
//! pools, normal rules, choice rules with bounds (`l {…} u`, `{…} = n`, conditional
//! elements), disjunctive heads (also with conditional literals), integrity constraints,
//! body aggregates `#count`, `#sum`, `#sum+`, `#min`, `#max` with one or two guards
//! (including `#inf`/`#sup` and negative weights), a head aggregate, classical negation
//! (with its implicit constraint), conditional literals in bodies, `not` and `not not`,
//! comparisons over arithmetic (`+ - * / \ ** & ? ^ ~ |x|`), `#true`/`#false`, strings,
//! tuples and function symbols, anonymous variables, `#const`, `#external`, `#defined`,
//! `#program base.`, `#project`, `#heuristic`, `#edge` (acyclicity),
//! `#show` (signatures and `#show t : body.`), `#minimize`/`#maximize` and weak
//! constraints with priorities and tuples, and, with [`LpConfig::cr_rules`],
//! consistency-restoring rules `name: head :+ body.` Not generated: `#include` (it needs
//! files) and theory atoms (out of scope). Three optional classes, each off by default
//! (`LpConfig::negated_conditions`, `nested_terms`, `show_conditions`; all on in
//! [`LpConfig::extended`]), add conditional literals with `not` inside, nested terms and
//! show conditions (`lp_classes`); when they are off the generator draws the same
//! random numbers as without them, so a seed's default program does not change.
//!
//! Programs stay small: constants `1..=domain` (default 2), at most two variables per
//! rule, each bound by a `dom/1` literal, so that every rule is safe and the ground
//! program has a few dozen atoms at most (usually ≤ 16, small enough to brute-force).
//!
//! Each [`LpProgram`] has two texts: [`LpProgram::text`] in aspire's language (with
//! CR-rules when enabled) and [`LpProgram::clingo_text`], the same program for clingo,
//! where each CR-rule `n: h :+ b. [1@P]` (`n` is `crI(V)` over the rule's variables `V`,
//! or `cr_unnamed(I,V)` for an unnamed rule, like aspire's own names for unnamed rules)
//! is translated as aspire does (DESIGN.md §6, docs/language.md):
//! `{ cr_appl(n) } :- b.  h :- cr_appl(n); b.  #minimize { 1@P,n : cr_appl(n) }.` with
//! `P` = [`LpConfig::cr_priority`], and `#show` directives for the program's own
//! predicates hide `cr_appl/1`. Without CR-rules the two texts are equal.

use crate::rng::Rng;

/// Shape of the generated programs.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LpConfig {
    /// Constants are `1..=domain`. `[default: 2] [range: 1..=4]`
    pub domain: u32,
    /// The most rules after the fixed facts. `[default: 6] [range: 1..]`
    pub max_rules: usize,
    /// Chance (percent) of minimize statements / weak constraints. `[default: 35]`
    pub optimization: u64,
    /// Generate CR-rules `r: h :+ b.` `[default: false]`
    pub cr_rules: bool,
    /// The priority `P` of applied CR-rules (`[1@P]`; aspire's default is 0).
    /// `[default: 0]`
    pub cr_priority: i32,
    /// Conditional literals with `not`/`not not` inside, in the literal and in the
    /// condition, in bodies, heads and aggregate elements, with anonymous variables
    /// in negated literals of conditions (see `lp_classes`). `[default: false]`
    pub negated_conditions: bool,
    /// Nested terms: functions and tuples inside functions, nested absolute values
    /// `| |x| - y |` and `||x||`, nested arithmetic. `[default: false]`
    pub nested_terms: bool,
    /// `#show t : body.` with negative and conjunctive conditions (`#show x : not t.`,
    /// `#show y(X) : p(X), not q(X).`). `[default: false]`
    pub show_conditions: bool,
}

impl Default for LpConfig {
    fn default() -> Self {
        LpConfig {
            domain: 2,
            max_rules: 6,
            optimization: 35,
            cr_rules: false,
            cr_priority: 0,
            negated_conditions: false,
            nested_terms: false,
            show_conditions: false,
        }
    }
}

impl LpConfig {
    /// Every class of [`LpConfig`] on (the default shape otherwise).
    pub fn extended() -> LpConfig {
        LpConfig {
            negated_conditions: true,
            nested_terms: true,
            show_conditions: true,
            ..LpConfig::default()
        }
    }
}

/// A generated program.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LpProgram {
    /// The program in aspire's language.
    pub text: String,
    /// The same program in clingo's language (CR-rules translated).
    pub clingo_text: String,
    /// The constructs used (names as in the module doc), sorted, without duplicates.
    pub features: Vec<&'static str>,
}

/// The program of `seed` under `config`.
pub fn lp_program(seed: u64, config: &LpConfig) -> LpProgram {
    let mut g = Gen {
        rng: Rng::new(seed),
        d: config.domain.clamp(1, 4) as i64,
        features: Vec::new(),
        constant_defined: false,
        negated_conditions: config.negated_conditions,
        nested_terms: config.nested_terms,
    };
    let mut text = String::new();
    let mut clingo = String::new();
    let mut both = |s: &str| {
        text.push_str(s);
        text.push('\n');
        clingo.push_str(s);
        clingo.push('\n');
    };
    if g.rng.chance(20) {
        both("#program base.");
        g.feature("#program");
    }
    both(&format!("dom(1..{}).", g.d));
    g.feature("interval");
    both(&g.fact());
    let rules = g.rng.range(1, config.max_rules.max(1) as i64);
    for _ in 0..rules {
        let r = g.rule();
        both(&r);
    }
    if g.rng.chance(config.optimization) {
        for _ in 0..g.rng.range(1, 2) {
            let s = g.optimization();
            both(&s);
        }
    }
    if g.rng.chance(15) {
        both(&format!("#external ext(1..{}).", g.d));
        both("s :- ext(X), dom(X).");
        g.feature("#external");
    }
    if g.rng.chance(10) {
        // Projection changes nothing unless the solver is asked to project.
        both("#project p/1.");
        g.feature("#project");
    }
    if g.rng.chance(10) {
        // Domain heuristics change nothing unless `--heuristic=Domain` is given.
        both("#heuristic p(X) : dom(X). [1, level]");
        g.feature("#heuristic");
    }
    if g.rng.chance(10) {
        // Acyclicity: the chosen r/2 edges must not form a cycle.
        both("#edge (X,Y) : r(X,Y).");
        g.feature("#edge");
    }
    let mut cr = 0;
    if config.cr_rules {
        for i in 0..g.rng.range(1, 2) {
            let (aspire, translated) = g.cr_rule(i, config.cr_priority);
            text.push_str(&aspire);
            text.push('\n');
            clingo.push_str(&translated);
            clingo.push('\n');
            cr += 1;
        }
    }
    if config.show_conditions && g.rng.chance(50) {
        let shows = g.show_conditions();
        text.push_str(&shows);
        text.push('\n');
        clingo.push_str(&shows);
        clingo.push('\n');
    }
    if cr > 0 || g.rng.chance(20) {
        // Every predicate of the program, so that only cr_appl/2 is hidden.
        let mut shows = String::new();
        for sig in [
            "dom/1", "p/1", "q/1", "r/2", "s/0", "t/0", "v/1", "-p/1", "-q/1", "ext/1",
        ] {
            shows.push_str(&format!("#show {sig}. "));
        }
        shows.push_str("#show w(X) : p(X), q(X).");
        text.push_str(&shows);
        text.push('\n');
        clingo.push_str(&shows);
        clingo.push('\n');
        g.feature("#show");
    }
    g.features.sort_unstable();
    g.features.dedup();
    LpProgram {
        text,
        clingo_text: clingo,
        features: g.features,
    }
}

pub(super) struct Gen {
    pub(super) rng: Rng,
    pub(super) d: i64,
    pub(super) features: Vec<&'static str>,
    /// Whether `#const n` was defined (it may be defined once).
    constant_defined: bool,
    /// [`LpConfig::negated_conditions`].
    pub(super) negated_conditions: bool,
    /// [`LpConfig::nested_terms`].
    pub(super) nested_terms: bool,
}

/// The variables a rule may use; each is bound by `dom(V)`.
const VARS: [&str; 2] = ["X", "Y"];

impl Gen {
    pub(super) fn feature(&mut self, f: &'static str) {
        self.features.push(f);
    }

    /// A constant of the domain.
    pub(super) fn constant(&mut self) -> String {
        self.rng.range(1, self.d).to_string()
    }

    /// A term over the rule's variables `vars` (or a constant).
    pub(super) fn simple(&mut self, vars: &[&str]) -> String {
        if !vars.is_empty() && self.rng.chance(70) {
            self.rng.pick(vars).to_string()
        } else {
            self.constant()
        }
    }

    /// An atom (no sign) over `vars`.
    pub(super) fn atom(&mut self, vars: &[&str]) -> String {
        if self.nested_terms && self.rng.chance(15) {
            return self.nested_atom(vars);
        }
        match self.rng.below(9) {
            0 | 1 => format!("p({})", self.simple(vars)),
            2 | 3 => format!("q({})", self.simple(vars)),
            4 => format!("r({},{})", self.simple(vars), self.simple(vars)),
            5 => "s".to_string(),
            6 => "t".to_string(),
            7 => {
                self.feature("function");
                format!("v(f({}))", self.simple(vars))
            }
            _ => {
                self.feature("classical-negation");
                format!("-{}({})", self.rng.pick(&["p", "q"]), self.simple(vars))
            }
        }
    }

    /// Facts with a pool and a function symbol.
    fn fact(&mut self) -> String {
        if self.nested_terms && self.rng.chance(30) {
            return self.nested_fact();
        }
        self.feature("pool");
        let a = self.constant();
        let b = self.constant();
        match self.rng.below(3) {
            0 => format!("q({a};{b})."),
            1 => format!("r({a},({b};{a}))."),
            _ => format!("v(f({a})). p({b})."),
        }
    }

    /// An arithmetic term over `vars`.
    pub(super) fn arith(&mut self, vars: &[&str]) -> String {
        if self.nested_terms && self.rng.chance(25) {
            return self.nested_arith(vars);
        }
        let a = self.simple(vars);
        let b = self.simple(vars);
        self.feature("arithmetic");
        match self.rng.below(12) {
            0 => format!("{a}+{b}"),
            1 => format!("{a}-{b}"),
            2 => format!("{a}*{b}"),
            3 => format!("{a}/{b}"),
            4 => format!("{a}\\{b}"),
            5 => format!("{a}**{b}"),
            6 => format!("({a}&{b})"),
            7 => format!("({a}?{b})"),
            8 => format!("({a}^{b})"),
            9 => format!("~{a}"),
            10 => format!("|{a}-{b}|"),
            11 if self.rng.chance(30) => {
                // Division by zero: clingo drops the instance (with an info message).
                self.feature("undefined-arithmetic");
                format!("{a}/({b}-{b})")
            }
            _ => a,
        }
    }

    /// A comparison over `vars` (also strings, tuples, `#inf`/`#sup`).
    fn comparison(&mut self, vars: &[&str]) -> String {
        self.feature("comparison");
        if self.nested_terms && self.rng.chance(20) {
            return self.nested_comparison(vars);
        }
        let op = *self.rng.pick(&["=", "!=", "<", "<=", ">", ">="]);
        match self.rng.below(10) {
            0 => {
                self.feature("string");
                format!("\"a\" {op} \"b\"")
            }
            1 => {
                self.feature("tuple");
                format!("({},1) {op} (1,{})", self.simple(vars), self.simple(vars))
            }
            2 => {
                self.feature("#inf/#sup");
                format!(
                    "{} {op} {}",
                    self.simple(vars),
                    self.rng.pick(&["#inf", "#sup"])
                )
            }
            _ => format!("{} {op} {}", self.arith(vars), self.arith(vars)),
        }
    }

    /// An aggregate over `vars` with one or two guards.
    fn aggregate(&mut self, vars: &[&str]) -> String {
        let x = self.simple(vars);
        if self.negated_conditions && self.rng.chance(25) {
            return self.negated_aggregate(vars);
        }
        let (name, elements) = match self.rng.below(5) {
            0 => ("#count", format!("Z : p(Z); Z : q(Z), Z != {x}")),
            1 => ("#sum", format!("Z,a : q(Z); -{x},b : s; 1,c : not t")),
            2 => ("#sum+", format!("Z : r({x},Z); 2 : t")),
            3 => ("#min", "Z : p(Z); Z : -q(Z)".to_string()),
            _ => ("#max", format!("Z : q(Z); {x} : s")),
        };
        self.feature(name);
        self.feature("aggregate");
        let bound = |g: &mut Gen| -> String {
            if (name == "#min" || name == "#max") && g.rng.chance(25) {
                g.feature("#inf/#sup");
                g.rng.pick(&["#inf", "#sup"]).to_string()
            } else if g.rng.chance(30) {
                g.simple(vars)
            } else {
                g.rng.range(-1, g.d + 2).to_string()
            }
        };
        let op = *self.rng.pick(&["=", "!=", "<", "<=", ">", ">="]);
        match self.rng.below(3) {
            0 => format!("{name} {{ {elements} }} {op} {}", bound(self)),
            1 => format!("{} {op} {name} {{ {elements} }}", bound(self)),
            _ => {
                let lo = bound(self);
                let hi = bound(self);
                format!("{lo} <= {name} {{ {elements} }} < {hi}")
            }
        }
    }

    /// A body literal over `vars`.
    pub(super) fn literal(&mut self, vars: &[&str]) -> String {
        if self.negated_conditions && self.rng.chance(20) {
            return self.negated_conditional(vars);
        }
        match self.rng.below(20) {
            0..=6 => self.atom(vars),
            7..=9 => {
                self.feature("not");
                format!("not {}", self.atom(vars))
            }
            10 => {
                self.feature("not-not");
                format!("not not {}", self.atom(vars))
            }
            11..=13 => self.comparison(vars),
            14 | 15 => self.aggregate(vars),
            16 => {
                self.feature("conditional-literal");
                format!("p(Z) : dom(Z), Z != {}", self.simple(vars))
            }
            17 => {
                self.feature("anonymous-variable");
                "r(_,1)".to_string()
            }
            18 => {
                self.feature("#true/#false");
                self.rng.pick(&["#true", "not #false"]).to_string()
            }
            _ => {
                self.feature("pool");
                format!("q((1;{}))", self.simple(vars))
            }
        }
    }

    /// `dom(V)` binders, then 0–2 random literals.
    fn body_lits(&mut self, vars: &[&str]) -> Vec<String> {
        let mut lits: Vec<String> = vars.iter().map(|v| format!("dom({v})")).collect();
        for _ in 0..self.rng.range(0, 2) {
            let l = self.literal(vars);
            lits.push(l);
        }
        lits
    }

    /// [`Gen::body_lits`] as text.
    fn body(&mut self, vars: &[&str]) -> String {
        let lits = self.body_lits(vars);
        join_body(&lits)
    }

    fn vars(&mut self) -> Vec<&'static str> {
        VARS[..self.rng.below(3) as usize].to_vec()
    }

    /// `:- body.` suffix: ` :- body` or nothing.
    pub(super) fn rule_body(&mut self, vars: &[&str]) -> String {
        let b = self.body(vars);
        if b.is_empty() {
            String::new()
        } else {
            format!(" :- {b}")
        }
    }

    fn rule(&mut self) -> String {
        if self.negated_conditions && self.rng.chance(15) {
            return self.negated_loop();
        }
        let vars = self.vars();
        match self.rng.below(100) {
            0..=24 => {
                self.feature("normal");
                let h = self.head_atom(&vars);
                format!("{h}{}.", self.rule_body(&vars))
            }
            25..=44 => self.choice(&vars),
            45..=57 => {
                self.feature("disjunction");
                let a = self.head_atom(&vars);
                let b = self.head_atom(&vars);
                if self.negated_conditions && self.rng.chance(30) {
                    let e = self.negated_head_element();
                    format!("{a} ; {e}{}.", self.rule_body(&vars))
                } else if self.rng.chance(25) {
                    self.feature("conditional-literal");
                    format!("{a} ; q(Z) : dom(Z), Z > 1{}.", self.rule_body(&vars))
                } else {
                    format!("{a} ; {b}{}.", self.rule_body(&vars))
                }
            }
            58..=69 => {
                self.feature("constraint");
                let mut b = self.body_lits(&vars);
                let l = self.literal(&vars);
                b.push(l);
                format!(":- {}.", join_body(&b))
            }
            70..=84 => {
                // An aggregate in the body, sure to appear.
                let h = self.head_atom(&vars);
                let agg = self.aggregate(&vars);
                let mut b = self.body_lits(&vars);
                b.push(agg);
                format!("{h} :- {}.", join_body(&b))
            }
            85..=89 => {
                self.feature("head-aggregate");
                self.feature("aggregate");
                format!(
                    "#count {{ Z : p(Z) : dom(Z) }} <= 1{}.",
                    self.rule_body(&vars)
                )
            }
            90..=93 => {
                self.feature("#const");
                let define = if self.constant_defined {
                    String::new()
                } else {
                    self.constant_defined = true;
                    format!("#const n = {}. ", self.constant())
                };
                format!("{define}q(n){}.", self.rule_body(&vars))
            }
            94..=96 => {
                self.feature("#defined");
                format!("#defined u/1. s :- u({}).", self.constant())
            }
            _ => {
                self.feature("arithmetic");
                let x = self.simple(&vars);
                format!("q(({x}\\{d})+1){}.", self.rule_body(&vars), d = self.d)
            }
        }
    }

    /// A head atom over `vars` (never a comparison).
    fn head_atom(&mut self, vars: &[&str]) -> String {
        self.atom(vars)
    }

    fn choice(&mut self, vars: &[&str]) -> String {
        self.feature("choice");
        let a = self.head_atom(vars);
        let elements = match self.rng.below(3) {
            0 => a,
            1 => {
                let b = self.head_atom(vars);
                format!("{a}; {b}")
            }
            _ if self.negated_conditions && self.rng.chance(40) => {
                let e = self.negated_head_element();
                format!("{a}; {e}")
            }
            _ => {
                self.feature("conditional-literal");
                format!("{a}; p(Z) : dom(Z)")
            }
        };
        let n = self.rng.range(0, 2);
        let m = self.rng.range(n, 3);
        let body = self.rule_body(vars);
        match self.rng.below(4) {
            0 => format!("{{ {elements} }}{body}."),
            1 => {
                self.feature("choice-bounds");
                format!("{n} {{ {elements} }} {m}{body}.")
            }
            2 => {
                self.feature("choice-bounds");
                format!("{{ {elements} }} = {n}{body}.")
            }
            _ => {
                self.feature("choice-bounds");
                format!("{n} <= {{ {elements} }}{body}.")
            }
        }
    }

    fn optimization(&mut self) -> String {
        let p = self.rng.range(0, 2);
        match self.rng.below(3) {
            0 => {
                self.feature("weak-constraint");
                let w = self.rng.range(-2, 3);
                format!(":~ p(X), not q(X). [{w}@{p}, X]\n:~ s. [1@{p}, s]")
            }
            1 => {
                self.feature("#minimize");
                format!("#minimize {{ X@{p},p : p(X); -1@{p},t : t; 2@{p},X,Y : r(X,Y) }}.")
            }
            _ => {
                self.feature("#maximize");
                format!("#maximize {{ 1@{p},X : q(X); X@{p},v : v(f(X)) }}.")
            }
        }
    }

    /// A CR-rule: its aspire text and its clingo translation (module doc).
    fn cr_rule(&mut self, i: i64, priority: i32) -> (String, String) {
        self.feature("cr-rule");
        let vars = self.vars();
        let h = self.head_atom(&vars);
        // Never an empty body: `h :+ .` is not worth a syntax question.
        let mut lits = self.body_lits(&vars);
        let l = self.literal(&vars);
        lits.push(l);
        let body = join_body(&lits);
        let args = if vars.is_empty() {
            String::new()
        } else {
            format!("({})", vars.join(","))
        };
        // The cost `[1@P]` is written out unless it is the default `[1@0]` (sometimes).
        let annotation = if priority != 0 || self.rng.chance(50) {
            format!(" [1@{priority}]")
        } else {
            String::new()
        };
        // A named rule's instances are named by its variables, as aspire names an
        // unnamed rule's instances: each applied instance costs 1.
        let (aspire, name) = if self.rng.chance(50) {
            let name = format!("cr{i}{args}");
            (format!("{name}: {h} :+ {body}.{annotation}"), name)
        } else {
            let name = if vars.is_empty() {
                format!("cr_unnamed({i})")
            } else {
                format!("cr_unnamed({i},{})", vars.join(","))
            };
            (format!("{h} :+ {body}.{annotation}"), name)
        };
        let appl = format!("cr_appl({name})");
        let translated = format!(
            "{{ {appl} }} :- {body}.\n{h} :- {appl}; {body}.\n#minimize {{ 1@{priority},{name} : {appl} }}."
        );
        (aspire, translated)
    }
}

/// Joins body literals: `, ` in general, `; ` after a literal with a condition (a
/// conditional literal's condition would otherwise swallow the next literal).
fn join_body(lits: &[String]) -> String {
    let mut out = String::new();
    for (i, l) in lits.iter().enumerate() {
        if i > 0 {
            out.push_str(if lits[i - 1].contains(" : ") {
                "; "
            } else {
                ", "
            });
        }
        out.push_str(l);
    }
    out
}

#[cfg(test)]
#[path = "lp_tests.rs"]
mod tests;
