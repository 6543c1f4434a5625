//! The command line: raw arguments (clap) → a subcommand of the library → an exit code.
//! Exit codes: 0 realizable, 1 unrealizable, 2 error (message on stderr).

/// `print!` for the CLI's reports: a closed or full standard output ends the run with a
/// message and an exit code ([`write_out`]), never a panic.
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::cli::write_out(format_args!($($arg)*))
    };
}

/// `println!` for the CLI's reports, as [`out!`].
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::cli::write_out(format_args!("{}\n", format_args!($($arg)*)))
    };
}

mod check;
mod export;
mod new;
mod revise;
mod simulate;
mod trace;
mod why;

use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// `--sys-init`: how a slugs file's `SYS_INIT` is read ([`crate::load::SysInitRule`]).
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub(crate) enum SysInitArg {
    /// slugs' default: for every input ENV_INIT allows, some output SYS_INIT allows must win.
    Slugs,
    /// slugs' --sysInitRoboticsSemantics, as LTLMoP runs slugs: every start ENV_INIT and
    /// SYS_INIT allow must win.
    Robotics,
}

/// The reading options of every subcommand that reads slugs files.
#[derive(clap::Args, Clone, Copy, Debug, Default)]
pub(crate) struct Reading {
    /// How a slugs file's SYS_INIT is read: `slugs` (slugs' default) or `robotics` (slugs'
    /// --sysInitRoboticsSemantics, as LTLMoP runs slugs). TOML tasks are read the robotics
    /// way.
    #[arg(long, value_enum, value_name = "RULE")]
    pub sys_init: Option<SysInitArg>,
}

impl Reading {
    /// The rule to read with (`None`: the format's own).
    pub fn rule(self) -> Option<crate::load::SysInitRule> {
        self.sys_init.map(Into::into)
    }
}

impl From<SysInitArg> for crate::load::SysInitRule {
    fn from(arg: SysInitArg) -> Self {
        match arg {
            SysInitArg::Slugs => crate::load::SysInitRule::Slugs,
            SysInitArg::Robotics => crate::load::SysInitRule::Robotics,
        }
    }
}

/// The embedded default task: the paper's Example 1.
pub const DEFAULT_SPEC: &str = include_str!("../specs/paper_example1.toml");
/// The name the embedded default is reported under.
pub const DEFAULT_SPEC_NAME: &str = "specs/paper_example1.toml (embedded)";

#[derive(Parser, Debug)]
#[command(
    name = "specmend",
    version,
    about = "Why a robot task cannot be guaranteed, and how to fix it."
)]
#[command(args_conflicts_with_subcommands = true)]
struct Args {
    #[command(subcommand)]
    command: Option<Command>,
    /// Open this task in the terminal UI (the embedded paper example when omitted).
    file: Option<PathBuf>,
    /// The UI's theme: dark, light, high-contrast, or a theme file.
    #[arg(long)]
    theme: Option<String>,
    /// The UI's largest BDD (in nodes) in any step of a synthesis; beyond it the step stops
    /// with a message instead of eating the machine's memory.
    #[arg(long, default_value_t = crate::check::DEFAULT_NODE_BUDGET)]
    node_budget: usize,
    /// The UI's largest counterstrategy (in states) extracted whole; beyond it, one execution
    /// is walked on demand.
    #[arg(long, default_value_t = crate::session::DEFAULT_STATE_BUDGET)]
    state_budget: usize,
    /// The memory cap, GiB (any subcommand, and the UI): past it the run stops with an error
    /// naming what it was building, instead of being killed. 0 for no cap.
    #[arg(long, global = true, value_name = "GIB", default_value_t = crate::memory::DEFAULT_CAP_GIB)]
    memory_cap: f64,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Decide whether a task (or slugs file) is realizable, and whether vacuously.
    Check(check::CheckArgs),
    /// Show how the environment wins: a counterstrategy execution to a deadlock or around a
    /// livelock, with the guarantee it breaks.
    Trace(trace::TraceArgs),
    /// Propose revisions that make an unrealizable task realizable (the paper's Algorithm 1),
    /// asking before adding each.
    Revise(revise::ReviseArgs),
    /// Run the controller of a continuous-model task in closed loop on its dynamics (the
    /// paper's Section 7), checking every step; CSV and SVG (Figure 6) output.
    Simulate(simulate::SimulateArgs),
    /// Say why a task is unrealizable (or vacuous): who is to blame (would a helping
    /// environment let the robot win?), a minimal set of conflicting lines, and what
    /// dropping each gives.
    Why(why::WhyArgs),
    /// Write a game for another tool: `--slugsin OUT` writes any game specmend reads as a
    /// plain `.slugsin` that slugs solves as it is; `--paper-code DIR` writes a task's
    /// `.slugsin` and the DDDMP abstraction that the paper authors' slugs fork (`slugs
    /// --nonDeterministicMotion`) reads, so it can play the same game.
    Export(export::ExportArgs),
    /// Write a commented starter task (a small grid, two regions, a sensor, two goals) to
    /// FILE, to learn the format from and open with `specmend FILE`; never overwrites.
    New(new::NewArgs),
}

