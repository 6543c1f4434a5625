//! Writing the user's files so that nothing they wrote is lost: the text goes to a temporary
//! file in the same folder, is synced to disk, and only then takes the file's name by one
//! rename (a crash or a full disk leaves the old file whole, never a cut one). A replace
//! first checks that the file still holds what specmend last saw, so an edit saved meanwhile
//! is kept; no write goes through a symbolic link into another file.

use std::io::Write;
use std::path::{Path, PathBuf};

/// What may be at the path before the write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expect<'a> {
    /// Nothing: the write creates the file and never replaces one.
    Absent,
    /// Exactly this text (what specmend read or wrote there): a different text means the
    /// user changed the file, and it is not replaced.
    Holding(&'a str),
    /// Anything (the user asked to replace it, e.g. `--force`); still not a symbolic link.
    Anything,
}

/// Why a file was not written (the messages leave the path to the caller's context).
#[derive(Debug, thiserror::Error)]
pub enum SaveError {
    #[error("it exists; not replacing it")]
    Exists(PathBuf),
    #[error("it changed on disk since specmend read it; not overwriting it")]
    Changed(PathBuf),
    #[error("it is a symbolic link; not writing through it into another file")]
    Symlink(PathBuf),
    #[error("it is read-only; not replacing it (make it writable first if it should change)")]
    ReadOnly(PathBuf),
    #[error("its folder {} is not writable, so no file can be made there", .0.display())]
    FolderNotWritable(PathBuf),
    #[error("{source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
}

impl SaveError {
    /// The error as a command with a `--force` flag reports it.
    pub fn with_force_hint(self) -> String {
        match self {
            SaveError::Exists(_) => format!("{self} (choose another name, or pass --force)"),
            e => e.to_string(),
        }
    }
}

/// Where a revised copy of `path` goes when the user names no file: `task.toml` →
/// `task.revised.toml`, `net.slugsin` → `net.revised.slugsin` (the input's own extension,
/// so the copy is read in the input's format), `task` → `task.revised`.
pub fn revised_path(path: &Path) -> PathBuf {
    let stem = path
        .file_stem()
        .map_or_else(|| "task".into(), |s| s.to_string_lossy().into_owned());
    let name = match path.extension() {
        Some(ext) => format!("{stem}.revised.{}", ext.to_string_lossy()),
        None => format!("{stem}.revised"),
    };
    path.with_file_name(name)
}

/// Another name for `target` when it exists: the first of `task.revised-2.toml`,
/// `task.revised-3.toml`, … that does not exist (`target` itself after 10,000 tries).
pub fn free_name(target: &Path) -> PathBuf {
    let stem = target
        .file_stem()
        .map_or_else(|| "task".into(), |s| s.to_string_lossy().into_owned());
    let ext = target
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    (2..10_000)
        .map(|k| target.with_file_name(format!("{stem}-{k}{ext}")))
        .find(|p| !p.exists())
        .unwrap_or_else(|| target.to_path_buf())
}

/// [`revised_path`] of `path` if no file is there, else [`free_name`] of it: a name that
/// replaces nothing (a write with [`Expect::Absent`] still refuses if one appeared since).
pub fn free_revised_path(path: &Path) -> PathBuf {
    let target = revised_path(path);
    if target.exists() {
        free_name(&target)
    } else {
        target
    }
}

