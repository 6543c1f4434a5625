//! The paper authors' own inputs (the external corpus's `paper-code/`, found by `tests/external/mod.rs`): `.slugsin` files with motion
//! sections and DDDMP abstractions, read as `slugs --nonDeterministicMotion` reads them
//! (`src/slugs/motion.rs`).
//!
//! * every row of `verdicts.tsv`: the paper code's verdict, recomputed from our winning region
//!   with the fork's own initial formula, is the expected one; specmend's verdict (slugs'
//!   initial rule without vacuous witnesses) is pinned too, and where the two differ the test
//!   shows the fork's answer comes from a vacuous witness;
//! * the explicit move table against the BDD file, with a separate evaluator and counter
//!   written here on the parsed nodes, and facts derived by hand from the files;
//! * the import's errors, and `specmend check --abstraction` through the binary.

mod common;
mod external;

use biodivine_lib_bdd::BddVariable;
use specmend::check::{DEFAULT_NODE_BUDGET, check_game};
use specmend::game::SymbolicGame;
use specmend::ir::logic::{Game, MoveTable};
use specmend::slugs::dddmp::{self, DddmpBdd, Node};
use specmend::slugs::{self, SlugsError};
use std::path::{Path, PathBuf};

fn corpus(relative: &str) -> PathBuf {
    external::path("paper-code").join(relative)
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn load(spec: &str, abstraction: &str) -> Game {
    let (s, a) = (corpus(spec), corpus(abstraction));
    slugs::parse_with_abstraction(&read(&s), &s, &read(&a), &a).unwrap_or_else(|e| panic!("{e}"))
}

/// `(slugsin, abstraction, expected realizable)`, the rows of `verdicts.tsv`.
fn rows() -> Vec<(String, String, bool)> {
    let text = read(&corpus("verdicts.tsv"));
    let mut out = Vec::new();
    for line in text.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let cols: Vec<&str> = line.split('\t').collect();
        assert!(cols.len() >= 3, "verdicts.tsv row `{line}`");
        let expected = match cols[2] {
            "realizable" => true,
            "unrealizable" => false,
            other => panic!("verdicts.tsv: unknown verdict `{other}`"),
        };
        out.push((cols[0].to_string(), cols[1].to_string(), expected));
    }
    assert!(out.len() >= 2, "verdicts.tsv has its rows");
    out
}

/// The fork's realizability test on our winning region (`XNonDeterministicMotion::
/// checkRealizability`): `∀x. ∃ cell, command. (θe → θs ∧ Win)` (other outputs, which the fork
/// leaves unquantified, are quantified existentially with the cell).
fn fork_verdict(game: &Game) -> bool {
    let g = SymbolicGame::new(game, DEFAULT_NODE_BUDGET).unwrap();
    let win = g.solve().unwrap().win;
    let non_inputs: Vec<BddVariable> = g
        .enc
        .current_bits()
        .iter()
        .copied()
        .filter(|b| !g.x_current.contains(b))
        .collect();
    let body = g.env_init.not().or(&g.sys_init.and(&win));
    body.exists(&non_inputs).for_all(&g.x_current).is_true()
}

/// Whether every input valuation has a cell and command outside `θe`: a vacuous witness for
/// the fork's test.
fn vacuous_witness_everywhere(game: &Game) -> bool {
    let g = SymbolicGame::new(game, DEFAULT_NODE_BUDGET).unwrap();
    let non_inputs: Vec<BddVariable> = g
        .enc
        .current_bits()
        .iter()
        .copied()
        .filter(|b| !g.x_current.contains(b))
        .collect();
    g.env_init
        .not()
        .exists(&non_inputs)
        .for_all(&g.x_current)
        .is_true()
}

/// specmend's verdict for the rows where it differs from the paper code's (with the reason).
fn specmend_verdict(spec: &str, fork: bool) -> bool {
    match spec {
        // `[ENV_INIT]` fixes the start cell (all x/y bits set, no velocity). From it every
        // command may lead to any of the 64 cells (the abstraction constrains only cell 4 under
        // command 1, and its file has 12 of the 14 variables the spec's bits need, so it never
        // constrains `xbit1'`, `xbit0'`), so the abstraction can keep the robot away from
        // `x = y = 0` forever: the start cell loses. The fork still says "realizable", because
        // its formula `∀x ∃y,u. (θe → …)` is satisfied by any cell outside `θe`.
        "three_regions_with_coarse_abstraction/three_regions.slugsin" => false,
        _ => fork,
    }
}

