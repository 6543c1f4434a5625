//! `specmend check FILE [--json] [--abstraction BDD]`.

use crate::check::{self, CheckReport, DEFAULT_NODE_BUDGET};
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct CheckArgs {
    /// A task (`.toml`) or a slugs file (`.structuredslugs`, `.slugsin`); the embedded paper
    /// example when omitted.
    pub file: Option<PathBuf>,
    /// Print the report as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Largest BDD (in nodes) any step may build before giving up with an error.
    #[arg(long, default_value_t = DEFAULT_NODE_BUDGET)]
    pub node_budget: usize,
    /// When realizable, write the explicit controller (states, labels, successors) as JSON.
    #[arg(long, value_name = "OUT")]
    pub controller: Option<PathBuf>,
    /// Let --controller replace an existing file (never through a symbolic link).
    #[arg(long, requires = "controller")]
    pub force: bool,
    /// Largest explicit controller (in states) `--controller` may build.
    #[arg(long, default_value_t = 1_000_000)]
    pub state_budget: usize,
    /// The robot's abstraction for a `.slugsin` file in the paper's motion format
    /// (`[MOTION STATE OUTPUT]` …): a DDDMP text BDD (Pessoa, SCOTS) over the current state,
    /// next command and next state bits, read as `slugs --nonDeterministicMotion` reads it.
    #[arg(long, value_name = "BDD")]
    pub abstraction: Option<PathBuf>,
    #[command(flatten)]
    pub reading: super::Reading,
}

/// `specmend` with no arguments: check the embedded paper example.
pub fn run_default() -> i32 {
    run(&CheckArgs {
        file: None,
        json: false,
        node_budget: DEFAULT_NODE_BUDGET,
        controller: None,
        force: false,
        state_budget: 1_000_000,
        abstraction: None,
        reading: super::Reading::default(),
    })
}

/// `specmend FILE` without a terminal: check FILE.
pub fn run_file(file: &std::path::Path) -> i32 {
    run(&CheckArgs {
        file: Some(file.to_path_buf()),
        json: false,
        node_budget: DEFAULT_NODE_BUDGET,
        controller: None,
        force: false,
        state_budget: 1_000_000,
        abstraction: None,
        reading: super::Reading::default(),
    })
}

pub fn run(args: &CheckArgs) -> i32 {
    match report(args) {
        Ok((name, report)) => {
            for w in &report.warnings {
                eprintln!("{w}");
            }
            if args.json {
                let mut value = serde_json::to_value(&report).unwrap_or_default();
                if let Some(map) = value.as_object_mut() {
                    map.insert("verdict".into(), verdict(&report).into());
                    map.insert("file".into(), name.into());
                }
                outln!(
                    "{}",
                    serde_json::to_string_pretty(&value).unwrap_or_default()
                );
            } else {
                out!("{}", render(&name, &report));
            }
            i32::from(!report.realizable)
        }
        Err(e) => {
            eprintln!("{e}");
            2
        }
    }
}

/// Reads, abstracts and solves `args.file`; the report's `time_ms` is the whole run's
/// (reading and abstraction included: a slow `near` or `ε` used to hide behind a solve of
/// milliseconds).
fn report(args: &CheckArgs) -> Result<(String, CheckReport), crate::Error> {
    let started = std::time::Instant::now();
    let (name, loaded) = load(
        args.file.as_ref(),
        args.abstraction.as_deref(),
        args.reading.sys_init,
    )?;
    let (mut report, controller) = match &args.controller {
        Some(_) => check::check_with_controller(&loaded, args.node_budget, args.state_budget)?,
        None => (check::check_game(&loaded.game, args.node_budget)?, None),
    };
    check::complete_report(&mut report, &loaded);
    report.time_ms = started.elapsed().as_secs_f64() * 1000.0;
    if let Some(out) = &args.controller {
        match controller {
            Some(doc) => {
                let text = serde_json::to_string_pretty(&doc).unwrap_or_default();
                let expect = if args.force {
                    crate::save::Expect::Anything
                } else {
                    crate::save::Expect::Absent
                };
                crate::save::save(out, &(text + "\n"), expect).map_err(|e| crate::Error::Io {
                    path: out.display().to_string(),
                    source: std::io::Error::other(e.with_force_hint()),
                })?;
            }
            None => eprintln!(
                "no controller written to {}: the specification is unrealizable",
                out.display()
            ),
        }
    }
    Ok((name, report))
}