/// Writes `text` to `path` atomically, if what is there matches `expect`.
///
/// # Errors
/// The file is there when it should not be, holds other text than expected, is a symbolic
/// link, or cannot be written (then it is left as it was).
pub fn save(path: &Path, text: &str, expect: Expect<'_>) -> Result<(), SaveError> {
    let io = |source| SaveError::Io {
        path: path.to_path_buf(),
        source,
    };
    check(path, expect)?;
    fault(Step::Checked);
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    // The permission bits are asked, not only the OS: root may write anywhere, but a
    // read-only folder still says the user does not want files made in it.
    if std::fs::metadata(&folder).is_ok_and(|m| m.permissions().readonly()) {
        return Err(SaveError::FolderNotWritable(folder));
    }
    let name = path
        .file_name()
        .map_or_else(|| "file".into(), |n| n.to_string_lossy().into_owned());
    let prefix = format!(".{name}.specmend-");
    remove_stale_temporaries(&folder, &prefix);
    let temporary = folder.join(format!("{prefix}{}", std::process::id()));
    let written = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&temporary)
        .and_then(|mut f| {
            fault(Step::TemporaryMade);
            let (first, rest) = text.as_bytes().split_at(text.len() / 2);
            f.write_all(first)?;
            fault(Step::HalfWritten);
            disk_full_at(Step::HalfWritten)?;
            f.write_all(rest)?;
            fault(Step::Written);
            f.sync_all()?;
            fault(Step::Synced);
            Ok(())
        });
    // A replaced file keeps its permissions (a private spec stays private).
    let written = written.and_then(|()| match std::fs::metadata(path) {
        Ok(old) => std::fs::set_permissions(&temporary, old.permissions()),
        Err(_) => Ok(()),
    });
    if let Err(e) = written {
        let _ = std::fs::remove_file(&temporary);
        return Err(match e.kind() {
            std::io::ErrorKind::PermissionDenied => SaveError::FolderNotWritable(folder),
            _ => io(e),
        });
    }
    // Checked again just before the rename, which is as close as a path-based write gets
    // to the user's last save.
    let placed = check(path, expect).and_then(|()| {
        fault(Step::Rechecked);
        if expect == Expect::Absent {
            // Create-if-absent in one step: a link fails if the name appeared meanwhile.
            match std::fs::hard_link(&temporary, path) {
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    Err(SaveError::Exists(path.to_path_buf()))
                }
                Err(_) => std::fs::rename(&temporary, path).map_err(io),
                Ok(()) => Ok(()),
            }
        } else {
            std::fs::rename(&temporary, path).map_err(io)
        }
    });
    let _ = std::fs::remove_file(&temporary);
    placed?;
    fault(Step::Renamed);
    // The rename itself is durable once the folder is synced.
    if let Ok(dir) = std::fs::File::open(&folder) {
        let _ = dir.sync_all();
    }
    Ok(())
}

