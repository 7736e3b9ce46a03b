//! Dependency graphs and their strongly connected components, in gringo's order.
//!
//! An edge `u → v` says that `u` depends on `v`. Tarjan's algorithm (Tarjan,
//! "Depth-first search and linear graph algorithms", SIAM J. Comput. 1972) emits a
//! component once everything it reaches is emitted, so [`Graph::sccs`] lists the
//! components dependencies first — the order a grounder instantiates them in.
//!
//! Components that do not depend on each other can come in any order, and which one a
//! grounder picks decides which literals it can simplify (a `not a` over a component
//! that is already done is decided, one over a later component is not). aspire follows
//! gringo's `Graph::tarjan` (`gringo/graph.hh`) to the letter, so that it decides the
//! same literals: the roots are tried from the *last* node to the first (gringo keeps
//! its nodes in a list it prepends to), the edges of a node in insertion order, and the
//! nodes of a component are listed in the order they leave the trail (the root last).
//!
//! Invariants: every node is in exactly one component; for an edge `u → v` between
//! different components, `v`'s component comes first; the result depends only on the
//! node numbering and the edge order.

/// A directed graph over nodes `0..n`.
#[derive(Clone, Debug, Default)]
pub struct Graph {
    succ: Vec<Vec<u32>>,
}

impl Graph {
    /// A graph with `n` nodes and no edges.
    pub fn new(n: usize) -> Graph {
        Graph {
            succ: vec![Vec::new(); n],
        }
    }

    /// Adds the edge `from → to`: `from` depends on `to`.
    pub fn add_edge(&mut self, from: u32, to: u32) {
        self.succ[from as usize].push(to);
    }

    /// The strongly connected components, dependencies first, in gringo's order (see
    /// the module doc).
    pub fn sccs(&self) -> Vec<Vec<u32>> {
        // `visited`: UNSEEN, DONE (emitted), or the node's (lowered) DFS number.
        const UNSEEN: u32 = u32::MAX;
        const DONE: u32 = u32::MAX - 1;
        let n = self.succ.len();
        let mut visited = vec![UNSEEN; n];
        let mut next = vec![0usize; n];
        let mut stack: Vec<u32> = Vec::new();
        let mut trail: Vec<u32> = Vec::new();
        let mut out = Vec::new();
        for root in (0..n as u32).rev() {
            if visited[root as usize] != UNSEEN {
                continue;
            }
            let mut index = 1u32;
            let mut push =
                |x: u32, visited: &mut [u32], stack: &mut Vec<u32>, trail: &mut Vec<u32>| {
                    index += 1;
                    visited[x as usize] = index;
                    stack.push(x);
                    trail.push(x);
                };
            push(root, &mut visited, &mut stack, &mut trail);
            while let Some(&y) = stack.last() {
                let edges = &self.succ[y as usize];
                let yi = y as usize;
                while next[yi] < edges.len() && visited[edges[next[yi]] as usize] != UNSEEN {
                    next[yi] += 1;
                }
                if next[yi] < edges.len() {
                    let z = edges[next[yi]];
                    next[yi] += 1;
                    push(z, &mut visited, &mut stack, &mut trail);
                    continue;
                }
                stack.pop();
                let mut root = true;
                for &z in edges {
                    let vz = visited[z as usize];
                    if vz != DONE && vz < visited[yi] {
                        root = false;
                        visited[yi] = vz;
                    }
                }
                if root {
                    let mut comp = Vec::new();
                    loop {
                        let w = trail.pop().expect("the trail holds the component's root");
                        visited[w as usize] = DONE;
                        comp.push(w);
                        if w == y {
                            break;
                        }
                    }
                    out.push(comp);
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn position(comps: &[Vec<u32>], node: u32) -> usize {
        comps
            .iter()
            .position(|c| c.contains(&node))
            .expect("every node is in a component")
    }

    #[test]
    fn chain_is_ordered_dependencies_first() {
        // 0 depends on 1, 1 on 2.
        let mut g = Graph::new(3);
        g.add_edge(0, 1);
        g.add_edge(1, 2);
        let c = g.sccs();
        assert_eq!(c, vec![vec![2], vec![1], vec![0]]);
    }

    #[test]
    fn cycles_are_one_component() {
        // 0 ⇄ 1, 2 self-loop, 3 depends on 1.
        let mut g = Graph::new(4);
        g.add_edge(0, 1);
        g.add_edge(1, 0);
        g.add_edge(2, 2);
        g.add_edge(3, 1);
        let c = g.sccs();
        let mut c01 = c[position(&c, 0)].clone();
        c01.sort_unstable();
        assert_eq!(c01, vec![0, 1]);
        assert!(position(&c, 0) < position(&c, 3));
        assert_eq!(c.len(), 3);
    }

    #[test]
    fn independent_nodes_come_last_first_as_in_gringo() {
        // No edges: roots are tried from the last node, each is its own component.
        let g = Graph::new(3);
        assert_eq!(g.sccs(), vec![vec![2], vec![1], vec![0]]);
        // 2 depends on 0: visiting 2 first emits 0, then 2, then 1.
        let mut g = Graph::new(3);
        g.add_edge(2, 0);
        assert_eq!(g.sccs(), vec![vec![0], vec![2], vec![1]]);
    }

    #[test]
    fn deep_chain_does_not_overflow() {
        let n = 200_000u32;
        let mut g = Graph::new(n as usize);
        for i in 0..n - 1 {
            g.add_edge(i + 1, i);
        }
        let c = g.sccs();
        assert_eq!(c.len(), n as usize);
        assert_eq!(c[0], vec![0]);
    }
}
