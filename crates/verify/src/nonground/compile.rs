//! From the parsed programs to the checker's statements (`ir`).
//!
//! What a one-shot run grounds is the `base` part: the statements before any
//! `#program` and after `#program base.`, of every file (each file starts in `base`;
//! included files are separate programs, loaded by the engine). For each statement:
//!
//! - constants are substituted and pools listed ([`Unpool`]);
//! - a pool in a body literal, a head literal, a disjunct's literal or a guard makes
//!   separate statements (every combination); a pool in the element of a choice, an
//!   aggregate, a condition or a disjunct's condition makes separate elements;
//! - a `#minimize`/`#maximize` element is a statement of its own, as a weak constraint
//!   whose body is its condition;
//! - an unnamed CR-rule gets the engine's name `#cr(k, X1, …, Xn)`: `k` numbers the
//!   CR-rules of the base part from 1 in load order, `X1, …, Xn` are the variables of
//!   its head literals and then of its plain body literals, in order of first
//!   occurrence (docs/language.md); the applied names are read from the model;
//! - variables are numbered, each `_` fresh; the variables of a conditional literal or
//!   an aggregate that also occur outside every condition and element are its
//!   `globals` (`ir`), the others its local variables.
//!
//! Rules, literals and terms below the statement level are lowered in `lower`.
//!
//! `#project` (it selects which answer sets are printed, not what one is),
//! `#heuristic` (heuristics never change answer sets) and `#defined` are not
//! statements of the check. An external function call `@f(…)` cannot be evaluated
//! without its script and makes the program unsupported.

use super::NgError;
use super::consts::Consts;
use super::eval;
use super::ir::*;
use super::unpool::Unpool;
use aspire_base::{HashMap, StrId};
use aspire_program::SymbolTable;
use aspire_syntax::ast::{self, BodyLiteral, StatementKind, TermKind};

/// Compiles the base part of `programs`.
pub fn compile(
    programs: &[ast::Program],
    consts: &Consts,
    tab: &mut SymbolTable,
) -> Result<Vec<Stmt>, NgError> {
    let mut c = Compiler {
        up: Unpool { consts },
        tab,
        cr_index: 0,
    };
    let mut out = Vec::new();
    for p in programs {
        let mut base = true;
        for st in &p.statements {
            if let StatementKind::Program(d) = &st.kind {
                base = c.tab.str(d.name.name) == "base" && d.params.is_empty();
                continue;
            }
            if base {
                c.statement(st, &mut out)?;
            }
        }
    }
    Ok(out)
}

/// The variables of one statement while it is compiled.
#[derive(Default)]
pub(super) struct Sc {
    pub(super) scope: Scope,
    map: HashMap<StrId, Var>,
}

impl Sc {
    pub(super) fn var(&mut self, id: StrId, tab: &SymbolTable) -> Var {
        if let Some(&v) = self.map.get(&id) {
            return v;
        }
        let v = self.fresh(tab.str(id).to_string(), false);
        self.map.insert(id, v);
        v
    }

    pub(super) fn fresh(&mut self, name: String, anonymous: bool) -> Var {
        self.scope.names.push(name);
        self.scope.anonymous.push(anonymous);
        self.scope.names.len() - 1
    }
}

pub(super) struct Compiler<'a> {
    pub(super) up: Unpool<'a>,
    pub(super) tab: &'a mut SymbolTable,
    cr_index: u32,
}

