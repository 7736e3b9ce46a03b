//! The positive dependency graph of atoms and its strongly connected components.
//!
//! Atom `a` depends positively on atom `b` when some rule with `a` in its head has `b`
//! in its positive body. A program is *tight* when this graph is acyclic (Fages 1994;
//! Erdem & Lifschitz 2003): then the stable models are exactly the models of the Clark
//! completion, and no unfounded-set check is needed. Otherwise the check is confined to
//! the non-trivial strongly connected components (clasp's `SccChecker`; Gebser,
//! Kaufmann, Schaub, AIJ 2012, §4), computed here with Tarjan's algorithm written
//! iteratively, so deep graphs do not overflow the stack.
//!
//! Invariant of the result: `scc[a]` is `NONE` for atoms on no positive cycle, and
//! otherwise the index of the component; two atoms share an index iff each reaches the
//! other.

/// Marks atoms that are on no positive cycle.
pub(crate) const NONE: u32 = u32::MAX;

/// A graph in compressed rows: the successors of `v` are
/// `targets[offsets[v]..offsets[v + 1]]`.
pub(crate) struct Csr {
    pub offsets: Vec<u32>,
    pub targets: Vec<u32>,
}

impl Csr {
    /// The graph over `0..n` of the edges `edges` enumerates (called twice: once to
    /// count, once to fill).
    pub fn build(n: usize, edges: impl Fn(&mut dyn FnMut(u32, u32))) -> Csr {
        let mut offsets = vec![0u32; n + 1];
        edges(&mut |from, _| offsets[from as usize + 1] += 1);
        for v in 0..n {
            offsets[v + 1] += offsets[v];
        }
        let mut fill = offsets.clone();
        let mut targets = vec![0u32; offsets[n] as usize];
        edges(&mut |from, to| {
            targets[fill[from as usize] as usize] = to;
            fill[from as usize] += 1;
        });
        Csr { offsets, targets }
    }

    /// The non-trivial SCCs: the component of each node (`NONE` for trivial ones) and
    /// the number of non-trivial components.
    pub fn nontrivial_sccs(&self) -> (Vec<u32>, u32) {
        let n = self.offsets.len() - 1;
        nontrivial_sccs_of(n, |v| {
            &self.targets[self.offsets[v] as usize..self.offsets[v + 1] as usize]
        })
    }
}

fn nontrivial_sccs_of<'a>(n: usize, succ: impl Fn(usize) -> &'a [u32]) -> (Vec<u32>, u32) {
    let mut index = vec![u32::MAX; n];
    let mut low = vec![0u32; n];
    let mut on_stack = vec![false; n];
    let mut stack: Vec<u32> = Vec::new();
    let mut scc = vec![NONE; n];
    let mut count = 0u32;
    let mut next = 0u32;
    // Explicit DFS: (node, next successor position).
    let mut dfs: Vec<(u32, usize)> = Vec::new();
    // A node without successors is a trivial component on its own: it is never
    // numbered nor stacked (most atoms of a ground program are such nodes).
    for root in 0..n as u32 {
        if index[root as usize] != u32::MAX || succ(root as usize).is_empty() {
            continue;
        }
        dfs.push((root, 0));
        index[root as usize] = next;
        low[root as usize] = next;
        next += 1;
        stack.push(root);
        on_stack[root as usize] = true;
        while let Some(&(v, i)) = dfs.last() {
            let vs = succ(v as usize);
            if i < vs.len() {
                let w = vs[i];
                let top = dfs.len() - 1;
                dfs[top].1 += 1;
                if succ(w as usize).is_empty() {
                    continue;
                }
                if index[w as usize] == u32::MAX {
                    index[w as usize] = next;
                    low[w as usize] = next;
                    next += 1;
                    stack.push(w);
                    on_stack[w as usize] = true;
                    dfs.push((w, 0));
                } else if on_stack[w as usize] {
                    low[v as usize] = low[v as usize].min(index[w as usize]);
                }
                continue;
            }
            dfs.pop();
            if let Some(&(u, _)) = dfs.last() {
                low[u as usize] = low[u as usize].min(low[v as usize]);
            }
            if low[v as usize] == index[v as usize] {
                // The component is the top of the stack down to `v` (no copy of it: most
                // components are single atoms).
                let start = stack
                    .iter()
                    .rposition(|&w| w == v)
                    .expect("Tarjan stack holds the component");
                let members = &stack[start..];
                let nontrivial = members.len() > 1 || succ(v as usize).contains(&v);
                for &w in members {
                    on_stack[w as usize] = false;
                    if nontrivial {
                        scc[w as usize] = count;
                    }
                }
                count += u32::from(nontrivial);
                stack.truncate(start);
            }
        }
    }
    (scc, count)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_cycles_only() {
        // 0 → 1 → 2 → 0, 3 → 3, 4 → 0.
        let g = [vec![1], vec![2], vec![0], vec![3], vec![0]];
        let (scc, n) = nontrivial_sccs_of(g.len(), |v| &g[v]);
        assert_eq!(n, 2);
        assert_eq!(scc[0], scc[1]);
        assert_eq!(scc[1], scc[2]);
        assert_ne!(scc[3], NONE);
        assert_ne!(scc[3], scc[0]);
        assert_eq!(scc[4], NONE);
        let csr = Csr::build(g.len(), |e| {
            for (v, ws) in g.iter().enumerate() {
                for &w in ws {
                    e(v as u32, w);
                }
            }
        });
        assert_eq!(csr.nontrivial_sccs(), (scc, n));
    }
}
