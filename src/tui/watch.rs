//! Watching the spec file (notify): the parent directory is watched, so editors that save by
//! writing a new file and renaming it over the old one keep working; events for other files
//! are ignored. A spec that is a symbolic link is watched twice: the link where it is (it may
//! be replaced or retargeted) and the file it points to, in that file's own directory (where
//! the edits happen). The event loop debounces the events and re-reads the file.

use notify::{RecommendedWatcher, RecursiveMode, Watcher};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, channel};

/// A live watch on one file.
pub struct FileWatch {
    /// Keeps the OS watch alive.
    _watcher: RecommendedWatcher,
    /// One message per change to the file (creation, write, removal, rename).
    pub changes: Receiver<()>,
}

/// Starts watching `file` (through its directory).
///
/// # Errors
/// The OS refused the watch (the message says why).
pub fn watch(file: &Path) -> Result<FileWatch, String> {
    watch_and_wake(file, || {})
}

/// [`watch`], calling `wake` after each change is queued (the UI's event loop sleeps until
/// something wakes it).
///
/// # Errors
/// As [`watch`].
pub fn watch_and_wake(file: &Path, wake: impl Fn() + Send + 'static) -> Result<FileWatch, String> {
    let file: PathBuf = std::path::absolute(file).map_err(|e| e.to_string())?;
    let mut watched = vec![file.clone()];
    if let Ok(target) = std::fs::canonicalize(&file)
        && target != file
    {
        watched.push(target);
    }
    let folders: Vec<PathBuf> = watched
        .iter()
        .map(|f| {
            f.parent()
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
        })
        .collect();
    let names: Vec<(PathBuf, std::ffi::OsString)> = folders
        .iter()
        .zip(&watched)
        .filter_map(|(dir, f)| Some((dir.clone(), f.file_name()?.to_os_string())))
        .collect();
    let (tx, rx) = channel();
    let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
        // Reading the file is an event too (open, close without writing): specmend's own
        // reads must not count as changes, or every read would ask for another.
        if let Ok(event) = event
            && !matches!(event.kind, notify::EventKind::Access(_))
            && event.paths.iter().any(|p| {
                names
                    .iter()
                    .any(|(dir, name)| p.parent() == Some(dir) && p.file_name() == Some(name))
            })
        {
            let _ = tx.send(());
            wake();
        }
    })
    .map_err(|e| format!("cannot watch {}: {e}", folders[0].display()))?;
    for dir in folders.iter().collect::<std::collections::BTreeSet<_>>() {
        watcher
            .watch(dir, RecursiveMode::NonRecursive)
            .map_err(|e| format!("cannot watch {}: {e}", dir.display()))?;
    }
    Ok(FileWatch {
        _watcher: watcher,
        changes: rx,
    })
}
