//! `specmend simulate FILE [--steps N] [--seed S] [--inputs SCRIPT] [--start X,Y,...]
//! [--csv OUT.csv [--csv-every-step]] [--svg OUT.svg] [--json]`.
//!
//! Exit codes: 0 every check held, 1 unrealizable, 2 error, 3 a violation (printed on stderr).

use crate::check::{self, DEFAULT_NODE_BUDGET};
use crate::simulate::csv::CsvWriter;
use crate::simulate::inputs::Script;
use crate::simulate::svg::{self, Trace};
use crate::simulate::{self, Event, Options, Prepared, SimulateError, Summary, World};
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    /// A task with a continuous model (`model = "unicycle"` or `"double-integrator"`).
    pub file: PathBuf,
    /// Number of steps (samples after the start), each `tau` seconds long.
    #[arg(long, default_value_t = 200)]
    pub steps: usize,
    /// Seeds the start (when --start is absent) and the random environment.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// The environment's inputs instead of random ones: one line per sample, `[K:]
    /// name=value ...` with values 0/1/true/false; the first line is sample 0, names left
    /// out keep their value, samples after the last line hold it, `#` starts a comment.
    /// An input the environment may not set there is an error naming the line.
    #[arg(long, value_name = "SCRIPT")]
    pub inputs: Option<PathBuf>,
    /// The initial continuous state, e.g. `1.5,2.0,0.0` for the unicycle's x, y, theta
    /// (metres from the map's bottom-left corner, y up; radians). Its cell must be an
    /// initial position. By default: the centre of an initial position's cell, picked by the
    /// seed.
    #[arg(
        long,
        value_name = "X,Y,...",
        value_delimiter = ',',
        allow_hyphen_values = true
    )]
    pub start: Option<Vec<f64>>,
    /// Write the trajectory as CSV, one row per sample.
    #[arg(long, value_name = "OUT.csv")]
    pub csv: Option<PathBuf>,
    /// With --csv: also one row per 0.001 s integration step.
    #[arg(long, requires = "csv")]
    pub csv_every_step: bool,
    /// Draw the workspace and the trajectory as SVG (the paper's Figure 6).
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
    /// Let --csv and --svg replace existing files (never through a symbolic link).
    #[arg(long)]
    pub force: bool,
    /// Print the summary as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Largest BDD (in nodes) any step of the synthesis may build.
    #[arg(long, default_value_t = DEFAULT_NODE_BUDGET)]
    pub node_budget: usize,
}

pub fn run(args: &SimulateArgs) -> i32 {
    match simulate(args) {
        Ok(done) => {
            for v in &done.violations {
                eprintln!("{v}");
            }
            if args.json {
                let mut value = serde_json::to_value(&done.summary).unwrap_or_default();
                if let Some(map) = value.as_object_mut() {
                    map.insert("file".into(), done.name.clone().into());
                }
                outln!(
                    "{}",
                    serde_json::to_string_pretty(&value).unwrap_or_default()
                );
            } else {
                out!("{}", done.text);
            }
            if done.violations.is_empty() { 0 } else { 3 }
        }
        Err(e @ SimulateError::Unrealizable { .. }) => {
            eprintln!("{e}");
            1
        }
        Err(e) => {
            eprintln!("{e}");
            2
        }
    }
}

/// A finished run, rendered.
struct Done {
    name: String,
    summary: Summary,
    text: String,
    violations: Vec<String>,
}

fn io_error(path: &Path) -> impl Fn(std::io::Error) -> SimulateError + '_ {
    move |source| SimulateError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// Writes an output file atomically; an existing one only with `--force`.
fn save_output(path: &Path, text: &str, force: bool) -> Result<(), SimulateError> {
    let expect = if force {
        crate::save::Expect::Anything
    } else {
        crate::save::Expect::Absent
    };
    crate::save::save(path, text, expect).map_err(|e| SimulateError::Write {
        path: path.display().to_string(),
        reason: e.with_force_hint(),
    })
}

/// Refuses, before the simulation runs, outputs that would replace a file unasked.
fn outputs_are_free(args: &SimulateArgs) -> Result<(), SimulateError> {
    if args.force {
        return Ok(());
    }
    for path in args.csv.iter().chain(&args.svg) {
        if path.symlink_metadata().is_ok() {
            return Err(SimulateError::Write {
                path: path.display().to_string(),
                reason: crate::save::SaveError::Exists(path.clone()).with_force_hint(),
            });
        }
    }
    Ok(())
}

