//! Checking a condition against the domain, and evaluating it on a situation.
//!
//! A binding maps the named variables to ground values. The literals that bind are
//! joined in the order written (each extends every binding so far by every match of its
//! atom), then the tests (`not`, comparisons) filter the bindings; the safety check has
//! made sure every variable a test or the action reads is bound by then.

use super::ast::{Atom, Condition, Literal, Pattern, Value};
use aspire_base::{Diagnostic, Diagnostics};
use std::collections::{BTreeMap, BTreeSet};

/// What a domain offers conditions: its fluents, sorts and actions, read once.
#[derive(Clone, Debug, Default)]
pub struct Vocabulary {
    /// Every physical inertial fluent, with its printed form, in printed order.
    fluents: Vec<(String, Value)>,
    /// The sorts of the physical domain and their elements.
    sorts: BTreeMap<String, Vec<Value>>,
    /// The physical exogenous actions, printed.
    exogenous: BTreeSet<String>,
    /// The names and arities of the actions the agent can attempt.
    agent_actions: BTreeSet<(String, usize)>,
    /// The physical agent actions.
    physical_agent_actions: Vec<Value>,
}

impl Vocabulary {
    /// The vocabulary of a domain given its printed fluents, sorts (name and printed
    /// elements), exogenous and agent actions.
    pub fn new<'a>(
        fluents: impl IntoIterator<Item = &'a String>,
        sorts: impl IntoIterator<Item = (&'a String, &'a Vec<String>)>,
        exogenous: &BTreeSet<String>,
        agent_actions: impl IntoIterator<Item = &'a String>,
    ) -> Vocabulary {
        let parse = |s: &String| Value::parse(s);
        let physical_agent_actions: Vec<Value> =
            agent_actions.into_iter().filter_map(parse).collect();
        let mut agent: BTreeSet<(String, usize)> = physical_agent_actions
            .iter()
            .filter_map(signature)
            .collect();
        // The agent's mental actions of the Theory of Intentions.
        agent.extend([
            ("start".to_string(), 1),
            ("stop".to_string(), 1),
            ("finish".to_string(), 0),
        ]);
        Vocabulary {
            fluents: fluents
                .into_iter()
                .filter_map(|f| Some((f.clone(), parse(f)?)))
                .collect(),
            sorts: sorts
                .into_iter()
                .map(|(n, xs)| (n.clone(), xs.iter().filter_map(parse).collect()))
                .collect(),
            exogenous: exogenous.clone(),
            agent_actions: agent,
            physical_agent_actions,
        }
    }
}

fn signature(v: &Value) -> Option<(String, usize)> {
    match v {
        Value::Fun(n, args) => Some((n.clone(), args.len())),
        _ => None,
    }
}

fn pattern_signature(p: &Pattern) -> Option<(String, usize)> {
    match p {
        Pattern::Fun(n, args, _) => Some((n.clone(), args.len())),
        _ => None,
    }
}

/// The situation of one step: the true state and the agent's attempted action.
#[derive(Copy, Clone, Debug)]
pub struct Situation<'a> {
    /// The true physical fluents, printed.
    pub state: &'a BTreeSet<String>,
    /// The action the agent attempts at the step, if any.
    pub attempt: Option<&'a Value>,
}

