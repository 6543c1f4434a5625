//! A reader for BDDs stored in DDDMP text format (`.mode A`), as CUDD's `dddmp` package writes
//! them for Pessoa and SCOTS, and an enumerator of their satisfying assignments; and the way
//! back: [`Builder`] makes a BDD in CUDD's complement-edge form and [`write()`] stores it in
//! the same format (`specmend export --paper-code`).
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

mod bdd;
mod builder;
mod header;
mod nodes;
mod tokens;
mod write;

pub use bdd::{DddmpBdd, Edge, EnumerateError, Node, Span};
pub use builder::{Builder, Ref, View};
pub use write::write;

use header::{Header, finish_header, header_line, positions};
use nodes::node_line;
use tokens::tokens;

/// A problem in a DDDMP file, located in it (rendered as every reader's errors are).
pub type DddmpError = crate::diagnostic::SourceError;

/// Builds the error for `message` at `line:column` (1-based) of `text`.
#[must_use]
pub fn error_at(text: &str, path: &str, line: usize, column: usize, message: &str) -> DddmpError {
    let raw = text.split('\n').nth(line.saturating_sub(1)).unwrap_or("");
    DddmpError::at(path, line, column, raw, message)
}

/// The file being read: its text and path, for errors.
pub(super) struct Reader<'a> {
    pub(super) text: &'a str,
    pub(super) path: &'a str,
}

impl Reader<'_> {
    fn err(&self, line: usize, column: usize, message: impl AsRef<str>) -> DddmpError {
        error_at(self.text, self.path, line, column, message.as_ref())
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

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
