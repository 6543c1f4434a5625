//! A reader for BDDs stored in DDDMP text format (`.mode A`), as CUDD's `dddmp` package writes
//! them for Pessoa and SCOTS, and an enumerator of their satisfying assignments.
//!
//! The format, as `dddmp-2.0`'s `DddmpCuddDdArrayLoad` and `DddmpBddReadHeader` read it:
//!
//! ```text
//! .ver DDDMP-2.0
//! .mode A                    text mode (`B`, binary, is not supported here)
//! .varinfo 4                 0–3: node lines carry one extra field (id, permid, auxid or
//!                            name of the variable), 4: they do not; 0 when absent
//! .nnodes 14                 number of node lines
//! .nvars 12                  variables in the manager that stored the BDD
//! .nsuppvars 12              variables the BDD depends on (its support)
//! .ids 0 1 2 …               the support's variable ids (one per support variable)
//! .permids 0 1 2 …           their positions in the variable order
//! .nroots 1
//! .rootids 14                root node ids; a negative id is a complemented root
//! .nodes
//! 1 1 0 0                    `id var then else`: the constant-1 terminal (var `1`, no children)
//! 2 11 1 -1                  node 2 tests var 11: then → node 1, else → complement of node 1
//! …
//! .end
//! ```
//!
//! Optional header lines: `.dd NAME`, `.varnames` / `.orderedvarnames` (`.nvars` names),
//! `.suppvarnames` (`.nsuppvars` names), `.auxids`, `.rootnames`, `.bdd`; `#` starts a comment
//! line. The `var` field of a node line is **not** a variable id: it is the node's position
//! in the support, sorted by `.permids` (dddmp's `permsupport`); the reader resolves it back
//! to the id in `.ids` (the `var` of [`Node::Branch`]). Nodes are numbered `1..=nnodes` and
//! may only point to smaller ids, so a file cannot describe a cycle; else-edges may be
//! complemented (a negative id), then-edges never are (CUDD's canonical form). The one
//! terminal is the constant 1; 0 is its complement.
//!
//! This reader is stricter than dddmp, which trusts its input: every count, id and reference is
//! checked, node ids must be consecutive, the BDD must be ordered (children test later
//! positions) and `.end` must close the file. Any problem is a [`DddmpError`] naming the file,
//! line and column, with a caret, in the style of specmend's other readers. No input panics.

use std::collections::{HashMap, HashSet};

/// A problem in a DDDMP file, located in it (rendered as every reader's errors are).
pub type DddmpError = crate::diagnostic::SourceError;

/// Builds the error for `message` at `line:column` (1-based) of `text`.
#[must_use]
pub fn error_at(text: &str, path: &str, line: usize, column: usize, message: &str) -> DddmpError {
    let raw = text.split('\n').nth(line.saturating_sub(1)).unwrap_or("");
    DddmpError::at(path, line, column, raw, message)
}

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

/// One whitespace-separated token and its 1-based column.
#[derive(Clone, Copy)]
struct Token<'a> {
    column: usize,
    text: &'a str,
}

fn tokens(raw: &str) -> Vec<Token<'_>> {
    let mut out = Vec::new();
    let mut start: Option<(usize, usize)> = None;
    let mut column = 0;
    for (byte, c) in raw.char_indices() {
        column += 1;
        if c.is_whitespace() {
            if let Some((b, col)) = start.take() {
                out.push(Token {
                    column: col,
                    text: &raw[b..byte],
                });
            }
        } else if start.is_none() {
            start = Some((byte, column));
        }
    }
    if let Some((b, col)) = start {
        out.push(Token {
            column: col,
            text: &raw[b..],
        });
    }
    out
}

/// The header keywords this reader knows, for messages.
const KEYWORDS: &str = ".ver .mode .varinfo .dd .nnodes .nvars .nsuppvars .varnames \
     .orderedvarnames .suppvarnames .ids .permids .auxids .nroots .rootids .rootnames .bdd .nodes";

/// The file being read: its text and path, for errors.
struct Reader<'a> {
    text: &'a str,
    path: &'a str,
}

impl Reader<'_> {
    fn err(&self, line: usize, column: usize, message: impl AsRef<str>) -> DddmpError {
        error_at(self.text, self.path, line, column, message.as_ref())
    }
}

/// A header list value with where each entry is.
type Listed<T> = Vec<(T, Span)>;

