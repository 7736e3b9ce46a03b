//! The grounder's non-ground program: rules after rewriting.
//!
//! The rewrite passes (`crate::rewrite`) turn the AST into this representation, which is
//! what safety checking, dependency analysis, planning and instantiation work on. It is
//! smaller than the AST: pools, intervals inside terms, anonymous variables, constants,
//! head aggregates, bounded choices, set aggregates, CR-rules, weak constraints and
//! `#minimize` are gone (see each pass for the *before ⇒ after*). What remains:
//!
//! - [`Term`]: symbols, variables, functions (with a classical-negation sign) and
//!   arithmetic. Variables are rule-local [`VarId`]s.
//! - [`Lit`]: body literals: atoms under a sign, comparisons, interval literals
//!   `X = l..u`, `#true`/`#false`, body aggregates and body conditional literals.
//! - [`Head`]: a single atom, a disjunction of (conditional) atoms, an unbounded choice,
//!   nothing (integrity constraint), or one of the directive heads (`Minimize`, `Show`,
//!   `External`, `Project`, `Heuristic`, `Edge`) whose instances feed the output tables.
//!
//! Invariants: a rule's variables are `0..vars.len()`; variables local to an aggregate
//! element, a conditional literal or a head element are distinct from every other
//! variable of the rule (the lowering pass renames them), so a binding array indexed by
//! [`VarId`] never confuses two scopes.

pub(crate) mod display;
pub(crate) mod preds;

use aspire_base::{Span, StrId, newtype_index};
use aspire_program::Symbol;
use aspire_syntax::ast::{AggregateFunction, BinOp, CmpOp, Sign, UnOp};

newtype_index! {
    /// A variable of one rule (an index into the rule's binding array).
    pub struct VarId;
}

newtype_index! {
    /// A predicate (name, arity, classical sign) of the grounder's predicate table.
    pub struct PredId;
}

newtype_index! {
    /// An input statement, for statistics (instances per input rule).
    pub struct OriginId;
}

/// A non-ground term.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Term {
    /// A ground value.
    Sym(Symbol),
    /// A variable.
    Var(VarId),
    /// A function or tuple (empty name) with arguments; the flag is the classical sign
    /// (`-f(X)`). Constants are [`Term::Sym`].
    Fun(StrId, Box<[Term]>, bool),
    /// A unary operation, with the span of the whole term for messages.
    Unary(UnOp, Box<Term>, Span),
    /// A binary operation, with the span of the whole term for messages.
    Binary(BinOp, Box<Term>, Box<Term>, Span),
}

impl Term {
    /// Calls `f` on every variable occurrence, left to right.
    pub fn for_each_var(&self, f: &mut impl FnMut(VarId)) {
        match self {
            Term::Sym(_) => {}
            Term::Var(v) => f(*v),
            Term::Fun(_, args, _) => args.iter().for_each(|a| a.for_each_var(f)),
            Term::Unary(_, t, _) => t.for_each_var(f),
            Term::Binary(_, l, r, _) => {
                l.for_each_var(f);
                r.for_each_var(f);
            }
        }
    }
}

/// A non-ground atom `p(t1, …, tn)` (the predicate carries the classical sign).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct AtomPat {
    /// The predicate.
    pub pred: PredId,
    /// The arguments.
    pub args: Vec<Term>,
}

/// A body literal.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Lit {
    /// `p(t)`, `not p(t)`, `not not p(t)`.
    Atom {
        /// The default-negation sign.
        sign: Sign,
        /// The atom.
        atom: AtomPat,
        /// Where it is.
        span: Span,
    },
    /// `l op r`.
    Cmp {
        /// The operator.
        op: CmpOp,
        /// Left side.
        lhs: Term,
        /// Right side.
        rhs: Term,
        /// Where it is.
        span: Span,
    },
    /// `t = lo..hi`: binds the pattern `t` (usually a fresh variable) to each integer.
    Range {
        /// The pattern.
        lhs: Term,
        /// Lower end (inclusive).
        lo: Term,
        /// Upper end (inclusive).
        hi: Term,
        /// Where it is.
        span: Span,
    },
    /// `#true` / `#false`.
    Bool(bool),
    /// A body aggregate.
    Agg(Box<Aggregate>),
    /// A body conditional literal `l : c`.
    Cond(Box<CondLit>),
}

