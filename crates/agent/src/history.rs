//! The agent's history: what it observed, attempted and saw happen, and the activities
//! it created (§2.1 of the seed).
//!
//! - `obs(F, B, I)`: fluent `F` was observed to have value `B` at step `I`;
//! - `hpd(A, B, I)`: action `A` happened (`true`) or not (`false`) at step `I`;
//! - `attempt(A, I)`: the agent attempted `A` at step `I`;
//! - `activity_component(AN, K, A)`, `activity_length(AN, L)`, `activity_goal(AN, G)`:
//!   an activity the agent started, recorded when it starts so that later steps know its
//!   plan (the TI's statics).
//!
//! The history only grows. Its fluents and actions are [`Symbol`]s of the history's own
//! [`SymbolTable`], the table of the run: the loop interns what the scenario says and
//! imports what the world and the reasoner find (`terms::import`). Each reasoning call gets
//! the history (or what was recorded since a [`Mark`]) as ground facts built directly
//! as syntax trees in the call's names ([`History::facts_since`]): nothing is printed
//! and parsed again. The facts are in record order (observations, occurrences,
//! attempts, activities), the order in which a text of them would be read.

use crate::terms::{constant, fact, int, term_of};
use aspire_base::Strings;
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::Statement;

/// An observation `obs(F, B, I)`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Observation {
    /// The fluent.
    pub fluent: Symbol,
    /// Its observed value.
    pub value: bool,
    /// The step.
    pub step: u32,
}

/// An occurrence `hpd(A, B, I)`: whether an action happened.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Occurrence {
    /// The action.
    pub action: Symbol,
    /// Whether it happened.
    pub happened: bool,
    /// The step.
    pub step: u32,
}

/// An attempt `attempt(A, I)`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Attempt {
    /// The action.
    pub action: Symbol,
    /// The step.
    pub step: u32,
}

/// A started activity: its name, plan and goal.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Activity {
    /// The activity's name (1, 2, …).
    pub name: u32,
    /// The plan: physical agent actions, component 1 first.
    pub plan: Vec<Symbol>,
    /// The goal (`my_goal`).
    pub goal: Symbol,
}

/// The history of one run, with the symbol table of its terms.
#[derive(Clone, Debug, Default)]
pub struct History {
    symbols: SymbolTable,
    /// `obs(F, B, I)`, in the order recorded.
    pub obs: Vec<Observation>,
    /// `hpd(A, B, I)`.
    pub hpd: Vec<Occurrence>,
    /// `attempt(A, I)`.
    pub attempts: Vec<Attempt>,
    /// The activities started so far.
    pub activities: Vec<Activity>,
    /// The explanation the agent holds: the diagnosis of its last reasoning step (the
    /// unobserved exogenous actions it assumed, with their steps), which the reasoners
    /// keep while it stays optimal (`crate::reasoner`). Not a fact of the history.
    pub explanation: Vec<(Symbol, u32)>,
}

/// How much of a history was recorded: the lengths of its lists.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Mark {
    obs: usize,
    hpd: usize,
    attempts: usize,
    activities: usize,
}

impl History {
    /// The table of the history's symbols.
    pub fn symbols(&self) -> &SymbolTable {
        &self.symbols
    }

    /// The table of the history's symbols, mutably (to intern what is recorded).
    pub fn symbols_mut(&mut self) -> &mut SymbolTable {
        &mut self.symbols
    }

    /// A symbol printed as clingo prints it.
    pub fn text(&self, s: Symbol) -> String {
        self.symbols.to_string(s)
    }

    /// Records an observation.
    pub fn observe(&mut self, fluent: Symbol, value: bool, step: u32) {
        self.obs.push(Observation {
            fluent,
            value,
            step,
        });
    }

    /// Records that `action` happened or not.
    pub fn happened(&mut self, action: Symbol, happened: bool, step: u32) {
        self.hpd.push(Occurrence {
            action,
            happened,
            step,
        });
    }

    /// Records an attempt.
    pub fn attempt(&mut self, action: Symbol, step: u32) {
        self.attempts.push(Attempt { action, step });
    }

