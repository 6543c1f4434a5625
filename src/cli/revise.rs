//! `specmend revise FILE`: the paper's Algorithm 1 with the user in the loop. Each round
//! checks the task; when it is unrealizable, extracts the counterstrategy, proposes deadlock
//! revisions (or, without deadlocks, a livelock revision), asks about each proposal exactly
//! as the paper's Section 7 shows, and re-synthesizes with the accepted ones.

use crate::check::{self, DEFAULT_NODE_BUDGET};
use crate::revision::{Cause, Proposal, Revision, apply, propose, zone};
use serde_json::{Value, json};
use std::io::{BufRead, IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(clap::Args, Debug)]
pub struct ReviseArgs {
    /// The task to revise (`.toml`); the embedded paper example when omitted.
    pub file: Option<PathBuf>,
    /// Accept every proposed revision without asking.
    #[arg(long)]
    pub yes: bool,
    /// Print every round as JSON on stdout (implies no prompts: use with --yes).
    #[arg(long)]
    pub json: bool,
    /// Write the revised spec here (the input file is never touched without --in-place).
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Write the revised spec back into FILE, keeping its comments and layout; refuses if
    /// FILE changed on disk since it was read.
    #[arg(long, conflicts_with = "output")]
    pub in_place: bool,
    /// Give up after this many rounds of Algorithm 1.
    #[arg(long, default_value_t = 10)]
    pub max_rounds: usize,
    #[arg(long, default_value_t = DEFAULT_NODE_BUDGET)]
    pub node_budget: usize,
    #[arg(long, default_value_t = 200_000)]
    pub state_budget: usize,
}

/// How a question is answered.
enum Answers {
    All,
    Ask,
}

/// Exit 0 when the loop ends realizable, 1 when it does not, 2 on error.
pub fn run(args: &ReviseArgs) -> i32 {
    let answers = if args.yes {
        Answers::All
    } else if std::io::stdin().is_terminal() && !args.json {
        Answers::Ask
    } else {
        eprintln!(
            "specmend revise asks before adding each revision, but there is no terminal to ask on; pass --yes to accept every revision"
        );
        return 2;
    };
    match revise(args, &answers) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("{e}");
            2
        }
    }
}