/// One guard of an aggregate, read as `AGG op term`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AggGuard {
    /// The operator with the aggregate on its left.
    pub op: CmpOp,
    /// The bound.
    pub term: Term,
}

/// A body aggregate `sign #f { elements } guards`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Aggregate {
    /// A number unique in the program (keys the cache of evaluated instances).
    pub id: u32,
    /// Default negation of the whole aggregate.
    pub sign: Sign,
    /// The function.
    pub fun: AggregateFunction,
    /// Zero, one or two guards, each `AGG op term`.
    pub guards: Vec<AggGuard>,
    /// The elements.
    pub elems: Vec<AggElem>,
    /// Where it is.
    pub span: Span,
    /// The global variables occurring in it (guards included), in order of first
    /// occurrence.
    pub globals: Vec<VarId>,
}

/// An aggregate element `t1, …, tn : c1, …, cm`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AggElem {
    /// The tuple.
    pub terms: Vec<Term>,
    /// The condition.
    pub cond: Vec<Lit>,
}

/// A conditional literal `l : c1, …, cm` in a body.
///
/// For every instance of the condition, *some* instance of the literal must hold:
/// variables of `l` that the condition does not bind, and intervals in `l`, are
/// existential (clingo: `a :- p(X) : q.` is `a :- p(1) | p(2).` over `p(1), p(2)`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CondLit {
    /// A number unique in the program (keys the cache of evaluated instances).
    pub id: u32,
    /// The literal that must hold for every instance of the condition, as alternatives
    /// (a pool in it is a disjunction): each an atom under a sign, a comparison or a
    /// boolean, with the interval literals from its terms.
    pub alts: Vec<(Lit, Vec<Lit>)>,
    /// The condition.
    pub cond: Vec<Lit>,
    /// Where it is.
    pub span: Span,
    /// The global variables occurring in it.
    pub globals: Vec<VarId>,
}

/// An element of a disjunctive head: `l : c`, where the literal `l` may stand for a
/// conjunction (`p(1;2)` and `p(1..2)` are `p(1) & p(2)` in a disjunction, as in clingo).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HeadElem {
    /// The literals, all of which the element asserts (atoms under `not` are only
    /// checked, positive atoms are derived).
    pub lits: Vec<(Sign, AtomPat)>,
    /// Interval literals that multiply `lits` conjunctively (from intervals inside the
    /// literal), evaluated after the condition.
    pub conj: Vec<Lit>,
    /// The condition (empty for a plain disjunct): one element per instance.
    pub cond: Vec<Lit>,
}

impl HeadElem {
    /// Whether this is a plain positive atom without condition.
    pub fn plain(&self) -> Option<&AtomPat> {
        match self.lits.as_slice() {
            [(Sign::Pos, a)] if self.cond.is_empty() && self.conj.is_empty() => Some(a),
            _ => None,
        }
    }
}

