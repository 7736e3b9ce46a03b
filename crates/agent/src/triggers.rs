//! Triggered events: exogenous actions that happen when the world's state and the
//! agent's attempted action satisfy a condition, once per run, or again and again with
//! `repeat = true`.
//!
//! At every step at which the agent acts, each trigger that has not happened yet
//! computes its candidates: its action under every binding of its condition
//! ([`crate::condition`]) on the true state and the agent's attempted action, kept only
//! if the world can execute it in the state (an
//! impossible action would not happen anyway, and "the first book not in the library"
//! means the first one that can be moved there). Then
//!
//! - with `chance` below 1, a draw decides whether the trigger acts at this step;
//! - `pick = "first"` takes the candidates in printed order, `pick = "random"` in an
//!   order drawn uniformly;
//! - with `spares_agent`, a candidate whose effects would make the agent's attempted
//!   action fail (the world lets exogenous actions win a clash, `crate::world`) is
//!   passed over: the event disturbs the world, not the robot's hand. The world is
//!   stepped on a copy to find out.
//!
//! The first candidate left happens with the step's other actions. No trigger fires at a
//! step of the controller (`select`, `abandon`): the Theory of Intentions rules out an
//! exogenous action concurrent with the controller's (rule 30), so the agent could never
//! explain it, and a scripted event at such a step is an error (`crate::scenario`). A trigger is spent
//! once its action has happened, unless it repeats: a repeating trigger with a `chance`
//! below 1 and `pick = "random"` is the seeded random interference of a long run (the
//! interference of the batch trials, [`crate::trials`], made to last); one whose candidates are all passed over, or whose
//! draw fails, stays armed for the next step. The draws come from one stream per run,
//! seeded by the scenario's `seed` ([`crate::rng`]), consumed in the order of the
//! triggers in the file: a run is deterministic, and two controllers given the same
//! seed see the same stream (although they may reach the triggers at other steps).

use crate::condition::{self, Situation, Value, Vocabulary};
use crate::domain::Knowledge;
use crate::error::Error;
use crate::rng::Rng;
use crate::scenario::Scenario;
use crate::trigger::{Pick, Trigger};
use crate::world::World;
use aspire_base::Diagnostics;

/// A triggered event chosen for a step: the trigger's index and its action.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fired {
    /// The trigger (in file order).
    pub index: usize,
    /// Its action, printed.
    pub action: String,
}

/// The triggers of one run.
#[derive(Clone, Debug)]
pub struct Triggers<'s> {
    triggers: &'s [Trigger],
    vocab: Vocabulary,
    spent: Vec<bool>,
    rng: Rng,
}

impl<'s> Triggers<'s> {
    /// The triggers of `scenario`, none spent.
    pub fn new(scenario: &'s Scenario, knowledge: &Knowledge) -> Triggers<'s> {
        Triggers {
            triggers: &scenario.triggers,
            vocab: vocabulary(knowledge),
            spent: vec![false; scenario.triggers.len()],
            rng: Rng::new(scenario.seed),
        }
    }

    /// The triggered events of a step of `world` whose other actions are `actions`
    /// (the agent's attempt or the controller's request first, then the scripted
    /// events); `attempt` is the agent's attempted action, `None` at a controller's step
    /// (where nothing fires).
    pub fn fire(
        &mut self,
        world: &World<'_>,
        actions: &[String],
        attempt: Option<&str>,
    ) -> Result<Vec<Fired>, Error> {
        if attempt.is_none() || self.spent.iter().all(|&s| s) {
            return Ok(Vec::new());
        }
        let attempt = attempt.and_then(Value::parse);
        let sit = Situation {
            state: world.state(),
            attempt: attempt.as_ref(),
        };
        let mut impossible = None;
        let mut fired: Vec<Fired> = Vec::new();
        for (index, t) in self.triggers.iter().enumerate() {
            if self.spent[index] {
                continue;
            }
            let mut candidates = condition::instances(&t.condition, &t.template, &self.vocab, &sit);
            if candidates.is_empty() {
                continue;
            }
            if impossible.is_none() {
                impossible = Some(world.impossible()?);
            }
            let impossible = impossible.as_ref().expect("just computed");
            candidates.retain(|c| !impossible.contains(c));
            if candidates.is_empty() || (t.chance_ppm < 1_000_000 && !self.rng.chance(t.chance_ppm))
            {
                continue;
            }
            if t.pick == Pick::Random {
                self.rng.shuffle(&mut candidates);
            }
            let mut step_actions: Vec<String> = actions.to_vec();
            step_actions.extend(fired.iter().map(|f| f.action.clone()));
            let chosen = if t.spares_agent {
                spared(world, &step_actions, candidates)?
            } else {
                candidates.into_iter().next()
            };
            if let Some(action) = chosen {
                fired.push(Fired { index, action });
            }
        }
        Ok(fired)
    }

    /// Steps `world` with `actions` (the agent's attempt or the controller's request
    /// first, then the scripted events) and the triggered events they set off; returns
    /// the transition (`happened` for `actions`, then for the triggered events) and the
    /// triggered events that happened.
    pub fn step(
        &mut self,
        world: &mut World<'_>,
        mut actions: Vec<String>,
        attempt: Option<&str>,
    ) -> Result<(crate::world::Transition, Vec<String>), Error> {
        let fired = self.fire(world, &actions, attempt)?;
        let n = actions.len();
        actions.extend(fired.iter().map(|f| f.action.clone()));
        let t = world.step(&actions)?;
        self.settle(&fired, &t.happened[n..]);
        let happened = fired
            .iter()
            .zip(&t.happened[n..])
            .filter(|(_, h)| **h)
            .map(|(f, _)| f.action.clone())
            .collect();
        Ok((t, happened))
    }

    /// Records which of the step's fired events happened (`happened[i]` for `fired[i]`):
    /// those are spent, unless they repeat.
    pub fn settle(&mut self, fired: &[Fired], happened: &[bool]) {
        for (f, &h) in fired.iter().zip(happened) {
            if h && !self.triggers[f.index].repeat {
                self.spent[f.index] = true;
            }
        }
    }
}

/// The first candidate with which the agent's actions of the step happen as they would
/// without it.
fn spared(
    world: &World<'_>,
    actions: &[String],
    candidates: Vec<String>,
) -> Result<Option<String>, Error> {
    let agent_happened = |t: &crate::world::Transition| t.happened.first().copied();
    let without = world.clone().step(actions)?;
    for c in candidates {
        let mut with: Vec<String> = actions.to_vec();
        with.push(c.clone());
        match world.clone().step(&with) {
            Ok(t) if agent_happened(&t) == agent_happened(&without) => return Ok(Some(c)),
            // A clash among the exogenous actions, or the agent's action made to fail.
            Ok(_) | Err(Error::World(_)) => {}
            Err(e) => return Err(e),
        }
    }
    Ok(None)
}

/// The vocabulary of the knowledge's physical domain.
pub fn vocabulary(k: &Knowledge) -> Vocabulary {
    Vocabulary::new(
        &k.fluents,
        k.sorts.iter(),
        &k.exogenous_actions,
        &k.agent_actions,
    )
}

/// Checks the scenario's triggers against the domain; errors go to `diags`.
pub fn check(scenario: &Scenario, knowledge: &Knowledge, diags: &mut Diagnostics) {
    let vocab = vocabulary(knowledge);
    for t in &scenario.triggers {
        condition::check(&t.condition, &t.template, &vocab, diags);
    }
}
