//! The statistics tree: a control's figures as nested maps of numbers, under clingo's
//! names where aspire has the same figure (`summary.models.enumerated`,
//! `solving.solvers.choices`, `problem.lp.atoms`, …), as clingo's `Control.statistics`.
//!
//! The tree is built when asked for, from the summary of the last solve call, the
//! solver's counters and the grounder's; it holds no state of its own. Values are
//! `f64`, as clingo's are. Figures aspire does not compute are absent, never made up:
//! a reader that finds a key can trust its value.

use crate::control::Control;
use aspire_solve::Satisfiability;

/// A node of the statistics tree: a number, a list, or a map with keys in a fixed order.
#[derive(Clone, Debug, PartialEq)]
pub enum Statistic {
    /// A figure.
    Value(f64),
    /// A list of figures (the costs of the best model, most important level first).
    Array(Vec<Statistic>),
    /// Named children, in a fixed order.
    Map(Vec<(&'static str, Statistic)>),
}

impl Statistic {
    /// The node at a dotted path (`"summary.models.enumerated"`; a list's entries are
    /// numbered from 0), if there is one.
    ///
    /// # Example
    /// ```
    /// use aspire_engine::{Control, Options};
    /// let mut ctl = Control::new(Options { models: 0, ..Options::default() });
    /// ctl.add("base", &[], "{ a ; b }.").expect("parses");
    /// ctl.ground().expect("grounds");
    /// ctl.solve(&[], &mut |_, _| true).expect("solves");
    /// let stats = ctl.statistics();
    /// assert_eq!(stats.value("summary.models.enumerated"), Some(4.0));
    /// assert_eq!(stats.value("summary.exhausted"), Some(1.0));
    /// assert!(stats.value("solving.solvers.choices").is_some());
    /// assert_eq!(stats.value("no.such.key"), None);
    /// ```
    pub fn get(&self, path: &str) -> Option<&Statistic> {
        path.split('.')
            .filter(|k| !k.is_empty())
            .try_fold(self, |node, key| match node {
                Statistic::Map(children) => {
                    children.iter().find(|(k, _)| *k == key).map(|(_, c)| c)
                }
                Statistic::Array(items) => key.parse::<usize>().ok().and_then(|i| items.get(i)),
                Statistic::Value(_) => None,
            })
    }

    /// The figure at a dotted path, if the path names a figure.
    pub fn value(&self, path: &str) -> Option<f64> {
        match self.get(path)? {
            Statistic::Value(v) => Some(*v),
            _ => None,
        }
    }
}

fn map(children: Vec<(&'static str, Statistic)>) -> Statistic {
    Statistic::Map(children)
}

fn num(v: u64) -> Statistic {
    Statistic::Value(v as f64)
}

fn flag(b: bool) -> Statistic {
    Statistic::Value(if b { 1.0 } else { 0.0 })
}

impl Control {
    /// The statistics tree (see the module documentation): `summary` (the number of
    /// the last solve call, counted from 0 as clingo counts, and for the last call that
    /// ended its result, 1 sat, 2 unsat, 0 unknown, as clingo's, `exhausted`, `signal`,
    /// `costs`, `models.enumerated` and `models.optimal`), `solving.solvers` (the search
    /// counters), `problem.lp` and `problem.generator` (the sizes of the solver's
    /// program, and its ground rules), and `problem.ground` (the rules and atoms
    /// grounded so far, the grounding time in seconds).
    pub fn statistics(&self) -> Statistic {
        // clingo numbers the calls from 0: `call` is the last call's number (0 before any).
        let mut summary = vec![("call", num(self.calls.saturating_sub(1)))];
        if let Some(s) = &self.last_call.1 {
            let result = match s.result {
                Satisfiability::Sat => 1.0,
                Satisfiability::Unsat => 2.0,
                Satisfiability::Unknown => 0.0,
            };
            summary.extend([
                ("result", Statistic::Value(result)),
                ("exhausted", flag(s.exhausted)),
                ("signal", flag(s.interrupted)),
                (
                    "costs",
                    Statistic::Array(
                        s.costs
                            .iter()
                            .map(|&c| Statistic::Value(c as f64))
                            .collect(),
                    ),
                ),
                (
                    "models",
                    map(vec![
                        ("enumerated", num(s.models)),
                        ("optimal", num(s.optimal_models)),
                    ]),
                ),
            ]);
        }
        let mut root = vec![("summary", map(summary))];
        let g = self.ground_stats();
        let ground = map(vec![
            ("rules", num(self.program.rules.len() as u64)),
            ("atoms", num(self.program.atom_count as u64)),
            ("time", Statistic::Value(g.total_time.as_secs_f64())),
        ]);
        let mut problem = vec![("ground", ground)];
        if let Some(solver) = &self.solver {
            let st = solver.stats();
            root.push((
                "solving",
                map(vec![(
                    "solvers",
                    map(vec![
                        ("choices", num(st.choices)),
                        ("conflicts", num(st.conflicts)),
                        ("restarts", num(st.restarts)),
                        (
                            "extra",
                            map(vec![
                                ("learnt_clauses", num(st.learnt)),
                                ("propagations", num(st.propagations)),
                            ]),
                        ),
                    ]),
                )]),
            ));
            problem.push((
                "lp",
                map(vec![
                    ("atoms", num(st.atoms)),
                    ("bodies", num(st.bodies)),
                    ("rules", num(self.program.rules.len() as u64)),
                ]),
            ));
            problem.push((
                "generator",
                map(vec![
                    ("vars", num(st.variables)),
                    ("constraints", num(st.clauses)),
                ]),
            ));
        }
        root.push(("problem", map(problem)));
        map(root)
    }
}
