//! The interactive terminal UI (`specmend [FILE]`): the workspace map with the
//! counterstrategy's execution and the deadlock, committed and cut cells, the revisions to
//! accept or reject (each toggle re-synthesizes in a background worker: the paper's
//! Algorithm 1, interactively), the current step, and a status bar.
//!
//! Layout of the code: [`app`] is the state and the keymap (no terminal), [`view`] draws a
//! frame from it, [`worker`] runs [`analysis`] off the UI thread, [`theme`] reads
//! `themes/*.toml`. This module is the event loop on the real terminal.

pub mod analysis;
pub mod app;
pub mod theme;
pub mod view;
pub mod worker;

use app::{App, Effect, Key};
use crossterm::event::{self, Event, KeyCode, KeyEventKind, KeyModifiers};
use std::path::PathBuf;
use std::time::Duration;

/// Runs the UI on the terminal; the exit code is 0, or 2 when the terminal fails.
pub fn run(source: String, path: PathBuf, name: String, theme: Option<&str>) -> i32 {
    let (theme, message) = match theme.map(theme::Theme::named) {
        None => (theme::Theme::default_theme(), None),
        Some(Ok(t)) => (t, None),
        Some(Err(e)) => (theme::Theme::default_theme(), Some(e)),
    };
    let mut app = App::new(source, path, name, theme);
    app.message = message;
    let worker = worker::Worker::start(|| {});
    worker.submit(app.job());
    // `ratatui::init` enters raw mode and the alternate screen, and restores the terminal on
    // panic; `restore` undoes it on every way out.
    let mut terminal = ratatui::init();
    let result = event_loop(&mut terminal, &mut app, &worker);
    ratatui::restore();
    match result {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("specmend: the terminal failed: {e}");
            2
        }
    }
}

fn event_loop(
    terminal: &mut ratatui::DefaultTerminal,
    app: &mut App,
    worker: &worker::Worker,
) -> std::io::Result<()> {
    loop {
        terminal.draw(|f| view::draw(f, app))?;
        // Idle: block on the terminal (no redraw loop). Busy: poll, so results show up.
        let event = if app.busy {
            if let Ok(done) = worker.results.try_recv() {
                app.finished(done.generation, done.result);
                continue;
            }
            if event::poll(Duration::from_millis(50))? {
                Some(event::read()?)
            } else {
                None
            }
        } else {
            Some(event::read()?)
        };
        let Some(event) = event else { continue };
        let key = match event {
            Event::Key(k) if k.kind != KeyEventKind::Release => match k.code {
                KeyCode::Char('c') if k.modifiers.contains(KeyModifiers::CONTROL) => Key::CtrlC,
                KeyCode::Char(c) => Key::Char(c),
                KeyCode::Up => Key::Up,
                KeyCode::Down => Key::Down,
                KeyCode::Left => Key::Left,
                KeyCode::Right => Key::Right,
                KeyCode::Enter => Key::Enter,
                KeyCode::Esc => Key::Esc,
                _ => continue,
            },
            // A resize just redraws.
            _ => continue,
        };
        match app.key(key) {
            Effect::Quit => return Ok(()),
            Effect::Synthesize => worker.submit(app.job()),
            Effect::Write => write_revised(app),
            Effect::None => {}
        }
    }
}

/// Writes the accepted revisions into a copy of the file (`FILE.revised.toml`), never over
/// the user's file.
pub fn write_revised(app: &mut App) {
    let target = app.revised_path();
    let text = match crate::revision::apply::with_revisions(&app.source, &app.accepted_revisions())
    {
        Ok(t) => t,
        Err(e) => {
            app.message = Some(format!("not written: {e}"));
            return;
        }
    };
    app.message = Some(match std::fs::write(&target, text) {
        Ok(()) => format!("written to {}", target.display()),
        Err(e) => format!("not written to {}: {e}", target.display()),
    });
}
