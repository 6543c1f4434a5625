//! `specmend why FILE [--json] [--all]`: who is to blame and the minimal lines at fault.

use crate::check::DEFAULT_NODE_BUDGET;
use crate::diagnosis::{self, Diagnosis, Options, Verdict};
use crate::game::SymbolicGame;
use std::path::PathBuf;
use std::time::Instant;

#[derive(clap::Args, Debug)]
pub struct WhyArgs {
    /// A task (`.toml`) or a slugs file; the embedded paper example when omitted.
    pub file: Option<PathBuf>,
    /// Print the diagnosis as JSON on stdout (the stable contract of the README).
    #[arg(long)]
    pub json: bool,
    /// List every minimal conflicting set of lines, not only one (up to `--bound`).
    #[arg(long)]
    pub all: bool,
    /// Also run slugs' analyses: which assumptions are needed at all (realizable tasks), and
    /// the realizability of the sixteen combinations of the four parts.
    #[arg(long)]
    pub analyze: bool,
    /// Most cores `--all` lists.
    #[arg(long, default_value_t = 20)]
    pub bound: usize,
    /// Largest BDD (in nodes) any step may build before giving up with an error.
    #[arg(long, default_value_t = DEFAULT_NODE_BUDGET)]
    pub node_budget: usize,
    /// The robot's abstraction for a `.slugsin` file in the paper's motion format.
    #[arg(long, value_name = "BDD")]
    pub abstraction: Option<PathBuf>,
    #[command(flatten)]
    pub reading: super::Reading,
}

pub fn run(args: &WhyArgs) -> i32 {
    let started = Instant::now();
    let result = super::check::load(
        args.file.as_ref(),
        args.abstraction.as_deref(),
        args.reading.sys_init,
    )
    .and_then(|(name, loaded)| {
        let game = SymbolicGame::new(&loaded.game, args.node_budget)?;
        let options = Options {
            all: args.all,
            bound: args.bound,
            analyses: args.analyze,
        };
        Ok((name, diagnosis::diagnose(&loaded, &game, options)?))
    });
    match result {
        Ok((name, d)) => {
            if args.json {
                let mut value = serde_json::to_value(&d).unwrap_or_default();
                if let Some(map) = value.as_object_mut() {
                    map.insert("file".into(), name.into());
                    map.insert(
                        "time_ms".into(),
                        (started.elapsed().as_secs_f64() * 1000.0).into(),
                    );
                }
                outln!(
                    "{}",
                    serde_json::to_string_pretty(&value).unwrap_or_default()
                );
            } else {
                out!(
                    "{}",
                    render(&name, &d, Some(started.elapsed().as_secs_f64()))
                );
            }
            i32::from(!d.realizable)
        }
        Err(e) => {
            eprintln!("{e}");
            2
        }
    }
}

/// The human-readable diagnosis: the library's headline and sentences, then each core's
/// lines in a table with their labels ([`diagnosis::words`]).
/// `seconds`: the whole run's time, printed with the number of solves.
pub fn render(name: &str, d: &Diagnosis, seconds: Option<f64>) -> String {
    let mut out = format!("{name}: {}\n", d.headline);
    for sentence in d.sentences.iter().chain(&d.deletions) {
        out.push_str(&format!("  {sentence}\n"));
    }
    let cores: Vec<&Vec<diagnosis::CoreLine>> = match &d.cores {
        Some(all) => all.iter().collect(),
        None if d.verdict != Verdict::Realizable => vec![&d.core],
        None => Vec::new(),
    };
    for (k, core) in cores.iter().enumerate() {
        out.push_str(&format!(
            "{}:\n",
            diagnosis::words::core_title(k + 1, cores.len(), core.len())
        ));
        out.push_str(&table(core, d.verdict));
    }
    if !d.together_core.is_empty() {
        out.push_str(&format!(
            "{}:\n",
            diagnosis::words::together_title(d.together_core.len())
        ));
        out.push_str(&table(&d.together_core, d.verdict));
    }
    if let Some(a) = &d.analyses {
        out.push_str("analyses:\n");
        for sentence in &a.sentences {
            out.push_str(&format!("  {sentence}\n"));
        }
        out.push_str("  env safety  env liveness  sys safety  sys liveness  realizable\n");
        let mark = |on: bool| if on { "+" } else { "-" };
        for row in &a.interaction {
            out.push_str(&format!(
                "  {:^10}  {:^12}  {:^10}  {:^12}  {}\n",
                mark(row.env_safety),
                mark(row.env_liveness),
                mark(row.sys_safety),
                mark(row.sys_liveness),
                if row.realizable { "yes" } else { "no" }
            ));
        }
    }
    if d.cores_complete == Some(false) {
        out.push_str("  (more cores exist: raise --bound to list them)\n");
    }
    if let Some(seconds) = seconds {
        out.push_str(&format!("  {} solves in {seconds:.2} s\n", d.solves));
    }
    out
}

/// A core's lines, one a row: line number, place, role, what the core and the file become
/// without it, the formula. Columns as wide as their widest entry.
fn table(core: &[diagnosis::CoreLine], verdict: Verdict) -> String {
    let rows: Vec<[String; 5]> = core
        .iter()
        .map(|l| {
            [
                format!("line {:>4}", l.line),
                l.place(),
                l.role_label().to_string(),
                l.core_label().to_string(),
                l.file_label(verdict).to_string(),
            ]
        })
        .collect();
    let widths: Vec<usize> = (0..5)
        .map(|c| rows.iter().map(|r| r[c].chars().count()).max().unwrap_or(0))
        .collect();
    let mut out = String::new();
    for (row, line) in rows.iter().zip(core) {
        out.push(' ');
        for (cell, width) in row.iter().zip(&widths) {
            if *width > 0 {
                let pad = width - cell.chars().count();
                out.push_str(&format!(" {cell}{}", " ".repeat(pad + 1)));
            }
        }
        out.push_str(&format!(" {}", line.formula));
        out.push('\n');
    }
    out
}