/// The file argument (or the embedded example) read and abstracted, with the name it is
/// reported under; `abstraction` is `--abstraction`'s BDD for a motion `.slugsin` file,
/// `sys_init` the `--sys-init` rule.
///
/// # Errors
/// Reading, parsing, building the abstraction, and `--sys-init slugs` for a TOML task.
pub(super) fn load(
    file: Option<&PathBuf>,
    abstraction: Option<&Path>,
    sys_init: Option<super::SysInitArg>,
) -> Result<(String, check::Loaded), crate::Error> {
    let (source, path, name) = super::source_of(file)?;
    let loaded = match abstraction {
        None => check::load_with_progress(&source, &path, &mut super::progress_bar())?,
        Some(bdd) => with_abstraction(&source, &path, bdd)?,
    };
    let loaded = crate::load::with_sys_init(loaded, sys_init.map(Into::into), &path)?;
    Ok((name, loaded))
}

/// A motion `.slugsin` spec and its `--abstraction` BDD as a loaded game.
fn with_abstraction(source: &str, path: &Path, bdd: &Path) -> Result<check::Loaded, crate::Error> {
    if path.extension().and_then(|e| e.to_str()) != Some("slugsin") {
        let message = "--abstraction goes with a `.slugsin` file in the paper's motion format \
                       ([MOTION STATE OUTPUT], [MOTION CONTROLLER OUTPUT], [OTHER OUTPUT])";
        return Err(crate::slugs::SlugsError::of_file(path, message).into());
    }
    let text = check::read(bdd)?;
    let (game, warnings) =
        crate::slugs::parse_with_abstraction_and_warnings(source, path, &text, bdd)?;
    Ok(check::Loaded {
        game,
        warnings,
        task: None,
        abstraction_ms: None,
    })
}

/// The verdict in one word, as `--json`'s `verdict` (the values of `why --json`'s).
fn verdict(r: &CheckReport) -> &'static str {
    match (r.realizable, r.vacuous) {
        (true, false) => "realizable",
        (true, true) => "vacuous",
        (false, _) if no_start(r) => "no_initial_position",
        (false, _) => "unrealizable",
    }
}

/// Unrealizable because no position satisfies the init sections (the robot then has no
/// start to win from, whatever it does).
fn no_start(r: &CheckReport) -> bool {
    !r.realizable && r.initial_positions == 0.0
}

/// The sentence for a task whose init sections no position satisfies, with the command
/// that names the lines at fault (`trace` and `check` say the same).
pub(super) fn no_start_sentence(name: &str) -> String {
    format!(
        "no position satisfies [env] init and [sys] init together, so the robot has no start to win from; `{}` names the init lines that contradict each other",
        why_command(name)
    )
}

/// `specmend why FILE` for the file reported as `name`.
fn why_command(name: &str) -> String {
    match name.strip_suffix(" (embedded)") {
        Some(_) => "specmend why".to_string(),
        None => format!("specmend why {name}"),
    }
}

/// The human-readable report.
pub fn render(name: &str, r: &CheckReport) -> String {
    let verdict = match (r.realizable, r.vacuous) {
        (true, false) => "realizable".to_string(),
        (true, true) => {
            "realizable, but VACUOUSLY: the robot can make the environment break its assumptions"
                .to_string()
        }
        (false, _) if no_start(r) => format!("unrealizable: {}", no_start_sentence(name)),
        (false, _) => "unrealizable".to_string(),
    };
    let region = match r.winning_region_nodes {
        Some(nodes) => format!("winning region {nodes}"),
        None => "winning region not computed (no initial position was left)".to_string(),
    };
    let mut out = format!(
        "{name}: {verdict}\n  initial positions: {} ({} winning)\n  positions: {}\n  BDD nodes: {region}, largest relation {}\n",
        count(r.initial_positions),
        count(r.winning_initial),
        count(r.positions),
        r.relation_nodes,
    );
    if let Some(a) = &r.abstraction {
        out.push_str(&format!(
            "  abstraction ({}): {} cells, {} commands, {} transitions, δa {} BDD nodes, built in {:.1} ms\n",
            a.model,
            a.cells,
            a.commands,
            count(a.transitions),
            a.delta_nodes,
            a.build_ms
        ));
    }
    if let Some(paper) = r.paper_code_verdict {
        let theirs = if paper { "realizable" } else { "unrealizable" };
        out.push_str(&format!(
            "  the paper code's initial test (∀x ∃y,u. θe → θs ∧ Win) says: {theirs}{}\n",
            if paper != r.realizable {
                " (through a start cell outside [ENV_INIT], which satisfies its implication vacuously)"
            } else {
                ""
            }
        ));
    }
    for assumption in &r.assumptions {
        out.push_str(&format!("  assumption: {assumption}\n"));
    }
    out.push_str(&format!("  time: {:.1} ms\n", r.time_ms));
    if (!r.realizable && !no_start(r)) || r.vacuous {
        out.push_str(&format!(
            "  why: `{}` names who is to blame and the lines at fault\n",
            why_command(name)
        ));
    }
    out
}

fn count(x: f64) -> String {
    crate::game::count::display(x)
}
