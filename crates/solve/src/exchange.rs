//! Learnt-clause exchange between the threads of a compete portfolio.
//!
//! clasp's threads share short learnt clauses through their common `SharedContext`
//! (Gebser, Kaufmann, Schaub, "Multi-threaded ASP solving with clasp", TPLP 2012, §3.2):
//! the distribution policy `--distribute=conflict,4` sends every conflict clause of
//! glue (LBD) at most 4, and each receiver integrates what it received when it next
//! reaches a safe point. Here each thread's CDCL core gets an [`Endpoint`] as its
//! [`ClauseExchange`](aspire_cdcl::ClauseExchange): a learnt clause that passes the
//! policy ([`MAX_GLUE`], [`MAX_LEN`], over shared variables only) is copied into a
//! local batch, and a batch goes into every other thread's inbox (one mutex each) when
//! it is full, when it holds a unit or a binary clause, and at every restart of the
//! sender. At a restart the receiver empties its inbox into its database.
//!
//! # When clauses are shared
//! Exchange is sound only where every thread's learnt clause is a consequence of the
//! same formula over the same variables ([`shares_clauses`]):
//! - only in a race for one answer set without optimisation: a learnt clause there is
//!   a consequence of the program (loop nogoods included) under no bound. With
//!   optimisation the threads' clauses depend on their own bounds, and the optimisers'
//!   bound activations and core-guided cardinality constraints are variables of one
//!   thread alone; enumeration of several models flips decisions whose negations are
//!   no consequences (and runs on thread 0 alone anyway);
//! - only when the threads' translations agree: the same literal for every atom and the
//!   same number of variables, and no thread has variables an optimisation call added
//!   (these are created per thread, so equal counts would not mean equal meanings).
//!   Then every variable was made by the deterministic translation of the same program
//!   steps, in the same order, and means the same in every thread.
//!
//! Invariants: an endpoint passes on only clauses over the first `shared_vars`
//! variables; a thread never receives its own clauses; an inbox holds at most
//! [`INBOX_LITS`] literals (a receiver that does not restart drops what does not fit,
//! which only loses pruning).

use std::sync::{Arc, Mutex};

use aspire_cdcl::{ClauseExchange, Lit};

use crate::solver::Solver;

/// The largest glue of a clause sent (clasp's default distribution policy).
pub(crate) const MAX_GLUE: u32 = 4;
/// The longest clause sent: long clauses of low glue are rare and costly to copy.
pub(crate) const MAX_LEN: usize = 64;
/// How many clauses a sender collects before it delivers them.
const BATCH: usize = 16;
/// The most literals an inbox holds.
const INBOX_LITS: usize = 1 << 20;

/// Clauses in transit: their literals one after the other, and per clause its end in
/// `lits` and its glue.
#[derive(Default)]
struct Clauses {
    lits: Vec<Lit>,
    ends: Vec<(u32, u32)>,
}

impl Clauses {
    fn push(&mut self, lits: &[Lit], glue: u32) {
        self.lits.extend_from_slice(lits);
        self.ends.push((self.lits.len() as u32, glue));
    }

    fn append(&mut self, other: &Clauses) {
        let base = self.lits.len() as u32;
        self.lits.extend_from_slice(&other.lits);
        self.ends
            .extend(other.ends.iter().map(|&(e, g)| (base + e, g)));
    }

    fn clear(&mut self) {
        self.lits.clear();
        self.ends.clear();
    }
}

/// One thread's end of the exchange.
pub(crate) struct Endpoint {
    me: usize,
    inboxes: Arc<[Mutex<Clauses>]>,
    shared_vars: usize,
    /// Clauses waiting to be delivered.
    outbox: Clauses,
    /// The last inbox taken, reused.
    received: Clauses,
}

/// The endpoints of an exchange among `n` threads over the first `shared_vars`
/// variables, one per thread in thread order.
pub(crate) fn endpoints(n: usize, shared_vars: usize) -> Vec<Endpoint> {
    let inboxes: Arc<[Mutex<Clauses>]> = (0..n).map(|_| Mutex::new(Clauses::default())).collect();
    (0..n)
        .map(|me| Endpoint {
            me,
            inboxes: inboxes.clone(),
            shared_vars,
            outbox: Clauses::default(),
            received: Clauses::default(),
        })
        .collect()
}

impl Endpoint {
    /// Delivers the outbox to every other thread's inbox.
    fn flush(&mut self) {
        if self.outbox.ends.is_empty() {
            return;
        }
        for (k, inbox) in self.inboxes.iter().enumerate() {
            if k == self.me {
                continue;
            }
            // A poisoned inbox belongs to a thread that panicked; the panic reaches the
            // caller when the thread is joined, so its inbox is simply skipped here.
            if let Ok(mut inbox) = inbox.lock()
                && inbox.lits.len() + self.outbox.lits.len() <= INBOX_LITS
            {
                inbox.append(&self.outbox);
            }
        }
        self.outbox.clear();
    }
}

