//! `specmend export --paper-code`: the tasks of `specs/` written as the paper authors' tool
//! input (a motion `.slugsin` and a DDDMP abstraction) and read back through the import that
//! `specmend check --abstraction` uses.
//!
//! For every continuous task (and every grid task), the read-back game is the task's game:
//! * the same sizes: inputs, outputs, commands with moves, free cells with moves, and the
//!   move table itself, `(cell, command) → successors` entry for entry (so the number of
//!   `(cell, command, successor)` transitions too);
//! * the same verdict, both games solved here: the import has slugs' initial rule, so it is
//!   compared with the task's game solved under that rule; where the export reports one start
//!   position per input valuation, also with the task's own (robotics) verdict; and the fork's
//!   own initial test agrees (the export leaves it no vacuous witness).
//!
//! The unicycle factory's import lists 11.9 million transitions and takes about a minute in a
//! debug build: it is in [`SLOW`], run by `cargo test --release --test export_paper_code --
//! --ignored`. The DDDMP writer is checked against the paper's own files: rebuilt node by
//! node, they are written back byte for byte.

mod common;
mod external;

use common::specmend;

use specmend::check::{DEFAULT_NODE_BUDGET, Loaded, check_game, load};
use specmend::ir::logic::{Game, InitRule, MoveTable, Owner};
use specmend::slugs::dddmp::{self, Builder, Node, Ref};
use specmend::slugs::export::{self, Naming, PaperCode};
use specmend::slugs::parse_with_abstraction_and_warnings;
use specmend::spec::Robot;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Continuous tasks whose round trip needs a release build (see the module docs).
const SLOW: &[&str] = &["factory_unicycle.toml"];

