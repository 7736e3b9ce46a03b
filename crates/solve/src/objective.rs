//! The objective: minimize statements grouped into priority levels.
//!
//! `#minimize`, `#maximize` and weak constraints all arrive as `Minimize` statements
//! `(priority, weighted literals)`; equal literals of one level add up. A level's cost
//! is `Σ wᵢ·[lᵢ true]`. Negative weights are normalised for search: `w·l` with `w < 0`
//! is `w + |w|·¬l`, so every search weight is positive and each level carries a
//! constant offset. Levels are compared lexicographically, highest priority first.

use aspire_cdcl::Lit;

/// One priority level with positive search weights.
#[derive(Clone, Debug, Default)]
pub(crate) struct Level {
    pub(crate) priority: i32,
    /// `(literal, weight > 0)`, sorted by literal, merged.
    pub(crate) lits: Vec<(Lit, i64)>,
    /// The constant part: cost = offset + Σ weights of true literals.
    pub(crate) offset: i64,
}

/// All levels, most important first.
#[derive(Clone, Debug, Default)]
pub(crate) struct Objective {
    pub(crate) levels: Vec<Level>,
    /// Counts the changes (additions, prunings): what was built for one version (the
    /// minimize propagator) is stale for the next. The number of literals is no such
    /// key: merging a repeated literal changes a weight and not the size, pruning can
    /// shrink what a later step grows back.
    pub(crate) version: u64,
}

impl Objective {
    /// Adds the weighted literals `(priority, l, w)` (`w·l` at `priority`), then merges
    /// each level once. Merging after each literal would sort a level per literal:
    /// quadratic in the soft literals of a program, and the agent's programs have
    /// hundreds of thousands.
    pub(crate) fn add_all(&mut self, lits: impl IntoIterator<Item = (i32, Lit, i64)>) {
        self.version += 1;
        let mut touched = vec![false; self.levels.len()];
        for (priority, l, w) in lits {
            let i = match self.levels.iter().position(|lv| lv.priority == priority) {
                Some(i) => i,
                None => {
                    self.levels.push(Level {
                        priority,
                        ..Level::default()
                    });
                    touched.push(false);
                    self.levels.len() - 1
                }
            };
            touched[i] = true;
            let lv = &mut self.levels[i];
            if w < 0 {
                lv.offset += w;
                lv.lits.push((!l, -w));
            } else if w > 0 {
                lv.lits.push((l, w));
            }
        }
        for (lv, touched) in self.levels.iter_mut().zip(touched) {
            if touched {
                normalize(lv);
            }
        }
        self.levels.sort_by_key(|lv| std::cmp::Reverse(lv.priority));
    }

    /// Drops the literals whose value is fixed (`value` gives `Some` for them): a true
    /// one's weight moves into the level's offset.
    /// A multi-shot objective collects the soft literals of every step; those of steps
    /// whose rules are gone are false for good and would only lengthen each call's
    /// assumptions.
    pub(crate) fn prune(&mut self, value: impl Fn(Lit) -> Option<bool>) {
        let mut changed = false;
        for lv in &mut self.levels {
            let before = lv.lits.len();
            let mut offset = 0;
            lv.lits.retain(|&(l, w)| match value(l) {
                Some(true) => {
                    offset += w;
                    false
                }
                Some(false) => false,
                None => true,
            });
            lv.offset += offset;
            changed |= lv.lits.len() != before;
        }
        if changed {
            self.version += 1;
        }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.levels.is_empty()
    }

    /// The cost vector of an assignment given by `is_true`.
    pub(crate) fn costs(&self, is_true: impl Fn(Lit) -> bool) -> Vec<i64> {
        self.levels
            .iter()
            .map(|lv| {
                lv.offset
                    + lv.lits
                        .iter()
                        .filter(|&&(l, _)| is_true(l))
                        .map(|&(_, w)| w)
                        .sum::<i64>()
            })
            .collect()
    }

    pub(crate) fn priorities(&self) -> Vec<i32> {
        self.levels.iter().map(|lv| lv.priority).collect()
    }
}

/// Merges equal literals and complementary pairs of a level.
fn normalize(lv: &mut Level) {
    lv.lits.sort_unstable();
    let mut out: Vec<(Lit, i64)> = Vec::with_capacity(lv.lits.len());
    for &(l, w) in &lv.lits {
        match out.last_mut() {
            Some((m, mw)) if *m == l => *mw += w,
            Some((m, mw)) if *m == !l => {
                // a·l + b·¬l = b + (a − b)·l.
                let (a, b) = (*mw, w);
                lv.offset += a.min(b);
                let d = a - b;
                if d > 0 {
                    // `m` keeps weight d.
                    *mw = d;
                } else if d < 0 {
                    *m = l;
                    *mw = -d;
                } else {
                    out.pop();
                }
            }
            _ => out.push((l, w)),
        }
    }
    lv.lits = out;
}