impl ClauseExchange for Endpoint {
    fn export(&mut self, lits: &[Lit], glue: u32) {
        if glue > MAX_GLUE
            || lits.len() > MAX_LEN
            || lits.iter().any(|l| l.var().index() >= self.shared_vars)
        {
            return;
        }
        self.outbox.push(lits, glue);
        if lits.len() <= 2 || self.outbox.ends.len() >= BATCH {
            self.flush();
        }
    }

    fn import(&mut self, add: &mut dyn FnMut(&[Lit], u32)) {
        self.flush();
        self.received.clear();
        if let Ok(mut inbox) = self.inboxes[self.me].lock() {
            std::mem::swap(&mut *inbox, &mut self.received);
        }
        let mut start = 0;
        for &(end, glue) in &self.received.ends {
            add(&self.received.lits[start..end as usize], glue);
            start = end as usize;
        }
    }
}

/// Whether the threads `solvers` may exchange clauses in a race (see the module
/// comment), and over how many variables.
pub(crate) fn shares_clauses<'a>(
    first: &Solver,
    workers: impl IntoIterator<Item = &'a Solver>,
    optimize: bool,
) -> Option<usize> {
    if optimize || first.opt_vars {
        return None;
    }
    let n = first.sat.num_vars();
    for w in workers {
        if w.opt_vars || w.sat.num_vars() != n || w.atom_lit != first.atom_lit {
            return None;
        }
    }
    Some(n)
}

#[cfg(test)]
mod tests {
    use super::*;
    use aspire_cdcl::Var;

    fn lit(v: u32) -> Lit {
        Var::new(v).pos()
    }

    fn drain(e: &mut Endpoint) -> Vec<(Vec<Lit>, u32)> {
        let mut got = Vec::new();
        e.import(&mut |c, g| got.push((c.to_vec(), g)));
        got
    }

    #[test]
    fn sends_short_low_glue_clauses_to_the_others_only() {
        let mut e = endpoints(3, 10);
        e[0].export(&[lit(1)], 1);
        e[0].export(&[lit(1), lit(2), lit(3)], 3);
        // Too high a glue, and a variable beyond the shared ones: never sent.
        e[0].export(&[lit(1), lit(2), lit(4)], MAX_GLUE + 1);
        e[0].export(&[lit(1), lit(11)], 2);
        // The unit went at once; the ternary clause waits for the batch or a restart.
        assert_eq!(drain(&mut e[1]), vec![(vec![lit(1)], 1)]);
        assert_eq!(drain(&mut e[1]), vec![]);
        // A restart of the sender delivers it; its own clauses come back to no one.
        assert!(drain(&mut e[0]).is_empty());
        let want = vec![(vec![lit(1), lit(2), lit(3)], 3)];
        assert_eq!(drain(&mut e[1]), want);
        assert_eq!(drain(&mut e[2]), [vec![(vec![lit(1)], 1)], want].concat());
    }

    /// Pigeonhole `p` into `h` as a program: `{in(i,j)}`, every pigeon somewhere, no
    /// hole twice.
    fn pigeons(p: usize, h: usize) -> aspire_program::GroundProgram {
        let mut g = aspire_program::GroundProgram::new();
        let x: Vec<Vec<_>> = (0..p)
            .map(|_| (0..h).map(|_| g.new_atom()).collect())
            .collect();
        g.add_choice(x.iter().flatten().copied().collect(), vec![]);
        for row in &x {
            g.add_constraint(row.iter().map(|a| a.neg()).collect());
        }
        for j in 0..h {
            for a in 0..p {
                for b in a + 1..p {
                    g.add_constraint(vec![x[a][j].pos(), x[b][j].pos()]);
                }
            }
        }
        g
    }

    #[test]
    fn a_thread_imports_what_another_learnt_and_stays_correct() {
        use crate::{Satisfiability, SolveConfig};
        let mut config = SolveConfig {
            threads: 2,
            ..SolveConfig::default()
        };
        config.cdcl.luby_unit = 1;
        let mut s = Solver::new(&pigeons(6, 5), &config).expect("a valid program");
        let mut w = s.workers.pop().expect("one worker");
        let vars = shares_clauses(&s, [&w], false).expect("equal translations");
        assert!(
            shares_clauses(&s, [&w], true).is_none(),
            "not while optimising"
        );
        let mut ends = endpoints(2, vars).into_iter();
        s.sat.set_exchange(ends.next().map(|e| Box::new(e) as _));
        w.sat.set_exchange(ends.next().map(|e| Box::new(e) as _));
        // One after the other, so that the second surely receives the first one's
        // clauses (at its restarts).
        let first = w.solve_alone(&[], &mut |_| true);
        let second = s.solve_alone(&[], &mut |_| true);
        assert_eq!(first.result, Satisfiability::Unsat);
        assert_eq!(second.result, Satisfiability::Unsat);
        assert!(w.sat.stats().exported_offers > 0);
        assert!(s.sat.stats().imported_clauses > 0);
        assert_eq!(w.sat.stats().imported_clauses, 0);
    }
}