#[derive(Default)]
struct Header {
    version: Option<String>,
    name: Option<String>,
    mode: Option<char>,
    varinfo: Option<u32>,
    nnodes: Option<(usize, Span)>,
    nvars: Option<(usize, Span)>,
    nsuppvars: Option<(usize, Span)>,
    varnames: Option<Vec<String>>,
    orderedvarnames: Option<Vec<String>>,
    suppvarnames: Option<Vec<String>>,
    ids: Option<Listed<usize>>,
    permids: Option<Listed<usize>>,
    auxids: Option<Vec<i64>>,
    nroots: Option<(usize, Span)>,
    rootids: Option<Listed<i64>>,
    rootnames: Option<Vec<String>>,
    seen: HashSet<String>,
}

/// Parses a DDDMP text file; `path` is only used in messages.
///
/// # Errors
/// The first problem found, located in the file (see the module docs for what is checked).
pub fn parse(text: &str, path: &str) -> Result<DddmpBdd, DddmpError> {
    let r = Reader { text, path };
    let lines: Vec<&str> = text
        .split('\n')
        .map(|l| l.strip_suffix('\r').unwrap_or(l))
        .collect();
    let mut header = Header::default();
    let mut index = 0;
    // The header, up to `.nodes`.
    let nodes_line = loop {
        let Some(raw) = lines.get(index) else {
            let (line, column) = end_position(&lines);
            return Err(r.err(
                line,
                column,
                "the file ends before the `.nodes` line that starts the node list",
            ));
        };
        index += 1;
        let line = index;
        let toks = tokens(raw);
        let Some(first) = toks.first() else { continue };
        if first.text.starts_with('#') {
            continue;
        }
        if first.text == ".nodes" {
            if let Some(extra) = toks.get(1) {
                return Err(r.err(line, extra.column, "`.nodes` takes no value"));
            }
            break line;
        }
        header_line(&r, &mut header, line, &toks)?;
    };
    let h = finish_header(&r, &header, nodes_line)?;

    // The node lines, then `.end`.
    let fields = if h.varinfo == 4 { 4 } else { 5 };
    let permsupport = positions(&h.permids);
    // support position -> variable id
    let mut id_at_position = vec![0usize; h.ids.len()];
    for (i, &p) in permsupport.iter().enumerate() {
        id_at_position[p] = h.ids[i];
    }
    let mut nodes: Vec<Node> = Vec::with_capacity(h.nnodes.min(1 << 20));
    let end_line = loop {
        let Some(raw) = lines.get(index) else {
            let (line, column) = end_position(&lines);
            let message = if nodes.len() < h.nnodes {
                format!(
                    "the file ends after {} of the {} nodes that `.nnodes` announces",
                    nodes.len(),
                    h.nnodes
                )
            } else {
                "the file ends without the closing `.end` line".to_string()
            };
            return Err(r.err(line, column, message));
        };
        index += 1;
        let line = index;
        let toks = tokens(raw);
        let Some(first) = toks.first() else { continue };
        if first.text.starts_with('#') {
            continue;
        }
        if first.text == ".end" {
            if nodes.len() < h.nnodes {
                return Err(r.err(
                    line,
                    first.column,
                    format!(
                        "`.end` after {} nodes, but `.nnodes` announces {}",
                        nodes.len(),
                        h.nnodes
                    ),
                ));
            }
            if let Some(extra) = toks.get(1) {
                return Err(r.err(line, extra.column, "`.end` takes no value"));
            }
            break line;
        }
        if nodes.len() == h.nnodes {
            return Err(r.err(
                line,
                first.column,
                format!(
                    "expected `.end`: `.nnodes` announces {} nodes and all of them have been read",
                    h.nnodes
                ),
            ));
        }
        nodes.push(node_line(
            &r,
            line,
            &toks,
            fields,
            nodes.len() + 1,
            &nodes,
            &id_at_position,
        )?);
    };
    for (offset, raw) in lines[index..].iter().enumerate() {
        if let Some(t) = tokens(raw).first() {
            return Err(r.err(
                end_line + 1 + offset,
                t.column,
                "text after `.end` (a DDDMP file holds one dump)",
            ));
        }
    }
    let roots: Vec<Edge> = h
        .rootids
        .iter()
        .map(|&(id, _)| Edge {
            node: usize::try_from(id.unsigned_abs()).unwrap_or(usize::MAX),
            complemented: id < 0,
        })
        .collect();
    Ok(DddmpBdd {
        version: header.version,
        name: header.name,
        varinfo: h.varinfo,
        nvars: h.nvars,
        ids: h.ids,
        permids: h.permids,
        auxids: header.auxids,
        varnames: header.varnames,
        suppvarnames: header.suppvarnames,
        orderedvarnames: header.orderedvarnames,
        roots,
        rootnames: header.rootnames,
        nodes,
        id_spans: h.id_spans,
        root_span: h.rootids[0].1,
    })
}