/// Removes the temporary files (`prefix` + a process id) that a write of the same name left
/// when its process was killed: they hold no text the user wrote (the file itself is whole).
fn remove_stale_temporaries(folder: &Path, prefix: &str) {
    let Ok(entries) = std::fs::read_dir(folder) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name.to_str().and_then(|n| n.strip_prefix(prefix)) else {
            continue;
        };
        let alive = Path::new("/proc").join(pid).exists();
        if pid.parse::<u32>().is_ok() && !alive {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

/// The steps of [`save`], in order: where the end-to-end test kills the process.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    Checked,
    TemporaryMade,
    HalfWritten,
    Written,
    Synced,
    Rechecked,
    Renamed,
}

impl Step {
    pub const ALL: [Step; 7] = [
        Step::Checked,
        Step::TemporaryMade,
        Step::HalfWritten,
        Step::Written,
        Step::Synced,
        Step::Rechecked,
        Step::Renamed,
    ];

    /// The value of `SPECMEND_FAULT` that kills the process at this step.
    pub fn fault_name(self) -> String {
        format!("save-kill-{self:?}").to_lowercase()
    }
}

/// The value of `SPECMEND_FAULT` that fills the disk halfway through the text.
pub const DISK_FULL_FAULT: &str = "save-disk-full";

/// Fault injection for the full-disk test: with `SPECMEND_FAULT=save-disk-full` the write
/// fails at `step` as a full disk makes it fail (ENOSPC).
fn disk_full_at(step: Step) -> std::io::Result<()> {
    if step == Step::HalfWritten
        && std::env::var_os("SPECMEND_FAULT").is_some_and(|v| v == DISK_FULL_FAULT)
    {
        return Err(std::io::Error::from_raw_os_error(28));
    }
    Ok(())
}

/// Fault injection for the test that kills a write at every step:
/// `SPECMEND_FAULT=save-kill-<step>` aborts the process there, as a SIGKILL or a power cut
/// would (no destructor runs, nothing more is written).
fn fault(step: Step) {
    if std::env::var_os("SPECMEND_FAULT").is_some_and(|v| *v == *step.fault_name()) {
        std::process::abort();
    }
}

fn check(path: &Path, expect: Expect<'_>) -> Result<(), SaveError> {
    let meta = path.symlink_metadata();
    if meta.as_ref().is_ok_and(|m| m.file_type().is_symlink()) {
        return Err(SaveError::Symlink(path.to_path_buf()));
    }
    if expect != Expect::Absent && meta.as_ref().is_ok_and(|m| m.permissions().readonly()) {
        return Err(SaveError::ReadOnly(path.to_path_buf()));
    }
    match (expect, meta.is_ok()) {
        (Expect::Absent, true) => Err(SaveError::Exists(path.to_path_buf())),
        (Expect::Holding(text), true) => match std::fs::read_to_string(path) {
            Ok(now) if now == text => Ok(()),
            _ => Err(SaveError::Changed(path.to_path_buf())),
        },
        (Expect::Holding(_), false) => Err(SaveError::Changed(path.to_path_buf())),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder(what: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("specmend-save-{what}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn a_revised_copy_takes_the_first_free_name_with_the_inputs_extension() {
        let dir = folder("names");
        let slugs = dir.join("net.slugsin");
        assert_eq!(revised_path(&slugs), dir.join("net.revised.slugsin"));
        assert_eq!(free_revised_path(&slugs), dir.join("net.revised.slugsin"));
        std::fs::write(dir.join("net.revised.slugsin"), "mine").unwrap();
        assert_eq!(free_revised_path(&slugs), dir.join("net.revised-2.slugsin"));
        std::fs::write(dir.join("net.revised-2.slugsin"), "mine too").unwrap();
        assert_eq!(free_revised_path(&slugs), dir.join("net.revised-3.slugsin"));
        assert_eq!(
            revised_path(Path::new("task")),
            PathBuf::from("task.revised")
        );
        assert_eq!(
            revised_path(Path::new("specs/a.toml")),
            PathBuf::from("specs/a.revised.toml")
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_write_creates_replaces_what_was_seen_and_keeps_what_was_not() {
        let dir = folder("modes");
        let file = dir.join("task.toml");
        save(&file, "one", Expect::Absent).unwrap();
        assert!(matches!(
            save(&file, "two", Expect::Absent),
            Err(SaveError::Exists(_))
        ));
        save(&file, "two", Expect::Holding("one")).unwrap();
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "two");
        // The user saved an edit meanwhile: it stays.
        std::fs::write(&file, "the user's edit").unwrap();
        assert!(matches!(
            save(&file, "three", Expect::Holding("two")),
            Err(SaveError::Changed(_))
        ));
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "the user's edit");
        save(&file, "forced", Expect::Anything).unwrap();
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "forced");
        // No temporary file is left behind.
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_replaced_file_keeps_its_permissions() {
        use std::os::unix::fs::PermissionsExt;
        let dir = folder("mode");
        let file = dir.join("task.toml");
        std::fs::write(&file, "one").unwrap();
        std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o600)).unwrap();
        save(&file, "two", Expect::Holding("one")).unwrap();
        let mode = std::fs::metadata(&file).unwrap().permissions().mode() & 0o777;
        assert_eq!(mode, 0o600);
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "two");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn no_write_goes_through_a_symbolic_link() {
        let dir = folder("link");
        let spec = dir.join("task.toml");
        std::fs::write(&spec, "the spec").unwrap();
        let link = dir.join("task.revised.toml");
        std::os::unix::fs::symlink(&spec, &link).unwrap();
        for expect in [
            Expect::Anything,
            Expect::Holding("the spec"),
            Expect::Absent,
        ] {
            assert!(
                matches!(
                    save(&link, "revised", expect),
                    Err(SaveError::Symlink(_)) | Err(SaveError::Exists(_))
                ),
                "{expect:?}"
            );
        }
        assert_eq!(std::fs::read_to_string(&spec).unwrap(), "the spec");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_folder_that_is_not_writable_is_named_and_the_file_left_whole() {
        use std::os::unix::fs::PermissionsExt;
        let dir = folder("readonly-folder");
        let file = dir.join("task.toml");
        std::fs::write(&file, "whole").unwrap();
        std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o555)).unwrap();
        let result = save(&file, "new", Expect::Holding("whole"));
        std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o755)).unwrap();
        let e = result.expect_err("a read-only folder is refused (even for root)");
        assert!(matches!(e, SaveError::FolderNotWritable(_)), "{e:?}");
        assert!(e.to_string().contains("not writable"), "{e}");
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "whole");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_read_only_file_is_not_replaced_even_when_forced() {
        use std::os::unix::fs::PermissionsExt;
        let dir = folder("readonly-file");
        let file = dir.join("task.toml");
        std::fs::write(&file, "whole").unwrap();
        std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o444)).unwrap();
        for expect in [Expect::Holding("whole"), Expect::Anything] {
            let e = save(&file, "new", expect).expect_err("read-only is refused");
            assert!(matches!(e, SaveError::ReadOnly(_)), "{e:?}");
            assert!(e.to_string().contains("read-only"), "{e}");
        }
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "whole");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_killed_writes_temporary_file_is_removed_by_the_next_write() {
        let dir = folder("stale");
        let file = dir.join("task.toml");
        std::fs::write(&file, "one").unwrap();
        // A process id above the kernel's largest (4194304) was never alive.
        let stale = dir.join(".task.toml.specmend-99999999");
        std::fs::write(&stale, "half").unwrap();
        let other = dir.join(".other.toml.specmend-99999999");
        std::fs::write(&other, "not ours to remove").unwrap();
        save(&file, "two", Expect::Holding("one")).unwrap();
        assert!(!stale.exists());
        assert!(
            other.exists(),
            "only the temporaries of this name are removed"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
