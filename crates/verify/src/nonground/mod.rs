//! A check of a printed answer set against the *non-ground* program.
//!
//! `check::Checker` decides whether a set of atoms is an answer set of a ground
//! program, the one the grounder produced; a grounder bug that changes the ground
//! program (a conditional literal read as a fact, say) is invisible to it. This module
//! checks the model against the program as written, with nothing of the grounder: the
//! statements are compiled again from the parsed programs ([`compile`], with its own
//! constants and pools), terms are evaluated by its own arithmetic and order
//! ([`eval`], [`order`]), and rules are instantiated only over the model M itself by
//! a naive join that evaluates every conjunct in M by its definition ([`body`]).
//!
//! Given M, the set of *all* true atoms of a printed answer set (by name), the check
//! is the definition of an answer set (Ferraris's, which clingo follows for
//! conditional literals and aggregates; see [`formula`]):
//!
//! 1. M is a model: every rule instance whose body holds in M has its head hold in M
//!    ([`instances`]), no atom is true with its classical negation, every external
//!    given the value `true` is true;
//! 2. M is a minimal model of its reduct: the least model of the reduct is M when the
//!    reduct is definite ([`least`]), and otherwise varisat finds no smaller model
//!    ([`sat`]); an atom of M that no rule derives is unfounded either way;
//! 3. the chosen `#edge` edges form no cycle, the shown symbols are exactly those M
//!    implies (`#show p/n`, `#show t : body`), and the printed cost vector is M's
//!    (the distinct tuples `w@p, t` of weak constraints and minimize elements whose
//!    conditions hold, summed per priority) ([`output`]).
//!
//! [`run`] strings these together, statement by statement.
//!
//! CR-rules: the printed model says which CR-rules it applied (the engine's atoms
//! `#appl(n)`, read from the model). The check is that M is an answer set of the
//! program plus the instances whose name is applied, that every applied name has an
//! instance whose body holds in M, and (with costs) that the applied names cost what
//! the cost vector says. That the set of applied rules is minimal, by cost or by
//! inclusion, is a property of all answer sets together, not of one, and is not
//! checked here (the differential tests check it).
//!
//! `#external` atoms are inputs: their values are given (`true`, `free`, or `false`).
//! `#project` and `#heuristic` do not change what an answer set is; `#project`
//! changes which ones are printed, which one model cannot show. What the check
//! cannot decide it says, with [`NgError::Unsupported`]: an external function call,
//! an external atom that rules also define (whether clasp then ignores the declaration
//! depends on the ground program), an external whose condition is not made of facts,
//! an interval inside a conditional or disjunctive head's literal, an aggregate whose
//! exact minimality encoding is too large. It never passes a model it did not check.

pub mod aggregate;
pub mod body;
pub mod compile;
pub mod consts;
pub mod eval;
pub mod formula;
pub mod instances;
pub mod ir;
pub mod least;
pub mod lower;
pub mod model;
pub mod order;
pub mod output;
pub mod run;
pub mod sat;
pub mod unpool;

use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::Program;
use std::fmt;

pub use run::Claim;

/// Why a model was not accepted.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NgError {
    /// The model is not an answer set (or its output is wrong).
    Rejected(Rejection),
    /// The program has something the check cannot decide.
    Unsupported(String),
    /// A variable (of the statement being evaluated) that nothing binds; turned into
    /// [`NgError::Unsupported`], with its name, before it leaves the checker.
    Unsafe(Option<ir::Var>),
}

impl NgError {
    /// The check cannot decide `what`.
    pub fn unsupported(what: &str) -> NgError {
        NgError::Unsupported(what.to_string())
    }

    /// An unsafe variable (see [`NgError::Unsafe`]).
    pub fn unsafe_var(v: Option<ir::Var>) -> NgError {
        NgError::Unsafe(v)
    }

    /// Whether this is a rejection (not a limit of the check).
    pub fn is_rejection(&self) -> bool {
        matches!(self, NgError::Rejected(_))
    }
}

/// How a model fails.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Rejection {
    /// An instance of a statement is violated.
    Violated {
        /// The statement as written.
        statement: String,
        /// The substitution of the instance.
        instance: String,
    },
    /// An atom and its classical negation are both true.
    Complementary(String),
    /// True atoms that the reduct's least model does not contain.
    Unfounded(Vec<String>),
    /// The reduct has a smaller model: it makes these atoms false.
    NotMinimal(Vec<String>),
    /// An external atom with the value `true` is false.
    External(String),
    /// An applied CR-rule name without an instance whose body holds.
    Applied(String),
    /// The chosen `#edge` edges form this cycle.
    Cycle(Vec<String>),
    /// The printed shown symbols are not those M implies.
    Shown {
        /// Implied but not printed.
        missing: Vec<String>,
        /// Printed but not implied.
        extra: Vec<String>,
    },
    /// The printed cost vector is not M's: `(priority, cost)`, most important first.
    Cost {
        /// M's costs (every priority with a tuple).
        expected: Vec<(i32, i64)>,
        /// The printed costs.
        printed: Vec<(i32, i64)>,
    },
}