    /// The observations of one step, in the order recorded.
    pub fn observed_at(&self, step: u32) -> Vec<(Symbol, bool)> {
        self.obs
            .iter()
            .filter(|o| o.step == step)
            .map(|o| (o.fluent, o.value))
            .collect()
    }

    /// How much is recorded now.
    pub fn mark(&self) -> Mark {
        Mark {
            obs: self.obs.len(),
            hpd: self.hpd.len(),
            attempts: self.attempts.len(),
            activities: self.activities.len(),
        }
    }

    /// The whole history as ground facts in the names of `strings`.
    pub fn facts(&self, strings: &mut Strings) -> Vec<Statement> {
        self.facts_since(Mark::default(), strings)
    }

    /// The facts recorded since `from`, in the names of `strings`: the observations,
    /// the occurrences, the attempts, then each activity's components, length and goal.
    pub fn facts_since(&self, from: Mark, strings: &mut Strings) -> Vec<Statement> {
        let mut out = Vec::new();
        let t = &self.symbols;
        let truth = |b: bool| if b { "true" } else { "false" };
        for o in &self.obs[from.obs..] {
            let name = strings.intern("obs");
            let args = vec![
                term_of(t, o.fluent, strings),
                constant(truth(o.value), strings),
                int(o.step as i32),
            ];
            out.push(fact(name, args));
        }
        for h in &self.hpd[from.hpd..] {
            let name = strings.intern("hpd");
            let args = vec![
                term_of(t, h.action, strings),
                constant(truth(h.happened), strings),
                int(h.step as i32),
            ];
            out.push(fact(name, args));
        }
        for a in &self.attempts[from.attempts..] {
            let name = strings.intern("attempt");
            let args = vec![term_of(t, a.action, strings), int(a.step as i32)];
            out.push(fact(name, args));
        }
        for act in &self.activities[from.activities..] {
            let n = act.name as i32;
            for (k, &a) in act.plan.iter().enumerate() {
                let name = strings.intern("activity_component");
                let args = vec![int(n), int(k as i32 + 1), term_of(t, a, strings)];
                out.push(fact(name, args));
            }
            let name = strings.intern("activity_length");
            out.push(fact(name, vec![int(n), int(act.plan.len() as i32)]));
            let name = strings.intern("activity_goal");
            let args = vec![int(n), term_of(t, act.goal, strings)];
            out.push(fact(name, args));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_syntax::spans::same_modulo_spans;

    #[test]
    fn facts_are_the_trees_of_their_text_in_record_order() {
        let mut h = History::default();
        let t = h.symbols_mut();
        let loc = t.parse("loc(rob1,office)").expect("a term");
        let select = t.parse("select(my_goal)").expect("a term");
        let start = t.parse("start(1)").expect("a term");
        let mv = t.parse("move(rob1,kitchen)").expect("a term");
        let goal = t.parse("my_goal").expect("a term");
        let odd = t.parse("f(\"s\",(a,-b),-3,#sup)").expect("a term");
        h.observe(loc, true, 0);
        h.happened(select, true, 0);
        h.happened(odd, false, 1);
        h.attempt(start, 1);
        h.activities.push(Activity {
            name: 1,
            plan: vec![mv],
            goal,
        });
        let text = "obs(loc(rob1,office),true,0).\nhpd(select(my_goal),true,0).\n\
             hpd(f(\"s\",(a,-b),-3,#sup),false,1).\nattempt(start(1),1).\n\
             activity_component(1,1,move(rob1,kitchen)).\nactivity_length(1,1).\n\
             activity_goal(1,my_goal).\n";
        let mut strings = Strings::new();
        let (_, parse) = aspire_syntax::parse_str("h.lp", text, &mut strings);
        assert!(parse.diagnostics.is_empty());
        // Built in a table that has seen the same names in the same order: the same
        // names, numbered alike.
        let mut strings2 = Strings::new();
        let built = h.facts(&mut strings2);
        assert_eq!(built.len(), parse.program.statements.len());
        for (a, b) in built.iter().zip(&parse.program.statements) {
            assert!(same_modulo_spans(a, b), "{a:?}\n{b:?}");
        }
        // What came after a mark.
        let m = h.mark();
        h.attempt(mv, 2);
        assert_eq!(h.facts_since(m, &mut strings2).len(), 1);
    }
}
