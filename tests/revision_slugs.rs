//! `specmend revise --yes` on the unrealizable files of slugs' corpus
//! (the external corpus, found by `tests/external/mod.rs`): where the environment is to blame, the
//! session mines an assumption from the environment's inputs and writes it into the file in
//! the file's own syntax. Every file it calls fixed is written to disk and solved again from
//! scratch by the engine: realizable and not vacuous. The written file is the original byte
//! for byte, plus the added lines. At least half the environment-blamed files get fixed;
//! `baby_network.slugsin` and `unrealizable_waiter.txt` each by one `GF` literal.
//!
//! The files whose revision takes minutes (`SLOW`) run with
//! `cargo test --release --test revision_slugs -- --ignored`.

mod external;

use specmend::check::check_source;
use specmend::diagnosis::Blame;
use specmend::revision::{Cause, RevisionKind};
use specmend::session::{Limits, Session};
use std::path::{Path, PathBuf};

/// Rounds of Algorithm 1 at most, as `revise`'s default.
const MAX_ROUNDS: usize = 10;

/// Corpus files whose revision takes minutes here (release build, 2 cores), or whose solve
/// alone does.
const SLOW: &[&str] = &[
    "generated/cinderella_stepmother_n6c1_14_by_5.structuredslugs",
    "generated/cinderella_stepmother_n6c2_13_by_6.structuredslugs",
    "generated/factory_assembly_5x3_1_5errors.structuredslugs",
    "generated/factory_assembly_5x4_1_0errors.structuredslugs",
    "generated/factory_assembly_5x6_2_0errors.structuredslugs",
    "generated/moving_obstacle_16x16_4glitches.structuredslugs",
    "generated/moving_obstacle_24x24_8glitches.structuredslugs",
    "generated/moving_obstacle_32x32_12glitches.structuredslugs",
];

/// The corpus files slugs calls unrealizable.
fn unrealizable_corpus() -> Vec<String> {
    let table = std::fs::read_to_string(external::path("slugs").join("verdicts.tsv"))
        .expect("verdicts.tsv");
    table
        .lines()
        .skip(1)
        .filter_map(|line| {
            let cols: Vec<&str> = line.split('\t').collect();
            (cols.get(1) == Some(&"unrealizable")).then(|| cols[0].to_string())
        })
        .collect()
}

/// How revising one file ended.
#[derive(Debug)]
struct Revised {
    blame: Blame,
    fixed: bool,
    rounds: usize,
    /// The formulas added, as written.
    added: Vec<(RevisionKind, String)>,
}

/// The session loop of `revise --yes` on `file`; a claimed fix is confirmed from disk.
fn revise(file: &str) -> Revised {
    let path = external::path("slugs").join(file);
    let source = std::fs::read_to_string(&path).unwrap();
    let mut s = Session::open(
        source.clone(),
        path.clone(),
        Limits::default(),
        &mut |_, _| {},
    )
    .unwrap_or_else(|e| panic!("{file}: {e}"));
    let mut blame = None;
    for _ in 0..MAX_ROUNDS {
        let round = s.round(&|_| {}).unwrap_or_else(|e| panic!("{file}: {e}"));
        if round.report.realizable {
            break;
        }
        if blame.is_none() {
            blame = Some(match round.diagnosis.as_ref().and_then(|d| d.blame) {
                Some(Blame::Robot) => Blame::Robot,
                _ => Blame::Environment,
            });
        }
        if round.proposals.is_empty() {
            break;
        }
        for p in &round.proposals {
            assert_eq!(p.cause, Cause::Mined, "{file}: {p:?}");
            s.accept(p);
        }
    }
    let solved = s.solve().unwrap();
    let fixed = solved.report.realizable && !solved.report.vacuous;
    let text = s.revised_text().unwrap();
    if fixed {
        confirm(file, &path, &source, &text);
    }
    Revised {
        blame: blame.unwrap_or(Blame::Environment),
        fixed,
        rounds: s.rounds(),
        added: s
            .accepted_revisions()
            .into_iter()
            .map(|r| (r.kind, r.formula))
            .collect(),
    }
}

