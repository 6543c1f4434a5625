//! `cargo bench --bench corpus`: `specmend check` on slugs' generated benchmark files
//! (the external corpus's `slugs/generated/`, `$SPECMEND_CORPUS`), parsing included, in a release build.
//!
//! Filter by name as divan does, e.g. `cargo bench --bench corpus -- moving_obstacle_16`.
//! Files slugs needs over 30 s for are skipped unless `SPECMEND_BENCH_ALL=1`.
//! `benches/corpus_table.sh` produces the closing-note table (median seconds, peak memory).

use std::path::PathBuf;

fn main() {
    divan::main();
}

/// Generated files with slugs' time, from `verdicts.tsv`.
fn files() -> Vec<(String, f64)> {
    // The corpus is not part of the project: `SPECMEND_CORPUS` names the folder holding
    // `slugs/`, by default `../shared/corpus` beside the project (as `tests/external/mod.rs`).
    let root = std::env::var_os("SPECMEND_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/corpus"))
        .join("slugs");
    let table = std::fs::read_to_string(root.join("verdicts.tsv")).unwrap_or_default();
    let all = std::env::var("SPECMEND_BENCH_ALL").is_ok();
    table
        .lines()
        .skip(1)
        .filter_map(|line| {
            let cols: Vec<&str> = line.split('\t').collect();
            let file = cols.first()?;
            let seconds: f64 = cols.get(2)?.trim_start_matches('>').parse().ok()?;
            (file.starts_with("generated/") && (all || seconds <= 30.0))
                .then(|| (root.join(file).display().to_string(), seconds))
        })
        .collect()
}

#[divan::bench(args = bench_names(), sample_count = 3, sample_size = 1)]
fn check(file: &str) -> bool {
    let path = PathBuf::from(file);
    specmend::check::check_file(&path)
        .map(|r| r.realizable)
        .unwrap_or(false)
}

fn bench_names() -> Vec<&'static str> {
    files()
        .into_iter()
        .map(|(f, _)| &*Box::leak(f.into_boxed_str()))
        .collect()
}