/// Where "the file ends here" errors point: just after the last non-empty line.
fn end_position(lines: &[&str]) -> (usize, usize) {
    match lines.iter().rposition(|l| !l.trim().is_empty()) {
        Some(i) => (i + 1, lines[i].trim_end().chars().count() + 1),
        None => (1, 1),
    }
}

/// For each entry of `permids`, its rank among them (dddmp's `permsupport`). `permids` are
/// distinct (checked by the header reader).
fn positions(permids: &[usize]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..permids.len()).collect();
    order.sort_unstable_by_key(|&i| permids[i]);
    let mut rank = vec![0; permids.len()];
    for (r, i) in order.into_iter().enumerate() {
        rank[i] = r;
    }
    rank
}

fn parse_count(r: &Reader, line: usize, t: &Token, what: &str) -> Result<usize, DddmpError> {
    t.text.parse::<usize>().map_err(|_| {
        r.err(
            line,
            t.column,
            format!("{what} must be a non-negative integer, found `{}`", t.text),
        )
    })
}

/// Reads one header line (`toks` is non-empty) into `h`.
fn header_line(r: &Reader, h: &mut Header, line: usize, toks: &[Token]) -> Result<(), DddmpError> {
    let key = toks[0];
    let values = &toks[1..];
    if !key.text.starts_with('.') {
        return Err(r.err(
            line,
            key.column,
            format!(
                "expected a header keyword ({KEYWORDS}) or a `#` comment, found `{}`",
                key.text
            ),
        ));
    }
    let known = [
        ".ver",
        ".mode",
        ".varinfo",
        ".dd",
        ".nnodes",
        ".nvars",
        ".nsuppvars",
        ".varnames",
        ".orderedvarnames",
        ".suppvarnames",
        ".ids",
        ".permids",
        ".auxids",
        ".nroots",
        ".rootids",
        ".rootnames",
        ".bdd",
        ".add",
        ".end",
    ];
    if !known.contains(&key.text) {
        return Err(r.err(
            line,
            key.column,
            format!(
                "unknown header keyword `{}`; DDDMP headers use {KEYWORDS}",
                key.text
            ),
        ));
    }
    if !h.seen.insert(key.text.to_string()) {
        return Err(r.err(line, key.column, format!("`{}` is given twice", key.text)));
    }
    // Exactly one value.
    let single = || -> Result<Token, DddmpError> {
        match values {
            [v] => Ok(*v),
            [] => Err(r.err(
                line,
                key.column + key.text.chars().count(),
                format!("`{}` needs a value", key.text),
            )),
            [_, extra, ..] => Err(r.err(
                line,
                extra.column,
                format!("`{}` takes one value", key.text),
            )),
        }
    };
    // Exactly `n` values, `n` given by the earlier header line `by`.
    let list = |n: Option<(usize, Span)>, by: &str, what: &str| -> Result<&[Token], DddmpError> {
        let Some((n, _)) = n else {
            return Err(r.err(
                line,
                key.column,
                format!(
                    "`{}` must come after `{by}`, which says how many {what} it lists",
                    key.text
                ),
            ));
        };
        if values.len() != n {
            let column = values.get(n).map_or(
                toks.last().map_or(1, |t| t.column + t.text.chars().count()),
                |t| t.column,
            );
            return Err(r.err(
                line,
                column,
                format!(
                    "`{}` lists {} {what}, but `{by} {n}` says there are {n}",
                    key.text,
                    values.len()
                ),
            ));
        }
        Ok(values)
    };
    let span = |t: &Token| Span {
        line,
        column: t.column,
    };
    match key.text {
        ".ver" => h.version = Some(single()?.text.to_string()),
        ".dd" => h.name = Some(single()?.text.to_string()),
        ".bdd" => {
            if let Some(v) = values.first() {
                return Err(r.err(line, v.column, "`.bdd` takes no value"));
            }
        }
        ".add" => {
            return Err(r.err(
                line,
                key.column,
                "this file stores an ADD (`.add`); an abstraction must be a BDD",
            ));
        }
        ".end" => {
            return Err(r.err(
                line,
                key.column,
                "`.end` before `.nodes`: the file has no node list",
            ));
        }
        ".mode" => {
            let v = single()?;
            match v.text {
                "A" => h.mode = Some('A'),
                "B" => {
                    return Err(r.err(
                        line,
                        v.column,
                        "binary DDDMP files (`.mode B`) are not supported; store the BDD in text \
                         mode (`DDDMP_MODE_TEXT`, `.mode A`)",
                    ));
                }
                other => {
                    return Err(r.err(
                        line,
                        v.column,
                        format!("`.mode` is `A` (text) or `B` (binary), found `{other}`"),
                    ));
                }
            }
        }
        ".varinfo" => {
            let v = single()?;
            let n = parse_count(r, line, &v, "`.varinfo`")?;
            if n > 4 {
                return Err(r.err(
                    line,
                    v.column,
                    format!("`.varinfo` is 0 (ids), 1 (permids), 2 (auxids), 3 (names) or 4 (none), found {n}"),
                ));
            }
            h.varinfo = Some(u32::try_from(n).unwrap_or(0));
        }
        ".nnodes" | ".nvars" | ".nsuppvars" | ".nroots" => {
            let v = single()?;
            let n = parse_count(r, line, &v, &format!("`{}`", key.text))?;
            if n == 0 && matches!(key.text, ".nnodes" | ".nroots") {
                return Err(r.err(line, v.column, format!("`{}` must be at least 1", key.text)));
            }
            let slot = match key.text {
                ".nnodes" => &mut h.nnodes,
                ".nvars" => &mut h.nvars,
                ".nsuppvars" => &mut h.nsuppvars,
                _ => &mut h.nroots,
            };
            *slot = Some((n, span(&v)));
        }
        ".varnames" | ".orderedvarnames" => {
            let names = list(h.nvars, ".nvars", "names")?
                .iter()
                .map(|t| t.text.to_string())
                .collect();
            if key.text == ".varnames" {
                h.varnames = Some(names);
            } else {
                h.orderedvarnames = Some(names);
            }
        }
        ".suppvarnames" => {
            h.suppvarnames = Some(
                list(h.nsuppvars, ".nsuppvars", "names")?
                    .iter()
                    .map(|t| t.text.to_string())
                    .collect(),
            );
        }
        ".ids" | ".permids" => {
            let what = if key.text == ".ids" {
                "ids"
            } else {
                "positions"
            };
            let vals = list(h.nsuppvars, ".nsuppvars", what)?;
            let mut out = Vec::with_capacity(vals.len());
            let mut seen = HashSet::new();
            for t in vals {
                let v = parse_count(r, line, t, &format!("an entry of `{}`", key.text))?;
                if !seen.insert(v) {
                    return Err(r.err(line, t.column, format!("`{}` lists {v} twice", key.text)));
                }
                out.push((v, span(t)));
            }
            if key.text == ".ids" {
                h.ids = Some(out);
            } else {
                h.permids = Some(out);
            }
        }
        ".auxids" => {
            let vals = list(h.nsuppvars, ".nsuppvars", "auxiliary ids")?;
            let mut out = Vec::with_capacity(vals.len());
            for t in vals {
                out.push(t.text.parse::<i64>().map_err(|_| {
                    r.err(
                        line,
                        t.column,
                        format!("an auxiliary id must be an integer, found `{}`", t.text),
                    )
                })?);
            }
            h.auxids = Some(out);
        }
        ".rootids" => {
            let vals = list(h.nroots, ".nroots", "root ids")?;
            let mut out = Vec::with_capacity(vals.len());
            for t in vals {
                let v = t.text.parse::<i64>().map_err(|_| {
                    r.err(
                        line,
                        t.column,
                        format!(
                            "a root id must be a (possibly negative) node id, found `{}`",
                            t.text
                        ),
                    )
                })?;
                if v == 0 {
                    return Err(r.err(
                        line,
                        t.column,
                        "root id 0 is the NULL root: the file stores no BDD here",
                    ));
                }
                out.push((v, span(t)));
            }
            h.rootids = Some(out);
        }
        ".rootnames" => {
            h.rootnames = Some(
                list(h.nroots, ".nroots", "names")?
                    .iter()
                    .map(|t| t.text.to_string())
                    .collect(),
            );
        }
        _ => {}
    }
    Ok(())
}