/// The revised text, written beside a copy of the file's name (same extension, so the same
/// reader) and solved from disk, is realizable and not vacuous; and it is the original with
/// lines added, every original line kept in order.
fn confirm(file: &str, path: &Path, source: &str, text: &str) {
    let dir = std::env::temp_dir().join(format!("specmend-revise-slugs-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out: PathBuf = dir.join(path.file_name().unwrap());
    std::fs::write(&out, text).unwrap();
    let read = std::fs::read_to_string(&out).unwrap();
    let report = check_source(&read, &out).unwrap_or_else(|e| panic!("{file}: {e}\n{text}"));
    assert!(
        report.realizable && !report.vacuous,
        "{file}: the revised file is {report:?}\n{text}"
    );
    let mut original = source.split('\n').peekable();
    for line in text.split('\n') {
        if original.peek() == Some(&line) {
            original.next();
        }
    }
    assert!(
        original.peek().is_none(),
        "{file}: an original line is missing from the revised file\n{text}"
    );
    let _ = std::fs::remove_file(&out);
}

fn run(files: &[String]) -> Vec<(String, Revised)> {
    let mut out = Vec::new();
    for file in files {
        let started = std::time::Instant::now();
        let r = revise(file);
        println!(
            "{file}\tblame {:?}\trounds {}\tfixed {}\t{:.1} s\t{:?}",
            r.blame,
            r.rounds,
            r.fixed,
            started.elapsed().as_secs_f64(),
            r.added
        );
        out.push((file.clone(), r));
    }
    out
}

#[test]
fn at_least_half_of_the_environment_blamed_corpus_files_are_fixed() {
    if external::absent("slugs") {
        return;
    }
    let files: Vec<String> = unrealizable_corpus()
        .into_iter()
        .filter(|f| !SLOW.contains(&f.as_str()))
        .collect();
    assert!(files.len() >= 10, "{files:?}");
    let results = run(&files);
    let blamed: Vec<&(String, Revised)> = results
        .iter()
        .filter(|(_, r)| r.blame == Blame::Environment)
        .collect();
    let fixed = blamed.iter().filter(|(_, r)| r.fixed).count();
    println!("fixed {fixed} of {} environment-blamed files", blamed.len());
    assert!(blamed.len() >= 8, "{results:?}");
    assert!(2 * fixed >= blamed.len(), "{results:?}");
    // A robot-blamed file gets no environment revision.
    for (file, r) in &results {
        if r.blame == Blame::Robot {
            assert!(r.added.is_empty(), "{file}: {r:?}");
        }
    }
    // Two files whose mined revision is known in advance: one recurring input literal each.
    for name in [
        "examples/baby_network.slugsin",
        "examples/unrealizable_waiter.txt",
    ] {
        let (_, r) = results
            .iter()
            .find(|(f, _)| f == name)
            .expect("in the corpus");
        assert!(r.fixed, "{name}: {r:?}");
        assert_eq!(r.added.len(), 1, "{name}: {r:?}");
        let (kind, formula) = &r.added[0];
        assert_eq!(*kind, RevisionKind::EnvLiveness, "{name}");
        let literal = formula.trim_start_matches("! ");
        assert!(
            literal.ends_with('\'') && !literal.contains(' '),
            "{name}: `{formula}` is not a literal"
        );
    }
}

#[test]
#[ignore = "minutes: run with --release -- --ignored"]
fn the_slow_corpus_files_too() {
    if external::absent("slugs") {
        return;
    }
    let files: Vec<String> = unrealizable_corpus()
        .into_iter()
        .filter(|f| SLOW.contains(&f.as_str()))
        .collect();
    // Each fix is confirmed from disk inside `revise`; here the figures are printed.
    let results = run(&files);
    let fixed = results.iter().filter(|(_, r)| r.fixed).count();
    println!("fixed {fixed} of {} slow files", results.len());
}