fn simulate(args: &SimulateArgs) -> Result<Done, SimulateError> {
    outputs_are_free(args)?;
    let source = check::read(&args.file)?;
    let limits =
        crate::session::Limits::new(args.node_budget, crate::session::DEFAULT_STATE_BUDGET);
    let session = Prepared::load(&source, &args.file, limits)?;
    // Read the script before the solve, so a typo fails fast.
    let script = match (&args.inputs, &session.written().task) {
        (Some(path), Some((task, _))) => {
            let text = check::read(path)?;
            let shown = path.display().to_string();
            Some(Script::parse(&text, &shown, &task.inputs)?)
        }
        _ => None,
    };
    let prepared = Prepared::solve(session)?;
    for w in &prepared.report.warnings {
        eprintln!("{w}");
    }
    if prepared.report.vacuous {
        eprintln!(
            "{}: note: realizable but vacuous: the robot can make the environment break its \
             assumptions",
            prepared.path
        );
    }
    let world = World::new(&prepared)?;
    let options = Options {
        steps: args.steps,
        seed: args.seed,
        start: args.start.clone(),
        script,
    };
    // The CSV is kept in memory and written whole at the end (one atomic write).
    let mut csv = match &args.csv {
        Some(path) => {
            Some(CsvWriter::new(&world, Vec::new(), args.csv_every_step).map_err(io_error(path))?)
        }
        None => None,
    };
    let mut trace = args.svg.as_ref().map(|_| Trace::new());
    let csv_path = args.csv.clone().unwrap_or_default();
    let summary = simulate::run(&world, &options, |event| {
        if let Some(c) = csv.as_mut() {
            match event {
                Event::Start(s) => c.start(s),
                Event::Step(s) => c.step(s),
            }
            .map_err(io_error(&csv_path))?;
        }
        if let Some(t) = trace.as_mut() {
            match event {
                Event::Start(s) => t.start(&world, s),
                Event::Step(s) => t.step(&world, s),
            }
        }
        Ok(())
    })?;
    if let Some(c) = csv {
        let bytes = c.finish().map_err(io_error(&csv_path))?;
        let text = String::from_utf8(bytes).unwrap_or_default();
        save_output(&csv_path, &text, args.force)?;
    }
    if let (Some(path), Some(t)) = (&args.svg, &trace) {
        save_output(path, &svg::render(&world, t), args.force)?;
    }
    let violations = summary
        .violations
        .iter()
        .map(|v| v.render(&world))
        .collect();
    let mut text = render(&world, &summary);
    if let Some(path) = &args.csv {
        let per = if args.csv_every_step {
            "sample and integration step"
        } else {
            "sample"
        };
        text.push_str(&format!("  csv: {} (one row per {per})\n", path.display()));
    }
    if let Some(path) = &args.svg {
        text.push_str(&format!("  svg: {}\n", path.display()));
    }
    Ok(Done {
        name: prepared.path.clone(),
        summary,
        text,
        violations,
    })
}

/// The human-readable summary.
fn render(world: &World<'_>, s: &Summary) -> String {
    let mut out = format!(
        "{}: simulated {} steps ({:.2} s) of the {} under its controller: τ = {} s, integrated \
         in steps of {} s\n",
        world.path,
        s.steps,
        s.steps as f64 * s.tau,
        s.model,
        s.tau,
        s.integration_step
    );
    out.push_str(&format!(
        "  start: {}, {}\n",
        world.state_label(&s.start_state),
        s.start
    ));
    out.push_str(&format!("  environment: {}\n", s.environment));
    out.push_str(&format!(
        "  checks: the abstraction's prediction at every sample; the workspace, obstacles and \
         {} sys safety formula(s) on the true positions at every integration step\n",
        s.safety_formulas
    ));
    out.push_str(&format!("  violations: {}\n", s.violations.len()));
    if s.goals.is_empty() {
        out.push_str("  goals: none ([sys] liveness is empty)\n");
    } else {
        out.push_str("  goals ([sys] liveness):\n");
        for g in &s.goals {
            out.push_str(&format!(
                "    `{}`: held at {} of {} steps on the true positions; reached by the \
                 controller {} time{}\n",
                g.formula,
                g.visits,
                s.steps,
                g.fulfilled,
                if g.fulfilled == 1 { "" } else { "s" }
            ));
        }
    }
    let goal = s
        .goals
        .get(s.last.rank)
        .map(|g| format!(", pursuing `{}`", g.formula))
        .unwrap_or_default();
    out.push_str(&format!(
        "  final: t = {:.3} s, state {}, cell {}, inputs {}{goal}\n",
        s.last.time,
        world.state_label(&s.last.state),
        s.last.cell,
        s.last.inputs
    ));
    if let Some(why) = &s.stopped {
        out.push_str(&format!("  stopped early: {why}\n"));
    }
    out
}
