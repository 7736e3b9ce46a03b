//! The world: a simulator of the physical domain, its transitions computed by the engine.
//!
//! The true state is the set of physical inertial fluents that hold (all others are
//! false). A transition takes the state and the physical actions of one step (the
//! agent's attempted action and the scenario's exogenous events), drops the ones whose
//! executability conditions fail in the state (an impossible action does not happen),
//! and computes the next state with the domain's causal laws, state constraints and
//! inertia — the same AL translation the agent reasons with, so world and mind agree on
//! what actions do. When the step's actions together have no next state, the exogenous
//! ones win and the agent's physical action fails (docs/al.md, "The world of the
//! agent's runs"). Mental actions (`start`, `stop`, `finish`, `select`, `abandon`) are
//! the agent's and its controller's own: they always happen and do not touch the world.
//!
//! Sensing evaluates the sensor model (`senses(F,I)`, see [`crate::sensors`]) on the true
//! state: what the robot observes at each step. A sensed term that is not a physical
//! inertial fluent stops the run ([`WorldFailure::SensedNonFluent`]): its value is not
//! part of the state, and an observation of it would mislead the agent.

use crate::domain::Knowledge;
use crate::error::{Error, WorldFailure};
use crate::terms::{binary_at, import};
use aspire_engine::{Control, Options, Symbol, SymbolTable};
use std::collections::BTreeSet;
use std::fmt::Write as _;

/// The simulated world.
#[derive(Clone, Debug)]
pub struct World<'k> {
    knowledge: &'k Knowledge,
    state: BTreeSet<String>,
}

/// The result of one transition.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Transition {
    /// For each given action, whether it happened.
    pub happened: Vec<bool>,
}

impl Transition {
    /// The scripted events of a step (`events`, the transition's actions after the first,
    /// the agent's or the controller's) that happened, and those that did not.
    pub fn split_events(&self, events: Vec<String>) -> (Vec<String>, Vec<String>) {
        let (done, not): (Vec<_>, Vec<_>) = events
            .into_iter()
            .zip(self.happened.iter().skip(1))
            .partition(|(_, h)| **h);
        (
            done.into_iter().map(|(e, _)| e).collect(),
            not.into_iter().map(|(e, _)| e).collect(),
        )
    }
}