/// Checks a condition and an event's action against the domain: known fluents, sorts
/// and actions, safe variables. Errors go to `diags` at the place they are written.
pub fn check(cond: &Condition, action: &Pattern, vocab: &Vocabulary, diags: &mut Diagnostics) {
    let fluents: BTreeSet<(String, usize)> = vocab
        .fluents
        .iter()
        .filter_map(|(_, v)| signature(v))
        .collect();
    let exogenous_values: Vec<Value> = vocab
        .exogenous
        .iter()
        .filter_map(|a| Value::parse(a))
        .collect();
    let exogenous: BTreeSet<(String, usize)> =
        exogenous_values.iter().filter_map(signature).collect();
    // Whether a pattern could match one of `values` (a typo'd constant never would).
    let any = |p: &Pattern, values: &mut dyn Iterator<Item = &Value>| {
        for v in values {
            if matches(p, v, &mut Vec::new()) {
                return true;
            }
        }
        false
    };
    let none_matches = |p: &Pattern, what: &str, diags: &mut Diagnostics| {
        diags.push(Diagnostic::error(
            p.span(),
            format!("no {what} of the domain matches '{p}'"),
        ));
    };
    let atom = |a: &Atom, diags: &mut Diagnostics| match a {
        Atom::Fluent { pattern, .. } => match pattern_signature(pattern) {
            Some(sig) if fluents.contains(&sig) => {
                if !any(pattern, &mut vocab.fluents.iter().map(|(_, v)| v)) {
                    none_matches(pattern, "physical inertial fluent", diags);
                }
            }
            Some((n, k)) => diags.push(Diagnostic::error(
                pattern.span(),
                format!("unknown fluent '{n}/{k}': not a physical inertial fluent of the domain"),
            )),
            None => diags.push(Diagnostic::error(
                pattern.span(),
                "a fluent is expected here",
            )),
        },
        Atom::Sort {
            name,
            span,
            pattern,
        } => match vocab.sorts.get(name) {
            None => diags.push(Diagnostic::error(
                *span,
                format!("unknown sort '{name}': not a sort of the domain"),
            )),
            Some(xs) => {
                if !any(pattern, &mut xs.iter()) {
                    none_matches(pattern, &format!("element of sort '{name}'"), diags);
                }
            }
        },
        Atom::Attempt(p) => match pattern_signature(p) {
            Some((n, k)) if !vocab.agent_actions.contains(&(n.clone(), k)) => {
                diags.push(Diagnostic::error(
                    p.span(),
                    format!("unknown agent action '{n}/{k}'"),
                ));
            }
            Some(sig)
                if vocab
                    .physical_agent_actions
                    .iter()
                    .any(|v| signature(v) == Some(sig.clone()))
                    && !any(p, &mut vocab.physical_agent_actions.iter()) =>
            {
                none_matches(p, "physical agent action", diags);
            }
            _ => {}
        },
    };
    for conj in &cond.alternatives {
        let mut bound = BTreeSet::new();
        for lit in &conj.literals {
            match lit {
                Literal::Pos(a) => {
                    atom(a, diags);
                    let mut vars = Vec::new();
                    atom_pattern(a).vars(&mut vars);
                    bound.extend(vars.into_iter().map(|(v, _)| v));
                }
                Literal::Not(a, _) => atom(a, diags),
                Literal::Cmp { .. } => {}
            }
        }
        let mut unsafe_vars = Vec::new();
        for lit in &conj.literals {
            match lit {
                Literal::Not(a, _) => atom_pattern(a).vars(&mut unsafe_vars),
                Literal::Cmp { left, right, .. } => {
                    left.vars(&mut unsafe_vars);
                    right.vars(&mut unsafe_vars);
                }
                Literal::Pos(_) => {}
            }
        }
        action.vars(&mut unsafe_vars);
        for (v, span) in unsafe_vars {
            if !bound.contains(&v) {
                diags.push(Diagnostic::error(
                    span,
                    format!(
                        "unsafe variable '{v}': no fluent, '#sort(…)' or 'attempt(…)' of the condition binds it"
                    ),
                ));
            }
        }
    }
    check_anon(action, diags);
    match action {
        Pattern::Var(..) => {}
        Pattern::Fun(..) => {
            if let Some((n, k)) = pattern_signature(action)
                && !exogenous.contains(&(n.clone(), k))
            {
                diags.push(Diagnostic::error(
                    action.span(),
                    format!("unknown exogenous action '{n}/{k}'"),
                ));
            } else if !any(action, &mut exogenous_values.iter()) {
                none_matches(action, "exogenous action", diags);
            }
        }
        _ => diags.push(Diagnostic::error(
            action.span(),
            "an exogenous action is expected here",
        )),
    }
}

fn check_anon(p: &Pattern, diags: &mut Diagnostics) {
    match p {
        Pattern::Anon(s) => diags.push(Diagnostic::error(
            *s,
            "'_' in an action: nothing gives it a value",
        )),
        Pattern::Fun(_, args, _) => args.iter().for_each(|a| check_anon(a, diags)),
        _ => {}
    }
}

