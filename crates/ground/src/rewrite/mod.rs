//! The rewrite pipeline: from parsed statements to the grounder's rules.
//!
//! Each pass is a module of its own, documented *before ⇒ after*, and they run in this
//! order on every statement of the parts being grounded:
//!
//! 1. [`consts`]: `#const` values and `#program` parameters are substituted;
//! 2. [`cr`]: CR-rules become a choice, a rule and a marked weak constraint;
//! 3. [`unpool`]: pools are expanded;
//! 4. [`heads`]: choices with bounds or conditions, head aggregates and literal heads
//!    become plain choices and integrity constraints;
//! 5. [`lower`]: variables are scoped and numbered, intervals and anonymous variables
//!    are replaced, constants are folded, weak constraints and `#minimize` become rules
//!    with a minimize head;
//! 6. [`project`]: anonymous variables (`_`) are projected out of body literals and
//!    negated head literals; a named variable that occurs once is kept, as in gringo
//!    (instances that differ only in such a variable are merged later, by
//!    [`crate::instantiate::dedupe`]).
//!
//! The result is checked for safety ([`crate::analyze::safety`]) before it is grounded.

pub mod consts;
pub mod cr;
pub mod heads;
pub mod lower;
pub mod project;
pub mod unpool;
pub mod visit;

use crate::ir::{self, OriginId};
use aspire_base::{Diagnostics, HashMap, StrId};
use aspire_syntax::ast::{self, Project, Show, StatementKind};
use consts::Consts;
use lower::{Directives, HeadIn, Lowerer};

fn sig(s: &ast::Signature) -> ir::Sig {
    ir::Sig {
        name: s.name,
        arity: s.arity,
        negated: s.negated,
    }
}

/// Lowers one statement (of a part with parameters `params`), appending its rules.
#[allow(clippy::too_many_arguments)]
pub fn statement(
    stmt: &ast::Statement,
    origin: OriginId,
    consts: &Consts,
    params: &HashMap<StrId, ast::Term>,
    cr_index: &mut u32,
    lw: &mut Lowerer<'_>,
    rules: &mut Vec<ir::Rule>,
    directives: &mut Directives,
) {
    let mut kind = stmt.kind.clone();
    visit::statement_terms(&mut kind, &mut |t| consts::substitute(t, consts, params));
    let staged: Vec<(StatementKind, bool)> = match kind {
        StatementKind::CrRule(r) => {
            *cr_index += 1;
            cr::rewrite(&r, *cr_index, lw.symbols.strings_mut())
        }
        other => vec![(other, false)],
    };
    let span = stmt.span;
    for (mut kind, cr) in staged {
        if !unpool::needed(&mut kind) {
            lower_one(kind, cr, span, origin, lw, rules, directives);
            continue;
        }
        for kind in unpool::statement(&kind) {
            lower_one(kind, cr, span, origin, lw, rules, directives);
        }
    }
}

fn lower_one(
    kind: StatementKind,
    cr: bool,
    span: aspire_base::Span,
    origin: OriginId,
    lw: &mut Lowerer<'_>,
    rules: &mut Vec<ir::Rule>,
    directives: &mut Directives,
) {
    let mut lowered: Vec<ir::Rule> = Vec::new();
    let mut push = |r: Option<ir::Rule>| lowered.extend(r);
    match kind {
        StatementKind::Rule(r) => {
            let mut diags = Diagnostics::new();
            let parts = heads::rule(r, lw.symbols.strings_mut(), &mut diags);
            lw.diags.append(&mut diags);
            for r in parts {
                push(lw.rule(HeadIn::Rule(&r.head), &r.body, &[], span, origin));
            }
        }
        StatementKind::Weak(w) => {
            push(lw.rule(
                HeadIn::Minimize {
                    weight: &w.weight,
                    priority: w.priority.as_ref(),
                    terms: &w.terms,
                    negate: false,
                    cr,
                },
                &w.body,
                &[],
                span,
                origin,
            ));
        }
        StatementKind::Optimize(o) => {
            for e in &o.elements {
                push(lw.rule(
                    HeadIn::Minimize {
                        weight: &e.weight,
                        priority: e.priority.as_ref(),
                        terms: &e.terms,
                        negate: o.maximize,
                        cr: false,
                    },
                    &[],
                    &e.condition,
                    span,
                    origin,
                ));
            }
        }
        StatementKind::Show(Show::Nothing) => directives.show_nothing = true,
        StatementKind::Show(Show::Signature(s)) => directives.show.push((sig(&s), s.span)),
        StatementKind::Show(Show::Term { term, body }) => {
            push(lw.rule(HeadIn::Show(&term), &body, &[], span, origin));
        }
        StatementKind::Project(Project::Signature(s)) => directives.project.push(sig(&s)),
        StatementKind::Project(Project::Atom { atom, body }) => {
            push(lw.rule(HeadIn::Project(&atom), &body, &[], span, origin));
        }
        StatementKind::External(e) => {
            push(lw.rule(
                HeadIn::External(&e.atom, e.value.as_ref()),
                &e.body,
                &[],
                span,
                origin,
            ));
        }
        StatementKind::Defined(s) => directives.defined.push(sig(&s)),
        StatementKind::Heuristic(h) => {
            push(lw.rule(HeadIn::Heuristic(&h), &h.body, &[], span, origin));
        }
        StatementKind::Edge(e) => {
            for (u, v) in &e.pairs {
                push(lw.rule(HeadIn::Edge(u, v), &e.body, &[], span, origin));
            }
        }
        StatementKind::CrRule(_) => unreachable!("the CR pass ran before"),
        StatementKind::Const(_) | StatementKind::Include(_) | StatementKind::Program(_) => {}
    }
    for r in lowered {
        project::project(r, lw.preds, lw.symbols, lw.next_id, lw.projections, rules);
    }
}