/// The header values the node list and the caller need, all present and consistent.
struct Checked {
    varinfo: u32,
    nnodes: usize,
    nvars: usize,
    ids: Vec<usize>,
    id_spans: Vec<Span>,
    permids: Vec<usize>,
    rootids: Listed<i64>,
}

fn finish_header(r: &Reader, h: &Header, nodes_line: usize) -> Result<Checked, DddmpError> {
    let missing = |what: &str| {
        r.err(
            nodes_line,
            1,
            format!("the header has no `{what}` line, which a DDDMP BDD needs"),
        )
    };
    if h.mode.is_none() {
        return Err(missing(".mode"));
    }
    let (nnodes, _) = h.nnodes.ok_or_else(|| missing(".nnodes"))?;
    let (nvars, _) = h.nvars.ok_or_else(|| missing(".nvars"))?;
    let (nsupp, nsupp_span) = h.nsuppvars.ok_or_else(|| missing(".nsuppvars"))?;
    let ids = h.ids.clone().ok_or_else(|| missing(".ids"))?;
    let permids = h.permids.clone().ok_or_else(|| missing(".permids"))?;
    let rootids = h.rootids.clone().ok_or_else(|| missing(".rootids"))?;
    if nsupp > nvars {
        return Err(r.err(
            nsupp_span.line,
            nsupp_span.column,
            format!("`.nsuppvars {nsupp}` is more than `.nvars {nvars}`"),
        ));
    }
    for (what, list) in [(".ids", &ids), (".permids", &permids)] {
        for &(v, s) in list {
            if v >= nvars {
                return Err(r.err(
                    s.line,
                    s.column,
                    format!(
                        "`{what}` entry {v} is out of range: `.nvars {nvars}` allows 0..{nvars}"
                    ),
                ));
            }
        }
    }
    for &(id, s) in &rootids {
        if id.unsigned_abs() > nnodes as u64 {
            return Err(r.err(
                s.line,
                s.column,
                format!(
                    "root id {id} is out of range: `.nnodes {nnodes}` allows node ids 1..={nnodes}"
                ),
            ));
        }
    }
    Ok(Checked {
        varinfo: h.varinfo.unwrap_or(0),
        nnodes,
        nvars,
        id_spans: ids.iter().map(|&(_, s)| s).collect(),
        ids: ids.into_iter().map(|(v, _)| v).collect(),
        permids: permids.into_iter().map(|(v, _)| v).collect(),
        rootids,
    })
}

