//! The checker's own form of a non-ground program: statements with numbered variables,
//! pools expanded, constants substituted.
//!
//! The tree of `aspire_syntax::ast` is close to the source; this form is close to the
//! definitions the checker evaluates. It is built by [`super::compile`] and read by the
//! evaluator, and nothing else uses it: the grounder has its own intermediate form, and
//! sharing one would let a bug in the translation hide in both.
//!
//! Invariants:
//! - no term contains a pool: a pool in a body literal made separate statements, a pool
//!   in an element of a choice, an aggregate or a condition made separate elements
//!   (clingo's unpooling); intervals stay, since their bounds may be variables, and are
//!   multi-valued when evaluated;
//! - every variable of a statement is a [`Var`] index below [`Scope::names`]' length;
//!   each anonymous `_` is a variable of its own, marked in [`Scope::anonymous`];
//! - `#const` names are replaced by their values (a constant term `n` only, never a
//!   predicate name), so a `Fun` with no arguments is a genuine constant.

use aspire_base::StrId;
use aspire_program::Symbol;
use aspire_syntax::ast::{AggregateFunction, BinOp, CmpOp, Sign, UnOp};

/// A variable of one statement.
pub type Var = usize;

/// A term: like `ast::Term` without pools, with variables numbered.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Term {
    /// A ground value known at compile time (numbers, strings, `#inf`, `#sup`).
    Sym(Symbol),
    /// A variable.
    Var(Var),
    /// A constant (no arguments) or function term.
    Fun(StrId, Vec<Term>),
    /// A tuple; `()` and `(a,)` included.
    Tuple(Vec<Term>),
    /// `-t`, `~t`, `|t|`.
    Unary(UnOp, Box<Term>),
    /// `l op r`.
    Binary(BinOp, Box<Term>, Box<Term>),
    /// `l..r`: every integer from `l` to `r`.
    Interval(Box<Term>, Box<Term>),
}

/// A symbolic atom `p(t1,…,tn)` or `-p(t1,…,tn)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Atom {
    /// The predicate name.
    pub name: StrId,
    /// Classical negation.
    pub negated: bool,
    /// The arguments.
    pub args: Vec<Term>,
}

/// What a literal is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LitKind {
    /// A symbolic atom.
    Atom(Atom),
    /// A comparison chain `t0 op1 t1 op2 t2 …`.
    Cmp(Term, Vec<(CmpOp, Term)>),
    /// `#true` / `#false`.
    Bool(bool),
}

/// A literal under a default-negation sign.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lit {
    /// `not`, `not not` or nothing.
    pub sign: Sign,
    /// The atom, comparison or constant.
    pub kind: LitKind,
}

/// A conditional literal `l : c1, …, cn` (the condition may be empty).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CondLit {
    /// The literal.
    pub lit: Lit,
    /// The condition (plain literals only).
    pub cond: Vec<BodyElem>,
    /// Its variables that occur in the statement outside any condition or aggregate
    /// element (in a body: those bound before it is evaluated); the others are local.
    pub globals: Vec<Var>,
}

/// A guard `op t` of an aggregate: the left one means `t op AGG`, the right `AGG op t`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Guard {
    /// The operator as written.
    pub op: CmpOp,
    /// The bound.
    pub term: Term,
}

/// An element of a body aggregate: the tuple counts when the condition holds. For the
/// lparse-style set aggregates (`1 { a : b } 2` in a body) the tuple is the literal
/// itself ([`AggElem::lit`]), which is then also part of the condition.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AggElem {
    /// The tuple (empty for a set aggregate's element).
    pub tuple: Vec<Term>,
    /// The literal of a set aggregate's element.
    pub lit: Option<Lit>,
    /// The condition (plain literals only; for a set aggregate's element the literal
    /// first).
    pub cond: Vec<BodyElem>,
}