fn revise(args: &ReviseArgs, answers: &Answers) -> Result<i32, crate::Error> {
    let (original, path, name) = super::source_of(args.file.as_ref())?;
    let mut text = original.clone();
    let mut rounds: Vec<Value> = Vec::new();
    let mut previous_commit: Vec<u32> = Vec::new();
    let mut realizable = false;
    let mut vacuous = false;
    let say = |line: &str| {
        if !args.json {
            println!("{line}");
        }
    };
    for round in 1..=args.max_rounds {
        let started = Instant::now();
        let loaded = check::load_with_progress(&text, &path, &mut super::progress_bar())?;
        let continuous = loaded
            .task
            .as_ref()
            .is_some_and(|(_, l)| matches!(l.geometry, crate::compile::Geometry::Continuous(_)));
        let (report, symbolic, solution) = check::solved(&loaded.game, args.node_budget)?;
        if report.realizable {
            realizable = true;
            vacuous = report.vacuous;
            rounds.push(
                json!({"round": round, "realizable": true, "vacuous": report.vacuous,
                "check_ms": report.time_ms}),
            );
            break;
        }
        let mut why_none =
            "No revisions found: specmend cannot make this task realizable by revising it.";
        let (proposals, committed, mut record) = if continuous {
            // The explicit counterstrategy of a continuous abstraction has millions of
            // states: the deadlock region is read symbolically instead.
            let (proposals, stats) =
                zone::zone_proposals(&text, &loaded, &symbolic, &solution.win)?;
            if stats.input_zones == 0 {
                why_none = crate::revision::zone::LIVELOCK_ONLY;
            }
            let record = json!({
                "round": round,
                "realizable": false,
                "deadlock_positions": stats.deadlock_positions,
                "committed_positions": stats.committed_positions,
                "input_zones": stats.input_zones,
                "check_ms": report.time_ms,
            });
            (proposals, Vec::new(), record)
        } else {
            drop((symbolic, solution));
            let cs = check::counterstrategy(&loaded, args.node_budget, args.state_budget)?;
            let deadlocks = propose::deadlock_proposals(&text, &loaded, &cs)?;
            let committed = propose::committed_cells(&loaded, &cs);
            let proposals: Vec<Proposal> = if deadlocks.is_empty() {
                propose::livelock_proposal(&text, &loaded, &cs, &previous_commit)?
                    .into_iter()
                    .collect()
            } else {
                deadlocks
            };
            let record = json!({
                "round": round,
                "realizable": false,
                "counterstrategy_states": cs.states.len(),
                "deadlock_states": cs.states.iter().filter(|s| s.deadlock).count(),
                "check_ms": report.time_ms,
            });
            (proposals, committed, record)
        };
        if proposals.is_empty() {
            say(why_none);
            record["proposals"] = json!([]);
            rounds.push(record);
            break;
        }
        say(match proposals[0].cause {
            Cause::Deadlock => "Deadlock revisions found.",
            Cause::Livelock => "Livelock revisions found.",
        });
        let mut accepted: Vec<Revision> = Vec::new();
        let mut shown = Vec::new();
        for p in &proposals {
            say(&p.explanation);
            if !args.json {
                for r in &p.revisions {
                    match r.kind {
                        // The robot's own guarantee, in its own words.
                        crate::revision::RevisionKind::SysSafety => println!(
                            "    {:<15} {:<34} {}",
                            section_name(r),
                            r.formula,
                            r.comment.lines().next().unwrap_or_default()
                        ),
                        _ => println!("    {:<15} {}", section_name(r), r.formula),
                    }
                }
            }
            let yes = match answers {
                Answers::All => true,
                Answers::Ask => ask("Accept? (y/n)")?,
            };
            if yes {
                accepted.extend(p.revisions.iter().cloned());
                if p.cause == Cause::Deadlock {
                    previous_commit.extend(committed.iter().copied());
                }
            }
            let mut v = serde_json::to_value(p).unwrap_or_default();
            v["accepted"] = Value::Bool(yes);
            shown.push(v);
        }
        record["proposals"] = Value::Array(shown);
        record["round_ms"] = json!(started.elapsed().as_secs_f64() * 1000.0);
        rounds.push(record);
        if accepted.is_empty() {
            say("No revision accepted: the specification stays unrealizable.");
            break;
        }
        text = apply::with_revisions(&text, &accepted)?;
    }
    if realizable {
        say(if vacuous {
            "The specification is now realizable, but VACUOUSLY: the robot can make the environment break its assumptions."
        } else {
            "The specification is now realizable."
        });
    } else if rounds.len() >= args.max_rounds {
        say(&format!(
            "Gave up after {} rounds: the specification is still unrealizable.",
            args.max_rounds
        ));
    }
    let written = write_out(args, &original, &text)?;
    if let Some(out) = &written {
        say(&format!(
            "Revised specification written to {}.",
            out.display()
        ));
    }
    if args.json {
        let doc = json!({
            "file": name,
            "realizable": realizable,
            "vacuous": vacuous,
            "rounds": rounds,
            "written": written.map(|p| p.display().to_string()),
        });
        println!("{}", serde_json::to_string_pretty(&doc).unwrap_or_default());
    }
    Ok(i32::from(!realizable))
}

fn section_name(r: &Revision) -> String {
    let (table, key) = r.kind.section();
    format!("[{table}] {key}")
}

/// Prints the question and reads `y`/`n` from the terminal.
fn ask(question: &str) -> Result<bool, crate::Error> {
    let stdin = std::io::stdin();
    loop {
        println!("{question}");
        let _ = std::io::stdout().flush();
        let mut line = String::new();
        let n = stdin
            .lock()
            .read_line(&mut line)
            .map_err(|source| crate::Error::Io {
                path: "<stdin>".into(),
                source,
            })?;
        if n == 0 {
            return Ok(false);
        }
        match line.trim() {
            "y" | "Y" | "yes" => return Ok(true),
            "n" | "N" | "no" => return Ok(false),
            _ => {}
        }
    }
}

/// Writes the revised text to `-o OUT` or, with `--in-place`, back to the input file if it
/// did not change on disk meanwhile.
fn write_out(
    args: &ReviseArgs,
    original: &str,
    text: &str,
) -> Result<Option<PathBuf>, crate::Error> {
    let io = |path: &Path| {
        let path = path.display().to_string();
        move |source| crate::Error::Io { path, source }
    };
    if let Some(out) = &args.output {
        std::fs::write(out, text).map_err(io(out))?;
        return Ok(Some(out.clone()));
    }
    if args.in_place {
        let Some(file) = &args.file else {
            return Err(crate::Error::Io {
                path: "<embedded>".into(),
                source: std::io::Error::other(
                    "--in-place needs a FILE (the embedded example cannot be written)",
                ),
            });
        };
        let now = std::fs::read_to_string(file).map_err(io(file))?;
        if now != original {
            return Err(crate::Error::Io {
                path: file.display().to_string(),
                source: std::io::Error::other(
                    "the file changed on disk since specmend read it; not overwriting it (run revise again)",
                ),
            });
        }
        if text != original {
            std::fs::write(file, text).map_err(io(file))?;
        }
        return Ok(Some(file.clone()));
    }
    Ok(None)
}
