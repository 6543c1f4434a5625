//! slugs' own verdicts on its corpus (`verdicts.tsv` of the external corpus, found by
//! `tests/external/mod.rs`): every known verdict must agree. Files whose verdict slugs did not
//! find (`unknown`) are solved by the benchmark (`benches/corpus_table.sh`), not here. The
//! sample of the corpus in `tests/corpus-sample/slugs/` (with its own lines of slugs'
//! `verdicts.tsv`) is checked always, the full corpus when it is present.
//!
//! The files specmend needs over 20 s for (release build, this 2-core machine) are in
//! [`SLOW`] and run with `cargo test --release --test corpus -- --ignored`, so the default
//! suite stays within CI's time; the benchmark table covers them too.

mod external;

use std::path::{Path, PathBuf};

fn corpus() -> PathBuf {
    external::path("slugs")
}

/// `(file, expected realizable, slugs seconds)` for every known verdict of the corpus (or
/// sample) at `root`.
fn known(root: &Path) -> Vec<(String, bool, f64)> {
    let table = std::fs::read_to_string(root.join("verdicts.tsv")).expect("verdicts.tsv");
    table
        .lines()
        .skip(1)
        .filter_map(|line| {
            let cols: Vec<&str> = line.split('\t').collect();
            let expected = match cols[1] {
                "realizable" => true,
                "unrealizable" => false,
                _ => return None,
            };
            Some((
                cols[0].to_string(),
                expected,
                cols[2].parse().unwrap_or(f64::MAX),
            ))
        })
        .collect()
}

/// Known-verdict files that take specmend over 20 s in a release build. (The moving
/// obstacles up to 48×48 and cinderella n6c1_14 left the list when `check` began to reorder
/// between passes: 0.2–3 s now, so slugs' verdicts check the reordering on every run.)
const SLOW: &[&str] = &[
    "examples/EvasionOnGrid/basicEvasion.structuredslugs",
    "generated/factory_assembly_5x6_2_0errors.structuredslugs",
];

/// Checks every known verdict of the corpus at `root` that `filter` keeps; returns how many.
fn agree_in(root: &Path, filter: impl Fn(&str, f64) -> bool) -> usize {
    let mut checked = 0;
    let mut wrong = Vec::new();
    for (file, expected, seconds) in known(root) {
        if !filter(&file, seconds) {
            continue;
        }
        let report = specmend::check::check_file(&root.join(&file))
            .unwrap_or_else(|e| panic!("{file}: {e}"));
        checked += 1;
        if report.realizable != expected {
            wrong.push(format!(
                "{file}: slugs says realizable={expected}, specmend says {}",
                report.realizable
            ));
        }
    }
    assert!(checked > 0, "no corpus file was checked");
    assert!(wrong.is_empty(), "verdicts disagree:\n{}", wrong.join("\n"));
    checked
}

fn agree(filter: impl Fn(&str, f64) -> bool) {
    agree_in(&corpus(), filter);
}

/// The sample's six verdicts, against slugs' own (its `verdicts.tsv` lines), in every clone.
#[test]
fn verdicts_agree_on_the_sample() {
    let checked = agree_in(&external::sample("slugs"), |_, _| true);
    assert_eq!(checked, 6, "the sample lists six verdicts");
}

#[test]
fn verdicts_agree_on_files_slugs_solves_within_a_second() {
    if external::absent("slugs") {
        return;
    }
    agree(|file, s| s <= 1.0 && !SLOW.contains(&file));
}

#[test]
fn verdicts_agree_on_the_larger_files() {
    if external::absent("slugs") {
        return;
    }
    agree(|file, s| s > 1.0 && !SLOW.contains(&file));
}

#[test]
#[ignore = "minutes: run with --release --ignored"]
fn verdicts_agree_on_the_slow_files() {
    if external::absent("slugs") {
        return;
    }
    agree(|file, _| SLOW.contains(&file));
}