#[test]
fn verdicts_match_the_paper_code() {
    if external::absent("paper-code") {
        return;
    }
    for (spec, abstraction, expected) in rows() {
        let game = load(&spec, &abstraction);
        let started = std::time::Instant::now();
        let report = check_game(&game, DEFAULT_NODE_BUDGET).unwrap();
        let fork = fork_verdict(&game);
        eprintln!(
            "{spec}: specmend {}, paper code {fork}, expected {expected} ({:.1} ms)",
            report.realizable,
            started.elapsed().as_secs_f64() * 1000.0
        );
        assert_eq!(
            fork, expected,
            "{spec}: the paper code's verdict from our winning region"
        );
        assert_eq!(
            report.paper_code_verdict,
            Some(expected),
            "{spec}: specmend's report of the paper code's verdict"
        );
        assert_eq!(
            report.realizable,
            specmend_verdict(&spec, fork),
            "{spec}: specmend's verdict"
        );
        if report.realizable != fork {
            assert!(
                fork && vacuous_witness_everywhere(&game),
                "{spec}: the verdicts differ only through the fork's vacuous witnesses"
            );
            assert_eq!(report.winning_initial, 0.0, "{spec}");
        }
    }
}

/// The four-region spec needs the progress assumption nowhere, but the fork adds it: so does
/// the import.
#[test]
fn the_import_adds_progress_and_slugs_initial_rule() {
    if external::absent("paper-code") {
        return;
    }
    for (spec, abstraction, _) in rows() {
        let game = load(&spec, &abstraction);
        let motion = game.motion.as_ref().expect("an abstraction");
        assert!(motion.progress, "{spec}");
        assert_eq!(motion.no_command, None, "{spec}");
        assert_eq!(
            game.init_rule,
            specmend::ir::logic::InitRule::Slugs,
            "{spec}"
        );
        let cells = game.variables[motion.cell].domain;
        assert_eq!(motion.free_cells, (0..cells).collect::<Vec<_>>(), "{spec}");
    }
}

// --- The move table against the file, independently --------------------------------------

/// Satisfying assignments over positions `level..` of the node at `id` (complemented or not),
/// by the textbook recursion on an ordered BDD.
fn count(bdd: &DddmpBdd, id: usize, complemented: bool, level: usize) -> u64 {
    let levels = bdd.ids.len();
    let (position, here) = match bdd.nodes[id - 1] {
        Node::One => (levels, 1),
        Node::Branch {
            position,
            then_edge,
            else_edge,
            ..
        } => (
            position,
            count(bdd, then_edge.node, then_edge.complemented, position + 1)
                + count(bdd, else_edge.node, else_edge.complemented, position + 1),
        ),
    };
    let here = if complemented {
        (1u64 << (levels - position)) - here
    } else {
        here
    };
    here << (position - level)
}

/// The value of the BDD under `value` (by variable id), walking the parsed nodes.
fn eval(bdd: &DddmpBdd, value: &dyn Fn(usize) -> bool) -> bool {
    let mut parity = bdd.roots[0].complemented;
    let mut id = bdd.roots[0].node;
    loop {
        match bdd.nodes[id - 1] {
            Node::One => return !parity,
            Node::Branch {
                var,
                then_edge,
                else_edge,
                ..
            } => {
                let e = if value(var) { then_edge } else { else_edge };
                parity ^= e.complemented;
                id = e.node;
            }
        }
    }
}

/// The BDD's value at (cell, command, successor) under the documented numbering: id `k < n`
/// is cell bit `n-1-k`, id `n+j` command bit `m-1-j`, id `n+m+k` successor bit `n-1-k`.
fn delta(bdd: &DddmpBdd, n: usize, m: usize, cell: u32, command: u32, next: u32) -> bool {
    eval(bdd, &|id| {
        if id < n {
            cell >> (n - 1 - id) & 1 == 1
        } else if id < n + m {
            command >> (m - 1 - (id - n)) & 1 == 1
        } else {
            next >> (n - 1 - (id - n - m)) & 1 == 1
        }
    })
}

type Table = Vec<(u32, u32, Vec<u32>)>;

/// The import's table, the parsed BDD, and the bit counts `(n, m)`.
fn table_and_bdd(spec: &str, abstraction: &str) -> (Table, DddmpBdd, usize, usize) {
    let game = load(spec, abstraction);
    let motion = game.motion.as_ref().unwrap();
    let n = game.variables[motion.cell].domain.trailing_zeros() as usize;
    let m = game.variables[motion.command].domain.trailing_zeros() as usize;
    let MoveTable::Explicit(entries) = &motion.moves else {
        panic!("an explicit table")
    };
    let path = corpus(abstraction);
    let bdd = dddmp::parse(&read(&path), &path.display().to_string()).unwrap();
    (entries.clone(), bdd, n, m)
}

