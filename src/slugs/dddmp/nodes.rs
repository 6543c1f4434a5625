//! One node line of a DDDMP file, checked against the header and the nodes before it.

use super::bdd::{Edge, Node};
use super::header::parse_count;
use super::tokens::Token;
use super::{DddmpError, Reader};

/// Reads node line `expected` (1-based id).
pub(super) fn node_line(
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