/// Reads node line `expected` (1-based id).
fn node_line(
    r: &Reader,
    line: usize,
    toks: &[Token],
    fields: usize,
    expected: usize,
    nodes: &[Node],
    id_at_position: &[usize],
) -> Result<Node, DddmpError> {
    let shape = if fields == 4 {
        "`id var then else` (`.varinfo 4`)"
    } else {
        "`id info var then else` (`.varinfo` other than 4)"
    };
    if toks.len() != fields {
        let column = toks.get(fields).map_or_else(
            || toks.last().map_or(1, |t| t.column + t.text.chars().count()),
            |t| t.column,
        );
        return Err(r.err(
            line,
            column,
            format!(
                "a node line has {fields} fields, {shape}; this one has {}",
                toks.len()
            ),
        ));
    }
    let id_tok = toks[0];
    let var_tok = toks[fields - 3];
    let then_tok = toks[fields - 2];
    let else_tok = toks[fields - 1];
    let id = parse_count(r, line, &id_tok, "a node id")?;
    if id != expected {
        return Err(r.err(
            line,
            id_tok.column,
            format!(
                "expected node {expected} (nodes are numbered 1, 2, … in order), found node `{}`",
                id_tok.text
            ),
        ));
    }
    let reference = |t: &Token| -> Result<i64, DddmpError> {
        t.text.parse::<i64>().map_err(|_| {
            r.err(
                line,
                t.column,
                format!(
                    "a child must be a (possibly negative) node id, found `{}`",
                    t.text
                ),
            )
        })
    };
    let then_id = reference(&then_tok)?;
    let else_id = reference(&else_tok)?;
    if then_id == 0 && else_id == 0 {
        return match var_tok.text {
            "1" => Ok(Node::One),
            "0" => Err(r.err(
                line,
                var_tok.column,
                "a constant-0 terminal is an ADD node; a BDD has only the constant 1 (0 is its complement)",
            )),
            other => Err(r.err(
                line,
                var_tok.column,
                format!("a terminal (children `0 0`) must be the constant `1`, found `{other}`"),
            )),
        };
    }
    let nsupp = id_at_position.len();
    let position = var_tok.text.parse::<usize>().map_err(|_| {
        r.err(
            line,
            var_tok.column,
            format!(
                "a node's variable must be a support position 0..{nsupp}, found `{}`",
                var_tok.text
            ),
        )
    })?;
    if position >= nsupp {
        return Err(r.err(
            line,
            var_tok.column,
            format!(
                "variable position {position} is out of range: `.nsuppvars {nsupp}` allows 0..{nsupp}"
            ),
        ));
    }
    let child = |t: &Token, v: i64, which: &str| -> Result<Edge, DddmpError> {
        let n = v.unsigned_abs();
        if v == 0 {
            return Err(r.err(
                line,
                t.column,
                format!("the {which} child of a non-terminal node cannot be 0"),
            ));
        }
        if n >= expected as u64 {
            return Err(r.err(
                line,
                t.column,
                format!(
                    "node {expected} points to node {n}, which is not defined before it; children \
                     must have smaller ids (this also rules out cycles)"
                ),
            ));
        }
        let node = usize::try_from(n).unwrap_or(usize::MAX);
        if let Node::Branch { position: p, .. } = nodes[node - 1]
            && p <= position
        {
            return Err(r.err(
                line,
                t.column,
                format!(
                    "node {expected} tests variable position {position}, but its {which} child, \
                     node {node}, tests position {p}: the BDD is not ordered"
                ),
            ));
        }
        Ok(Edge {
            node,
            complemented: v < 0,
        })
    };
    if then_id < 0 {
        return Err(r.err(
            line,
            then_tok.column,
            "a then-edge cannot be complemented (CUDD stores complements on else-edges only)",
        ));
    }
    let then_edge = child(&then_tok, then_id, "then")?;
    let else_edge = child(&else_tok, else_id, "else")?;
    Ok(Node::Branch {
        var: id_at_position[position],
        position,
        then_edge,
        else_edge,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `three_regions_with_coarse_abstraction/coarseTestAbstraction.bdd` of the paper's code.
    const SMALL: &str = ".ver DDDMP-2.0
.mode A
.varinfo 4
.nnodes 14
.nvars 12
.nsuppvars 12
.ids 0 1 2 3 4 5 6 7 8 9 10 11
.permids 0 1 2 3 4 5 6 7 8 9 10 11
.nroots 1
.rootids 14
.nodes
1 1 0 0
2 11 1 -1
3 10 1 2
4 10 2 -2
5 9 3 4
6 8 1 5
7 7 6 -1
8 6 1 -7
9 5 1 8
10 4 1 9
11 3 10 1
12 2 1 11
13 1 1 12
14 0 1 13
.end
";

    fn all(bdd: &DddmpBdd) -> Vec<Vec<bool>> {
        let mut out = Vec::new();
        bdd.for_each_assignment(
            bdd.root(),
            &(0..bdd.nvars).collect::<Vec<_>>(),
            1 << 20,
            |r| {
                out.push(r.to_vec());
            },
        )
        .unwrap();
        out
    }

    #[test]
    fn reads_the_paper_file() {
        let bdd = parse(SMALL, "small.bdd").unwrap();
        assert_eq!(bdd.nvars, 12);
        assert_eq!(bdd.ids, (0..12).collect::<Vec<_>>());
        assert_eq!(bdd.nodes.len(), 14);
        assert_eq!(bdd.nodes[0], Node::One);
        assert_eq!(
            bdd.root(),
            Edge {
                node: 14,
                complemented: false
            }
        );
        assert_eq!(bdd.version.as_deref(), Some("DDDMP-2.0"));
    }

    #[test]
    fn enumeration_agrees_with_evaluation_and_count() {
        let bdd = parse(SMALL, "small.bdd").unwrap();
        let rows = all(&bdd);
        let mut brute = 0;
        for a in 0u32..1 << 12 {
            let value = |v: usize| (a >> v) & 1 == 1;
            if bdd.eval(bdd.root(), value) {
                brute += 1;
                let row: Vec<bool> = (0..12).map(value).collect();
                assert!(rows.contains(&row));
            }
        }
        assert_eq!(rows.len(), brute);
        assert!((bdd.count_over_support(bdd.root()) - brute as f64).abs() < 0.5);
        // The rows are distinct.
        let set: HashSet<_> = rows.iter().collect();
        assert_eq!(set.len(), rows.len());
    }

    #[test]
    fn positions_are_resolved_through_permids() {
        // Support {5, 2}: position 0 is id 5 (permid 0), position 1 is id 2 (permid 3).
        // f = id5 ∧ ¬id2.
        let text = ".mode A\n.varinfo 4\n.nnodes 3\n.nvars 6\n.nsuppvars 2\n.ids 2 5\n\
                    .permids 3 0\n.nroots 1\n.rootids 3\n.nodes\n1 1 0 0\n2 1 1 -1\n3 0 -2 -1\n.end\n";
        assert!(
            parse(text, "p.bdd").is_err(),
            "then-edges are never complemented"
        );
        let text = ".mode A\n.varinfo 4\n.nnodes 3\n.nvars 6\n.nsuppvars 2\n.ids 2 5\n\
                    .permids 3 0\n.nroots 1\n.rootids -3\n.nodes\n1 1 0 0\n2 1 1 -1\n3 0 2 1\n.end\n";
        // node 3 = id5 ? id2 : 1; root = ¬node3 = id5 ∧ ¬id2.
        let bdd = parse(text, "p.bdd").unwrap();
        assert_eq!(bdd.support_in_order(), vec![5, 2]);
        for a in 0u32..64 {
            let v = |i: usize| (a >> i) & 1 == 1;
            assert_eq!(bdd.eval(bdd.root(), v), v(5) && !v(2), "{a:06b}");
        }
        let mut rows = Vec::new();
        bdd.for_each_assignment(bdd.root(), &[2, 5, 0], 100, |r| rows.push(r.to_vec()))
            .unwrap();
        rows.sort();
        assert_eq!(
            rows,
            vec![vec![false, true, false], vec![false, true, true]]
        );
        assert_eq!(
            bdd.for_each_assignment(bdd.root(), &[2], 100, |_| {}),
            Err(EnumerateError::Unlisted { var: 5 })
        );
    }

    #[test]
    fn the_size_guard_refuses_before_visiting() {
        let bdd = parse(SMALL, "small.bdd").unwrap();
        let mut visited = 0;
        let err = bdd
            .for_each_assignment(bdd.root(), &(0..12).collect::<Vec<_>>(), 3, |_| {
                visited += 1
            })
            .unwrap_err();
        assert!(
            matches!(err, EnumerateError::TooMany { limit: 3, .. }),
            "{err}"
        );
        assert_eq!(visited, 0);
    }

    #[test]
    fn varinfo_zero_lines_have_an_extra_field() {
        let text = ".ver DDDMP-2.0\n.mode A\n.varinfo 0\n.nnodes 2\n.nvars 1\n.nsuppvars 1\n.ids 0\n\
                    .permids 0\n.nroots 1\n.rootids 2\n.nodes\n1 T 1 0 0\n2 0 0 1 -1\n.end\n";
        let bdd = parse(text, "v0.bdd").unwrap();
        assert!(bdd.eval(bdd.root(), |_| true));
        assert!(!bdd.eval(bdd.root(), |_| false));
    }

    fn error(text: &str) -> DddmpError {
        parse(text, "bad.bdd").expect_err("the file is malformed")
    }

    fn replace(from: &str, to: &str) -> String {
        assert!(SMALL.contains(from), "{from}");
        SMALL.replacen(from, to, 1)
    }

    #[test]
    fn malformed_files_are_located_errors() {
        let cases: Vec<(String, usize, &str)> = vec![
            (
                replace(
                    ".ids 0 1 2 3 4 5 6 7 8 9 10 11",
                    ".ids 0 1 2 3 4 5 6 7 8 9 10",
                ),
                7,
                "lists 11 ids",
            ),
            (replace(".ids 0 1 2", ".ids 0 1 1"), 7, "twice"),
            (
                replace(
                    ".ids 0 1 2 3 4 5 6 7 8 9 10 11",
                    ".ids 0 1 2 3 4 5 6 7 8 9 10 12",
                ),
                7,
                "out of range",
            ),
            (replace(".nnodes 14", ".nnodes 15"), 26, "`.end` after 14"),
            (
                replace(".nnodes 14", ".nnodes 13").replace(".rootids 14", ".rootids 13"),
                25,
                "expected `.end`",
            ),
            (replace("5 9 3 4", "5 9 3 6"), 16, "not defined before it"),
            (replace("5 9 3 4", "5 9 5 4"), 16, "not defined before it"),
            (replace("5 9 3 4", "5 12 3 4"), 16, "out of range"),
            (replace("5 9 3 4", "5 10 3 4"), 16, "not ordered"),
            (replace("5 9 3 4", "5 9 -3 4"), 16, "complemented"),
            (replace("5 9 3 4", "5 9 3"), 16, "4 fields"),
            (replace("5 9 3 4", "6 9 3 4"), 16, "expected node 5"),
            (replace(".rootids 14", ".rootids 15"), 10, "out of range"),
            (replace(".rootids 14", ".rootids 0"), 10, "NULL root"),
            (replace(".mode A", ".mode B"), 2, "binary"),
            (replace(".mode A", ".add"), 2, "ADD"),
            (replace(".nvars 12", ".nvars 12\n.nvars 12"), 6, "twice"),
            (
                replace(".nvars 12", ".nvarz 12"),
                5,
                "unknown header keyword",
            ),
            (replace("1 1 0 0", "1 0 0 0"), 12, "ADD node"),
            (
                replace(".ids 0 1 2 3 4 5 6 7 8 9 10 11\n", ""),
                10,
                "no `.ids`",
            ),
            (replace(".end\n", ".end\n2 1 1 1\n"), 27, "after `.end`"),
            (replace(".varinfo 4", ".varinfo 7"), 3, "`.varinfo` is"),
            (replace("12 2 1 11", "12 x 1 11"), 23, "support position"),
        ];
        for (text, line, message) in cases {
            let e = error(&text);
            assert_eq!(e.line, line, "{}", e.rendered);
            assert!(
                message.split('|').any(|m| e.message.contains(m)),
                "expected `{message}`: {}",
                e.rendered
            );
            assert!(
                e.rendered.starts_with(&format!("bad.bdd:{line}:")),
                "{}",
                e.rendered
            );
            assert!(e.rendered.ends_with('^'), "{}", e.rendered);
        }
    }

    #[test]
    fn caret_under_the_offending_token() {
        let e = error(&replace("5 9 3 4", "5 9 3 6"));
        assert_eq!(e.column, 7);
        assert_eq!(
            e.rendered,
            "bad.bdd:16:7: error: node 5 points to node 6, which is not defined before it; \
             children must have smaller ids (this also rules out cycles)\n   |\n16 | 5 9 3 6\n   |       ^"
        );
    }

    /// Every truncation of a real file is an error, never a panic; only the full file (up to
    /// trailing whitespace) parses.
    #[test]
    fn every_truncation_is_an_error() {
        let full = SMALL.trim_end().len();
        for cut in 0..SMALL.len() {
            if !SMALL.is_char_boundary(cut) {
                continue;
            }
            let result = parse(&SMALL[..cut], "cut.bdd");
            if cut < full {
                let e = result.expect_err("a truncated file must not parse");
                assert!(e.line >= 1 && e.column >= 1);
            } else {
                result.expect("the full file parses");
            }
        }
    }

    /// Single-byte corruptions never panic (they may still parse, e.g. a changed digit).
    #[test]
    fn corruptions_do_not_panic() {
        let bytes = SMALL.as_bytes();
        for i in 0..bytes.len() {
            for &b in b"0-9 \n.x" {
                let mut v = bytes.to_vec();
                v[i] = b;
                if let Ok(text) = String::from_utf8(v)
                    && let Ok(bdd) = parse(&text, "c.bdd")
                {
                    let vars: Vec<usize> = (0..bdd.nvars).collect();
                    let _ = bdd.for_each_assignment(bdd.root(), &vars, 1 << 16, |_| {});
                    let _ = bdd.count_over_support(bdd.root());
                }
            }
        }
    }
}