#[test]
fn move_tables_agree_with_the_bdd_files() {
    if external::absent("paper-code") {
        return;
    }
    for (spec, abstraction, _) in rows() {
        let (entries, bdd, n, m) = table_and_bdd(&spec, &abstraction);
        // Every (cell, command, successor) triple: in the table iff the BDD holds there.
        for cell in 0..1u32 << n {
            for command in 0..1u32 << m {
                let listed = entries
                    .iter()
                    .find(|(c, u, _)| (*c, *u) == (cell, command))
                    .map(|(_, _, s)| s.as_slice());
                let truth: Vec<u32> = (0..1u32 << n)
                    .filter(|&t| delta(&bdd, n, m, cell, command, t))
                    .collect();
                match listed {
                    Some(s) => assert_eq!(s, truth, "{spec}: cell {cell}, command {command}"),
                    None => assert!(truth.is_empty(), "{spec}: cell {cell}, command {command}"),
                }
            }
        }
        // The number of transitions is the BDD's satisfying-assignment count, times 2 per
        // spec variable the file does not have.
        let root = bdd.roots[0];
        let sat = count(&bdd, root.node, root.complemented, 0);
        let missing = 2 * n + m - bdd.ids.len();
        let transitions: usize = entries.iter().map(|(_, _, s)| s.len()).sum();
        assert_eq!(transitions as u64, sat << missing, "{spec}");
        assert!(
            entries
                .windows(2)
                .all(|w| (w[0].0, w[0].1) < (w[1].0, w[1].1))
        );
        assert!(entries.iter().all(|(_, _, s)| !s.is_empty()));
    }
}

/// Facts read off the files by hand.
#[test]
fn hand_derived_facts() {
    if external::absent("paper-code") {
        return;
    }
    // four_regions: 24 deterministic moves on a 4×4 grid of cells (MSB-first codes), the four
    // one-hot commands moving by -4 (rc0), +4 (rc1), +1 (rc2), -1 (rc3).
    let (entries, bdd, n, m) = table_and_bdd(
        "four_regions_with_coarse_abstraction/four_regions.slugsin",
        "four_regions_with_coarse_abstraction/coarseTestAbstraction.bdd",
    );
    assert_eq!((n, m, bdd.nodes.len()), (4, 4, 125));
    assert_eq!(entries.len(), 24);
    assert!(entries.iter().all(|(_, _, s)| s.len() == 1));
    for (cell, command, next) in [(0, 2, 4), (1, 8, 0), (5, 1, 1), (8, 4, 9), (15, 1, 11)] {
        assert!(
            entries.contains(&(cell, command, vec![next])),
            "{cell} -{command}-> {next}"
        );
    }
    // three_regions: the 14-node BDD is `id0 ∨ id1 ∨ id2 ∨ ¬id3 ∨ id4 ∨ id5 ∨ id6 ∨ ¬id7 ∨ …`:
    // it restricts only cell 4 (ybit0 alone) under command 1 (axbit alone), to the successors
    // with vybit' = 0 and either vxbit' = 1, ybit1' = ybit0' = 0 (cells 16..19) or vxbit' = 0,
    // ybit1' ≠ ybit0' (cells 4..11). Every other cell and command reaches all 64 cells.
    let (entries, bdd, n, m) = table_and_bdd(
        "three_regions_with_coarse_abstraction/three_regions.slugsin",
        "three_regions_with_coarse_abstraction/coarseTestAbstraction.bdd",
    );
    assert_eq!((n, m, bdd.nvars), (6, 2, 12));
    assert_eq!(entries.len(), 256);
    let restricted: Vec<u32> = (4..12).chain(16..20).collect();
    for (cell, command, next) in &entries {
        if (*cell, *command) == (4, 1) {
            assert_eq!(next, &restricted);
        } else {
            assert_eq!(next.len(), 64, "cell {cell} command {command}");
        }
    }
}

// --- Errors ----------------------------------------------------------------------------------

const SPEC: &str = "[INPUT]
s

[MOTION STATE OUTPUT]
y0
y1

[MOTION CONTROLLER OUTPUT]
u0

[OTHER OUTPUT]
o

