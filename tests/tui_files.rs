//! The task file under the UI, headless: a parse error keeps the last result, edits on disk are
//! watched and re-synthesized (links, pipes, random bytes), and the revised copy is written
//! without ever losing the user's text.
//!
//! Frames are drawn into ratatui's TestBackend; the helpers the UI tests share are in
//! `tests/tui_common/`.

use specmend::tui::app::{App, Effect, Key};
use specmend::tui::theme::Theme;
use std::path::PathBuf;

mod tui_common;
use tui_common::{frame, opened, opened_with, press, settle, spec, text};

#[test]
fn a_parse_error_keeps_the_last_good_result_on_screen() {
    let mut app = opened("door_grid.toml", "dark");
    let good = app.analysis.as_ref().unwrap().report.realizable;
    app.source = app
        .source
        .replace("liveness = [\"A\", \"B\"]", "liveness = [\"A\", \"B & \"]")
        .into();
    settle(&mut app);
    assert!(app.error.is_some());
    assert_eq!(app.analysis.as_ref().unwrap().report.realizable, good);
    let shown = text(&frame(&app, 100, 40));
    assert!(shown.contains("error"), "{shown}");
    insta::assert_snapshot!(shown);
}

/// The embedded example has no file: `e` says so instead of opening an editor (and the file
/// is not then reported gone).
#[test]
fn the_embedded_example_has_no_file_to_edit() {
    let mut app = opened("paper_example1.toml", "dark");
    app.embedded = true;
    assert_eq!(app.key(Key::Char('e')), Effect::None);
    assert!(app.message.as_deref().unwrap().contains("no file to edit"));
    app.embedded = false;
    assert_eq!(app.key(Key::Char('e')), Effect::Edit { line: None });
}

