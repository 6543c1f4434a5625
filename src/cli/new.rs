//! `specmend new FILE`: a commented starter task to learn the format from and edit in the UI.

use std::path::{Path, PathBuf};

/// The starter task: a small grid with two regions, obstacles, a sensor and two goals,
/// realizable as written (tests/cli_new.rs checks it), every line commented.
pub const STARTER: &str = include_str!("starter.toml");

#[derive(clap::Args, Debug)]
pub struct NewArgs {
    /// Where to write the starter task (for example `my_task.toml`); an existing file is
    /// never overwritten.
    pub file: PathBuf,
}

/// Exit 0 when written, 2 when not (the file exists, or the folder cannot be written).
pub fn run(args: &NewArgs) -> i32 {
    match create_new(&args.file, STARTER) {
        Ok(()) => {
            let shown = args.file.display();
            outln!("Wrote {shown}: {}.", describe(STARTER));
            outln!("Next: `specmend {shown}` opens it in the terminal UI (`e` edits it there).");
            outln!(
                "Or `specmend check {shown}` checks it without the UI. The format: docs/FORMAT.md."
            );
            0
        }
        Err(e) => {
            eprintln!("{e}");
            2
        }
    }
}

/// What the starter holds, read from it (so the sentence cannot drift from the file).
fn describe(text: &str) -> String {
    let Ok((task, _)) = crate::spec::parse(text, Path::new("starter.toml")) else {
        return "a starter task".to_string();
    };
    let ws = &task.workspace;
    let quoted = |names: Vec<&str>| {
        names
            .iter()
            .map(|n| format!("`{n}`"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "a starter task, a {}×{} grid with the regions {}, {} obstacle cells, the sensor {} and the goals {}, every line commented",
        ws.cols,
        ws.rows,
        quoted(ws.regions.iter().map(|r| r.name.as_str()).collect()),
        ws.obstacles.len(),
        quoted(task.inputs.iter().map(String::as_str).collect()),
        quoted(task.sys.liveness.iter().map(|f| f.text.as_str()).collect()),
    )
}

/// Writes `text` to `path` only if nothing is there ([`crate::save`], as every write).
fn create_new(path: &Path, text: &str) -> Result<(), String> {
    crate::save::save(path, text, crate::save::Expect::Absent).map_err(|e| match e {
        crate::save::SaveError::Exists(_) | crate::save::SaveError::Symlink(_) => format!(
            "{}: the file exists; `specmend new` never overwrites a file (choose another name, or open it with `specmend FILE`)",
            path.display()
        ),
        e => format!("{}: {e}", path.display()),
    })
}
