//! `specmend new FILE`: a commented starter task to learn the format from and edit in the UI.

use std::io::Write;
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

/// Writes `text` to `path` all at once, only if `path` does not exist: the text goes to a
/// temporary file in the same folder, which is then hard-linked to `path` (an atomic
/// create-if-absent: a file that appeared meanwhile is not replaced, and no reader ever sees
/// half a file). Where the file system has no hard links, a rename after an existence check.
fn create_new(path: &Path, text: &str) -> Result<(), crate::Error> {
    let io = |source: std::io::Error| crate::Error::Io {
        path: path.display().to_string(),
        source,
    };
    let exists = || {
        io(std::io::Error::new(
            std::io::ErrorKind::AlreadyExists,
            "the file exists; `specmend new` never overwrites a file (choose another name, or open it with `specmend FILE`)",
        ))
    };
    if path.symlink_metadata().is_ok() {
        return Err(exists());
    }
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| io(std::io::Error::other("not a file name")))?;
    let temporary = folder.join(format!(
        ".{}.specmend-new-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&temporary)
        .and_then(|mut f| {
            f.write_all(text.as_bytes())?;
            f.sync_all()
        })
        .map_err(io)?;
    let placed = match std::fs::hard_link(&temporary, path) {
        Err(e) if e.kind() != std::io::ErrorKind::AlreadyExists => {
            if path.symlink_metadata().is_ok() {
                Err(std::io::ErrorKind::AlreadyExists.into())
            } else {
                std::fs::rename(&temporary, path)
            }
        }
        linked => linked,
    };
    let _ = std::fs::remove_file(&temporary);
    match placed {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => Err(exists()),
        Err(e) => Err(io(e)),
    }
}
