//! Bodies evaluated directly in M: every substitution under which a body holds.
//!
//! A naive join, on purpose unlike the grounder's: no dependency order, no domains, no
//! semi-naive rounds, no indexes beyond "the true atoms of a predicate". The body's
//! conjuncts are taken one at a time, each when it can be taken:
//!
//! 1. a conjunct whose variables are bound is *evaluated*: a positive atom must be in M,
//!    `not a` must not be (an anonymous `_` left unbound in it means "for no value",
//!    clingo's projection of anonymous variables), a comparison must hold in clingo's
//!    order, a conditional literal must hold by its definition (for every instance of
//!    the condition true in M the literal is true in M), an aggregate by its definition
//!    over the tuples of the elements whose conditions hold in M;
//! 2. otherwise a comparison `t = u` with one side bound *binds* the other by matching;
//! 3. otherwise a positive atom binds its variables by matching every true atom of its
//!    predicate;
//! 4. otherwise an aggregate `X = #f{…}` whose elements are ready binds `X` to its value.
//!
//! When nothing can be taken, some variable is unsafe: the checker reports it as
//! unsupported (a program with an unsafe variable does not ground). A term with
//! several values (an interval) makes one branch per value, as clingo's separate rule
//! instances; a term without a value (undefined arithmetic) makes none.
//!
//! Each branch carries the reduct formula of the conjuncts taken (`formula`): a
//! positive atom contributes `y_a`, a conditional literal the conjunction of
//! `[[c]] → [[l]]`, an aggregate an [`AggF`]; the other conjuncts hold in M and
//! contribute nothing.

use super::NgError;
use super::eval::{self, Subst, eval_all, has_unbound, matches, undo};
use super::formula::{AggF, F};
use super::ir::{Agg, Atom, BodyElem, CondLit, Lit, LitKind, Var};
use super::model::Model;
use super::{aggregate, order};
use aspire_program::{Symbol, SymbolTable};
use aspire_syntax::ast::{CmpOp, Sign};

/// The evaluator: M and the table its symbols live in.
pub struct Ev<'a> {
    /// The model.
    pub m: &'a Model,
    /// The symbol table (new terms are interned here).
    pub tab: &'a mut SymbolTable,
    /// Which variables of the statement are anonymous `_`.
    pub anonymous: &'a [bool],
}

/// What a conjunct's turn gives: bindings of new variables and a formula.
type Branch = (Vec<(Var, Symbol)>, F);

/// Called for each substitution under which a body holds, with its reduct formulas.
pub type Found<'f> = dyn FnMut(&mut Ev<'_>, &mut Subst, &[F]) -> Result<(), NgError> + 'f;

