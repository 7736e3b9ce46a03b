//! Rewrite pass: lowering the AST to the grounder's rules ([`crate::ir`]).
//!
//! This last pass does the rewrites that need variable scopes:
//! - **variables** get rule-local numbers; a variable is *global* if it occurs outside
//!   every aggregate element, conditional literal and conditional disjunct, and *local*
//!   to its element otherwise (two elements' `X` are different variables);
//! - **anonymous variables** `_` become fresh variables;
//! - **intervals** in terms become a fresh variable bound by an interval literal in the
//!   same scope (`X = l..u` stays one literal);
//! - **arithmetic** on constants is folded (`2*3` is `6`, `-f(1)` is the negated
//!   function symbol);
//! - **comparison chains** become one comparison per link;
//! - **set aggregates** in bodies become `#count` aggregates whose tuple is the literal;
//! - **classical negation** needs nothing here: `-p` is its own predicate, and the
//!   constraint `:- p(X), -p(X).` is emitted after grounding;
//! - **weak constraints** and `#minimize`/`#maximize` elements become rules with a
//!   minimize head (a maximised weight is negated).
//!
//! Before ⇒ after (variables are numbered in order of first occurrence):
//! ```text
//! p(1..N) :- n(N).                   ⇒  p(V1) :- n(V0), V1 = 1..V0.
//! q(X) :- r(X,_), 2 { s(X,Y) : t(Y) }.
//!     ⇒  q(V0) :- r(V0,V1), #count { s(V0,V2),0 : s(V0,V2), t(V2) } >= 2.
//! :~ p(X). [X@2, a]                  ⇒  #minimize(V0, 2, (a)) :- p(V0).
//! ```

use crate::instantiate::eval;
use crate::ir::preds::Preds;
use crate::ir::{self, AtomPat, HeadElem, Lit, OriginId, PredId, VarId};
use aspire_base::{Diagnostic, Diagnostics, HashMap, Span, StrId};
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::{self, BodyLiteral, LiteralKind, Sign, TermKind, UnOp};

mod body;

/// Directives that do not become rules.
#[derive(Clone, Debug, Default)]
pub struct Directives {
    /// `#show.` was given.
    pub show_nothing: bool,
    /// `#show p/n.` signatures.
    pub show: Vec<(ir::Sig, Span)>,
    /// `#project p/n.` signatures.
    pub project: Vec<ir::Sig>,
    /// `#defined p/n.` signatures.
    pub defined: Vec<ir::Sig>,
}

/// The lowering context of one ground call.
pub struct Lowerer<'a> {
    /// Symbols (constants are interned here).
    pub symbols: &'a mut SymbolTable,
    /// Predicates.
    pub preds: &'a mut Preds,
    /// The next aggregate / conditional-literal id.
    pub next_id: &'a mut u32,
    /// The projections of this ground call (shared by identical literals).
    pub projections: &'a mut crate::rewrite::project::Projections,
    /// Errors.
    pub diags: &'a mut Diagnostics,
}

/// Variables of the rule being lowered.
pub(super) struct RuleCx {
    vars: Vec<(StrId, Span)>,
    global: Vec<bool>,
    globals: HashMap<StrId, VarId>,
}

/// A variable scope: the rule's globals, or an element's locals.
pub(super) struct Scope {
    pub(super) locals: HashMap<StrId, VarId>,
    pub(super) is_global: bool,
    /// Interval literals produced by terms of this scope.
    pub(super) extra: Vec<Lit>,
}

impl Scope {
    pub(super) fn global() -> Scope {
        Scope {
            locals: HashMap::default(),
            is_global: true,
            extra: Vec::new(),
        }
    }
    pub(super) fn local() -> Scope {
        Scope {
            locals: HashMap::default(),
            is_global: false,
            extra: Vec::new(),
        }
    }
}

