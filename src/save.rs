//! Writing the user's files so that nothing they wrote is lost: the text goes to a temporary
//! file in the same folder, is synced to disk, and only then takes the file's name by one
//! rename (a crash or a full disk leaves the old file whole, never a cut one). A replace
//! first checks that the file still holds what specmend last saw, so an edit saved meanwhile
//! is kept; no write goes through a symbolic link into another file.
//!
//! A write keeps what the file was. Only a regular file is replaced: a device, a FIFO, a
//! socket or a folder at the path is refused, even when the user asked to replace what is
//! there (as root, a replaced `/dev/null` would be the whole system's). A file with other
//! hard links is refused too, and this is a choice: the rename gives this name a new file
//! while the other names keep the old text, and writing into the file itself, the one way to
//! reach every name, gives up the promise above (a crash halfway leaves a cut file), so the
//! user is told to write elsewhere or give the name its own copy first. The replacement gets
//! the old file's owner, group and mode: its temporary file is created with the mode (the
//! umask can only narrow it) and given the owner before any text goes in, so it is never more
//! open than the file it replaces; an owner that cannot be given is an error, not a file
//! quietly passed to whoever ran specmend. The temporary name is short and fixed in length
//! (`.specmend-<tag>-<pid>-<n>.tmp`, the tag a hash of the target's name), so a name of any
//! length a folder allows (255 bytes) can be written.

use std::ffi::OsStr;
use std::fs::{File, Metadata};
use std::io::Write;
use std::os::unix::fs::{FileTypeExt, MetadataExt, OpenOptionsExt, PermissionsExt};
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
    #[error("it is {1}, not a regular file; specmend writes only regular files")]
    NotRegular(PathBuf, &'static str),
    #[error(
        "it has {1} hard links; replacing it would leave the other names holding the old text \
         (write to another file, or give this name its own copy first)"
    )]
    HardLinked(PathBuf, u64),
    #[error(
        "it belongs to {uid}:{gid} and its replacement cannot be given that owner ({source}); \
         not replacing it"
    )]
    Owner {
        path: PathBuf,
        uid: u32,
        gid: u32,
        source: std::io::Error,
    },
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
    let suffix = match path.extension() {
        Some(ext) => format!(".revised.{}", ext.to_string_lossy()),
        None => ".revised".into(),
    };
    path.with_file_name(within_name_max(&stem, &suffix))
}

/// `stem` + `suffix`, the stem cut (at a character's end) so that the name stays within the
/// 255 bytes a folder allows: a revised copy of a long name is still a name.
fn within_name_max(stem: &str, suffix: &str) -> String {
    const NAME_MAX: usize = 255;
    let room = NAME_MAX.saturating_sub(suffix.len());
    let cut = (0..=room.min(stem.len()))
        .rev()
        .find(|&end| stem.is_char_boundary(end))
        .unwrap_or(0);
    format!("{}{suffix}", &stem[..cut])
}