impl fmt::Display for NgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NgError::Unsupported(w) => write!(f, "the non-ground check cannot decide {w}"),
            NgError::Unsafe(_) => write!(f, "the non-ground check met an unsafe variable"),
            NgError::Rejected(r) => write!(f, "{r}"),
        }
    }
}

impl fmt::Display for Rejection {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = |v: &[String]| v.join(" ");
        match self {
            Rejection::Violated {
                statement,
                instance,
            } if instance.is_empty() => write!(f, "`{statement}` is violated"),
            Rejection::Violated {
                statement,
                instance,
            } => write!(f, "`{statement}` is violated where {instance}"),
            Rejection::Complementary(a) => write!(f, "{a} and its classical negation are true"),
            Rejection::Unfounded(v) => write!(f, "{{{}}} is unfounded", list(v)),
            Rejection::NotMinimal(v) => write!(
                f,
                "not minimal: the reduct has a model without {{{}}}",
                list(v)
            ),
            Rejection::External(a) => write!(f, "the external {a} is true but false here"),
            Rejection::Applied(n) => {
                write!(
                    f,
                    "the CR-rule {n} is applied but no instance has its body true"
                )
            }
            Rejection::Cycle(v) => write!(f, "the edges form the cycle {}", v.join(" -> ")),
            Rejection::Shown { missing, extra } => write!(
                f,
                "the shown symbols are wrong: missing {{{}}}, extra {{{}}}",
                list(missing),
                list(extra)
            ),
            Rejection::Cost { expected, printed } => {
                let show = |v: &[(i32, i64)]| {
                    v.iter()
                        .map(|(p, c)| format!("{c}@{p}"))
                        .collect::<Vec<_>>()
                        .join(" ")
                };
                write!(
                    f,
                    "the cost is [{}], printed [{}]",
                    show(expected),
                    show(printed)
                )
            }
        }
    }
}

impl std::error::Error for NgError {}

/// A program prepared for checking models against its non-ground statements.
#[derive(Clone, Debug)]
pub struct NonGround {
    stmts: Vec<ir::Stmt>,
    tab: SymbolTable,
    /// Whether the CR-rules' applications count in the cost vector.
    cr_costs: bool,
}

impl NonGround {
    /// Prepares the base part of `programs` (in load order, `#include`d files
    /// included, as parsed) with the command-line constants `consts`, in the session
    /// whose symbol table is `symbols` (the programs' names are interned there).
    pub fn new(
        programs: &[Program],
        consts: &[(String, String)],
        symbols: &SymbolTable,
    ) -> Result<NonGround, NgError> {
        let mut tab = symbols.clone();
        let c = consts::Consts::new(programs, consts, tab.strings_mut())?;
        let stmts = compile::compile(programs, &c, &mut tab)?;
        run::check_externals(&stmts, &tab)?;
        Ok(NonGround {
            stmts,
            tab,
            cr_costs: true,
        })
    }

    /// Whether the CR-rules' applications are part of the cost vector (they are not
    /// under `--cr-mode=subset`). [default: true]
    pub fn set_cr_costs(&mut self, on: bool) {
        self.cr_costs = on;
    }

    /// Checks one printed answer set.
    pub fn check(&mut self, claim: &Claim<'_>) -> Result<(), NgError> {
        run::check(&self.stmts, &mut self.tab, self.cr_costs, claim)
    }

    /// The symbol table the check interns new terms in (a copy of the session's).
    pub fn symbols(&self) -> &SymbolTable {
        &self.tab
    }
}

/// `X=1, Y=f(a)`: the bound named variables of a substitution.
pub fn describe(scope: &ir::Scope, s: &[Option<Symbol>], tab: &SymbolTable) -> String {
    scope
        .names
        .iter()
        .zip(&scope.anonymous)
        .zip(s)
        .filter_map(|((n, &anon), v)| match v {
            Some(v) if !anon => Some(format!("{n}={}", tab.to_string(*v))),
            _ => None,
        })
        .collect::<Vec<_>>()
        .join(", ")
}