impl RuleCx {
    fn new() -> RuleCx {
        RuleCx {
            vars: Vec::new(),
            global: Vec::new(),
            globals: HashMap::default(),
        }
    }
    /// The name of variable `v`.
    pub(super) fn name(&self, v: VarId) -> StrId {
        self.vars[v.raw() as usize].0
    }
    pub(super) fn fresh(&mut self, name: StrId, span: Span, global: bool) -> VarId {
        let v = VarId::from_raw(self.vars.len() as u32);
        self.vars.push((name, span));
        self.global.push(global);
        v
    }
    pub(super) fn var(&mut self, name: StrId, span: Span, scope: &mut Scope) -> VarId {
        if let Some(&v) = scope.locals.get(&name) {
            return v;
        }
        if let Some(&v) = self.globals.get(&name) {
            return v;
        }
        let v = self.fresh(name, span, scope.is_global);
        if scope.is_global {
            self.globals.insert(name, v);
        } else {
            scope.locals.insert(name, v);
        }
        v
    }
}

/// Names of the variables occurring in a term.
fn term_var_names(t: &ast::Term, out: &mut Vec<(StrId, Span)>) {
    match &t.kind {
        TermKind::Var(v) => out.push((*v, t.span)),
        TermKind::Function { args, .. } | TermKind::Call { args, .. } => {
            args.iter().for_each(|a| term_var_names(a, out))
        }
        TermKind::Tuple(ts) | TermKind::Pool(ts) => ts.iter().for_each(|a| term_var_names(a, out)),
        TermKind::Unary(_, a) => term_var_names(a, out),
        TermKind::Binary(_, a, b) | TermKind::Interval(a, b) => {
            term_var_names(a, out);
            term_var_names(b, out);
        }
        _ => {}
    }
}

pub(super) fn literal_var_names(l: &ast::Literal, out: &mut Vec<(StrId, Span)>) {
    match &l.kind {
        LiteralKind::Atom(a) => a.args.iter().for_each(|t| term_var_names(t, out)),
        LiteralKind::Comparison(c) => {
            term_var_names(&c.left, out);
            c.guards.iter().for_each(|g| term_var_names(&g.term, out));
        }
        LiteralKind::Boolean(_) => {}
    }
}