[ENV_INIT]
! s

[SYS_INIT]
& ! y0 ! y1

[ENV_TRANS]
| ! y0 ! s'

[SYS_TRANS]
| ! s' ! y1'

[SYS_LIVENESS]
y1
";

/// `δa` for [`SPEC`] over its 5 ids (0 = y1, 1 = y0, 2 = u0', 3 = y1', 4 = y0'): the root is
/// `¬(y1 ∨ (y1' ∧ y0'))`, so from cells 0 and 1 every command reaches cells 0, 1 and 2, and
/// cells 2 and 3 are dead ends.
fn abstraction() -> String {
    ".ver DDDMP-2.0
.mode A
.varinfo 4
.nnodes 4
.nvars 5
.nsuppvars 5
.ids 0 1 2 3 4
.permids 0 1 2 3 4
.nroots 1
.rootids -4
.nodes
1 1 0 0
2 4 1 -1
3 3 2 -1
4 0 1 3
.end
"
    .to_string()
}

fn motion_error(spec: &str, bdd: &str) -> SlugsError {
    slugs::parse_with_abstraction(spec, Path::new("m.slugsin"), bdd, Path::new("m.bdd"))
        .expect_err("the import must fail")
}

#[test]
fn move_table_of_the_small_file() {
    let game = slugs::parse_with_abstraction(
        SPEC,
        Path::new("m.slugsin"),
        &abstraction(),
        Path::new("m.bdd"),
    )
    .unwrap();
    let motion = game.motion.as_ref().unwrap();
    let MoveTable::Explicit(entries) = &motion.moves else {
        panic!()
    };
    let all: Vec<u32> = vec![0, 1, 2];
    assert_eq!(
        entries,
        &vec![
            (0, 0, all.clone()),
            (0, 1, all.clone()),
            (1, 0, all.clone()),
            (1, 1, all)
        ]
    );
    assert_eq!(game.variables.len(), 4, "s, o, the command and the cell");
    assert_eq!(game.variables[motion.cell].domain, 4);
    assert_eq!(game.variables[motion.command].domain, 2);
}