impl Compiler<'_> {
    fn statement(&mut self, st: &ast::Statement, out: &mut Vec<Stmt>) -> Result<(), NgError> {
        let text = aspire_syntax::print::display(st, self.tab.strings()).to_string();
        let mut sc = Sc::default();
        let mut kinds: Vec<(Kind, Vec<Var>)> = Vec::new();
        match &st.kind {
            StatementKind::Rule(r) => {
                for (head, body) in self.rule(&r.head, &r.body, &mut sc)? {
                    kinds.push((Kind::Rule(Rule { head, body }), Vec::new()));
                }
            }
            StatementKind::CrRule(r) => {
                self.cr_index += 1;
                let name = match &r.name {
                    Some(n) => n.clone(),
                    None => self.cr_name(r),
                };
                let one = ast::Term {
                    span: r.span,
                    kind: TermKind::Int(1),
                };
                let zero = ast::Term {
                    span: r.span,
                    kind: TermKind::Int(0),
                };
                let w = r.weight.clone().unwrap_or(one);
                let p = r.priority.clone().unwrap_or(zero);
                let rules = self.rule(&r.head, &r.body, &mut sc)?;
                for ts in self.up.product(&[name, w, p]) {
                    let ts: Vec<Term> = ts
                        .iter()
                        .map(|t| self.term(t, &mut sc))
                        .collect::<Result<_, _>>()?;
                    let extra = vars_of(&ts);
                    for (head, body) in &rules {
                        let kind = Kind::Cr {
                            name: ts[0].clone(),
                            rule: Rule {
                                head: head.clone(),
                                body: body.clone(),
                            },
                            weight: ts[1].clone(),
                            priority: ts[2].clone(),
                        };
                        kinds.push((kind, extra.clone()));
                    }
                }
            }
            StatementKind::Weak(w) => {
                let zero = ast::Term {
                    span: w.span,
                    kind: TermKind::Int(0),
                };
                let mut terms = vec![w.weight.clone(), w.priority.clone().unwrap_or(zero)];
                terms.extend(w.terms.iter().cloned());
                let bodies = self.body(&w.body, &mut sc)?;
                self.weak(&terms, &bodies, false, &mut sc, &mut kinds)?;
            }
            StatementKind::Optimize(o) => {
                for e in &o.elements {
                    let zero = ast::Term {
                        span: e.span,
                        kind: TermKind::Int(0),
                    };
                    let mut terms = vec![e.weight.clone(), e.priority.clone().unwrap_or(zero)];
                    terms.extend(e.terms.iter().cloned());
                    let mut bodies = Vec::new();
                    for conj in self.up.conjunction(&e.condition) {
                        let lits = self.lits(&conj, &mut sc)?;
                        bodies.push(lits);
                    }
                    self.weak(&terms, &bodies, o.maximize, &mut sc, &mut kinds)?;
                }
            }
            StatementKind::Show(ast::Show::Nothing) => {
                kinds.push((Kind::Show(Show::Nothing), Vec::new()));
            }
            StatementKind::Show(ast::Show::Signature(s)) => {
                let show = Show::Sig(s.name, s.arity as usize, s.negated);
                kinds.push((Kind::Show(show), Vec::new()));
            }
            StatementKind::Show(ast::Show::Term { term, body }) => {
                let bodies = self.body(body, &mut sc)?;
                for t in self.up.term(term) {
                    let t = self.term(&t, &mut sc)?;
                    let extra = vars_of(std::slice::from_ref(&t));
                    for b in &bodies {
                        kinds.push((Kind::Show(Show::Term(t.clone(), b.clone())), extra.clone()));
                    }
                }
            }
            StatementKind::External(e) => {
                let value = match &e.value {
                    None => Term::Sym(self.tab.constant_str("false", false)),
                    Some(t) => {
                        let alts = self.up.term(t);
                        let [t] = &alts[..] else {
                            return Err(NgError::unsupported("an external's value with a pool"));
                        };
                        self.term(t, &mut sc)?
                    }
                };
                let bodies = self.body(&e.body, &mut sc)?;
                for a in self.up.atom(&e.atom) {
                    let a = self.atom(&a, &mut sc)?;
                    let mut extra = vars_of(&a.args);
                    extra.extend(vars_of(std::slice::from_ref(&value)));
                    for b in &bodies {
                        let kind = Kind::External(a.clone(), b.clone(), value.clone());
                        kinds.push((kind, extra.clone()));
                    }
                }
            }
            StatementKind::Edge(e) => {
                let mut pairs = Vec::new();
                for (u, v) in &e.pairs {
                    for uv in self.up.product(&[u.clone(), v.clone()]) {
                        pairs.push((self.term(&uv[0], &mut sc)?, self.term(&uv[1], &mut sc)?));
                    }
                }
                let extra: Vec<Var> = pairs
                    .iter()
                    .flat_map(|(u, v)| vars_of(&[u.clone(), v.clone()]))
                    .collect();
                for b in self.body(&e.body, &mut sc)? {
                    kinds.push((Kind::Edge(pairs.clone(), b), extra.clone()));
                }
            }
            StatementKind::Project(_)
            | StatementKind::Heuristic(_)
            | StatementKind::Defined(_)
            | StatementKind::Const(_)
            | StatementKind::Include(_)
            | StatementKind::Program(_) => {}
        }
        for (mut kind, extra) in kinds {
            set_globals(&mut kind, &extra);
            out.push(Stmt {
                kind,
                scope: sc.scope.clone(),
                text: text.clone(),
            });
        }
        Ok(())
    }

    /// The statements of one weak constraint or minimize element (`terms` are the
    /// weight, the priority and the tuple).
    fn weak(
        &mut self,
        terms: &[ast::Term],
        bodies: &[Vec<BodyElem>],
        negate: bool,
        sc: &mut Sc,
        kinds: &mut Vec<(Kind, Vec<Var>)>,
    ) -> Result<(), NgError> {
        for ts in self.up.product(terms) {
            let ts: Vec<Term> = ts
                .iter()
                .map(|t| self.term(t, sc))
                .collect::<Result<_, _>>()?;
            let extra = vars_of(&ts);
            for b in bodies {
                let kind = Kind::Weak {
                    body: b.clone(),
                    weight: ts[0].clone(),
                    priority: ts[1].clone(),
                    terms: ts[2..].to_vec(),
                    negate,
                };
                kinds.push((kind, extra.clone()));
            }
        }
        Ok(())
    }

    /// The engine's name of an unnamed CR-rule (module doc).
    fn cr_name(&mut self, r: &ast::CrRule) -> ast::Term {
        let mut vars: Vec<StrId> = Vec::new();
        let mut lits: Vec<&ast::Literal> = Vec::new();
        match &r.head {
            ast::Head::Literal(l) => lits.push(l),
            ast::Head::Disjunction(es) => lits.extend(es.iter().map(|e| &e.literal)),
            _ => {}
        }
        lits.extend(r.body.iter().filter_map(|b| match b {
            BodyLiteral::Literal(l) => Some(l),
            _ => None,
        }));
        for l in lits {
            match &l.kind {
                ast::LiteralKind::Atom(a) => {
                    for t in a.args.iter().chain(a.pool.iter().flatten()) {
                        ast_vars(t, &mut vars);
                    }
                }
                ast::LiteralKind::Comparison(c) => {
                    ast_vars(&c.left, &mut vars);
                    c.guards.iter().for_each(|g| ast_vars(&g.term, &mut vars));
                }
                ast::LiteralKind::Boolean(_) => {}
            }
        }
        let mut args = vec![ast::Term {
            span: r.span,
            kind: TermKind::Int(self.cr_index as i32),
        }];
        args.extend(vars.into_iter().map(|v| ast::Term {
            span: r.span,
            kind: TermKind::Var(v),
        }));
        ast::Term {
            span: r.span,
            kind: TermKind::Function {
                name: self.tab.strings_mut().intern("#cr"),
                args,
            },
        }
    }
}

