//! Learnt-clause exchange: the hooks through which solvers that search the same formula
//! share what they learn, without the core knowing about threads.
//!
//! In a parallel portfolio (Gebser, Kaufmann, Schaub, "Multi-threaded ASP solving with
//! clasp", TPLP 2012, §3.2) every solver learns clauses that are consequences of the one
//! formula, so each may add the others' clauses to its own database. Short clauses of low
//! glue (literal block distance, Audemard & Simon 2009) are the ones worth sending: they
//! prune much and are cheap to propagate. clasp's default `--distribute=conflict,4`
//! sends conflict clauses of glue at most 4, and its receivers integrate them when they
//! next reach a safe point.
//!
//! The core sees only a [`ClauseExchange`]: it offers every clause conflict analysis
//! learns ([`ClauseExchange::export`], with its glue; the exchange decides what to send),
//! and at every restart, back at the enumeration floor, it asks for the clauses received
//! ([`ClauseExchange::import`]) and adds each as a learnt clause with the sender's glue,
//! so that deletion treats it as the sender's own would be treated. Importing at a
//! restart keeps the trail simple: the floor is the root in a single-model search, so an
//! imported clause is a root unit, a root conflict, or an open clause to watch.
//!
//! # Soundness (the caller's contract)
//! An exchange may only connect solvers whose clause databases are all consequences of
//! one formula over one numbering of variables: every exported clause must be a
//! consequence of the importer's formula. So the caller installs an exchange only for a
//! search whose learnt clauses are consequences of the problem (not for enumeration by
//! flipped decisions, whose floor literals are not), and lets through only clauses over
//! variables that mean the same in every solver. The core adds whatever it is given.

use crate::lit::Lit;
use crate::solver::Solver;

/// The two ends of a learnt-clause exchange; see the module documentation.
pub trait ClauseExchange: Send {
    /// A clause conflict analysis just learnt (its first literal is the asserting one),
    /// with its glue. The exchange may keep it for the others or drop it.
    fn export(&mut self, lits: &[Lit], glue: u32);
    /// Passes every clause received since the last call to `add`, with its glue.
    fn import(&mut self, add: &mut dyn FnMut(&[Lit], u32));
}

impl Solver {
    /// Installs (or, with `None`, removes) the clause exchange and returns the previous
    /// one. The caller answers for the soundness contract of the module documentation.
    pub fn set_exchange(
        &mut self,
        exchange: Option<Box<dyn ClauseExchange>>,
    ) -> Option<Box<dyn ClauseExchange>> {
        std::mem::replace(&mut self.exchange, exchange)
    }

    /// Offers the clause just learnt to the exchange, if there is one.
    pub(crate) fn export_learnt(&mut self, lits: &[Lit], glue: u32) {
        if let Some(x) = self.exchange.as_mut() {
            self.stats.exported_offers += 1;
            x.export(lits, glue);
        }
    }

    /// Adds the clauses the exchange received. Called at a restart, at the floor; a
    /// clause that is false there leaves a pending conflict for the search loop.
    pub(crate) fn import_shared(&mut self) {
        let Some(mut x) = self.exchange.take() else {
            return;
        };
        let mut batch = std::mem::take(&mut self.import_buf);
        batch.clear();
        let mut glues: Vec<u32> = Vec::new();
        let mut ends: Vec<usize> = Vec::new();
        x.import(&mut |lits, glue| {
            batch.extend_from_slice(lits);
            ends.push(batch.len());
            glues.push(glue);
        });
        self.exchange = Some(x);
        let nv = self.num_vars();
        let mut start = 0;
        for (k, &end) in ends.iter().enumerate() {
            let c = &batch[start..end];
            start = end;
            if self.unsat || self.pending_conflict.is_some() {
                break;
            }
            if c.iter().any(|l| l.var().index() >= nv) {
                continue;
            }
            self.stats.imported_clauses += 1;
            self.add_clause_glued(c, true, Some(glues[k]));
        }
        self.import_buf = batch;
    }
}

#[cfg(test)]
mod tests {
    use std::sync::{Arc, Mutex};

    use super::*;
    use crate::{Config, SolveResult};

    /// The clauses an exchange was offered, with their glue.
    type Sent = Arc<Mutex<Vec<(Vec<Lit>, u32)>>>;

    /// An exchange that records exports and hands out a fixed list once.
    struct Fixed {
        inbox: Vec<Vec<Lit>>,
        sent: Sent,
    }

    impl ClauseExchange for Fixed {
        fn export(&mut self, lits: &[Lit], glue: u32) {
            self.sent
                .lock()
                .expect("not poisoned")
                .push((lits.to_vec(), glue));
        }
        fn import(&mut self, add: &mut dyn FnMut(&[Lit], u32)) {
            for c in self.inbox.drain(..) {
                add(&c, 2);
            }
        }
    }

    /// Pigeonhole 4 into 3: unsatisfiable, with enough conflicts to restart.
    #[allow(clippy::needless_range_loop)] // Holes index the inner lists, pigeons pairs.
    fn pigeons(s: &mut Solver) -> Vec<Vec<Lit>> {
        let (p, h) = (4, 3);
        let x: Vec<Vec<Lit>> = (0..p)
            .map(|_| (0..h).map(|_| s.new_var().pos()).collect())
            .collect();
        for row in &x {
            s.add_clause(row);
        }
        for j in 0..h {
            for a in 0..p {
                for b in a + 1..p {
                    s.add_clause(&[!x[a][j], !x[b][j]]);
                }
            }
        }
        x
    }

    #[test]
    fn exports_learnt_clauses_and_imports_at_restarts() {
        let config = Config {
            luby_unit: 1,
            ..Config::default()
        };
        let mut s = Solver::new(config);
        let x = pigeons(&mut s);
        let sent = Arc::new(Mutex::new(Vec::new()));
        // Pigeon 0 sits in no hole: an implied-false unit of the unsatisfiable formula
        // (anything is implied), handed in at the first restart.
        let inbox = vec![vec![!x[0][0]], vec![!x[0][1]], vec![!x[0][2]]];
        s.set_exchange(Some(Box::new(Fixed {
            inbox,
            sent: sent.clone(),
        })));
        assert_eq!(s.solve(&[]), SolveResult::Unsat);
        assert!(s.stats().exported_offers > 0);
        assert_eq!(
            s.stats().exported_offers as usize,
            sent.lock().expect("not poisoned").len()
        );
        assert!(s.set_exchange(None).is_some());
    }

    #[test]
    fn imported_units_prune_a_satisfiable_search() {
        // (a ∨ b) ∧ (¬a ∨ c): a unit ¬c from outside forces ¬a and b at the restart.
        let config = Config {
            luby_unit: 1,
            ..Config::default()
        };
        let mut s = Solver::new(config);
        let (a, b, c) = (s.new_var(), s.new_var(), s.new_var());
        s.add_clause(&[a.pos(), b.pos()]);
        s.add_clause(&[a.neg(), c.pos()]);
        s.set_exchange(Some(Box::new(Fixed {
            inbox: vec![vec![c.neg()]],
            sent: Arc::new(Mutex::new(Vec::new())),
        })));
        s.import_shared();
        assert_eq!(s.stats().imported_clauses, 1);
        assert_eq!(s.solve(&[]), SolveResult::Sat);
        assert_eq!(s.value(c.pos()), crate::Value::False);
        assert_eq!(s.value(b.pos()), crate::Value::True);
    }
}
