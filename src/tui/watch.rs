//! Watching the spec file (notify): the parent directory is watched, so editors that save by
//! writing a new file and renaming it over the old one keep working; events for other files
//! are ignored. The event loop debounces them and re-reads the file.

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
    let dir = file
        .parent()
        .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
    let name = file.file_name().map(std::ffi::OsStr::to_os_string);
    let (tx, rx) = channel();
    let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
        if let Ok(event) = event
            && event
                .paths
                .iter()
                .any(|p| p.file_name().map(std::ffi::OsStr::to_os_string) == name)
        {
            let _ = tx.send(());
            wake();
        }
    })
    .map_err(|e| format!("cannot watch {}: {e}", dir.display()))?;
    watcher
        .watch(&dir, RecursiveMode::NonRecursive)
        .map_err(|e| format!("cannot watch {}: {e}", dir.display()))?;
    Ok(FileWatch {
        _watcher: watcher,
        changes: rx,
    })
}