impl Ev<'_> {
    /// Calls `found` for every extension of `s` under which every conjunct of `body`
    /// holds in M. `s` is as it was when this returns.
    pub fn solve(
        &mut self,
        body: &[BodyElem],
        s: &mut Subst,
        found: &mut Found<'_>,
    ) -> Result<(), NgError> {
        let mut done = vec![false; body.len()];
        let mut acc = Vec::new();
        self.go(body, &mut done, s, &mut acc, found)
    }

    fn go(
        &mut self,
        body: &[BodyElem],
        done: &mut [bool],
        s: &mut Subst,
        acc: &mut Vec<F>,
        found: &mut Found<'_>,
    ) -> Result<(), NgError> {
        let Some(i) = self.pick(body, done, s)? else {
            return found(self, s, acc);
        };
        let branches = self.branches(&body[i], s)?;
        done[i] = true;
        for (binds, f) in branches {
            for &(v, x) in &binds {
                s[v] = Some(x);
            }
            acc.push(f);
            let r = self.go(body, done, s, acc, found);
            acc.pop();
            for &(v, _) in &binds {
                s[v] = None;
            }
            r?;
        }
        done[i] = false;
        Ok(())
    }

    /// The conjunct to take next (see the module doc), `None` when all are taken.
    fn pick(&self, body: &[BodyElem], done: &[bool], s: &Subst) -> Result<Option<usize>, NgError> {
        let open = || (0..body.len()).filter(|&i| !done[i]);
        if open().next().is_none() {
            return Ok(None);
        }
        if let Some(i) = open().find(|&i| self.ready(&body[i], s)) {
            return Ok(Some(i));
        }
        let binds_by_eq =
            |e: &BodyElem| matches!(e, BodyElem::Lit(l) if eq_binding(l, s).is_some());
        if let Some(i) = open().find(|&i| binds_by_eq(&body[i])) {
            return Ok(Some(i));
        }
        // A positive atom whose arguments can all be matched, the one with the most
        // bound arguments first (its candidates are looked up by one of them).
        let positive = |e: &BodyElem| match e {
            BodyElem::Lit(Lit {
                sign: Sign::Pos,
                kind: LitKind::Atom(a),
            }) if a.args.iter().all(|t| eval::bindable(t, s)) => {
                Some(a.args.iter().filter(|t| !has_unbound(t, s)).count())
            }
            _ => None,
        };
        let best = open()
            .filter_map(|i| positive(&body[i]).map(|bound| (bound, i)))
            .max_by_key(|&(bound, i)| (bound, std::cmp::Reverse(i)));
        if let Some((_, i)) = best {
            return Ok(Some(i));
        }
        if let Some(i) =
            open().find(|&i| matches!(&body[i], BodyElem::Agg(a) if assignment(a, s).is_some()))
        {
            return Ok(Some(i));
        }
        let mut vs = Vec::new();
        for i in open() {
            elem_vars(&body[i], &mut vs);
        }
        let v = vs
            .into_iter()
            .find(|&v| s[v].is_none() && !self.anonymous[v]);
        Err(NgError::unsafe_var(v))
    }

    /// Whether a conjunct can be evaluated as it is.
    fn ready(&self, e: &BodyElem, s: &Subst) -> bool {
        match e {
            BodyElem::Lit(l) => self.lit_ready(l, s),
            BodyElem::Cond(c) => c.globals.iter().all(|&v| s[v].is_some()),
            BodyElem::Agg(a) => {
                a.globals.iter().all(|&v| s[v].is_some())
                    && a.left
                        .iter()
                        .chain(&a.right)
                        .all(|g| !has_unbound(&g.term, s))
            }
        }
    }

    fn lit_ready(&self, l: &Lit, s: &Subst) -> bool {
        let mut vs = Vec::new();
        lit_vars(l, &mut vs);
        match (&l.kind, l.sign) {
            (LitKind::Atom(_), Sign::Not | Sign::NotNot) => {
                vs.iter().all(|&v| s[v].is_some() || self.anonymous[v])
            }
            _ => vs.iter().all(|&v| s[v].is_some()),
        }
    }

    /// The branches of taking conjunct `e` under `s`.
    fn branches(&mut self, e: &BodyElem, s: &mut Subst) -> Result<Vec<Branch>, NgError> {
        match e {
            BodyElem::Lit(l) => {
                if let Some((bound, free)) = eq_binding(l, s) {
                    return self.bind_eq(bound, free, s);
                }
                if let (Sign::Pos, LitKind::Atom(a)) = (l.sign, &l.kind) {
                    if a.args.iter().any(|t| has_unbound(t, s)) {
                        return self.match_atom(a, s);
                    }
                    let atoms = self.ground_atoms(a, s)?;
                    let m = self.m;
                    return Ok(atoms
                        .into_iter()
                        .filter_map(|x| m.index(x))
                        .map(|i| (Vec::new(), F::Atom(i)))
                        .collect());
                }
                Ok(self
                    .lit_holds(l, s)?
                    .then(|| (Vec::new(), F::True))
                    .into_iter()
                    .collect())
            }
            BodyElem::Cond(c) => Ok(self
                .conditional(c, s)?
                .map(|f| (Vec::new(), f))
                .into_iter()
                .collect()),
            BodyElem::Agg(a) => self.aggregate(a, s),
        }
    }

    /// A positive atom: one branch per true atom it matches. When an argument is bound
    /// to one value, only the atoms with that value there are tried.
    fn match_atom(&mut self, a: &Atom, s: &mut Subst) -> Result<Vec<Branch>, NgError> {
        let mut out = Vec::new();
        let m = self.m;
        let pred = (a.name, a.args.len(), a.negated);
        let mut keyed = None;
        for (pos, t) in a.args.iter().enumerate() {
            if !has_unbound(t, s)
                && let Some(v) =
                    eval::eval_one(t, s, self.tab).map_err(|v| NgError::unsafe_var(Some(v)))?
            {
                keyed = Some(m.with_arg(pred, pos, v, self.tab));
                break;
            }
        }
        let candidates: &[Symbol] = match &keyed {
            Some(v) => v,
            None => m.of(pred),
        };
        let mut trail = Vec::new();
        for &x in candidates {
            let ok = self.match_args(&a.args, x, s, &mut trail);
            let binds = trail.iter().map(|&v| (v, s[v].unwrap_or(x))).collect();
            undo(s, &mut trail, 0);
            if ok? {
                let i = m.index(x).expect("an atom of M");
                out.push((binds, F::Atom(i)));
            }
        }
        Ok(out)
    }

    fn match_args(
        &mut self,
        args: &[super::ir::Term],
        x: Symbol,
        s: &mut Subst,
        trail: &mut Vec<Var>,
    ) -> Result<bool, NgError> {
        let xargs = self.tab.args(x).to_vec();
        for (t, &v) in args.iter().zip(&xargs) {
            if !matches(t, v, s, trail, self.tab).map_err(|v| NgError::unsafe_var(Some(v)))? {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// `bound = free` (either side written first): one branch per value of `bound`
    /// that `free` matches.
    fn bind_eq(
        &mut self,
        bound: &super::ir::Term,
        free: &super::ir::Term,
        s: &mut Subst,
    ) -> Result<Vec<Branch>, NgError> {
        let mut vals = Vec::new();
        eval::eval(bound, s, self.tab, &mut vals).map_err(|v| NgError::unsafe_var(Some(v)))?;
        let mut out = Vec::new();
        let mut trail = Vec::new();
        for x in vals {
            let ok = matches(free, x, s, &mut trail, self.tab);
            let binds = trail.iter().map(|&v| (v, s[v].unwrap_or(x))).collect();
            undo(s, &mut trail, 0);
            if ok.map_err(|v| NgError::unsafe_var(Some(v)))? {
                out.push((binds, F::True));
            }
        }
        Ok(out)
    }

    /// The ground alternatives of an atom whose variables are bound.
    pub fn ground_atoms(&mut self, a: &Atom, s: &Subst) -> Result<Vec<Symbol>, NgError> {
        let combos = eval_all(&a.args, s, self.tab).map_err(|v| NgError::unsafe_var(Some(v)))?;
        Ok(combos
            .into_iter()
            .map(|args| self.tab.function(a.name, &args, a.negated))
            .collect())
    }

    /// Whether some true atom matches `a` (its anonymous variables free).
    fn some_match(&mut self, a: &Atom, s: &mut Subst) -> Result<bool, NgError> {
        let m = self.m;
        let mut trail = Vec::new();
        for &x in m.of((a.name, a.args.len(), a.negated)) {
            let ok = self.match_args(&a.args, x, s, &mut trail);
            undo(s, &mut trail, 0);
            if ok? {
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// Whether a literal whose variables are bound (but anonymous ones) holds in M:
    /// some alternative holds (an interval's values are separate instances).
    pub fn lit_holds(&mut self, l: &Lit, s: &mut Subst) -> Result<bool, NgError> {
        let positive = l.sign != Sign::Not;
        match &l.kind {
            LitKind::Bool(b) => Ok(*b == positive),
            LitKind::Cmp(first, links) => {
                let mut terms = vec![first.clone()];
                terms.extend(links.iter().map(|(_, t)| t.clone()));
                let combos =
                    eval_all(&terms, s, self.tab).map_err(|v| NgError::unsafe_var(Some(v)))?;
                Ok(combos.iter().any(|vals| {
                    let holds = links.iter().enumerate().all(|(k, (op, _))| {
                        aggregate::satisfies(*op, order::compare(self.tab, vals[k], vals[k + 1]))
                    });
                    holds == positive
                }))
            }
            LitKind::Atom(a) => {
                if a.args.iter().any(|t| has_unbound(t, s)) {
                    // Anonymous variables: `not p(_)` is "no p at all".
                    return Ok(self.some_match(a, s)? == positive);
                }
                let atoms = self.ground_atoms(a, s)?;
                Ok(atoms.iter().any(|&x| self.m.contains(x) == positive))
            }
        }
    }

    /// A conditional literal `l : c` (its global variables bound): `Some` of its reduct
    /// formula if it holds in M.
    pub fn conditional(&mut self, c: &CondLit, s: &mut Subst) -> Result<Option<F>, NgError> {
        let mut parts = Vec::new();
        let mut holds = true;
        let lit = &c.lit;
        self.solve(&c.cond, s, &mut |ev, s, cparts| {
            match ev.lit_formula(lit, s)? {
                Some(f) => parts.push(F::imp(F::and(cparts.iter().cloned()), f)),
                None => holds = false,
            }
            Ok(())
        })?;
        Ok(holds.then(|| F::and(parts)))
    }

    /// A literal with bound variables: `Some` of its reduct formula if it holds in M
    /// (`y_a` for a positive atom, true for the others).
    pub fn lit_formula(&mut self, l: &Lit, s: &mut Subst) -> Result<Option<F>, NgError> {
        if let (Sign::Pos, LitKind::Atom(a)) = (l.sign, &l.kind)
            && !a.args.iter().any(|t| has_unbound(t, s))
        {
            let atoms = self.ground_atoms(a, s)?;
            return Ok(match atoms.as_slice() {
                // Undefined: the conditional literal is false (clingo: `q :- p(a+0) :
                // #true.` does not derive q).
                [] => None,
                // An interval: the literal holds if one of its values does (clingo:
                // `s :- p(2*(X..X+1)-3) : X = 2.` holds with p(3) alone).
                xs => {
                    let m = self.m;
                    let fs: Vec<F> = xs.iter().filter_map(|&x| m.index(x)).map(F::Atom).collect();
                    (!fs.is_empty()).then(|| F::or(fs))
                }
            });
        }
        Ok(self.lit_holds(l, s)?.then_some(F::True))
    }

    /// The tuples of an aggregate's elements whose conditions hold in M, each with the
    /// disjunction of those conditions' reduct formulas.
    pub fn tuples(&mut self, a: &Agg, s: &mut Subst) -> Result<Vec<(Symbol, F)>, NgError> {
        let mut found: Vec<(Symbol, Vec<F>)> = Vec::new();
        let mut index: aspire_base::HashMap<Symbol, usize> = aspire_base::HashMap::default();
        for e in &a.elems {
            self.solve(&e.cond, s, &mut |ev, s, parts| {
                let keys = match &e.lit {
                    Some(l) => vec![ev.literal_key(l, s)?],
                    None => eval_all(&e.tuple, s, ev.tab)
                        .map_err(|v| NgError::unsafe_var(Some(v)))?
                        .into_iter()
                        .map(|vals| ev.tab.tuple(&vals))
                        .collect(),
                };
                for k in keys {
                    let f = F::and(parts.iter().cloned());
                    match index.get(&k) {
                        Some(&i) => found[i].1.push(f),
                        None => {
                            index.insert(k, found.len());
                            found.push((k, vec![f]));
                        }
                    }
                }
                Ok(())
            })?;
        }
        Ok(found.into_iter().map(|(t, fs)| (t, F::or(fs))).collect())
    }

    /// The tuple a set aggregate's (or a choice's) literal stands for: the atom, tagged
    /// with its sign.
    pub fn literal_key(&mut self, l: &Lit, s: &Subst) -> Result<Symbol, NgError> {
        let LitKind::Atom(a) = &l.kind else {
            return Err(NgError::unsupported(
                "a comparison as an element of a set aggregate",
            ));
        };
        let atoms = self.ground_atoms(a, s)?;
        let [x] = atoms[..] else {
            return Err(NgError::unsupported(
                "an interval in a set aggregate's element",
            ));
        };
        let tag = Symbol::int(match l.sign {
            Sign::Pos => 0,
            Sign::Not => 1,
            Sign::NotNot => 2,
        });
        Ok(self.tab.tuple(&[x, tag]))
    }

    /// A body aggregate: a branch if it holds in M (binding an assigned variable).
    fn aggregate(&mut self, a: &Agg, s: &mut Subst) -> Result<Vec<Branch>, NgError> {
        let tuples = self.tuples(a, s)?;
        let value = aggregate::value(a.func, tuples.iter().map(|(t, _)| *t), self.tab);
        let mut guards = Vec::new();
        let mut assign = None;
        for (g, left) in a
            .left
            .iter()
            .map(|g| (g, true))
            .chain(a.right.iter().map(|g| (g, false)))
        {
            let op = if left { g.op.flip() } else { g.op };
            if has_unbound(&g.term, s) {
                assign = Some(&g.term);
                continue;
            }
            let mut vals = Vec::new();
            eval::eval(&g.term, s, self.tab, &mut vals)
                .map_err(|v| NgError::unsafe_var(Some(v)))?;
            match vals[..] {
                [b] => guards.push((op, b)),
                [] => return Ok(Vec::new()),
                _ => return Err(NgError::unsupported("an interval in an aggregate's guard")),
            }
        }
        let holds = aggregate::guards_hold(value, &guards, self.tab);
        let mut binds = Vec::new();
        if let Some(t) = assign {
            let Some(x) = value.symbol() else {
                return Ok(Vec::new());
            };
            let mut trail = Vec::new();
            let ok = matches(t, x, s, &mut trail, self.tab);
            binds = trail.iter().map(|&v| (v, s[v].unwrap_or(x))).collect();
            undo(s, &mut trail, 0);
            if !ok.map_err(|v| NgError::unsafe_var(Some(v)))? {
                return Ok(Vec::new());
            }
            guards.push((CmpOp::Eq, x));
        }
        let positive = a.sign != Sign::Not;
        if holds != positive {
            return Ok(Vec::new());
        }
        let f = if a.sign == Sign::Pos {
            F::agg(
                AggF {
                    func: a.func,
                    guards,
                    tuples,
                },
                self.tab,
            )
        } else {
            F::True
        };
        Ok(vec![(binds, f)])
    }
}

/// `t = u` (one link, no `not`) with exactly one side bound: `(bound, free)`.
fn eq_binding<'l>(l: &'l Lit, s: &Subst) -> Option<(&'l super::ir::Term, &'l super::ir::Term)> {
    let LitKind::Cmp(first, links) = &l.kind else {
        return None;
    };
    let [(CmpOp::Eq, second)] = links.as_slice() else {
        return None;
    };
    if l.sign == Sign::Not {
        return None;
    }
    match (has_unbound(first, s), has_unbound(second, s)) {
        (false, true) if eval::bindable(second, s) => Some((first, second)),
        (true, false) if eval::bindable(first, s) => Some((second, first)),
        _ => None,
    }
}

/// An aggregate `X = #f{…}` (or `#f{…} = X`) ready to bind: its unbound guard term.
fn assignment<'a>(a: &'a Agg, s: &Subst) -> Option<&'a super::ir::Term> {
    if a.sign != Sign::Pos || !a.globals.iter().all(|&v| s[v].is_some()) {
        return None;
    }
    let guards: Vec<_> = a.left.iter().chain(&a.right).collect();
    let unbound: Vec<_> = guards.iter().filter(|g| has_unbound(&g.term, s)).collect();
    match unbound[..] {
        [g] if g.op == CmpOp::Eq => Some(&g.term),
        _ => None,
    }
}

/// Appends the variables of a literal.
pub fn lit_vars(l: &Lit, out: &mut Vec<Var>) {
    match &l.kind {
        LitKind::Atom(a) => a.args.iter().for_each(|t| eval::vars(t, out)),
        LitKind::Cmp(first, links) => {
            eval::vars(first, out);
            links.iter().for_each(|(_, t)| eval::vars(t, out));
        }
        LitKind::Bool(_) => {}
    }
}

/// Appends the variables of a conjunct (elements and guards of an aggregate included).
pub fn elem_vars(e: &BodyElem, out: &mut Vec<Var>) {
    match e {
        BodyElem::Lit(l) => lit_vars(l, out),
        BodyElem::Cond(c) => {
            lit_vars(&c.lit, out);
            c.cond.iter().for_each(|e| elem_vars(e, out));
        }
        BodyElem::Agg(a) => {
            for g in a.left.iter().chain(&a.right) {
                eval::vars(&g.term, out);
            }
            for e in &a.elems {
                e.tuple.iter().for_each(|t| eval::vars(t, out));
                e.cond.iter().for_each(|c| elem_vars(c, out));
            }
        }
    }
}