/// Runs the CLI on the process arguments and returns the exit code.
pub fn run() -> i32 {
    let args = match Args::try_parse() {
        Ok(args) => args,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return code;
        }
    };
    crate::memory::set_cap_gib(args.memory_cap);
    match args.command {
        Some(Command::Check(a)) => check::run(&a),
        Some(Command::Trace(a)) => trace::run(&a),
        Some(Command::Revise(a)) => revise::run(&a),
        Some(Command::Simulate(a)) => simulate::run(&a),
        Some(Command::Why(a)) => why::run(&a),
        Some(Command::Export(a)) => export::run(&a),
        Some(Command::New(a)) => new::run(&a),
        None => open_ui(
            args.file.as_ref(),
            args.theme.as_deref(),
            crate::session::Limits::new(args.node_budget, args.state_budget),
        ),
    }
}

/// `specmend [FILE]`: the terminal UI on a terminal; without one (a pipe, a script) the
/// check of the same file, so scripts keep working.
fn open_ui(file: Option<&PathBuf>, theme: Option<&str>, limits: crate::session::Limits) -> i32 {
    use std::io::IsTerminal;
    if !(std::io::stdin().is_terminal() && std::io::stdout().is_terminal()) {
        return match file {
            None => check::run_default(),
            Some(f) => check::run_file(f),
        };
    }
    match source_of(file) {
        Ok((source, path, name)) => {
            crate::tui::run(source, path, name, file.is_none(), theme, &limits)
        }
        Err(e) => {
            eprintln!("{e}");
            2
        }
    }
}

/// A file argument, or the embedded default when absent.
pub(crate) fn source_of(file: Option<&PathBuf>) -> Result<(String, PathBuf, String), crate::Error> {
    match file {
        Some(path) => Ok((
            crate::check::read(path)?,
            path.clone(),
            path.display().to_string(),
        )),
        None => Ok((
            DEFAULT_SPEC.to_string(),
            PathBuf::from("paper_example1.toml"),
            DEFAULT_SPEC_NAME.to_string(),
        )),
    }
}

/// A progress line on stderr for a continuous model's abstraction (`abstraction: 12/33
/// commands`), drawn only when stderr is a terminal and erased when done.
pub(crate) fn progress_bar() -> impl FnMut(usize, usize) -> bool {
    use std::io::{IsTerminal, Write};
    let live = std::io::stderr().is_terminal();
    move |done, total| {
        if live {
            let mut err = std::io::stderr();
            if done < total {
                let width = 30;
                let filled = done * width / total.max(1);
                let _ = write!(
                    err,
                    "\rabstraction [{}{}] {done}/{total} commands",
                    "#".repeat(filled),
                    "-".repeat(width - filled)
                );
            } else {
                let _ = write!(err, "\r{:60}\r", "");
            }
            let _ = err.flush();
        }
        true
    }
}

/// Writes to standard output. `specmend … | head` closes it early: the run ends quietly
/// with the shell's code for SIGPIPE (128 + 13). Any other failure (a full disk,
/// `>/dev/full`) ends it with the reason on stderr and exit 2, as every error does.
pub(crate) fn write_out(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = out.write_fmt(args).and_then(|()| out.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(141);
        }
        eprintln!("specmend: cannot write the report to standard output: {e}");
        std::process::exit(2);
    }
}