/// The head of a rule after rewriting.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Head {
    /// No head: an integrity constraint.
    Constraint,
    /// A single atom.
    Atom(AtomPat),
    /// A disjunction of at least two elements, or of one conditional element.
    Disjunction(Vec<HeadElem>),
    /// An unbounded choice `{a1; …; an}` of atoms (bounds and conditions were rewritten
    /// into separate rules).
    Choice(Vec<AtomPat>),
    /// One element of an optimisation statement: cost `weight` at `priority` for the
    /// distinct tuple `(weight, priority, terms)` when the body holds.
    Minimize {
        /// The weight.
        weight: Term,
        /// The priority level.
        priority: Term,
        /// The tuple.
        terms: Vec<Term>,
        /// Whether the statement comes from a CR-rule (subset-minimal mode may treat
        /// it differently).
        cr: bool,
    },
    /// `#show t : body.`
    Show(Term),
    /// `#external a : body. [value]`
    External {
        /// The atom.
        atom: AtomPat,
        /// The value term (`false`, `true`, `free`, `release`).
        value: Term,
    },
    /// `#project a : body.`
    Project(AtomPat),
    /// `#heuristic a : body. [w@p, m]`
    Heuristic {
        /// The atom.
        atom: AtomPat,
        /// The value `w`.
        weight: Term,
        /// The priority `p`.
        priority: Term,
        /// The modifier.
        modifier: Term,
    },
    /// `#edge (u, v) : body.`
    Edge {
        /// Source node.
        u: Term,
        /// Target node.
        v: Term,
    },
    /// Internal (recursive constructs, see `crate::aggregate::recursive`): registers the instance
    /// `key` of construct `rec`, with the ground body if `with_body`.
    Register {
        /// The construct.
        rec: u32,
        /// Its global variables' terms.
        key: Vec<Term>,
        /// Whether to keep the ground body (conditional disjunctions).
        with_body: bool,
        /// The pseudo-predicate of the instances.
        dom: PredId,
    },
    /// Internal: an element instance of element `elem` of construct `rec`.
    Accumulate {
        /// The construct.
        rec: u32,
        /// The element.
        elem: u32,
        /// The instance's key terms.
        key: Vec<Term>,
    },
}

impl Head {
    /// Calls `f` on every atom the head can derive (the predicates it defines).
    pub fn for_each_defined(&self, f: &mut impl FnMut(&AtomPat)) {
        match self {
            Head::Atom(a) | Head::External { atom: a, .. } => f(a),
            Head::Disjunction(elems) => elems
                .iter()
                .flat_map(|e| e.lits.iter())
                .filter(|(s, _)| *s == Sign::Pos)
                .for_each(|(_, a)| f(a)),
            Head::Choice(atoms) => atoms.iter().for_each(f),
            _ => {}
        }
    }

    /// Whether the head derives atoms (so the rule belongs to a component).
    pub fn defines(&self) -> bool {
        let mut any = false;
        self.for_each_defined(&mut |_| any = true);
        any
    }
}

/// A rule after rewriting.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rule {
    /// The head.
    pub head: Head,
    /// The body.
    pub body: Vec<Lit>,
    /// The variables: name and the span of the first occurrence.
    pub vars: Vec<(StrId, Span)>,
    /// The span of the statement the rule came from.
    pub span: Span,
    /// The input statement it came from.
    pub origin: OriginId,
}

/// Calls `f` on every literal of `lits`, descending into aggregate elements and
/// conditional literals (the literal itself is visited before its parts).
pub fn walk_lits<'a>(lits: &'a [Lit], f: &mut impl FnMut(&'a Lit)) {
    for lit in lits {
        f(lit);
        match lit {
            Lit::Agg(agg) => {
                for e in &agg.elems {
                    walk_lits(&e.cond, f);
                }
            }
            Lit::Cond(c) => {
                for (l, ext) in &c.alts {
                    walk_lits(std::slice::from_ref(l), f);
                    walk_lits(ext, f);
                }
                walk_lits(&c.cond, f);
            }
            _ => {}
        }
    }
}

