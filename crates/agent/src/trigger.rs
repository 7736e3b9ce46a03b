//! Triggered events as written: an `[[event]]` with `when` instead of `step`, read from
//! the scenario file into a [`Trigger`] (its condition and action parsed by
//! [`crate::condition`], its options checked), every error at its `file:line:col`.
//!
//! Reading is apart from running ([`crate::triggers`]): the scenario format needs the
//! one, and the other needs the compiled domain and the world, which the scenario
//! format must not know about.

use crate::condition::{self, Condition, Pattern};
use crate::item::{Item, inner_span, item};
use aspire_base::{Diagnostics, FileId, SourceMap, Span};
use serde::de::{self, Deserializer, SeqAccess, Visitor};
use std::fmt;
use toml::Spanned;

/// How a trigger picks among its candidates.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Pick {
    /// The first in printed order.
    First,
    /// In an order drawn uniformly.
    Random,
}

/// An `[[event]]` with `when`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Trigger {
    /// The condition's alternatives as written.
    pub when: Vec<Item>,
    /// The condition.
    pub condition: Condition,
    /// The action as written.
    pub action: Item,
    /// The action's pattern.
    pub template: Pattern,
    /// The probability of acting at a step where it could, in parts per million.
    pub chance_ppm: u32,
    /// How it picks among its candidates.
    pub pick: Pick,
    /// Whether it passes over candidates that would make the agent's action fail.
    pub spares_agent: bool,
    /// Whether it stays armed after its action happened (`repeat = true`): seeded
    /// random interference that can strike again and again over a long run.
    pub repeat: bool,
}

/// The optional fields of a triggered event, as read.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// `chance` and its span.
    pub chance: Option<(f64, Span)>,
    /// `pick` and its span.
    pub pick: Option<(String, Span)>,
    /// `spares_agent`.
    pub spares_agent: bool,
    /// `repeat`.
    pub repeat: bool,
}

impl Trigger {
    /// Reads a triggered event; errors go to `diags`.
    pub fn parse(
        when: Vec<Item>,
        action: Item,
        options: Options,
        sources: &SourceMap,
        diags: &mut Diagnostics,
    ) -> Option<Trigger> {
        let chance_ppm = match options.chance {
            None => 1_000_000,
            Some((c, _)) if (0.0..=1.0).contains(&c) => (c * 1e6).round() as u32,
            Some((c, span)) => {
                diags.error(span, format!("chance must be in 0..=1, not {c}"));
                1_000_000
            }
        };
        let pick = match options.pick {
            None => Pick::First,
            Some((p, _)) if p == "first" => Pick::First,
            Some((p, _)) if p == "random" => Pick::Random,
            Some((p, span)) => {
                diags.error(
                    span,
                    format!("unknown pick '{p}': use \"first\" or \"random\""),
                );
                Pick::First
            }
        };
        if when.is_empty() {
            diags.error(action.span, "`when` must name at least one condition");
            return None;
        }
        let condition = condition::parse_condition(&when, sources, diags);
        let template = condition::parse_template(&action, sources, diags);
        Some(Trigger {
            when,
            condition: condition?,
            action,
            template: template?,
            chance_ppm,
            pick,
            spares_agent: options.spares_agent,
            repeat: options.repeat,
        })
    }
}

/// `chance`, `pick`, `spares_agent` and `repeat` belong to triggered events only.
pub fn only_with_when(
    file: FileId,
    chance: Option<&Spanned<f64>>,
    pick: Option<&Spanned<String>>,
    spares_agent: Option<bool>,
    repeat: Option<&Spanned<bool>>,
    step: Span,
    diags: &mut Diagnostics,
) {
    let span = |r: std::ops::Range<usize>| Span::new(file, r.start as u32, r.end as u32);
    if let Some(c) = chance {
        diags.error(
            span(c.span()),
            "`chance` is for an event with `when`, not `step`",
        );
    }
    if let Some(p) = pick {
        diags.error(
            span(p.span()),
            "`pick` is for an event with `when`, not `step`",
        );
    }
    if let Some(r) = repeat {
        diags.error(
            span(r.span()),
            "`repeat` is for an event with `when`, not `step`",
        );
    }
    if spares_agent.is_some() {
        diags.error(
            step,
            "`spares_agent` is for an event with `when`, not `step`",
        );
    }
}

/// A `when` as read: one string or a list of alternatives (also the alternatives of a
/// trial specification's initial states: one fluent or a list of them).
#[derive(Debug)]
pub enum RawWhen {
    /// `"…"`.
    One(String),
    /// `["…", "…"]`.
    Many(Vec<Spanned<String>>),
}

impl<'de> serde::Deserialize<'de> for RawWhen {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<RawWhen, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawWhen;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a condition (a string) or a list of conditions")
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<RawWhen, E> {
                Ok(RawWhen::One(s.to_string()))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<RawWhen, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = seq.next_element::<Spanned<String>>()? {
                    v.push(x);
                }
                Ok(RawWhen::Many(v))
            }
        }
        d.deserialize_any(V)
    }
}

/// The alternatives of a `when` as scenario items.
pub fn when_items(file: FileId, w: &Spanned<RawWhen>) -> Vec<Item> {
    match w.get_ref() {
        RawWhen::One(text) => vec![Item {
            text: text.trim().to_string(),
            span: inner_span(file, &Spanned::new(w.span(), String::new())),
        }],
        RawWhen::Many(v) => v.iter().map(|s| item(file, s)).collect(),
    }
}