fn atom_pattern(a: &Atom) -> &Pattern {
    match a {
        Atom::Fluent { pattern, .. } | Atom::Attempt(pattern) | Atom::Sort { pattern, .. } => {
            pattern
        }
    }
}

type Binding = Vec<(String, Value)>;

/// Matches `p` against `v`, extending `b`; `false` (with `b` partly extended) if not.
fn matches(p: &Pattern, v: &Value, b: &mut Binding) -> bool {
    match (p, v) {
        (Pattern::Anon(_), _) => true,
        (Pattern::Var(x, _), _) => match b.iter().find(|(y, _)| y == x) {
            Some((_, bound)) => bound == v,
            None => {
                b.push((x.clone(), v.clone()));
                true
            }
        },
        (Pattern::Int(i, _), Value::Int(j)) => i == j,
        (Pattern::Str(s, _), Value::Str(t)) => s == t,
        (Pattern::Fun(f, ps, _), Value::Fun(g, vs)) => {
            f == g && ps.len() == vs.len() && ps.iter().zip(vs).all(|(p, v)| matches(p, v, b))
        }
        _ => false,
    }
}

/// The value of `p` under `b`; `None` if a variable is unbound or `p` has `_`.
fn ground(p: &Pattern, b: &Binding) -> Option<Value> {
    Some(match p {
        Pattern::Var(x, _) => b.iter().find(|(y, _)| y == x)?.1.clone(),
        Pattern::Anon(_) => return None,
        Pattern::Int(i, _) => Value::Int(*i),
        Pattern::Str(s, _) => Value::Str(s.clone()),
        Pattern::Fun(f, ps, _) => Value::Fun(
            f.clone(),
            ps.iter().map(|p| ground(p, b)).collect::<Option<_>>()?,
        ),
    })
}

/// The values an atom ranges over in the situation.
fn candidates<'v>(a: &Atom, vocab: &'v Vocabulary, sit: &Situation<'v>) -> Vec<&'v Value> {
    match a {
        Atom::Fluent { negative, .. } => vocab
            .fluents
            .iter()
            .filter(|(text, _)| sit.state.contains(text) != *negative)
            .map(|(_, v)| v)
            .collect(),
        Atom::Attempt(_) => sit.attempt.into_iter().collect(),
        Atom::Sort { name, .. } => vocab.sorts.get(name).into_iter().flatten().collect(),
    }
}

/// The event's actions in the situation: `action` under every binding that satisfies
/// an alternative of `cond`, those that are exogenous actions of the domain, printed,
/// sorted and without repetitions.
pub fn instances(
    cond: &Condition,
    action: &Pattern,
    vocab: &Vocabulary,
    sit: &Situation<'_>,
) -> Vec<String> {
    let mut out = BTreeSet::new();
    for conj in &cond.alternatives {
        let mut rows: Vec<Binding> = vec![Vec::new()];
        for lit in &conj.literals {
            if let Literal::Pos(a) = lit {
                let cands = candidates(a, vocab, sit);
                let p = atom_pattern(a);
                rows = rows
                    .iter()
                    .flat_map(|b| {
                        cands.iter().filter_map(move |v| {
                            let mut b = b.clone();
                            matches(p, v, &mut b).then_some(b)
                        })
                    })
                    .collect();
            }
        }
        rows.retain(|b| {
            conj.literals.iter().all(|lit| match lit {
                Literal::Pos(_) => true,
                Literal::Not(a, _) => {
                    let p = atom_pattern(a);
                    !candidates(a, vocab, sit)
                        .iter()
                        .any(|v| matches(p, v, &mut b.clone()))
                }
                Literal::Cmp { equal, left, right } => match (ground(left, b), ground(right, b)) {
                    (Some(l), Some(r)) => (l == r) == *equal,
                    _ => false,
                },
            })
        });
        for b in &rows {
            if let Some(a) = ground(action, b) {
                let text = a.to_string();
                if vocab.exogenous.contains(&text) {
                    out.insert(text);
                }
            }
        }
    }
    out.into_iter().collect()
}