#[test]
fn section_rules_are_the_forks() {
    let bdd = abstraction();
    let cases = [
        // The current command is not allowed in [SYS_TRANS] (the fork's allowedTypes).
        (
            "| ! s' ! y1'",
            "| ! u0 ! y1'",
            24,
            5,
            "motion controller bit `u0`",
        ),
        // Nor the next command in [ENV_TRANS].
        (
            "| ! y0 ! s'",
            "| ! u0' ! s'",
            21,
            5,
            "motion controller bit `u0'`",
        ),
        // Primed cells in [ENV_TRANS]: accepted by the fork, refused by specmend.
        (
            "| ! y0 ! s'",
            "| ! y0' ! s'",
            21,
            5,
            "motion state bit `y0'`",
        ),
        // [ENV_INIT] may not name the command.
        ("! s\n", "& ! s u0\n", 15, 7, "motion controller bit `u0`"),
    ];
    for (from, to, line, column, message) in cases {
        let spec = SPEC.replacen(from, to, 1);
        let e = motion_error(&spec, &bdd);
        assert_eq!((e.line, e.column), (line, column), "{}", e.rendered);
        assert!(e.message.contains(message), "{}", e.rendered);
        assert!(
            e.rendered
                .starts_with(&format!("m.slugsin:{line}:{column}: error:"))
        );
    }
    // The initial command may be constrained in [SYS_INIT], and the current command is fine
    // in [ENV_LIVENESS].
    let spec = SPEC.replacen("& ! y0 ! y1", "& & ! y0 ! y1 ! u0", 1) + "[ENV_LIVENESS]\n| u0 y0\n";
    slugs::parse_with_abstraction(&spec, Path::new("m.slugsin"), &bdd, Path::new("m.bdd"))
        .unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn mismatched_or_missing_parts_are_errors() {
    let bdd = abstraction();
    // No controller bits.
    let e = motion_error(&SPEC.replacen("u0\n", "", 1), &bdd);
    assert!(e.message.contains("declares no bits"), "{}", e.rendered);
    // A BDD over more variables than the spec's bits make.
    let wide = bdd
        .replace(".nvars 5", ".nvars 7")
        .replace(".ids 0 1 2 3 4", ".ids 0 1 2 3 6");
    let e = motion_error(SPEC, &wide);
    assert_eq!(
        (e.path.as_str(), e.line, e.column),
        ("m.bdd", 7, 14),
        "{}",
        e.rendered
    );
    assert!(e.message.contains("uses BDD variable 6"), "{}", e.rendered);
    // A broken BDD file is located in it.
    let e = motion_error(SPEC, &bdd.replace("3 3 2 -1", "3 3 5 -1"));
    assert_eq!((e.path.as_str(), e.line), ("m.bdd", 14), "{}", e.rendered);
    // [OUTPUT] has no place in a motion file.
    let e = motion_error(&SPEC.replacen("[OTHER OUTPUT]", "[OUTPUT]", 1), &bdd);
    assert_eq!((e.line, e.column), (11, 1), "{}", e.rendered);
    // Without the abstraction, a motion file says what it needs.
    let e = slugs::parse(SPEC, Path::new("m.slugsin"), slugs::Dialect::Slugsin).unwrap_err();
    assert_eq!((e.line, e.column), (4, 1), "{}", e.rendered);
    assert!(e.message.contains("--abstraction"), "{}", e.rendered);
}

#[test]
fn a_short_abstraction_is_a_warning() {
    if external::absent("paper-code") {
        return;
    }
    let s = corpus("three_regions_with_coarse_abstraction/three_regions.slugsin");
    let a = corpus("three_regions_with_coarse_abstraction/coarseTestAbstraction.bdd");
    let (_, warnings) =
        slugs::parse_with_abstraction_and_warnings(&read(&s), &s, &read(&a), &a).unwrap();
    assert_eq!(warnings.len(), 1);
    assert!(
        warnings[0].contains("does not constrain xbit1', xbit0'"),
        "{warnings:?}"
    );
    let s = corpus("four_regions_with_coarse_abstraction/four_regions.slugsin");
    let a = corpus("four_regions_with_coarse_abstraction/coarseTestAbstraction.bdd");
    let (_, warnings) =
        slugs::parse_with_abstraction_and_warnings(&read(&s), &s, &read(&a), &a).unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
}

// --- Through the binary ----------------------------------------------------------------------

fn specmend(args: &[&str]) -> (i32, String, String) {
    let out = common::specmend(args);
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn check_with_abstraction_through_the_binary() {
    if external::absent("paper-code") {
        return;
    }
    let spec = corpus("four_regions_with_coarse_abstraction/four_regions.slugsin");
    let bdd = corpus("four_regions_with_coarse_abstraction/coarseTestAbstraction.bdd");
    let (spec, bdd) = (spec.to_str().unwrap(), bdd.to_str().unwrap());
    let (code, out, err) = specmend(&["check", spec, "--abstraction", bdd]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("four_regions.slugsin: realizable"), "{out}");
    let (code, out, _) = specmend(&["check", "--json", spec, "--abstraction", bdd]);
    assert_eq!(code, 0);
    let json: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(json["realizable"], true);

    let three = corpus("three_regions_with_coarse_abstraction/three_regions.slugsin");
    let three_bdd = corpus("three_regions_with_coarse_abstraction/coarseTestAbstraction.bdd");
    let (code, out, err) = specmend(&[
        "check",
        three.to_str().unwrap(),
        "--abstraction",
        three_bdd.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(err.contains("warning:") && err.contains("xbit0'"), "{err}");

    // Without --abstraction: a located error that names the option.
    let (code, _, err) = specmend(&["check", spec]);
    assert_eq!(code, 2);
    assert!(err.contains("four_regions.slugsin:4:1: error:"), "{err}");
    assert!(err.contains("--abstraction"), "{err}");
    // --abstraction with a spec that is not a .slugsin.
    let toml = concat!(env!("CARGO_MANIFEST_DIR"), "/specs/paper_example1.toml");
    let (code, _, err) = specmend(&["check", toml, "--abstraction", bdd]);
    assert_eq!(code, 2);
    assert!(
        err.contains("paper_example1.toml: error: --abstraction"),
        "{err}"
    );
    // A broken abstraction file is located in it.
    let broken = std::env::temp_dir().join(format!("specmend-broken-{}.bdd", std::process::id()));
    std::fs::write(
        &broken,
        read(Path::new(bdd)).replace(".nnodes 125", ".nnodes 126"),
    )
    .unwrap();
    let (code, _, err) = specmend(&["check", spec, "--abstraction", broken.to_str().unwrap()]);
    let _ = std::fs::remove_file(&broken);
    assert_eq!(code, 2);
    assert!(
        err.contains(".bdd:137:1: error: `.end` after 125 nodes"),
        "{err}"
    );
}
