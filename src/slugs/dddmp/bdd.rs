//! The BDD a DDDMP file describes, as plain data: its nodes and edges, evaluation, counting
//! and enumeration of its satisfying assignments.

use std::collections::{HashMap, HashSet};

/// An edge to a node: its 1-based id and whether it is complemented.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    pub node: usize,
    pub complemented: bool,
}

/// One node of the file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Node {
    /// The constant-1 terminal.
    One,
    /// `if var then then_edge else else_edge`.
    Branch {
        /// The variable id (from `.ids`), resolved from the node line's support position.
        var: usize,
        /// The node line's `var` field: the position in the support, in variable order.
        position: usize,
        then_edge: Edge,
        else_edge: Edge,
    },
}

/// Where a header value sits in the file, for later errors about it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Span {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
}

/// A parsed DDDMP BDD file.
#[derive(Clone, Debug, PartialEq)]
pub struct DddmpBdd {
    pub version: Option<String>,
    /// `.dd`: the name the BDD was stored under.
    pub name: Option<String>,
    pub varinfo: u32,
    /// `.nvars`: variables of the manager that stored the BDD.
    pub nvars: usize,
    /// The support's variable ids (`.ids`), in file order.
    pub ids: Vec<usize>,
    /// The support's positions in the variable order (`.permids`), parallel to `ids`.
    pub permids: Vec<usize>,
    pub auxids: Option<Vec<i64>>,
    /// `.varnames`: one name per manager variable.
    pub varnames: Option<Vec<String>>,
    /// `.suppvarnames`: one name per support variable, parallel to `ids`.
    pub suppvarnames: Option<Vec<String>>,
    pub orderedvarnames: Option<Vec<String>>,
    pub roots: Vec<Edge>,
    pub rootnames: Option<Vec<String>>,
    /// `nodes[i]` is node id `i + 1`.
    pub nodes: Vec<Node>,
    /// Where each id of `.ids` is written.
    pub id_spans: Vec<Span>,
    /// Where the first root id is written.
    pub root_span: Span,
}

/// Why [`DddmpBdd::for_each_assignment`] refused to enumerate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnumerateError {
    #[error(
        "the BDD has about {count:.3e} satisfying assignments over the {vars} listed variables, more than the limit of {limit}"
    )]
    TooMany {
        count: f64,
        vars: usize,
        limit: usize,
    },
    #[error("the BDD depends on variable {var}, which is not among the listed variables")]
    Unlisted { var: usize },
}

impl DddmpBdd {
    /// The BDD's root (the first one when the file stores several, as `Dddmp_cuddBddLoad`
    /// loads only the first).
    #[must_use]
    pub fn root(&self) -> Edge {
        self.roots[0]
    }

    /// The value of the function at `edge` under `value` (variable id → value; ids the BDD
    /// does not test are never asked). `O(path length)`.
    pub fn eval(&self, edge: Edge, mut value: impl FnMut(usize) -> bool) -> bool {
        let mut parity = edge.complemented;
        let mut node = edge.node;
        loop {
            match self.nodes[node - 1] {
                Node::One => return !parity,
                Node::Branch {
                    var,
                    then_edge,
                    else_edge,
                    ..
                } => {
                    let next = if value(var) { then_edge } else { else_edge };
                    parity ^= next.complemented;
                    node = next.node;
                }
            }
        }
    }

    /// The support's variable ids, in variable order (by `.permids`).
    #[must_use]
    pub fn support_in_order(&self) -> Vec<usize> {
        let mut by_position: Vec<(usize, usize)> = self
            .permids
            .iter()
            .copied()
            .zip(self.ids.iter().copied())
            .collect();
        by_position.sort_unstable();
        by_position.into_iter().map(|(_, id)| id).collect()
    }

    /// Whether each `(node, parity)` denotes a satisfiable function: `sat[2·(id−1) + parity]`.
    /// Nodes only point to smaller ids, so one pass in id order suffices.
    fn satisfiable(&self) -> Vec<bool> {
        let mut sat = vec![false; 2 * self.nodes.len()];
        for (i, node) in self.nodes.iter().enumerate() {
            let (even, odd) = match *node {
                Node::One => (true, false),
                Node::Branch {
                    then_edge,
                    else_edge,
                    ..
                } => {
                    let at = |e: Edge, parity: bool| {
                        sat[2 * (e.node - 1) + usize::from(parity ^ e.complemented)]
                    };
                    (
                        at(then_edge, false) || at(else_edge, false),
                        at(then_edge, true) || at(else_edge, true),
                    )
                }
            };
            sat[2 * i] = even;
            sat[2 * i + 1] = odd;
        }
        sat
    }