/// Another name for `target` when it exists: the first of `task.revised-2.toml`,
/// `task.revised-3.toml`, … that does not exist (`target` itself after 10,000 tries). A name
/// cut to fit 255 bytes loses the end of its first part, never its last (`.revised`).
pub fn free_name(target: &Path) -> PathBuf {
    let stem = target
        .file_stem()
        .map_or_else(|| "task".into(), |s| s.to_string_lossy().into_owned());
    let (first, last) = stem
        .rfind('.')
        .map_or((&*stem, ""), |dot| stem.split_at(dot));
    let ext = target
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    (2..10_000)
        .map(|k| target.with_file_name(within_name_max(first, &format!("{last}-{k}{ext}"))))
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

/// Writes `text` to `path` atomically, if what is there matches `expect`; a replaced file
/// keeps its owner, group and mode.
///
/// # Errors
/// The file is there when it should not be, holds other text than expected, is a symbolic
/// link, is not a regular file, has other hard links, has an owner its replacement cannot be
/// given, or cannot be written (then it is left as it was).
pub fn save(path: &Path, text: &str, expect: Expect<'_>) -> Result<(), SaveError> {
    let io = |source| SaveError::Io {
        path: path.to_path_buf(),
        source,
    };
    let replaced = check(path, expect)?;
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
    let tag = temporary_tag(path.file_name().unwrap_or_default());
    remove_stale_temporaries(&folder, &tag);
    let (temporary, mut file) = create_temporary(&folder, &tag, path, replaced.as_ref())?;
    fault(Step::TemporaryMade);
    let written: std::io::Result<()> = (|| {
        let (first, rest) = text.as_bytes().split_at(text.len() / 2);
        file.write_all(first)?;
        fault(Step::HalfWritten);
        disk_full_at(Step::HalfWritten)?;
        file.write_all(rest)?;
        fault(Step::Written);
        file.sync_all()?;
        fault(Step::Synced);
        Ok(())
    })();
    drop(file);
    if let Err(e) = written {
        let _ = std::fs::remove_file(&temporary);
        return Err(match e.kind() {
            std::io::ErrorKind::PermissionDenied => SaveError::FolderNotWritable(folder),
            _ => io(e),
        });
    }
    // Checked again just before the rename, which is as close as a path-based write gets
    // to the user's last save.
    let placed = check(path, expect).and_then(|_| {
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

/// The start of every temporary name for a write of a file named `name`:
/// `.specmend-<8 hex digits>-`, the digits a hash (32-bit FNV-1a) of the name, so a write
/// finds the temporaries its own name left without the name itself making the temporary
/// name too long.
fn temporary_tag(name: &OsStr) -> String {
    use std::os::unix::ffi::OsStrExt;
    let hash = name.as_bytes().iter().fold(0x811c_9dc5_u32, |h, &b| {
        (h ^ u32::from(b)).wrapping_mul(0x0100_0193)
    });
    format!(".specmend-{hash:08x}-")
}

/// Makes a new temporary file `<tag><pid>-<n>.tmp` in `folder` for a write of `target` (the
/// first `n` whose name is free: `create_new`, so it never replaces a file). When it will
/// replace a file (`replaced`, that file's metadata) it is created with that file's mode and
/// given its owner and group before any text is written, so it is never more open than the
/// file; else it is created as any new file is (0666 less the umask).
fn create_temporary(
    folder: &Path,
    tag: &str,
    target: &Path,
    replaced: Option<&Metadata>,
) -> Result<(PathBuf, File), SaveError> {
    let mode = replaced.map_or(0o666, |old| old.mode() & 0o777);
    let opened = (0..1000).find_map(|n| {
        let temporary = folder.join(format!("{tag}{}-{n}.tmp", std::process::id()));
        match open_new(&temporary, mode) {
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => None,
            opened => Some(opened.map(|file| (temporary, file))),
        }
    });
    let (temporary, file) = match opened {
        Some(Ok(made)) => made,
        Some(Err(e)) if e.kind() == std::io::ErrorKind::PermissionDenied => {
            return Err(SaveError::FolderNotWritable(folder.to_path_buf()));
        }
        Some(Err(source)) => {
            return Err(SaveError::Io {
                path: target.to_path_buf(),
                source,
            });
        }
        None => {
            return Err(SaveError::Io {
                path: target.to_path_buf(),
                source: std::io::Error::other("no free name for a temporary file beside it"),
            });
        }
    };
    let Some(old) = replaced else {
        return Ok((temporary, file));
    };
    // The owner first: a change of owner clears the set-user-ID bit the mode may then set.
    let kept = give_owner(&file, old, target).and_then(|()| {
        file.set_permissions(std::fs::Permissions::from_mode(old.mode() & 0o7777))
            .map_err(|source| SaveError::Io {
                path: target.to_path_buf(),
                source,
            })
    });
    if let Err(e) = kept {
        drop(file);
        let _ = std::fs::remove_file(&temporary);
        return Err(e);
    }
    Ok((temporary, file))
}

/// Creates the file `path`, which must not exist, with `mode` from the start (the umask may
/// take bits away, never add them): no moment when it is more open than `mode`.
fn open_new(path: &Path, mode: u32) -> std::io::Result<File> {
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .mode(mode)
        .open(path)
}

/// Gives `file` the owner and group of `old` (the file it will replace). Nothing is asked of
/// the system when they are already right (a user replacing their own file); otherwise a
/// refusal (EPERM: only root may give a file away) is the caller's error.
fn give_owner(file: &File, old: &Metadata, target: &Path) -> Result<(), SaveError> {
    let failed = |source| SaveError::Owner {
        path: target.to_path_buf(),
        uid: old.uid(),
        gid: old.gid(),
        source,
    };
    let now = file.metadata().map_err(failed)?;
    if (now.uid(), now.gid()) == (old.uid(), old.gid()) {
        return Ok(());
    }
    std::os::unix::fs::fchown(file, Some(old.uid()), Some(old.gid())).map_err(failed)
}

/// Removes the temporary files (`tag` + a process id + `-n.tmp`) that a write of the same
/// name left when its process was killed: they hold no text the user wrote (the file itself
/// is whole).
fn remove_stale_temporaries(folder: &Path, tag: &str) {
    let Ok(entries) = std::fs::read_dir(folder) else {
        return;
    };
    for entry in entries.flatten() {
        let name = entry.file_name();
        let Some(pid) = name
            .to_str()
            .and_then(|n| n.strip_prefix(tag))
            .and_then(|rest| rest.strip_suffix(".tmp"))
            .and_then(|rest| rest.split_once('-'))
            .map(|(pid, _)| pid)
        else {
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

/// Whether `path` may be written as `expect` says; the metadata of the file it will replace,
/// if one is there.
fn check(path: &Path, expect: Expect<'_>) -> Result<Option<Metadata>, SaveError> {
    let Ok(meta) = path.symlink_metadata() else {
        return match expect {
            Expect::Holding(_) => Err(SaveError::Changed(path.to_path_buf())),
            Expect::Absent | Expect::Anything => Ok(None),
        };
    };
    let refused = |e: fn(PathBuf) -> SaveError| Err(e(path.to_path_buf()));
    let kind = meta.file_type();
    if kind.is_symlink() {
        return refused(SaveError::Symlink);
    }
    if !kind.is_file() {
        return Err(SaveError::NotRegular(path.to_path_buf(), kind_name(kind)));
    }
    if expect == Expect::Absent {
        return refused(SaveError::Exists);
    }
    if meta.permissions().readonly() {
        return refused(SaveError::ReadOnly);
    }
    if meta.nlink() > 1 {
        return Err(SaveError::HardLinked(path.to_path_buf(), meta.nlink()));
    }
    if let Expect::Holding(text) = expect {
        match std::fs::read_to_string(path) {
            Ok(now) if now == text => {}
            _ => return refused(SaveError::Changed),
        }
    }
    Ok(Some(meta))
}

/// What a file that is not a regular one is, as the refusal names it.
fn kind_name(kind: std::fs::FileType) -> &'static str {
    if kind.is_dir() {
        "a folder"
    } else if kind.is_fifo() {
        "a FIFO (named pipe)"
    } else if kind.is_char_device() {
        "a character device"
    } else if kind.is_block_device() {
        "a block device"
    } else if kind.is_socket() {
        "a socket"
    } else {
        "a special file"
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
        let tag = temporary_tag(OsStr::new("task.toml"));
        let stale = dir.join(format!("{tag}99999999-0.tmp"));
        std::fs::write(&stale, "half").unwrap();
        let other_tag = temporary_tag(OsStr::new("other.toml"));
        assert_ne!(tag, other_tag);
        let other = dir.join(format!("{other_tag}99999999-0.tmp"));
        std::fs::write(&other, "not ours to remove").unwrap();
        save(&file, "two", Expect::Holding("one")).unwrap();
        assert!(!stale.exists());
        assert!(
            other.exists(),
            "only the temporaries of this name are removed"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// The temporary file for a private file is 0600 from the moment it exists (it was made
    /// 0644 and narrowed after the text was in), and never replaces a file already there.
    #[test]
    fn the_temporary_file_is_made_with_the_replaced_files_mode_and_a_free_name() {
        let dir = folder("temporary-mode");
        let file = dir.join("task.toml");
        std::fs::write(&file, "private").unwrap();
        std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o600)).unwrap();
        let old = std::fs::metadata(&file).unwrap();
        let tag = temporary_tag(OsStr::new("task.toml"));
        let first = dir.join(format!("{tag}{}-0.tmp", std::process::id()));
        std::fs::write(&first, "someone's").unwrap();
        let (temporary, _file) = create_temporary(&dir, &tag, &file, Some(&old)).unwrap();
        assert_ne!(temporary, first, "a name already taken is not reused");
        assert_eq!(std::fs::read_to_string(&first).unwrap(), "someone's");
        let name = temporary.file_name().unwrap().len();
        assert!(name < 40, "a short name ({name} bytes)");
        let made = std::fs::metadata(&temporary).unwrap();
        assert_eq!(made.mode() & 0o7777, 0o600);
        assert_eq!((made.uid(), made.gid()), (old.uid(), old.gid()));
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_new_file_is_opened_no_more_open_than_its_mode_and_never_over_another() {
        let dir = folder("open-new");
        let path = dir.join("new");
        drop(open_new(&path, 0o600).unwrap());
        let mode = std::fs::metadata(&path).unwrap().mode() & 0o7777;
        assert_eq!(mode & !0o600, 0, "made {mode:o}");
        let again = open_new(&path, 0o600).expect_err("the name is taken");
        assert_eq!(again.kind(), std::io::ErrorKind::AlreadyExists);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_fifo_or_a_folder_is_not_replaced_even_when_forced() {
        let dir = folder("special");
        let fifo = dir.join("pipe");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.unwrap().success());
        let sub = dir.join("sub");
        std::fs::create_dir(&sub).unwrap();
        for (path, kind) in [(&fifo, "FIFO"), (&sub, "folder")] {
            for expect in [Expect::Anything, Expect::Holding(""), Expect::Absent] {
                let e = save(path, "text", expect).expect_err("refused");
                assert!(matches!(e, SaveError::NotRegular(..)), "{expect:?}: {e:?}");
                assert!(e.to_string().contains(kind), "{e}");
            }
        }
        assert!(fifo.symlink_metadata().unwrap().file_type().is_fifo());
        assert!(sub.is_dir());
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            2,
            "no temporary left"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_file_with_another_hard_link_is_not_replaced() {
        let dir = folder("hard-link");
        let file = dir.join("task.toml");
        std::fs::write(&file, "one").unwrap();
        let other = dir.join("other.toml");
        std::fs::hard_link(&file, &other).unwrap();
        for expect in [Expect::Anything, Expect::Holding("one")] {
            let e = save(&file, "two", expect).expect_err("refused");
            assert!(matches!(e, SaveError::HardLinked(_, 2)), "{e:?}");
            assert!(e.to_string().contains("2 hard links"), "{e}");
        }
        assert_eq!(std::fs::read_to_string(&other).unwrap(), "one");
        assert_eq!(std::fs::metadata(&file).unwrap().nlink(), 2);
        // Once the other name is gone the file is replaced as any other.
        std::fs::remove_file(&other).unwrap();
        save(&file, "two", Expect::Holding("one")).unwrap();
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "two");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_name_of_255_bytes_is_created_and_replaced() {
        let dir = folder("long-name");
        let file = dir.join(format!("{}.toml", "n".repeat(250)));
        save(&file, "one", Expect::Absent).unwrap();
        save(&file, "two", Expect::Holding("one")).unwrap();
        assert_eq!(std::fs::read_to_string(&file).unwrap(), "two");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        // Its revised copies' names are cut to fit, never mid-character.
        let wide = dir.join(format!("{}.toml", "é".repeat(125)));
        for source in [&file, &wide] {
            let copy = free_revised_path(source);
            let name = copy.file_name().unwrap().to_str().unwrap();
            assert!(
                name.len() <= 255 && name.ends_with(".revised.toml"),
                "{name}"
            );
            save(&copy, "copy", Expect::Absent).unwrap();
            let next = free_revised_path(source);
            let name = next.file_name().unwrap().to_str().unwrap();
            assert!(
                name.len() <= 255 && name.ends_with(".revised-2.toml"),
                "{name}"
            );
            save(&next, "copy", Expect::Absent).unwrap();
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// As root, a replaced file of another user stays theirs (it became root's).
    #[test]
    fn a_replaced_file_keeps_its_owner() {
        let dir = folder("owner");
        let file = dir.join("task.toml");
        std::fs::write(&file, "one").unwrap();
        if std::fs::metadata(&file).unwrap().uid() != 0 {
            eprintln!("not root: files cannot be given to another user, skipped");
            return;
        }
        std::os::unix::fs::chown(&file, Some(1234), Some(1234)).unwrap();
        std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o640)).unwrap();
        save(&file, "two", Expect::Holding("one")).unwrap();
        let meta = std::fs::metadata(&file).unwrap();
        assert_eq!(
            (meta.uid(), meta.gid(), meta.mode() & 0o7777),
            (1234, 1234, 0o640)
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
