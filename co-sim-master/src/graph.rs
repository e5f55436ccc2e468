//! Strongly connected components (Tarjan), for Gauss-Seidel ordering and algebraic-loop detection.

/// The SCCs of the graph with `n` nodes and adjacency lists `edges`, in topological order of the
/// condensation (a component comes before every component it has an edge to); each SCC's nodes sorted.
pub fn strongly_connected(n: usize, edges: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct State<'a> {
        edges: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        on_stack: Vec<bool>,
        stack: Vec<usize>,
        next: usize,
        out: Vec<Vec<usize>>,
    }
    fn visit(s: &mut State<'_>, v: usize) {
        let Some(slot) = s.index.get_mut(v) else {
            return;
        };
        *slot = Some(s.next);
        if let Some(l) = s.low.get_mut(v) {
            *l = s.next;
        }
        s.next += 1;
        s.stack.push(v);
        if let Some(o) = s.on_stack.get_mut(v) {
            *o = true;
        }
        let successors = s.edges.get(v).cloned().unwrap_or_default();
        for w in successors {
            match s.index.get(w).copied().flatten() {
                None => {
                    visit(s, w);
                    let lw = s.low.get(w).copied().unwrap_or(usize::MAX);
                    if let Some(lv) = s.low.get_mut(v) {
                        *lv = (*lv).min(lw);
                    }
                }
                Some(iw) if s.on_stack.get(w).copied().unwrap_or(false) => {
                    if let Some(lv) = s.low.get_mut(v) {
                        *lv = (*lv).min(iw);
                    }
                }
                Some(_) => {}
            }
        }
        if s.low.get(v) == s.index.get(v).copied().flatten().as_ref() {
            let mut component = Vec::new();
            while let Some(w) = s.stack.pop() {
                if let Some(o) = s.on_stack.get_mut(w) {
                    *o = false;
                }
                component.push(w);
                if w == v {
                    break;
                }
            }
            component.sort_unstable();
            s.out.push(component);
        }
    }
    let mut s = State {
        edges,
        index: vec![None; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in 0..n {
        if s.index.get(v).copied().flatten().is_none() {
            visit(&mut s, v);
        }
    }
    // Tarjan emits SCCs in reverse topological order.
    s.out.reverse();
    s.out
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn chain_and_cycle() {
        // 0 -> 1 -> 2 -> 1, 3 -> 0
        let edges = vec![vec![1], vec![2], vec![1], vec![0]];
        let scc = strongly_connected(4, &edges);
        assert_eq!(scc, vec![vec![3], vec![0], vec![1, 2]]);
    }
}