/// Calls `f` on every variable occurrence of `lit` (descending into aggregates and
/// conditional literals).
pub fn for_each_lit_var(lit: &Lit, f: &mut impl FnMut(VarId)) {
    match lit {
        Lit::Atom { atom, .. } => atom.args.iter().for_each(|t| t.for_each_var(f)),
        Lit::Cmp { lhs, rhs, .. } => {
            lhs.for_each_var(f);
            rhs.for_each_var(f);
        }
        Lit::Range { lhs, lo, hi, .. } => {
            lhs.for_each_var(f);
            lo.for_each_var(f);
            hi.for_each_var(f);
        }
        Lit::Bool(_) => {}
        Lit::Agg(a) => {
            for g in &a.guards {
                g.term.for_each_var(f);
            }
            for e in &a.elems {
                e.terms.iter().for_each(|t| t.for_each_var(f));
                e.cond.iter().for_each(|l| for_each_lit_var(l, f));
            }
        }
        Lit::Cond(c) => {
            for (l, ext) in &c.alts {
                for_each_lit_var(l, f);
                ext.iter().for_each(|l| for_each_lit_var(l, f));
            }
            c.cond.iter().for_each(|l| for_each_lit_var(l, f));
        }
    }
}

impl Rule {
    /// Calls `f` on every term of the rule (outermost terms; descend with
    /// [`Term::for_each_subterm`]).
    pub fn for_each_term<'a>(&'a self, f: &mut impl FnMut(&'a Term)) {
        fn lits<'a>(ls: &'a [Lit], f: &mut impl FnMut(&'a Term)) {
            for l in ls {
                match l {
                    Lit::Atom { atom, .. } => atom.args.iter().for_each(&mut *f),
                    Lit::Cmp { lhs, rhs, .. } => {
                        f(lhs);
                        f(rhs);
                    }
                    Lit::Range { lhs, lo, hi, .. } => {
                        f(lhs);
                        f(lo);
                        f(hi);
                    }
                    Lit::Bool(_) => {}
                    Lit::Agg(a) => {
                        a.guards.iter().for_each(|g| f(&g.term));
                        for e in &a.elems {
                            e.terms.iter().for_each(&mut *f);
                            lits(&e.cond, f);
                        }
                    }
                    Lit::Cond(c) => {
                        for (l, ext) in &c.alts {
                            lits(std::slice::from_ref(l), f);
                            lits(ext, f);
                        }
                        lits(&c.cond, f);
                    }
                }
            }
        }
        match &self.head {
            Head::Atom(a) | Head::Project(a) => a.args.iter().for_each(&mut *f),
            Head::Choice(atoms) => atoms.iter().flat_map(|a| a.args.iter()).for_each(&mut *f),
            Head::Disjunction(es) => {
                for e in es {
                    e.lits
                        .iter()
                        .flat_map(|(_, a)| a.args.iter())
                        .for_each(&mut *f);
                    lits(&e.conj, f);
                    lits(&e.cond, f);
                }
            }
            Head::Minimize {
                weight,
                priority,
                terms,
                ..
            } => {
                f(weight);
                f(priority);
                terms.iter().for_each(&mut *f);
            }
            Head::Show(t) => f(t),
            Head::External { atom, value } => {
                atom.args.iter().for_each(&mut *f);
                f(value);
            }
            Head::Heuristic {
                atom,
                weight,
                priority,
                modifier,
            } => {
                atom.args.iter().for_each(&mut *f);
                f(weight);
                f(priority);
                f(modifier);
            }
            Head::Edge { u, v } => {
                f(u);
                f(v);
            }
            Head::Constraint | Head::Register { .. } | Head::Accumulate { .. } => {}
        }
        lits(&self.body, f);
    }
}

impl Term {
    /// Calls `f` on this term and every subterm.
    pub fn for_each_subterm<'a>(&'a self, f: &mut impl FnMut(&'a Term)) {
        f(self);
        match self {
            Term::Fun(_, args, _) => args.iter().for_each(|a| a.for_each_subterm(f)),
            Term::Unary(_, a, _) => a.for_each_subterm(f),
            Term::Binary(_, a, b, _) => {
                a.for_each_subterm(f);
                b.for_each_subterm(f);
            }
            _ => {}
        }
    }
}

/// A predicate: name, arity and classical sign.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub struct Sig {
    /// The name.
    pub name: StrId,
    /// The arity.
    pub arity: u32,
    /// Classical negation.
    pub negated: bool,
}
