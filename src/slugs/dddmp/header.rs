//! The header of a DDDMP file (everything before `.nodes`): one keyword line at a time, then
//! the checks that tie the counts, ids and positions together.

use super::bdd::Span;
use super::tokens::{KEYWORDS, Token};
use super::{DddmpError, Reader};
use std::collections::HashSet;

/// A header list value with where each entry is.
pub(super) type Listed<T> = Vec<(T, Span)>;

#[derive(Default)]
pub(super) struct Header {
    pub(super) version: Option<String>,
    pub(super) name: Option<String>,
    pub(super) mode: Option<char>,
    pub(super) varinfo: Option<u32>,
    pub(super) nnodes: Option<(usize, Span)>,
    pub(super) nvars: Option<(usize, Span)>,
    pub(super) nsuppvars: Option<(usize, Span)>,
    pub(super) varnames: Option<Vec<String>>,
    pub(super) orderedvarnames: Option<Vec<String>>,
    pub(super) suppvarnames: Option<Vec<String>>,
    pub(super) ids: Option<Listed<usize>>,
    pub(super) permids: Option<Listed<usize>>,
    pub(super) auxids: Option<Vec<i64>>,
    pub(super) nroots: Option<(usize, Span)>,
    pub(super) rootids: Option<Listed<i64>>,
    pub(super) rootnames: Option<Vec<String>>,
    pub(super) seen: HashSet<String>,
}

/// For each entry of `permids`, its rank among them (dddmp's `permsupport`). `permids` are
/// distinct (checked by the header reader).
pub(super) fn positions(permids: &[usize]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..permids.len()).collect();
    order.sort_unstable_by_key(|&i| permids[i]);
    let mut rank = vec![0; permids.len()];
    for (r, i) in order.into_iter().enumerate() {
        rank[i] = r;
    }
    rank
}

pub(super) fn parse_count(
    r: &Reader,
    line: usize,
    t: &Token,
    what: &str,
) -> Result<usize, DddmpError> {
    t.text.parse::<usize>().map_err(|_| {
        r.err(
            line,
            t.column,
            format!("{what} must be a non-negative integer, found `{}`", t.text),
        )
    })
}

/// Reads one header line (`toks` is non-empty) into `h`.
pub(super) fn header_line(
    r: &Reader,
    h: &mut Header,
    line: usize,
    toks: &[Token],
) -> Result<(), DddmpError> {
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
pub(super) struct Checked {
    pub(super) varinfo: u32,
    pub(super) nnodes: usize,
    pub(super) nvars: usize,
    pub(super) ids: Vec<usize>,
    pub(super) id_spans: Vec<Span>,
    pub(super) permids: Vec<usize>,
    pub(super) rootids: Listed<i64>,
}

pub(super) fn finish_header(
    r: &Reader,
    h: &Header,
    nodes_line: usize,
) -> Result<Checked, DddmpError> {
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