/// A body aggregate (also a set aggregate, as `#count` of its literals).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Agg {
    /// Default negation of the whole aggregate.
    pub sign: Sign,
    /// The function.
    pub func: AggregateFunction,
    /// `t op AGG`.
    pub left: Option<Guard>,
    /// `AGG op t`.
    pub right: Option<Guard>,
    /// The elements.
    pub elems: Vec<AggElem>,
    /// The elements' variables that occur in the statement outside any condition or
    /// aggregate element (bound before it is evaluated); the others are local.
    pub globals: Vec<Var>,
}

/// A conjunct of a body.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BodyElem {
    /// A literal.
    Lit(Lit),
    /// A conditional literal.
    Cond(CondLit),
    /// An aggregate.
    Agg(Agg),
}

/// An element `t : l : c` of a head aggregate (for a choice, `t` is the literal).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct HeadElem {
    /// The tuple; `None` for a choice element, whose tuple is its literal.
    pub tuple: Option<Vec<Term>>,
    /// The literal and its condition.
    pub lit: CondLit,
}

/// The head of a rule.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Head {
    /// An integrity constraint.
    None,
    /// A single literal (an atom, `not a`, a comparison, `#true`, `#false`).
    Lit(Lit),
    /// A disjunction of conditional literals (also one conditional literal).
    Disj(Vec<CondLit>),
    /// A choice (`func` is `#count`) or a head aggregate, with its bounds.
    Choice {
        /// The aggregate function of the bounds.
        func: AggregateFunction,
        /// `t op AGG`.
        left: Option<Guard>,
        /// `AGG op t`.
        right: Option<Guard>,
        /// The elements.
        elems: Vec<HeadElem>,
    },
}

/// A rule `head :- body.`
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rule {
    /// The head.
    pub head: Head,
    /// The body.
    pub body: Vec<BodyElem>,
}

/// The forms of `#show`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Show {
    /// `#show.`
    Nothing,
    /// `#show p/n.` / `#show -p/n.`
    Sig(StrId, usize, bool),
    /// `#show t : body.`
    Term(Term, Vec<BodyElem>),
}

/// The value an `#external` gives its atom (its value term, evaluated).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum ExternalValue {
    /// `false` (the default) or `release`.
    False,
    /// `true`.
    True,
    /// `free`.
    Free,
}

/// A statement the checker evaluates.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A rule, fact or integrity constraint.
    Rule(Rule),
    /// A CR-rule: `name` is the application's name, `weight@priority` its cost.
    Cr {
        /// The name term of the rule (`#cr(k, X1, …)` for an unnamed one).
        name: Term,
        /// The rule `head :- body` applied when the name is applied.
        rule: Rule,
        /// The cost of one application.
        weight: Term,
        /// Its priority.
        priority: Term,
    },
    /// A weak constraint, or one element of `#minimize`/`#maximize` (the condition as
    /// body; `negate` for `#maximize`).
    Weak {
        /// The body.
        body: Vec<BodyElem>,
        /// The weight.
        weight: Term,
        /// The priority.
        priority: Term,
        /// The distinguishing tuple.
        terms: Vec<Term>,
        /// `#maximize`: the weight counts negated.
        negate: bool,
    },
    /// `#show …`
    Show(Show),
    /// `#external atom : body. [value]` (the value a term: `true`, `free`, `false`,
    /// `release`; any other value counts as `false`, as in clingo).
    External(Atom, Vec<BodyElem>, Term),
    /// `#edge (u, v) : body.`
    Edge(Vec<(Term, Term)>, Vec<BodyElem>),
}

/// The variables of a statement.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Scope {
    /// The name of each variable (`_` for an anonymous one).
    pub names: Vec<String>,
    /// Whether each variable is an anonymous `_`.
    pub anonymous: Vec<bool>,
}

/// One compiled statement.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Stmt {
    /// What it is.
    pub kind: Kind,
    /// Its variables.
    pub scope: Scope,
    /// The source statement as printed (for messages).
    pub text: String,
}
