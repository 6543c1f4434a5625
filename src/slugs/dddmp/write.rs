//! The DDDMP text writer: a [`DddmpBdd`] as `Dddmp_cuddBddStore` writes one in text mode and
//! `Dddmp_cuddBddLoad` reads it back (the format is in the docs of [`super`]).
//!
//! The header has the keywords and the order of the paper's own abstraction files
//! (`.ver DDDMP-2.0`, `.mode A`, `.varinfo 4`, `.nnodes`, `.nvars`, `.nsuppvars`, `.ids`,
//! `.permids`, `.nroots`, `.rootids`, `.nodes` … `.end`); the optional lines dddmp writes
//! when it has the data (`.dd`, `.suppvarnames`, `.orderedvarnames`, `.auxids`,
//! `.rootnames`) come where `DddmpCuddDdArrayStoreBdd` puts them. Node lines are
//! `id position then else`: `.varinfo 4` carries no extra field, whatever the BDD was read
//! with.

use super::bdd::{DddmpBdd, Edge, Node};
use std::fmt::Write as _;

/// The file text of `bdd` (`.varinfo 4`, one `\n` per line, ending after `.end`).
#[must_use]
pub fn write(bdd: &DddmpBdd) -> String {
    let mut out = String::new();
    let list = |out: &mut String, key: &str, items: &mut dyn Iterator<Item = String>| {
        out.push_str(key);
        for item in items {
            out.push(' ');
            out.push_str(&item);
        }
        out.push('\n');
    };
    let reference = |e: Edge| {
        let id = i64::try_from(e.node).unwrap_or(i64::MAX);
        if e.complemented { -id } else { id }
    };
    let _ = writeln!(
        out,
        ".ver {}",
        bdd.version.as_deref().unwrap_or("DDDMP-2.0")
    );
    out.push_str(".mode A\n.varinfo 4\n");
    if let Some(name) = &bdd.name {
        let _ = writeln!(out, ".dd {name}");
    }
    let _ = writeln!(out, ".nnodes {}", bdd.nodes.len());
    let _ = writeln!(out, ".nvars {}", bdd.nvars);
    let _ = writeln!(out, ".nsuppvars {}", bdd.ids.len());
    if let Some(names) = &bdd.suppvarnames {
        list(&mut out, ".suppvarnames", &mut names.iter().cloned());
    }
    if let Some(names) = &bdd.orderedvarnames {
        list(&mut out, ".orderedvarnames", &mut names.iter().cloned());
    }
    if let Some(names) = &bdd.varnames {
        list(&mut out, ".varnames", &mut names.iter().cloned());
    }
    list(&mut out, ".ids", &mut bdd.ids.iter().map(usize::to_string));
    list(
        &mut out,
        ".permids",
        &mut bdd.permids.iter().map(usize::to_string),
    );
    if let Some(aux) = &bdd.auxids {
        list(&mut out, ".auxids", &mut aux.iter().map(i64::to_string));
    }
    let _ = writeln!(out, ".nroots {}", bdd.roots.len());
    list(
        &mut out,
        ".rootids",
        &mut bdd.roots.iter().map(|&e| reference(e).to_string()),
    );
    if let Some(names) = &bdd.rootnames {
        list(&mut out, ".rootnames", &mut names.iter().cloned());
    }
    out.push_str(".nodes\n");
    for (i, node) in bdd.nodes.iter().enumerate() {
        let id = i + 1;
        let _ = match node {
            Node::One => writeln!(out, "{id} 1 0 0"),
            Node::Branch {
                position,
                then_edge,
                else_edge,
                ..
            } => writeln!(
                out,
                "{id} {position} {} {}",
                reference(*then_edge),
                reference(*else_edge)
            ),
        };
    }
    out.push_str(".end\n");
    out
}

#[cfg(test)]
mod tests {
    use super::super::builder::{Builder, Ref};
    use super::super::parse;
    use super::*;