impl<'k> World<'k> {
    /// The world in the given state (the true fluents); checks it against the domain's
    /// state constraints.
    pub fn new(
        knowledge: &'k Knowledge,
        holds: impl IntoIterator<Item = String>,
    ) -> Result<World<'k>, Error> {
        let w = World {
            knowledge,
            state: holds.into_iter().collect(),
        };
        // The state must be closed and consistent: recompute it at step 0.
        let facts = w.state_facts() + "step(0).\n";
        let (ctl, model) = w.solve(&facts)?;
        let Some(model) = model else {
            return Err(Error::World(WorldFailure::InitialState));
        };
        let mut state = BTreeSet::new();
        for s in &model {
            if let Some(f) = holds_at(&ctl, *s, 0)
                && knowledge.fluents.contains(&f)
            {
                state.insert(f);
            }
        }
        Ok(World { knowledge, state })
    }

    /// The true physical fluents.
    pub fn state(&self) -> &BTreeSet<String> {
        &self.state
    }

    /// The physical defined fluents that hold in the current state (their definitions,
    /// the domain's state constraints, evaluated on it).
    pub fn defined_now(&self) -> Result<BTreeSet<String>, Error> {
        let facts = self.state_facts() + "step(0).\n";
        let (ctl, model) = self.solve(&facts)?;
        let model = model.ok_or(Error::World(WorldFailure::State))?;
        Ok(model
            .iter()
            .filter_map(|&s| holds_at(&ctl, s, 0))
            .filter(|f| self.knowledge.defined_fluents.contains(f))
            .collect())
    }

    fn state_facts(&self) -> String {
        let mut t = String::new();
        for f in &self.state {
            let _ = writeln!(t, "holds({f},0).");
        }
        t.push_str("-holds(F,0) :- physical_inertial_fluent(F), not holds(F,0).\n");
        t
    }

    /// Grounds and solves the world program with `facts`; returns the true atoms' symbols.
    fn solve(&self, facts: &str) -> Result<(Control, Option<Vec<Symbol>>), Error> {
        solve_world(self.knowledge, &self.knowledge.world, facts)
    }

    /// What the robot senses in the current state: `(fluent, value)` pairs, in the
    /// order of the printed fluents, the fluents symbols of `into`.
    pub fn sense(&self, into: &mut SymbolTable) -> Result<Vec<(Symbol, bool)>, Error> {
        let facts = self.state_facts() + "step(0).\n";
        let (ctl, model) = self.solve(&facts)?;
        let model = model.ok_or(Error::World(WorldFailure::State))?;
        let t = ctl.symbols();
        let mut out = Vec::new();
        for &s in &model {
            if let Some((f, 0)) = binary_at(t, s, "senses") {
                let text = t.to_string(f);
                if !self.knowledge.fluents.contains(&text) {
                    return Err(Error::World(WorldFailure::SensedNonFluent(text)));
                }
                let value = self.state.contains(&text);
                out.push((text, value, f));
            }
        }
        out.sort_by(|x, y| (&x.0, x.1).cmp(&(&y.0, y.1)));
        out.dedup_by(|x, y| (&x.0, x.1) == (&y.0, y.1));
        Ok(out
            .into_iter()
            .map(|(_, value, f)| (import(t, f, into), value))
            .collect())
    }

    /// Performs one step with the given actions (physical and mental); returns which
    /// happened and moves the world to the next state. An impossible action does not
    /// happen. When the actions' effects together have no next state, the exogenous
    /// actions win: the agent's physical action does not happen either (as when
    /// somebody takes away the book the robot reaches for), and the world moves by the
    /// others.
    pub fn step(&mut self, actions: &[String]) -> Result<Transition, Error> {
        let k = self.knowledge;
        let physical: Vec<&String> = actions
            .iter()
            .filter(|a| k.agent_actions.contains(*a) || k.exogenous_actions.contains(*a))
            .collect();
        let base = self.state_facts() + "step(0..1).\n";
        // Which physical actions are executable in the current state?
        let impossible: BTreeSet<String> = if physical.is_empty() {
            BTreeSet::new()
        } else {
            self.impossible()?
        };
        let mut happened: Vec<bool> = actions
            .iter()
            .map(|a| {
                let is_physical = k.agent_actions.contains(a) || k.exogenous_actions.contains(a);
                !is_physical || !impossible.contains(a)
            })
            .collect();
        let mut model = self.next_state(&base, actions, &happened)?;
        if model.is_none()
            && actions
                .iter()
                .zip(&happened)
                .any(|(a, &h)| h && k.agent_actions.contains(a))
        {
            // The actions' effects together contradict the domain (an exogenous move of a
            // book the robot picks up at the same step: the book would be in two
            // places). The exogenous actions win: the agent's physical actions fail.
            for (a, h) in actions.iter().zip(happened.iter_mut()) {
                if k.agent_actions.contains(a) {
                    *h = false;
                }
            }
            model = self.next_state(&base, actions, &happened)?;
        }
        let Some((ctl, model)) = model else {
            let (agent, exogenous) = physical
                .iter()
                .filter(|a| !impossible.contains(**a))
                .map(|a| a.to_string())
                .partition(|a| k.agent_actions.contains(a));
            return Err(Error::World(WorldFailure::NoNextState { agent, exogenous }));
        };
        let mut next = BTreeSet::new();
        for &s in &model {
            if let Some(f) = holds_at(&ctl, s, 1)
                && k.fluents.contains(&f)
            {
                next.insert(f);
            }
        }
        self.state = next;
        Ok(Transition { happened })
    }

    /// The physical actions (the agent's and exogenous) whose executability conditions
    /// fail in the current state, printed.
    pub fn impossible(&self) -> Result<BTreeSet<String>, Error> {
        let base = self.state_facts() + "step(0..1).\n";
        let (ctl, model) = self.solve(&base)?;
        let model = model.ok_or(Error::World(WorldFailure::State))?;
        let t = ctl.symbols();
        Ok(model
            .iter()
            .filter_map(|&s| binary_at(t, s, "impossible"))
            .filter(|(_, i)| *i == 0)
            .map(|(a, _)| t.to_string(a))
            .collect())
    }

    /// The world's program over the current state (`base`) with the actions that
    /// happen, solved: `None` when it has no answer set (no next state).
    fn next_state(
        &self,
        base: &str,
        actions: &[String],
        happened: &[bool],
    ) -> Result<Option<(Control, Vec<Symbol>)>, Error> {
        let k = self.knowledge;
        let mut facts = base.to_string();
        for (a, &h) in actions.iter().zip(happened) {
            if h && (k.agent_actions.contains(a) || k.exogenous_actions.contains(a)) {
                let _ = writeln!(facts, "occurs({a},0).");
            }
        }
        let (ctl, model) = self.solve(&facts)?;
        Ok(model.map(|m| (ctl, m)))
    }
}

/// Grounds and solves `program` (a program in the names of the world's symbol table,
/// the world's or one made from it) with `facts`; returns the control and the first
/// model's shown symbols, if there is a model.
pub(crate) fn solve_world(
    knowledge: &Knowledge,
    program: &aspire_syntax::ast::Program,
    facts: &str,
) -> Result<(Control, Option<Vec<Symbol>>), Error> {
    let mut ctl = Control::with_symbols(Options::default(), knowledge.world_symbols.clone());
    ctl.add_ast(program);
    ctl.add_text("<world>", facts);
    if let Err(error) = ctl.ground() {
        return Err(Error::WorldProgram {
            error,
            diagnostics: Some(ctl.diagnostics().render(ctl.sources())),
        });
    }
    let mut found = None;
    ctl.solve(&[], &mut |c, m| {
        found = Some(c.shown(m));
        false
    })
    .map_err(|error| Error::WorldProgram {
        error,
        diagnostics: None,
    })?;
    Ok((ctl, found))
}

/// `holds(F, step)` → `F` printed.
fn holds_at(ctl: &Control, s: Symbol, step: i32) -> Option<String> {
    let t = ctl.symbols();
    match binary_at(t, s, "holds") {
        Some((f, i)) if i == step => Some(t.to_string(f)),
        _ => None,
    }
}
