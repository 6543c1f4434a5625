//! What the replay tests share: reading a play in the referee's terms and the graph search
//! their liveness checks use.

use super::formula::{Cmd, State};
use super::generator::Task;

/// A position as the messages show it: `(sen=1 door=0, E, x7)`.
pub fn show(task: &Task, s: &State) -> String {
    let inputs: Vec<String> = task
        .inputs
        .iter()
        .enumerate()
        .map(|(i, n)| format!("{n}={}", s.inputs >> i & 1))
        .collect();
    format!(
        "({}, {}, x{})",
        inputs.join(" "),
        s.cmd.map_or("-", Cmd::name),
        s.cell + 1
    )
}

/// The state the referee evaluates env safety on: env safety primes inputs only (validated).
pub fn env_next(inputs: u32) -> State {
    State {
        inputs,
        regions: 0,
        cmd: None,
        cell: usize::MAX,
    }
}

/// Iterative Tarjan: the SCC index of every node.
pub fn sccs(adj: &[Vec<usize>]) -> Vec<usize> {
    let n = adj.len();
    const UNSEEN: usize = usize::MAX;
    let mut index = vec![UNSEEN; n];
    let mut low = vec![0; n];
    let mut on_stack = vec![false; n];
    let mut stack = Vec::new();
    let mut comp = vec![UNSEEN; n];
    let (mut next, mut ncomp) = (0, 0);
    for root in 0..n {
        if index[root] != UNSEEN {
            continue;
        }
        let mut call: Vec<(usize, usize)> = vec![(root, 0)];
        index[root] = next;
        low[root] = next;
        next += 1;
        stack.push(root);
        on_stack[root] = true;
        while let Some(&(v, i)) = call.last() {
            if i < adj[v].len() {
                call.last_mut().expect("non-empty").1 += 1;
                let w = adj[v][i];
                if index[w] == UNSEEN {
                    index[w] = next;
                    low[w] = next;
                    next += 1;
                    stack.push(w);
                    on_stack[w] = true;
                    call.push((w, 0));
                } else if on_stack[w] {
                    low[v] = low[v].min(index[w]);
                }
            } else {
                call.pop();
                if let Some(&(p, _)) = call.last() {
                    low[p] = low[p].min(low[v]);
                }
                if low[v] == index[v] {
                    loop {
                        let w = stack.pop().expect("v is on the stack");
                        on_stack[w] = false;
                        comp[w] = ncomp;
                        if w == v {
                            break;
                        }
                    }
                    ncomp += 1;
                }
            }
        }
    }
    comp
}

#[cfg(test)]
mod tests {
    use super::sccs;

    /// Tarjan on a small graph with a self-loop, a 3-cycle and a sink.
    #[test]
    fn sccs_small_graph() {
        let adj = vec![vec![1], vec![2], vec![0, 3], vec![3], vec![]];
        let c = sccs(&adj);
        assert_eq!(c[0], c[1]);
        assert_eq!(c[1], c[2]);
        assert_ne!(c[2], c[3]);
        assert_ne!(c[3], c[4]);
        assert_ne!(c[0], c[4]);
    }
}