    /// The number of satisfying assignments of `edge` over the support (as `f64`, saturating
    /// to infinity), by the usual level-counting recursion on the ordered BDD, in one pass in
    /// id order (children have smaller ids).
    #[must_use]
    pub fn count_over_support(&self, edge: Edge) -> f64 {
        let levels = self.ids.len();
        let level = |id: usize| match self.nodes[id - 1] {
            Node::One => levels,
            Node::Branch { position, .. } => position,
        };
        let pow2 = |k: usize| 2f64.powi(i32::try_from(k).unwrap_or(i32::MAX));
        // An edge's count over the levels `from..`, given the nodes' own counts (over the
        // levels from their own on).
        let over = |count: &[f64], e: Edge, from: usize| {
            let l = level(e.node);
            let c = count[e.node - 1];
            let c = if e.complemented {
                pow2(levels - l) - c
            } else {
                c
            };
            c * pow2(l - from)
        };
        let mut count = vec![0f64; self.nodes.len()];
        for i in 0..self.nodes.len() {
            count[i] = match self.nodes[i] {
                Node::One => 1.0,
                Node::Branch {
                    position,
                    then_edge,
                    else_edge,
                    ..
                } => over(&count, then_edge, position + 1) + over(&count, else_edge, position + 1),
            };
        }
        over(&count, edge, 0)
    }

    /// Calls `visit` once per satisfying assignment of `edge` over the variables `vars`
    /// (distinct ids; `visit` gets the values in the order of `vars`). Variables of `vars` outside the
    /// support take both values. Refuses, before visiting anything, when there would be more
    /// than `limit` assignments or when the BDD depends on a variable not in `vars`.
    ///
    /// Cost: `O(assignments · |vars|)`; branches to unsatisfiable sub-functions are pruned, so
    /// no time goes to paths that reach 0.
    ///
    /// # Errors
    /// See above.
    pub fn for_each_assignment(
        &self,
        edge: Edge,
        vars: &[usize],
        limit: usize,
        mut visit: impl FnMut(&[bool]),
    ) -> Result<(), EnumerateError> {
        let support = self.support_in_order();
        let column_of: HashMap<usize, usize> =
            vars.iter().enumerate().map(|(i, &v)| (v, i)).collect();
        let mut support_columns = Vec::with_capacity(support.len());
        for &v in &support {
            support_columns.push(
                *column_of
                    .get(&v)
                    .ok_or(EnumerateError::Unlisted { var: v })?,
            );
        }
        let listed: HashSet<usize> = vars.iter().copied().collect();
        let outside = listed.len() - support.iter().filter(|v| listed.contains(v)).count();
        let count =
            self.count_over_support(edge) * 2f64.powi(i32::try_from(outside).unwrap_or(i32::MAX));
        if !count.is_finite() || count > limit as f64 {
            return Err(EnumerateError::TooMany {
                count,
                vars: vars.len(),
                limit,
            });
        }
        let sat = self.satisfiable();
        let is_sat =
            |e: Edge, parity: bool| sat[2 * (e.node - 1) + usize::from(parity ^ e.complemented)];
        let free: Vec<usize> = (0..vars.len())
            .filter(|i| !support_columns.contains(i))
            .collect();
        let mut row = vec![false; vars.len()];
        // Depth-first over (edge, parity, next support level); `assigned` holds the support
        // values chosen on the current path, by level.
        let mut stack: Vec<(Edge, bool, Vec<Option<bool>>)> =
            vec![(edge, false, vec![None; support.len()])];
        while let Some((e, parity, assigned)) = stack.pop() {
            if !is_sat(e, parity) {
                continue;
            }
            let parity = parity ^ e.complemented;
            match self.nodes[e.node - 1] {
                Node::One => {
                    // Expand the untested support levels and the unlisted-in-support columns.
                    let open: Vec<usize> = assigned
                        .iter()
                        .enumerate()
                        .filter(|(_, a)| a.is_none())
                        .map(|(level, _)| support_columns[level])
                        .chain(free.iter().copied())
                        .collect();
                    for (level, a) in assigned.iter().enumerate() {
                        if let Some(b) = a {
                            row[support_columns[level]] = *b;
                        }
                    }
                    for combo in 0u64..(1u64 << open.len().min(63)) {
                        for (k, &col) in open.iter().enumerate() {
                            row[col] = (combo >> k) & 1 == 1;
                        }
                        visit(&row);
                    }
                }
                Node::Branch {
                    position,
                    then_edge,
                    else_edge,
                    ..
                } => {
                    let mut on_else = assigned.clone();
                    on_else[position] = Some(false);
                    stack.push((else_edge, parity, on_else));
                    let mut on_then = assigned;
                    on_then[position] = Some(true);
                    stack.push((then_edge, parity, on_then));
                }
            }
        }
        Ok(())
    }
}