/// The variables of some terms.
fn vars_of(ts: &[Term]) -> Vec<Var> {
    let mut out = Vec::new();
    for t in ts {
        eval::vars(t, &mut out);
    }
    out
}

/// Appends the variables of an AST term in order of first occurrence.
fn ast_vars(t: &ast::Term, out: &mut Vec<StrId>) {
    match &t.kind {
        TermKind::Var(v) if !out.contains(v) => out.push(*v),
        TermKind::Function { args, .. } | TermKind::Call { args, .. } => {
            args.iter().for_each(|a| ast_vars(a, out))
        }
        TermKind::Tuple(ts) | TermKind::Pool(ts) => ts.iter().for_each(|a| ast_vars(a, out)),
        TermKind::Unary(_, a) => ast_vars(a, out),
        TermKind::Binary(_, a, b) | TermKind::Interval(a, b) => {
            ast_vars(a, out);
            ast_vars(b, out);
        }
        _ => {}
    }
}

/// Sets the `globals` of every conditional literal and aggregate of a statement: their
/// variables that occur outside every condition and element (`extra`: the statement's
/// own terms, such as a weight or a shown term).
fn set_globals(kind: &mut Kind, extra: &[Var]) {
    let mut g: Vec<Var> = extra.to_vec();
    let (head, body): (Option<&mut Head>, &mut Vec<BodyElem>) = match kind {
        Kind::Rule(r) | Kind::Cr { rule: r, .. } => (Some(&mut r.head), &mut r.body),
        Kind::Weak { body, .. }
        | Kind::Show(Show::Term(_, body))
        | Kind::External(_, body, _)
        | Kind::Edge(_, body) => (None, body),
        Kind::Show(_) => return,
    };
    for e in body.iter() {
        match e {
            BodyElem::Lit(l) => super::body::lit_vars(l, &mut g),
            BodyElem::Agg(a) => a
                .left
                .iter()
                .chain(&a.right)
                .for_each(|x| eval::vars(&x.term, &mut g)),
            BodyElem::Cond(_) => {}
        }
    }
    match head.as_deref() {
        Some(Head::Lit(l)) => super::body::lit_vars(l, &mut g),
        Some(Head::Choice { left, right, .. }) => left
            .iter()
            .chain(right)
            .for_each(|x| eval::vars(&x.term, &mut g)),
        _ => {}
    }
    for e in body.iter_mut() {
        let mut vs = Vec::new();
        match e {
            BodyElem::Agg(a) => {
                // The guards' variables are not the elements': `X = #count{…}` binds X.
                for el in &a.elems {
                    el.tuple.iter().for_each(|t| eval::vars(t, &mut vs));
                    el.cond
                        .iter()
                        .for_each(|c| super::body::elem_vars(c, &mut vs));
                }
            }
            _ => super::body::elem_vars(e, &mut vs),
        }
        vs.retain(|v| g.contains(v));
        vs.sort_unstable();
        vs.dedup();
        match e {
            BodyElem::Cond(c) => c.globals = vs,
            BodyElem::Agg(a) => a.globals = vs,
            BodyElem::Lit(_) => {}
        }
    }
}
