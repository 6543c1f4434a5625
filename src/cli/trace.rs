//! `specmend trace FILE [--json]`: one counterstrategy execution, step by step.

use crate::check::DEFAULT_NODE_BUDGET;
use crate::session::{DEFAULT_STATE_BUDGET, Limits, Session};
use crate::strategy::counter::CounterError;
use crate::strategy::trace::{Ending, Trace};
use crate::strategy::words;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct TraceArgs {
    /// A task (`.toml`) or slugs file; the embedded paper example when omitted.
    pub file: Option<PathBuf>,
    /// Print the trace as JSON.
    #[arg(long)]
    pub json: bool,
    #[arg(long, default_value_t = DEFAULT_NODE_BUDGET)]
    pub node_budget: usize,
    /// Largest counterstrategy (in states) to build.
    #[arg(long, default_value_t = DEFAULT_STATE_BUDGET)]
    pub state_budget: usize,
    #[command(flatten)]
    pub reading: super::Reading,
}

/// Exit 0 when realizable (nothing to trace), 1 with a trace or when no position satisfies
/// the init sections (unrealizable, but no play to show), 2 on error. `--json` prints one
/// object in every case (docs/trace.schema.json).
pub fn run(args: &TraceArgs) -> i32 {
    let outcome =
        super::source_of(args.file.as_ref()).and_then(|(source, path, name)| {
            match trace(args, source, path) {
                Ok(Some(t)) => Ok((name, Outcome::Trace(t))),
                Ok(None) => Ok((name, Outcome::Realizable)),
                Err(crate::Error::Counter(CounterError::NoInitialPositions)) => {
                    Ok((name, Outcome::NoStart))
                }
                Err(e) => Err(e),
            }
        });
    let (name, outcome) = match outcome {
        Ok(found) => found,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    if args.json {
        let (verdict, trace) = match &outcome {
            Outcome::Realizable => ("realizable", None),
            Outcome::NoStart => ("no_initial_position", None),
            Outcome::Trace(t) => ("unrealizable", Some(t)),
        };
        let mut value = serde_json::json!({
            "steps": [],
            "ending": null,
            "explored": false,
        });
        if let Some(t) = trace {
            value = serde_json::to_value(t).unwrap_or_default();
        }
        if let Some(map) = value.as_object_mut() {
            map.insert("verdict".into(), verdict.into());
            map.insert("file".into(), name.into());
        }
        outln!(
            "{}",
            serde_json::to_string_pretty(&value).unwrap_or_default()
        );
    } else {
        match &outcome {
            Outcome::Realizable => {
                outln!("{name}: realizable: the environment has no winning play to show");
            }
            Outcome::NoStart => outln!(
                "{name}: unrealizable: {}",
                super::check::no_start_sentence(&name)
            ),
            Outcome::Trace(t) => out!("{}", render(&name, t)),
        }
    }
    i32::from(!matches!(outcome, Outcome::Realizable))
}

/// What `trace` found.
enum Outcome {
    Realizable,
    /// Unrealizable without a start: no play to show.
    NoStart,
    Trace(Trace),
}

fn trace(args: &TraceArgs, source: String, path: PathBuf) -> Result<Option<Trace>, crate::Error> {
    let limits = Limits::new(args.node_budget, args.state_budget);
    let mut session = Session::open_as(source, path, limits, args.reading.rule(), &mut |_, _| {})?;
    session.trace()
}

/// The trace as a table, then how it ends.
pub fn render(name: &str, t: &Trace) -> String {
    let mut out = format!("{name}: unrealizable; the environment wins this execution:\n");
    let rows: Vec<[String; 5]> = t
        .steps
        .iter()
        .map(|s| {
            [
                s.cell.clone(),
                words::regions_label(&s.regions),
                s.command.clone().unwrap_or_else(|| "-".into()),
                words::inputs_label(&s.inputs),
                words::inputs_label(&s.next_inputs),
            ]
        })
        .collect();
    let headers = ["cell", "regions", "moved by", "inputs", "env sets next"];
    // Columns as wide as their widest entry (continuous cells and commands are long).
    let widths: Vec<usize> = (0..headers.len())
        .map(|c| {
            rows.iter()
                .map(|r| r[c].chars().count())
                .chain([headers[c].len()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let cells = |values: [&str; 5]| -> String {
        values
            .iter()
            .zip(&widths)
            .map(|(v, &w)| format!("{v:<w$}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    out.push_str(&format!("  {:>4}  {} keeps from\n", "step", cells(headers)));
    for (k, (s, row)) in t.steps.iter().zip(&rows).enumerate() {
        let marker = match &t.ending {
            Ending::Livelock { cycle_start, .. } if *cycle_start == k => "↻",
            _ => " ",
        };
        let [a, b, c, d, e] = row;
        out.push_str(&format!(
            "{marker} {:>4}  {} GF {}\n",
            k,
            cells([a, b, c, d, e]),
            s.blocking
        ));
    }
    match &t.ending {
        Ending::Deadlock { broken } => {
            let last = t.steps.len().saturating_sub(1);
            out.push_str(&format!(
                "deadlock at step {last}: {}\n",
                words::deadlock_sentence(t)
            ));
            for line in words::broken_moves(broken) {
                out.push_str(&format!("  {line}\n"));
            }
        }
        Ending::Livelock {
            cycle_start,
            blocked_goal,
        } => {
            let last = t.steps.len().saturating_sub(1);
            out.push_str(&format!(
                "livelock: step {last} returns to step {cycle_start} (↻); {}\n",
                words::livelock_sentence(*cycle_start, blocked_goal)
            ));
        }
    }
    if t.explored {
        out.push_str(
            "(the counterstrategy is too large to list; this execution was explored on demand, from the initial position nearest the environment's target)\n",
        );
    }
    out
}