fn specs_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("specs")
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The tasks of `specs/` with a continuous model (`true`) or a grid (`false`), by the
/// parsed task (nothing is abstracted yet).
fn specs(continuous: bool) -> Vec<PathBuf> {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(specs_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .filter(|p| {
            let (task, _) = specmend::spec::parse(&read(p), p).unwrap_or_else(|e| panic!("{e}"));
            matches!(task.robot, Robot::Continuous(_)) == continuous
        })
        .collect();
    paths.sort();
    assert!(!paths.is_empty(), "specs/ has no task of this kind");
    paths
}

fn load_task(path: &Path) -> Loaded {
    load(&read(path), path).unwrap_or_else(|e| panic!("{e}"))
}

fn name(path: &Path) -> String {
    path.file_name().unwrap().to_string_lossy().into_owned()
}

/// The naming the CLI uses.
fn naming(loaded: &Loaded) -> Naming {
    let (task, layout) = loaded.task.as_ref().expect("a TOML task");
    let commands = loaded.game.motion.as_ref().unwrap().no_command.unwrap();
    Naming {
        cell_fields: layout.cell_fields(),
        command_labels: (0..commands)
            .map(|c| layout.command_name(task, c).unwrap_or_default())
            .collect(),
    }
}

/// A fresh folder for one test's files.
fn fresh_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-export-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Exports `loaded` to a fresh folder and reads the two files back as `check --abstraction`
/// does.
fn round_trip(path: &Path, loaded: &Loaded) -> (PaperCode, Game) {
    let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
    let paper = export::paper_code(&loaded.game, &naming(loaded), &stem)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let dir = fresh_dir(&stem);
    let (spec, bdd) = (
        dir.join(format!("{stem}.slugsin")),
        dir.join(format!("{stem}.bdd")),
    );
    std::fs::write(&spec, &paper.slugsin).unwrap();
    std::fs::write(&bdd, &paper.abstraction).unwrap();
    let (game, warnings) =
        parse_with_abstraction_and_warnings(&read(&spec), &spec, &read(&bdd), &bdd)
            .unwrap_or_else(|e| panic!("{}: the export does not read back: {e}", path.display()));
    assert!(warnings.is_empty(), "{}: {warnings:?}", path.display());
    let _ = std::fs::remove_dir_all(&dir);
    (paper, game)
}

/// `(cell, command) → successors` of a game's abstraction, over its free cells.
fn table(game: &Game) -> BTreeMap<(u32, u32), Vec<u32>> {
    let motion = game.motion.as_ref().unwrap();
    match &motion.moves {
        MoveTable::Explicit(entries) => entries
            .iter()
            .map(|(cell, command, next)| ((*cell, *command), next.clone()))
            .collect(),
        MoveTable::Factored(_) => motion
            .free_cells
            .iter()
            .flat_map(|&cell| {
                motion
                    .moves
                    .at(cell)
                    .into_iter()
                    .map(move |(command, next)| ((cell, command), next))
            })
            .collect(),
    }
}

fn count(game: &Game, owner: Owner) -> usize {
    game.variables.iter().filter(|v| v.owner == owner).count()
}

fn realizable(game: &Game) -> (bool, Option<bool>, f64) {
    let started = Instant::now();
    let report = check_game(game, DEFAULT_NODE_BUDGET).unwrap();
    (
        report.realizable,
        report.paper_code_verdict,
        started.elapsed().as_secs_f64(),
    )
}

/// The whole comparison for one task (module docs); prints one line of sizes and verdicts.
fn check_task(path: &Path, loaded: &Loaded) {
    let file = name(path);
    let started = Instant::now();
    let (paper, imported) = round_trip(path, loaded);
    let exported_in = started.elapsed().as_secs_f64();
    let task = &loaded.game;

    // Sizes.
    assert_eq!(
        count(&imported, Owner::Env),
        count(task, Owner::Env),
        "{file}: inputs"
    );
    let inputs = |g: &Game| -> Vec<String> {
        g.variables
            .iter()
            .filter(|v| v.owner == Owner::Env)
            .map(|v| v.name.clone())
            .collect()
    };
    assert_eq!(inputs(&imported), inputs(task), "{file}: input names");
    // Outputs besides the command: none in a TOML task, none in the export.
    assert_eq!(count(&imported, Owner::Sys), 1, "{file}: outputs");
    assert_eq!(count(task, Owner::Sys), 1, "{file}: outputs");
    let motion = imported.motion.as_ref().unwrap();
    assert!(matches!(motion.moves, MoveTable::Explicit(_)));
    let (theirs, ours) = (table(&imported), table(task));
    let transitions =
        |t: &BTreeMap<(u32, u32), Vec<u32>>| -> usize { t.values().map(Vec::len).sum() };
    assert_eq!(
        transitions(&theirs),
        transitions(&ours),
        "{file}: transitions"
    );
    let cells =
        |t: &BTreeMap<(u32, u32), Vec<u32>>| -> BTreeSet<u32> { t.keys().map(|k| k.0).collect() };
    let commands =
        |t: &BTreeMap<(u32, u32), Vec<u32>>| -> BTreeSet<u32> { t.keys().map(|k| k.1).collect() };
    assert_eq!(
        cells(&theirs),
        cells(&ours),
        "{file}: free cells with moves"
    );
    assert_eq!(
        commands(&theirs),
        commands(&ours),
        "{file}: commands with moves"
    );
    assert!(theirs == ours, "{file}: the move tables differ");
    let task_motion = task.motion.as_ref().unwrap();
    let no_command = task_motion.no_command.unwrap();
    assert!(
        !commands(&theirs).contains(&no_command),
        "{file}: the \"no command yet\" code has no moves"
    );

    // Verdicts, from solving both games.
    let (theirs_ok, fork_says, t_import) = realizable(&imported);
    assert_eq!(
        fork_says,
        Some(theirs_ok),
        "{file}: the fork's initial test has no vacuous witness in an export"
    );
    let slugs_rule = Game {
        init_rule: InitRule::Slugs,
        ..task.clone()
    };
    let (slugs_ok, _, t_slugs) = realizable(&slugs_rule);
    assert_eq!(theirs_ok, slugs_ok, "{file}: the export's verdict");
    let (robotics_ok, _, _) = realizable(task);
    let starts = paper.starts.expect("the specs' starts are countable");
    if starts.rules_agree() {
        assert_eq!(
            theirs_ok, robotics_ok,
            "{file}: one start per input valuation"
        );
    } else {
        assert!(
            paper.notes.iter().any(|n| n.contains("initial rule")),
            "{file}: the rules can differ and the export says so"
        );
        assert!(paper.slugsin.contains("# note: the fork's initial rule"));
        if starts.fewest >= 1 && robotics_ok {
            assert!(theirs_ok, "{file}: every start wins, so some start wins");
        }
    }
    let verdict = |b: bool| if b { "realizable" } else { "unrealizable" };
    eprintln!(
        "{file}: {} state + {} command bits, {} cells and {} commands with moves, {} \
         transitions, δa {} nodes, {} start positions ({}–{} per input valuation); export and \
         import {exported_in:.1} s; imported {} ({t_import:.1} s), task under slugs' rule {} \
         ({t_slugs:.1} s), task's own rule {}",
        paper.state_bits,
        paper.command_bits,
        cells(&ours).len(),
        commands(&ours).len(),
        transitions(&ours),
        paper.abstraction_nodes,
        starts.total,
        starts.fewest,
        starts.most,
        verdict(theirs_ok),
        verdict(slugs_ok),
        verdict(robotics_ok),
    );
}

#[test]
fn every_continuous_task_reads_back_as_the_same_game() {
    let continuous = specs(true);
    let names: Vec<String> = continuous.iter().map(|p| name(p)).collect();
    for slow in SLOW {
        assert!(
            names.iter().any(|n| n == slow),
            "SLOW lists `{slow}`, not a continuous spec"
        );
    }
    for path in &continuous {
        if SLOW.contains(&name(path).as_str()) {
            eprintln!("{}: in SLOW, run with --release --ignored", name(path));
            continue;
        }
        check_task(path, &load_task(path));
    }
}

#[test]
#[ignore = "a minute in a debug build: run with --release --ignored"]
fn slow_continuous_tasks_read_back_as_the_same_game() {
    for path in specs(true)
        .iter()
        .filter(|p| SLOW.contains(&name(p).as_str()))
    {
        check_task(path, &load_task(path));
    }
}

#[test]
fn every_grid_task_reads_back_as_the_same_game() {
    for path in specs(false) {
        check_task(&path, &load_task(&path));
    }
}

/// A variant of a task of `specs/`: its text with `from` replaced by `to`.
fn variant(file: &str, from: &str, to: &str) -> (PathBuf, Loaded, String) {
    let text = read(&specs_dir().join(file));
    assert!(text.contains(from), "{file} has `{from}`");
    let text = text.replacen(from, to, 1);
    let path = std::env::temp_dir().join(format!("variant_{file}"));
    let loaded = load(&text, &path).unwrap_or_else(|e| panic!("{e}"));
    (path, loaded, text)
}

#[test]
fn a_unique_start_gives_the_tasks_own_verdict() {
    // Paper Example 1 started in one cell: the two initial rules are one.
    for cell in ["x1", "x9"] {
        let (path, loaded, _) = variant(
            "paper_example1.toml",
            "[sys]",
            &format!("[sys]\ninit = [\"{cell}\"]"),
        );
        let (paper, _) = round_trip(&path, &loaded);
        let starts = paper.starts.unwrap();
        assert!(starts.rules_agree(), "{starts:?}");
        assert!(
            !paper.notes.iter().any(|n| n.contains("initial rule")),
            "{:?}",
            paper.notes
        );
        check_task(&path, &loaded);
    }
}

#[test]
fn an_env_init_formula_on_the_cell_goes_to_sys_init() {
    let (path, loaded, _) = variant(
        "paper_example1.toml",
        "[env]",
        "[env]\ninit = [\"sen -> r2\"]",
    );
    let (paper, _) = round_trip(&path, &loaded);
    let sys_init = paper.slugsin.split("\n[SYS_INIT]\n").nth(1).unwrap();
    let env_init = paper.slugsin.split("\n[ENV_INIT]\n").nth(1).unwrap();
    let env_init = env_init.split("\n[SYS_INIT]\n").next().unwrap();
    assert!(sys_init.contains("`sen -> r2`"), "{}", paper.slugsin);
    assert!(!env_init.contains("`sen -> r2`"), "{}", paper.slugsin);
    assert!(paper.notes.iter().any(|n| n.contains("[SYS_INIT]")));
    check_task(&path, &loaded);
}

#[test]
fn a_formula_the_fork_cannot_read_is_refused_with_its_line() {
    // The fork's [SYS_TRANS] has no current command bits; the next command is fine.
    let safety = "safety = [\"sen' -> !r2'\"]";
    let (_, primed, _) = variant("paper_example1.toml", safety, "safety = [\"N' -> !r2'\"]");
    assert!(export::paper_code(&primed.game, &naming(&primed), "x").is_ok());
    let (_, current, text) = variant("paper_example1.toml", safety, "safety = [\"N -> !r2'\"]");
    let err = export::paper_code(&current.game, &naming(&current), "x").unwrap_err();
    let line = text.lines().position(|l| l.contains("N -> !r2'")).unwrap() + 1;
    assert!(
        err.0.contains(&format!("line {line}: `N -> !r2'`")),
        "{err}"
    );
    assert!(
        err.0.contains("[SYS_TRANS]") && err.0.contains("command"),
        "{err}"
    );
}

#[test]
fn a_progress_assumption_the_task_does_not_make_is_refused() {
    // The door unicycle can stop (v = 0): without progress, a command may stay or leave.
    let (_, loaded, _) = variant(
        "door_unicycle.toml",
        "epsilon = 0.4",
        "epsilon = 0.4\nprogress = false",
    );
    let err = export::paper_code(&loaded.game, &naming(&loaded), "x").unwrap_err();
    assert!(err.0.contains("progress"), "{err}");
}

/// The paper's own abstraction files, rebuilt node by node with the [`Builder`] in their
/// variable order, are written back byte for byte: the writer's header and dddmp's numbering
/// of the nodes are the real ones.
#[test]
fn the_paper_files_are_rebuilt_and_written_back_byte_for_byte() {
    if external::absent("paper-code") {
        return;
    }
    let corpus = external::path("paper-code");
    let mut files = 0;
    for dir in std::fs::read_dir(&corpus).unwrap() {
        let dir = dir.unwrap().path();
        if !dir.is_dir() {
            continue;
        }
        for file in std::fs::read_dir(&dir).unwrap() {
            let file = file.unwrap().path();
            if file.extension().is_none_or(|e| e != "bdd") {
                continue;
            }
            files += 1;
            let text = read(&file);
            let bdd = dddmp::parse(&text, &file.display().to_string()).unwrap();
            let mut b = Builder::new(bdd.support_in_order());
            let mut refs: Vec<Ref> = Vec::new();
            for node in &bdd.nodes {
                let edge = |refs: &[Ref], e: dddmp::Edge| {
                    let r = refs[e.node - 1];
                    if e.complemented { !r } else { r }
                };
                refs.push(match *node {
                    Node::One => Ref::ONE,
                    Node::Branch {
                        position,
                        then_edge,
                        else_edge,
                        ..
                    } => {
                        let (t, e) = (edge(&refs, then_edge), edge(&refs, else_edge));
                        b.node(position, t, e)
                    }
                });
            }
            let root = refs[bdd.root().node - 1];
            let root = if bdd.root().complemented { !root } else { root };
            assert_eq!(
                dddmp::write(&b.finish(root, bdd.nvars)),
                text,
                "{}",
                file.display()
            );
        }
    }
    assert!(files >= 3, "the corpus has its abstraction files");
}

#[test]
fn the_cli_writes_both_files_and_never_overwrites_unasked() {
    let dir = fresh_dir("cli");
    let out_dir = dir.join("new/folder");
    let out = out_dir.to_str().unwrap();
    let first = specmend(&["export", "--paper-code", out, "specs/paper_example1.toml"]);
    let stdout = String::from_utf8_lossy(&first.stdout);
    assert_eq!(
        first.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let (spec, bdd) = (
        out_dir.join("paper_example1.slugsin"),
        out_dir.join("paper_example1.bdd"),
    );
    assert!(stdout.contains(&format!(
        "slugs --nonDeterministicMotion {} {}",
        spec.display(),
        bdd.display()
    )));
    assert!(stdout.contains("note: the fork's initial rule"), "{stdout}");
    let written = read(&spec);

    // The export reads back through `check --abstraction` with the verdict of the task.
    let check = specmend(&[
        "check",
        "--abstraction",
        bdd.to_str().unwrap(),
        spec.to_str().unwrap(),
    ]);
    assert_eq!(
        check.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );

    // Again: refused, both files as they were.
    std::fs::write(&bdd, "mine").unwrap();
    let again = specmend(&["export", "--paper-code", out, "specs/paper_example1.toml"]);
    let stderr = String::from_utf8_lossy(&again.stderr);
    assert_eq!(again.status.code(), Some(2));
    assert!(
        stderr.contains("already exists") && stderr.contains("--force"),
        "{stderr}"
    );
    assert_eq!(read(&bdd), "mine");
    assert_eq!(read(&spec), written);
    // Only one of them there: still refused, the other not written.
    std::fs::remove_file(&spec).unwrap();
    let one = specmend(&["export", "--paper-code", out, "specs/paper_example1.toml"]);
    assert_eq!(one.status.code(), Some(2));
    assert!(!spec.exists());
    // With --force: both written.
    let forced = specmend(&[
        "export",
        "--paper-code",
        out,
        "--force",
        "specs/paper_example1.toml",
    ]);
    assert_eq!(forced.status.code(), Some(0));
    assert_eq!(read(&spec), written);
    assert_ne!(read(&bdd), "mine");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_cli_errors_name_the_file() {
    let dir = fresh_dir("errors");
    let out = dir.to_str().unwrap();
    let missing = specmend(&["export", "--paper-code", out, "specs/no_such_task.toml"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("specs/no_such_task.toml"));
    // A file that is not a task: the project's own README.
    let slugs = "README.md";
    let not_toml = specmend(&["export", "--paper-code", out, slugs]);
    assert_eq!(not_toml.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&not_toml.stderr).starts_with(slugs));
    let help = specmend(&["--help"]);
    assert!(String::from_utf8_lossy(&help.stdout).contains("export"));
    let _ = std::fs::remove_dir_all(&dir);
}