    /// The paper's `three_regions_with_coarse_abstraction/coarseTestAbstraction.bdd`.
    const PAPER: &str = ".ver DDDMP-2.0\n.mode A\n.varinfo 4\n.nnodes 14\n.nvars 12\n\
        .nsuppvars 12\n.ids 0 1 2 3 4 5 6 7 8 9 10 11\n.permids 0 1 2 3 4 5 6 7 8 9 10 11\n\
        .nroots 1\n.rootids 14\n.nodes\n1 1 0 0\n2 11 1 -1\n3 10 1 2\n4 10 2 -2\n5 9 3 4\n\
        6 8 1 5\n7 7 6 -1\n8 6 1 -7\n9 5 1 8\n10 4 1 9\n11 3 10 1\n12 2 1 11\n13 1 1 12\n\
        14 0 1 13\n.end\n";

    #[test]
    fn a_paper_file_is_written_back_byte_for_byte() {
        let bdd = parse(PAPER, "paper.bdd").unwrap();
        assert_eq!(write(&bdd), PAPER);
    }

    /// The BDD content two reads must agree on (spans aside).
    fn content(b: &DddmpBdd) -> impl PartialEq + std::fmt::Debug {
        (
            b.nvars,
            b.ids.clone(),
            b.permids.clone(),
            b.roots.clone(),
            b.nodes.clone(),
        )
    }

    /// A small deterministic generator (xorshift), so failures reproduce.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
    }

    #[test]
    fn random_bdds_read_back_exactly() {
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let mut complemented_roots = 0;
        let mut complemented_else = 0;
        for round in 0..300 {
            let vars = 1 + (rng.next() % 7) as usize;
            let nvars = vars + (rng.next() % 3) as usize;
            // A random variable order over random ids of the manager.
            let mut ids: Vec<usize> = (0..nvars).collect();
            for i in (1..ids.len()).rev() {
                ids.swap(i, (rng.next() % (i as u64 + 1)) as usize);
            }
            ids.truncate(vars);
            let mut b = Builder::new(ids.clone());
            // A random truth table over the levels, as rows; sometimes complemented, and
            // sometimes a conjunction of two tables, so `and` is exercised too.
            let levels: Vec<usize> = (0..vars).collect();
            let mut keys: Vec<u64> = (0..1u64 << vars)
                .filter(|_| rng.next().is_multiple_of(2))
                .collect();
            let mut f = b.rows(&levels, &mut keys);
            if rng.next().is_multiple_of(2) {
                let mut more: Vec<u64> = (0..1u64 << vars)
                    .filter(|_| !rng.next().is_multiple_of(3))
                    .collect();
                let g = b.rows(&levels, &mut more);
                f = b.and(f, !g);
            }
            if rng.next().is_multiple_of(3) {
                f = !f;
            }
            let written = b.finish(f, nvars);
            let text = write(&written);
            let read =
                parse(&text, "random.bdd").unwrap_or_else(|e| panic!("round {round}: {e}\n{text}"));
            assert_eq!(content(&read), content(&written), "round {round}:\n{text}");
            assert_eq!(
                write(&read),
                text,
                "round {round}: written again, the same text"
            );
            complemented_roots += usize::from(read.root().complemented);
            complemented_else += read
                .nodes
                .iter()
                .filter(|n| matches!(n, Node::Branch { else_edge, .. } if else_edge.complemented))
                .count();
            // The file's function is the builder's, through the ids.
            for a in 0u64..1 << nvars {
                let by_id = |id: usize| (a >> id) & 1 == 1;
                assert_eq!(
                    read.eval(read.root(), by_id),
                    b.eval(f, |level| by_id(ids[level])),
                    "round {round}, assignment {a:b}"
                );
            }
        }
        assert!(complemented_roots > 20 && complemented_else > 100);
    }

    #[test]
    fn constants_are_one_terminal() {
        let b = Builder::new(vec![0]);
        for (root, id) in [(Ref::ONE, "1"), (Ref::ZERO, "-1")] {
            let text = write(&b.finish(root, 3));
            assert!(text.contains(&format!(
                ".nsuppvars 0\n.ids\n.permids\n.nroots 1\n.rootids {id}\n"
            )));
            let read = parse(&text, "constant.bdd").unwrap();
            assert_eq!(read.eval(read.root(), |_| false), root == Ref::ONE);
        }
    }
}
