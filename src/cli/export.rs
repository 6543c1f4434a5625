//! `specmend export --slugsin OUT FILE [--force]`: any game specmend reads as a plain
//! `.slugsin` that slugs solves as it is (`src/slugs/export/plain.rs`);
//! `specmend export --paper-code DIR FILE [--force]`: a TOML task as the paper authors' own
//! tool input (`DIR/<stem>.slugsin` and `DIR/<stem>.bdd`, see `src/slugs/export.rs`).

use crate::slugs::export::{self, Naming};
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct ExportArgs {
    /// Write the game as a plain `.slugsin` that slugs solves as it is (`slugs OUT`), for any
    /// file specmend reads (TOML task, `.spectra`, `.structuredslugs`, `.slugsin`). A robot
    /// task's step (inputs, command, successor cell) becomes two slugs steps, told apart by
    /// the output `robot_moves`; the file's comments say how each line was made.
    #[arg(
        long,
        value_name = "OUT",
        required_unless_present = "paper_code",
        conflicts_with = "paper_code"
    )]
    pub slugsin: Option<PathBuf>,
    /// Write the task as the paper authors' slugs fork reads it (`slugs
    /// --nonDeterministicMotion`): DIR/<stem>.slugsin and the abstraction DIR/<stem>.bdd
    /// (DDDMP). DIR is created if missing.
    #[arg(long, value_name = "DIR")]
    pub paper_code: Option<PathBuf>,
    /// The task or game (`.toml`; for `--slugsin` also `.spectra`, `.structuredslugs`,
    /// `.slugsin`).
    pub file: PathBuf,
    /// Overwrite the output file(s) when they exist (without it, nothing is overwritten).
    #[arg(long)]
    pub force: bool,
}

pub fn run(args: &ExportArgs) -> i32 {
    match export(args) {
        Ok(report) => {
            out!("{report}");
            0
        }
        Err(e) => {
            eprintln!("{e}");
            2
        }
    }
}

/// `path: error: message`, as every reader's errors start.
fn error(path: &Path, message: impl std::fmt::Display) -> String {
    format!("{}: error: {message}", path.display())
}

fn export(args: &ExportArgs) -> Result<String, String> {
    match (&args.slugsin, &args.paper_code) {
        (Some(out), _) => plain(&args.file, out, args.force),
        (None, Some(dir)) => paper_code(&args.file, dir, args.force),
        (None, None) => Err("give --slugsin OUT or --paper-code DIR".into()),
    }
}

/// `--slugsin OUT`: the game as slugs reads it.
fn plain(file: &Path, out: &Path, force: bool) -> Result<String, String> {
    let source = crate::check::read(file).map_err(|e| e.to_string())?;
    let loaded = crate::check::load_with_progress(&source, file, &mut super::progress_bar())
        .map_err(|e| e.to_string())?;
    let exported = export::slugsin(&loaded.game).map_err(|e| error(file, e))?;
    if !force && out.exists() {
        return Err(error(
            out,
            "already exists; nothing was written (pass --force to overwrite it)",
        ));
    }
    write(out, &exported.text, force)?;
    let flags: String = exported.flags.iter().map(|f| format!("{f} ")).collect();
    let mut report = format!(
        "wrote {}\nrun slugs on it:\n  slugs {flags}{}\nor read it back with specmend:\n  \
         specmend check {}\n",
        out.display(),
        out.display(),
        out.display()
    );

    for note in &exported.notes {
        report.push_str(&format!("note: {note}\n"));
    }
    Ok(report)
}

/// `--paper-code DIR`: the two files of the paper authors' fork.
fn paper_code(file: &Path, dir: &Path, force: bool) -> Result<String, String> {
    if file.extension().and_then(|e| e.to_str()) != Some("toml") {
        return Err(error(
            file,
            "`export --paper-code` takes a TOML task; a slugs file is already slugs input",
        ));
    }
    let source = crate::check::read(file).map_err(|e| e.to_string())?;
    let loaded = crate::check::load_with_progress(&source, file, &mut super::progress_bar())
        .map_err(|e| e.to_string())?;
    let Some((task, layout)) = &loaded.task else {
        return Err(error(file, "not a TOML task"));
    };
    let commands = loaded
        .game
        .motion
        .as_ref()
        .and_then(|m| m.no_command)
        .unwrap_or(0);
    let naming = Naming {
        cell_fields: layout.cell_fields(),
        command_labels: (0..commands)
            .map(|c| layout.command_name(task, c).unwrap_or_default())
            .collect(),
    };
    let stem = file
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("task")
        .to_string();
    let exported = export::paper_code(&loaded.game, &naming, &stem).map_err(|e| error(file, e))?;
    std::fs::create_dir_all(dir)
        .map_err(|e| error(dir, format!("cannot create the folder: {e}")))?;
    let spec_path = dir.join(format!("{stem}.slugsin"));
    let bdd_path = dir.join(format!("{stem}.bdd"));
    if !force {
        let existing: Vec<&PathBuf> = [&spec_path, &bdd_path]
            .into_iter()
            .filter(|p| p.exists())
            .collect();
        if let Some(first) = existing.first() {
            return Err(error(
                first,
                format!(
                    "already exists; nothing was written (pass --force to overwrite {})",
                    if existing.len() == 2 {
                        "both files"
                    } else {
                        "it"
                    }
                ),
            ));
        }
    }
    write(&spec_path, &exported.slugsin, force)?;
    write(&bdd_path, &exported.abstraction, force)?;
    let (n, m) = (exported.state_bits, exported.command_bits);
    let mut report = format!(
        "wrote {}\nwrote {} (δa: {} BDD nodes over {} variables: {n} state, {m} command, {n} \
         next state bits)\nrun the paper authors' slugs fork (jadecastro/slugs) on them:\n  \
         slugs --nonDeterministicMotion {} {}\nor read them back with specmend:\n  specmend \
         check --abstraction {} {}\n",
        spec_path.display(),
        bdd_path.display(),
        exported.abstraction_nodes,
        2 * n + m,
        spec_path.display(),
        bdd_path.display(),
        bdd_path.display(),
        spec_path.display(),
    );
    for note in &exported.notes {
        report.push_str(&format!("note: {note}\n"));
    }
    Ok(report)
}

/// Writes `text` to `path` atomically; without `force` only as a new file, so a file that
/// appeared since the check is not overwritten either.
fn write(path: &Path, text: &str, force: bool) -> Result<(), String> {
    let expect = if force {
        crate::save::Expect::Anything
    } else {
        crate::save::Expect::Absent
    };
    crate::save::save(path, text, expect).map_err(|e| error(path, e.with_force_hint()))
}