/// The input of one lowered rule: a head in AST form or a directive head.
pub enum HeadIn<'h> {
    /// A rule head (after the heads pass).
    Rule(&'h ast::Head),
    /// A weak constraint or `#minimize` element.
    Minimize {
        /// Weight (already negated for `#maximize`).
        weight: &'h ast::Term,
        /// Priority.
        priority: Option<&'h ast::Term>,
        /// Tuple.
        terms: &'h [ast::Term],
        /// Negate the weight (`#maximize`).
        negate: bool,
        /// From a CR-rule.
        cr: bool,
    },
    /// `#show t`.
    Show(&'h ast::Term),
    /// `#project a`.
    Project(&'h ast::Atom),
    /// `#external a. [v]`
    External(&'h ast::Atom, Option<&'h ast::Term>),
    /// `#heuristic a. [w@p, m]`
    Heuristic(&'h ast::Heuristic),
    /// `#edge (u, v)`.
    Edge(&'h ast::Term, &'h ast::Term),
}

impl Lowerer<'_> {
    fn pred(&mut self, a: &ast::Atom) -> PredId {
        self.preds.intern(ir::Sig {
            name: a.name,
            arity: a.args.len() as u32,
            negated: a.negated,
        })
    }

    /// Lowers one rule; `body` is given as body literals, `cond_body` as plain literals
    /// (the condition of a `#minimize` element).
    pub fn rule(
        &mut self,
        head: HeadIn<'_>,
        body: &[BodyLiteral],
        cond_body: &[ast::Literal],
        span: Span,
        origin: OriginId,
    ) -> Option<ir::Rule> {
        let mut cx = RuleCx::new();
        // Pre-register the global variables in order of first occurrence.
        let mut names = Vec::new();
        match &head {
            HeadIn::Rule(h) => match h {
                ast::Head::Literal(l) => literal_var_names(l, &mut names),
                ast::Head::Choice(s) => {
                    for e in &s.elements {
                        literal_var_names(&e.literal, &mut names);
                    }
                }
                ast::Head::Disjunction(es) => {
                    for e in es.iter().filter(|e| e.condition.is_empty()) {
                        literal_var_names(&e.literal, &mut names);
                    }
                }
                _ => {}
            },
            HeadIn::Minimize {
                weight,
                priority,
                terms,
                ..
            } => {
                term_var_names(weight, &mut names);
                if let Some(p) = priority {
                    term_var_names(p, &mut names);
                }
                terms.iter().for_each(|t| term_var_names(t, &mut names));
            }
            HeadIn::Show(t) => term_var_names(t, &mut names),
            HeadIn::Project(a) => a.args.iter().for_each(|t| term_var_names(t, &mut names)),
            HeadIn::External(a, v) => {
                a.args.iter().for_each(|t| term_var_names(t, &mut names));
                if let Some(v) = v {
                    term_var_names(v, &mut names);
                }
            }
            HeadIn::Heuristic(h) => {
                h.atom
                    .args
                    .iter()
                    .for_each(|t| term_var_names(t, &mut names));
                term_var_names(&h.weight, &mut names);
                if let Some(p) = &h.priority {
                    term_var_names(p, &mut names);
                }
                term_var_names(&h.modifier, &mut names);
            }
            HeadIn::Edge(u, v) => {
                term_var_names(u, &mut names);
                term_var_names(v, &mut names);
            }
        }
        for b in body {
            match b {
                BodyLiteral::Literal(l) => literal_var_names(l, &mut names),
                BodyLiteral::Aggregate(a) => {
                    for g in a.left.iter().chain(a.right.iter()) {
                        term_var_names(&g.term, &mut names);
                    }
                }
                BodyLiteral::Set(s) => {
                    for g in s.left.iter().chain(s.right.iter()) {
                        term_var_names(&g.term, &mut names);
                    }
                }
                BodyLiteral::Conditional(_) => {}
            }
        }
        for l in cond_body {
            literal_var_names(l, &mut names);
        }
        for (name, vspan) in names {
            if !cx.globals.contains_key(&name) {
                let v = cx.fresh(name, vspan, true);
                cx.globals.insert(name, v);
            }
        }

        let mut scope = Scope::global();
        let mut lits = Vec::new();
        for b in body {
            self.body_literal(b, &mut cx, &mut scope, &mut lits)?;
        }
        for l in cond_body {
            self.literal(l, &mut cx, &mut scope, &mut lits)?;
        }
        let head = self.head(head, &mut cx, &mut scope)?;
        // `#project a : B.` and `#heuristic a : B.` range over the atoms `a` that
        // exist: the atom binds its variables like a positive body literal (clingo).
        if let ir::Head::Project(a) | ir::Head::Heuristic { atom: a, .. } = &head {
            lits.push(Lit::Atom {
                sign: Sign::Pos,
                atom: a.clone(),
                span,
            });
        }
        lits.append(&mut scope.extra);
        // Fill in the global variables of aggregates and conditional literals.
        for l in &mut lits {
            set_globals(l, &cx.global);
        }
        // Variables renamed apart by the heads pass (`X#3`) keep their source name.
        let mut vars = cx.vars;
        for (name, _) in &mut vars {
            let text = self.symbols.str(*name);
            if let Some(i) = text.find('#')
                && i > 0
            {
                let base = text[..i].to_string();
                *name = self.symbols.strings_mut().intern(&base);
            }
        }
        Some(ir::Rule {
            head,
            body: lits,
            vars,
            span,
            origin,
        })
    }

    fn head(&mut self, head: HeadIn<'_>, cx: &mut RuleCx, scope: &mut Scope) -> Option<ir::Head> {
        Some(match head {
            HeadIn::Rule(h) => match h {
                ast::Head::Empty => ir::Head::Constraint,
                ast::Head::Literal(l) => match &l.kind {
                    LiteralKind::Atom(a) => ir::Head::Atom(self.atom(a, cx, scope)?),
                    _ => unreachable!("the heads pass leaves only atom literal heads"),
                },
                ast::Head::Choice(s) => {
                    let mut atoms = Vec::new();
                    for e in &s.elements {
                        let LiteralKind::Atom(a) = &e.literal.kind else {
                            unreachable!("the heads pass checked choice elements")
                        };
                        atoms.push(self.atom(a, cx, scope)?);
                    }
                    ir::Head::Choice(atoms)
                }
                ast::Head::Disjunction(es) => {
                    let mut elems = Vec::new();
                    for e in es {
                        let mut local = Scope::local();
                        let mut cond = Vec::new();
                        for c in &e.condition {
                            self.literal(c, cx, &mut local, &mut cond)?;
                        }
                        cond.append(&mut local.extra);
                        // A pool in the literal is a conjunction; intervals in it too.
                        let mut lits = Vec::new();
                        for alt in crate::rewrite::unpool::literal(&e.literal) {
                            match &alt.kind {
                                LiteralKind::Atom(a) => {
                                    lits.push((alt.sign, self.atom(a, cx, &mut local)?))
                                }
                                // `#true : c` (the heads pass removed false ones).
                                LiteralKind::Boolean(_) => {}
                                LiteralKind::Comparison(_) => {
                                    unreachable!("the heads pass checked disjunction elements")
                                }
                            }
                        }
                        let conj = std::mem::take(&mut local.extra);
                        elems.push(HeadElem { lits, conj, cond });
                    }
                    ir::Head::Disjunction(elems)
                }
                ast::Head::Aggregate(_) => unreachable!("the heads pass removes head aggregates"),
            },
            HeadIn::Minimize {
                weight,
                priority,
                terms,
                negate,
                cr,
            } => {
                let mut w = self.term(weight, cx, scope)?;
                if negate {
                    w = fold(
                        ir::Term::Unary(UnOp::Neg, Box::new(w), weight.span),
                        self.symbols,
                    );
                }
                let priority = match priority {
                    Some(p) => self.term(p, cx, scope)?,
                    None => ir::Term::Sym(Symbol::int(0)),
                };
                let mut ts = Vec::new();
                for t in terms {
                    ts.push(self.term(t, cx, scope)?);
                }
                ir::Head::Minimize {
                    weight: w,
                    priority,
                    terms: ts,
                    cr,
                }
            }
            HeadIn::Show(t) => ir::Head::Show(self.term(t, cx, scope)?),
            HeadIn::Project(a) => ir::Head::Project(self.atom(a, cx, scope)?),
            HeadIn::External(a, v) => {
                let atom = self.atom(a, cx, scope)?;
                let value = match v {
                    Some(v) => self.term(v, cx, scope)?,
                    None => ir::Term::Sym(self.symbols.constant_str("false", false)),
                };
                ir::Head::External { atom, value }
            }
            HeadIn::Heuristic(h) => {
                let atom = self.atom(&h.atom, cx, scope)?;
                let weight = self.term(&h.weight, cx, scope)?;
                let priority = match &h.priority {
                    Some(p) => self.term(p, cx, scope)?,
                    None => ir::Term::Sym(Symbol::int(0)),
                };
                let modifier = self.term(&h.modifier, cx, scope)?;
                ir::Head::Heuristic {
                    atom,
                    weight,
                    priority,
                    modifier,
                }
            }
            HeadIn::Edge(u, v) => ir::Head::Edge {
                u: self.term(u, cx, scope)?,
                v: self.term(v, cx, scope)?,
            },
        })
    }

    pub(super) fn atom(
        &mut self,
        a: &ast::Atom,
        cx: &mut RuleCx,
        scope: &mut Scope,
    ) -> Option<AtomPat> {
        let pred = self.pred(a);
        let mut args = Vec::with_capacity(a.args.len());
        for t in &a.args {
            args.push(self.term(t, cx, scope)?);
        }
        Some(AtomPat { pred, args })
    }

    pub(super) fn term(
        &mut self,
        t: &ast::Term,
        cx: &mut RuleCx,
        scope: &mut Scope,
    ) -> Option<ir::Term> {
        Some(match &t.kind {
            TermKind::Int(n) => ir::Term::Sym(Symbol::int(*n)),
            TermKind::Str(s) => ir::Term::Sym(self.symbols.string_id(*s)),
            TermKind::Inf => ir::Term::Sym(Symbol::INF),
            TermKind::Sup => ir::Term::Sym(Symbol::SUP),
            TermKind::Var(name) => ir::Term::Var(cx.var(*name, t.span, scope)),
            TermKind::Anonymous => {
                let name = self.symbols.strings_mut().intern("_");
                ir::Term::Var(cx.fresh(name, t.span, scope.is_global))
            }
            TermKind::Function { name, args } => {
                if args.is_empty() {
                    return Some(ir::Term::Sym(self.symbols.constant(*name, false)));
                }
                let mut out = Vec::with_capacity(args.len());
                for a in args {
                    out.push(self.term(a, cx, scope)?);
                }
                fold(ir::Term::Fun(*name, out.into(), false), self.symbols)
            }
            TermKind::Tuple(ts) => {
                let mut out = Vec::with_capacity(ts.len());
                for a in ts {
                    out.push(self.term(a, cx, scope)?);
                }
                let empty = self.symbols.empty_name();
                fold(ir::Term::Fun(empty, out.into(), false), self.symbols)
            }
            TermKind::Call { .. } => {
                self.diags.push(Diagnostic::error(
                    t.span,
                    "unsupported: external function calls (@f) need a script",
                ));
                return None;
            }
            TermKind::Pool(_) => unreachable!("the unpool pass removes pools"),
            TermKind::Unary(op, a) => {
                let inner = self.term(a, cx, scope)?;
                match (op, inner) {
                    (UnOp::Neg, ir::Term::Fun(n, args, neg)) => ir::Term::Fun(n, args, !neg),
                    (op, inner) => {
                        fold(ir::Term::Unary(*op, Box::new(inner), t.span), self.symbols)
                    }
                }
            }
            TermKind::Binary(op, a, b) => {
                let l = self.term(a, cx, scope)?;
                let r = self.term(b, cx, scope)?;
                fold(
                    ir::Term::Binary(*op, Box::new(l), Box::new(r), t.span),
                    self.symbols,
                )
            }
            TermKind::Interval(a, b) => {
                let lo = self.term(a, cx, scope)?;
                let hi = self.term(b, cx, scope)?;
                let name = self.symbols.strings_mut().intern("#Range");
                let v = cx.fresh(name, t.span, scope.is_global);
                scope.extra.push(Lit::Range {
                    lhs: ir::Term::Var(v),
                    lo,
                    hi,
                    span: t.span,
                });
                ir::Term::Var(v)
            }
        })
    }
}

/// Sets the `globals` of every aggregate and conditional literal in `l`.
fn set_globals(l: &mut Lit, global: &[bool]) {
    let mut vars = Vec::new();
    crate::ir::for_each_lit_var(l, &mut |v| {
        if global[v.raw() as usize] && !vars.contains(&v) {
            vars.push(v);
        }
    });
    match l {
        Lit::Agg(a) => a.globals = vars,
        Lit::Cond(c) => c.globals = vars,
        _ => {}
    }
}

/// Folds operations on constants (leaves undefined operations for the instantiator to
/// report).
pub fn fold(t: ir::Term, symbols: &mut SymbolTable) -> ir::Term {
    match &t {
        ir::Term::Fun(_, args, _) if args.iter().all(|a| matches!(a, ir::Term::Sym(_))) => {
            match eval::eval_ground(&t, symbols) {
                Ok(s) => ir::Term::Sym(s),
                Err(_) => t,
            }
        }
        ir::Term::Unary(_, a, _) if matches!(**a, ir::Term::Sym(_)) => {
            match eval::eval_ground(&t, symbols) {
                Ok(s) => ir::Term::Sym(s),
                Err(_) => t,
            }
        }
        ir::Term::Binary(_, a, b, _)
            if matches!(**a, ir::Term::Sym(_)) && matches!(**b, ir::Term::Sym(_)) =>
        {
            match eval::eval_ground(&t, symbols) {
                Ok(s) => ir::Term::Sym(s),
                Err(_) => t,
            }
        }
        _ => t,
    }
}