/// The paper example written to `task.toml` in a fresh folder of its own (named by `what`):
/// the folder, the file and the text.
fn paper_example_on_disk(what: &str) -> (PathBuf, PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("specmend-tui-{what}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("task.toml");
    let (source, _) = spec("paper_example1.toml");
    std::fs::write(&file, &source).unwrap();
    (dir, file, source)
}

/// Waits for the watcher's report of a change, and lets the burst of events it belongs to
/// pass.
fn changed(watch: &specmend::tui::watch::FileWatch) {
    watch
        .changes
        .recv_timeout(std::time::Duration::from_secs(10))
        .expect("the watcher reports the change");
    std::thread::sleep(std::time::Duration::from_millis(60));
    while watch.changes.try_recv().is_ok() {}
}

/// A file edit on disk reaches the app through the real watcher and re-synthesizes; a
/// broken save shows the error with the last good result; a deleted file is survived.
#[test]
fn edits_on_disk_are_watched_and_re_synthesized() {
    let (dir, file, source) = paper_example_on_disk("watch");
    let mut app = App::new(
        source.clone(),
        file.clone(),
        "task.toml".into(),
        Theme::default_theme(),
    );
    app.show_times = false;
    settle(&mut app);
    assert!(!app.analysis.as_ref().unwrap().report.realizable);
    let watch = specmend::tui::watch::watch(&file).unwrap();
    // Without the sensor guarantee the task is realizable. Saved the way editors do: a new
    // file renamed over the old one.
    let relaxed = source.replace("safety = [\"sen' -> !r2'\"]", "safety = []");
    assert_ne!(
        relaxed, source,
        "the example's guarantee is where this test expects it"
    );
    std::fs::write(dir.join("task.toml.tmp"), &relaxed).unwrap();
    std::fs::rename(dir.join("task.toml.tmp"), &file).unwrap();
    changed(&watch);
    assert!(app.reload_from_disk());
    settle(&mut app);
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    // A broken save: the error is shown, the last good (realizable) result stays.
    std::fs::write(&file, relaxed.replace("[sys]", "[sys")).unwrap();
    changed(&watch);
    assert!(app.reload_from_disk());
    settle(&mut app);
    let e = app.error.clone().expect("the parse error is shown");
    assert!(e.contains("task.toml:") && e.contains('^'), "{e}");
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    // Deleted: survived and said.
    std::fs::remove_file(&file).unwrap();
    changed(&watch);
    assert!(!app.reload_from_disk());
    let shown = text(&frame(&app, 100, 40));
    assert!(shown.contains("is gone"), "{shown}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Reading the watched file is not a change: the UI's own reads after a change must not ask for
/// another read (before this was fixed, a 50 MB file was read again and again, and its state never
/// reached the screen; a small one was re-read about thirty times a second, for ever).
#[test]
fn reading_the_watched_file_is_not_a_change() {
    let (dir, file, source) = paper_example_on_disk("reads");
    let watch = specmend::tui::watch::watch(&file).unwrap();
    for _ in 0..5 {
        assert_eq!(std::fs::read_to_string(&file).unwrap(), source);
    }
    assert!(
        watch
            .changes
            .recv_timeout(std::time::Duration::from_millis(500))
            .is_err(),
        "a read was reported as a change"
    );
    std::fs::write(&file, "[sys]\n").unwrap();
    changed(&watch);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A spec that is a symbolic link to a file in another directory is followed there: an edit
/// of the target, saved in place or by an editor's rename, reaches the app through the real
/// watcher (before this was fixed, only the link's own directory was watched and edits were
/// never seen).
#[test]
fn a_linked_spec_is_watched_in_its_targets_directory() {
    let (real_dir, real, source) = paper_example_on_disk("link-target");
    let link_dir = std::env::temp_dir().join(format!("specmend-tui-link-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&link_dir);
    std::fs::create_dir_all(&link_dir).unwrap();
    let link = link_dir.join("task.toml");
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let mut app = opened_with(source.clone(), link.clone(), "dark");
    let watch = specmend::tui::watch::watch(&link).unwrap();
    let relaxed = source.replace("safety = [\"sen' -> !r2'\"]", "safety = []");
    assert_ne!(relaxed, source);
    // Saved in place.
    std::fs::write(&real, &relaxed).unwrap();
    changed(&watch);
    assert!(app.reload_from_disk());
    settle(&mut app);
    assert!(app.analysis.as_ref().unwrap().report.realizable);
    // Saved by an editor: a new file renamed over the target.
    std::fs::write(real_dir.join("task.toml.tmp"), &source).unwrap();
    std::fs::rename(real_dir.join("task.toml.tmp"), &real).unwrap();
    changed(&watch);
    assert!(app.reload_from_disk());
    settle(&mut app);
    assert!(!app.analysis.as_ref().unwrap().report.realizable);
    let _ = std::fs::remove_dir_all(&real_dir);
    let _ = std::fs::remove_dir_all(&link_dir);
}

/// A named pipe or a directory put where the spec was is said, not read: reading a pipe
/// would block the UI until some program wrote to it, and the UI must never hang on its file.
#[test]
fn a_pipe_or_a_directory_in_the_specs_place_is_said_not_read() {
    let (dir, file, source) = paper_example_on_disk("fifo");
    let mut app = opened_with(source, file.clone(), "dark");
    std::fs::remove_file(&file).unwrap();
    let made = std::process::Command::new("mkfifo").arg(&file).status();
    if made.is_ok_and(|s| s.success()) {
        assert!(!app.reload_from_disk(), "the pipe is not read");
        let state = app.file_state.clone().unwrap();
        assert!(state.contains("not a regular file"), "{state}");
        assert!(app.analysis.is_some(), "the last result stays");
        std::fs::remove_file(&file).unwrap();
    } else {
        assert!(
            std::env::var_os("CI").is_none(),
            "mkfifo is part of coreutils"
        );
    }
    std::fs::create_dir(&file).unwrap();
    assert!(!app.reload_from_disk());
    assert!(
        app.file_state
            .clone()
            .unwrap()
            .contains("is now a directory")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// `w` writes the accepted revisions to `FILE.revised.toml`, never over the file itself; a
/// revised copy that holds something else (the user's own edits) is replaced only after a
/// second `w`, and any other key in between takes the question back.
#[test]
fn writing_the_revised_copy_never_loses_the_users_text() {
    let dir = std::env::temp_dir().join(format!("specmend-w-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("task.toml");
    let (source, _) = spec("paper_example1.toml");
    std::fs::write(&file, &source).unwrap();
    let copy = dir.join("task.revised.toml");
    std::fs::write(&copy, "# my own notes\n").unwrap();

    let mut app = opened_with(source.clone(), file.clone(), "dark");
    press(&mut app, Key::Char(' '));
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    assert_eq!(std::fs::read_to_string(&copy).unwrap(), "# my own notes\n");
    assert!(app.message.as_deref().unwrap().contains("w replaces it"));
    // Another key takes the question back.
    press(&mut app, Key::Right);
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    assert_eq!(std::fs::read_to_string(&copy).unwrap(), "# my own notes\n");
    // Twice in a row: replaced, with the accepted revision in it.
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    let written = std::fs::read_to_string(&copy).unwrap();
    assert!(written.contains("x1 -> !sen'"), "{written}");
    assert_eq!(
        std::fs::read_to_string(&file).unwrap(),
        source,
        "the file itself is untouched"
    );
    // What this session wrote, it may write again at once.
    press(&mut app, Key::Down);
    press(&mut app, Key::Char(' '));
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    assert_ne!(
        std::fs::read_to_string(&copy).unwrap(),
        written,
        "rewritten with both rounds"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// `q` with accepted revisions no write holds asks first, as editors do; `d` discards, `w`
/// writes and quits, any other key keeps working. Once written, `q` quits at once.
#[test]
fn quitting_with_unwritten_revisions_asks_first() {
    let (dir, file, source) = paper_example_on_disk("quit");
    let mut app = opened_with(source, file, "dark");
    assert_eq!(
        app.key(Key::Char('q')),
        Effect::Quit,
        "nothing accepted yet"
    );
    press(&mut app, Key::Char(' '));
    assert_eq!(app.unwritten(), 1);
    assert_eq!(app.key(Key::Char('q')), Effect::None);
    let asked = app.message.clone().unwrap();
    assert!(
        asked.contains("1 accepted revision is not written"),
        "{asked}"
    );
    assert!(asked.contains("task.revised.toml"), "{asked}");
    assert_eq!(app.key(Key::Esc), Effect::None, "esc keeps working");
    assert_eq!(app.accepted.len(), 1);
    assert_eq!(app.key(Key::CtrlC), Effect::None, "Ctrl-C asks too");
    assert_eq!(
        app.key(Key::Char('d')),
        Effect::Quit,
        "d discards and quits"
    );
    assert_eq!(app.key(Key::Char('q')), Effect::None);
    assert_eq!(app.key(Key::Char('w')), Effect::WriteAndQuit);
    specmend::tui::write_revised(&mut app);
    assert_eq!(app.unwritten(), 0, "{:?}", app.message);
    assert!(
        std::fs::read_to_string(dir.join("task.revised.toml"))
            .unwrap()
            .contains("x1 -> !sen'")
    );
    assert_eq!(
        app.key(Key::Char('q')),
        Effect::Quit,
        "written: nothing to lose"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A revised copy's name taken by a file this session did not write: `w` says where it
/// would write and offers a free name, which `n` takes; the user's file stays as it was.
#[test]
fn a_taken_revised_name_offers_another() {
    let (dir, file, source) = paper_example_on_disk("taken");
    std::fs::write(dir.join("task.revised.toml"), "# mine\n").unwrap();
    std::fs::write(dir.join("task.revised-2.toml"), "# mine too\n").unwrap();
    let mut app = opened_with(source, file, "dark");
    press(&mut app, Key::Char(' '));
    assert_eq!(app.key(Key::Char('w')), Effect::Write);
    specmend::tui::write_revised(&mut app);
    let said = app.message.clone().unwrap();
    assert!(said.contains("task.revised.toml exists"), "{said}");
    assert!(said.contains("n writes"), "{said}");
    assert!(said.contains("task.revised-3.toml"), "{said}");
    assert_eq!(app.key(Key::Char('n')), Effect::WriteAlternative);
    specmend::tui::write_alternative(&mut app);
    assert!(
        std::fs::read_to_string(dir.join("task.revised-3.toml"))
            .unwrap()
            .contains("x1 -> !sen'")
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("task.revised.toml")).unwrap(),
        "# mine\n"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("task.revised-2.toml")).unwrap(),
        "# mine too\n"
    );
    assert_eq!(app.unwritten(), 0);
    // Both answers are in the message log.
    assert!(
        app.log.iter().any(|m| m.contains("n writes")),
        "{:?}",
        app.log
    );
    assert!(
        app.log.iter().any(|m| m.starts_with("written to")),
        "{:?}",
        app.log
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A save of random bytes over the watched file says the file cannot be read (it is not
/// UTF-8), not that it is gone; the last good result stays (a bad save loses nothing shown).
#[test]
fn random_bytes_over_the_file_are_not_called_gone() {
    let (dir, file, source) = paper_example_on_disk("random-bytes");
    let mut app = opened_with(source, file.clone(), "dark");
    let before = app.analysis.as_ref().map(|a| a.report.realizable);
    std::fs::write(&file, [0xff_u8, 0xfe, 0x00, 0x80].repeat(1000)).unwrap();
    assert!(!app.reload_from_disk());
    let state = app.file_state.clone().unwrap();
    assert!(
        state.contains("cannot be read") && state.contains("not UTF-8"),
        "{state}"
    );
    assert_eq!(app.analysis.as_ref().map(|a| a.report.realizable), before);
    std::fs::remove_file(&file).unwrap();
    assert!(!app.reload_from_disk());
    assert!(app.file_state.clone().unwrap().contains("is gone"));
    let _ = std::fs::remove_dir_all(&dir);
}
