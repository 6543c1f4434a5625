//! The UI's state and what each key does. No terminal here: [`App::key`] takes a key and
//! returns what the event loop must do, so scripted sessions drive it headlessly.

mod drive;
mod log;
mod play;
mod quit;
mod why;

pub use super::keymap::{Action, Binding, KEYMAP, Key, action_of};
pub use drive::{Drive, inputs_label};
pub use play::{Play, command_label};

use super::analysis::Analysis;
use super::analysis::Decisions;
use super::theme::Theme;
use super::worker::{Done, Job, Update};
use crate::revision::Proposal;
use crate::session::Weakening;
use std::path::PathBuf;
use std::sync::Arc;

/// The status message while a changed file is re-synthesized.
const RELOADING: &str = "file changed: re-synthesizing";
/// The status message after a cancel; a later result replaces it.
const CANCELLED: &str = "cancelled: the last result is shown";

/// Everything that changes the UI, in one type: the runtime (`tui.rs`) turns terminal input,
/// worker updates and the file watcher's events into messages, hands each to
/// [`App::update`] and carries out the [`Effect`] it returns. Tests drive a session through
/// the same function.
pub enum Msg {
    Key(Key),
    /// A click on the map cell at `(row, col)`.
    ClickCell {
        row: usize,
        col: usize,
    },
    /// An update of the worker's job.
    Worker(Done),
    /// The watched file changed on disk (debounced), or the editor returned: read it again.
    FileChanged,
    /// The file as another thread read it after a change ([`read_spec`]).
    FileRead(Result<std::sync::Arc<str>, String>),
}

/// What the runtime does after a message.
#[derive(Debug, PartialEq, Eq)]
pub enum Effect {
    None,
    Quit,
    /// Start a synthesis job.
    Synthesize,
    /// Write the revised spec.
    Write,
    /// Write the revised spec next to the file under another name (`w` found the usual one
    /// taken by a file this session did not write).
    WriteAlternative,
    /// Write the revised spec, then quit if that succeeded ([`App::unwritten`] is 0).
    WriteAndQuit,
    /// Open the file in `$EDITOR`, at `line` (1-based) when given.
    Edit {
        line: Option<usize>,
    },
    /// Stop the running synthesis.
    Cancel,
    /// Expand these states of the shown counterstrategy, off the UI thread (play mode).
    Expand(Vec<usize>),
}

/// An entry of the revisions list: an accepted revision group, a proposal of this round
/// still open, or a rejected one (`accepted` and `rejected` both false: open).
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub proposal: Proposal,
    pub accepted: bool,
    pub rejected: bool,
}

impl Entry {
    /// Neither accepted nor rejected.
    pub fn open(&self) -> bool {
        !self.accepted && !self.rejected
    }
}

/// Everything on screen.
pub struct App {
    /// The file as read (never modified by the UI); shared with the worker's jobs, which a
    /// 50 MB file would otherwise make slow to copy on every job.
    pub source: std::sync::Arc<str>,
    pub path: PathBuf,
    /// What the title bar calls the task.
    pub name: String,
    /// The last good analysis; kept on screen while a new one runs or when it fails.
    pub analysis: Option<Analysis>,
    /// A parse or engine error of the latest job (shown in its panel).
    pub error: Option<String>,
    /// Accepted proposals, in the order they were accepted (earlier rounds first).
    pub accepted: Vec<Proposal>,
    /// Rejected proposals, in the order they were rejected: never proposed again.
    pub rejected: Vec<Proposal>,
    /// Guarantees dropped from the why view (weakening, when the robot is to blame), in the
    /// order they were dropped.
    pub weakened: Vec<Weakening>,
    /// The next result moves the selection to its first open proposal (after an accept).
    select_open: bool,
    pub selected: usize,
    pub expanded: bool,
    pub step: usize,
    pub help: bool,
    pub theme: Theme,
    pub themes: Vec<String>,
    /// Jobs sent; the latest one's result is the one shown.
    pub generation: u64,
    pub busy: bool,
    /// A message in the status bar (written file, theme error, …).
    pub message: Option<String>,
    /// The last message that spoke of the result on screen ("nothing to cancel", "the task
    /// is realizable: …"): while the status bar still shows it, the next job or the next
    /// result clears it, for it may no longer hold. Other messages tell of something done
    /// (a file written) and stay until replaced.
    message_of_result: Option<String>,
    /// Show times in the status bar (off for deterministic snapshots).
    pub show_times: bool,
    /// The embedded example (no file on disk to watch, edit or write next to).
    pub embedded: bool,
    /// The file is being watched.
    pub watching: bool,
    /// What the watch last saw of the file (`None`: present and read).
    pub file_state: Option<String>,
    /// The selected map cell `(row, col)` in selection mode.
    pub cursor: Option<(usize, usize)>,
    /// The map's zoom level (an index of [`crate::tui::view::ZOOM_LEVELS`]); `None`: the
    /// most detailed level at which the whole map fits.
    pub zoom: Option<usize>,
    /// Play mode: the user is the robot, the environment plays its counterstrategy.
    pub play: Option<Play>,
    /// Play mode of a realizable task: the user is the environment, the robot plays its
    /// controller.
    pub drive: Option<Drive>,
    /// The why view is open, with this line of the diagnosis's core selected.
    pub why: Option<usize>,
    /// What the running job is computing.
    pub stage: Option<String>,
    /// `w` (or `w` at the quit question) was pressed while the result for the current
    /// decisions was still being computed: the write follows when it is in.
    write_when_ready: Option<Effect>,
    /// The revised copy this session wrote and the text it wrote there (it may be replaced
    /// without asking while it still holds that text).
    pub written: Option<PathBuf>,
    pub written_text: Option<String>,
    /// The next `w` replaces a revised copy this session did not write (and `n` writes
    /// [`Self::alternative`] instead).
    pub overwrite_armed: bool,
    /// A free name beside the file, offered when the revised copy's name is taken.
    pub alternative: Option<PathBuf>,
    /// The accepted revisions and dropped guarantees as of the last successful write
    /// (`None`: never written).
    pub written_decisions: Option<(Vec<Proposal>, Vec<Weakening>)>,
    /// `q` asked whether to write the unwritten revisions first.
    pub quit_asked: bool,
    /// Every status message of the session, oldest first ([`Self::log_message`]).
    pub log: Vec<String>,
    /// The message log is open (`m`).
    pub log_open: bool,
    /// Largest BDD a synthesis may build (`--node-budget`).
    pub node_budget: usize,
    /// Largest counterstrategy extracted whole (`--state-budget`).
    pub state_budget: usize,
}

impl App {
    pub fn new(source: String, path: PathBuf, name: String, theme: Theme) -> App {
        let source: std::sync::Arc<str> = source.into();
        App {
            source,
            path,
            name,
            analysis: None,
            error: None,
            accepted: Vec::new(),
            rejected: Vec::new(),
            weakened: Vec::new(),
            select_open: false,
            selected: 0,
            expanded: false,
            step: 0,
            help: false,
            theme,
            themes: super::theme::BUILT_IN
                .iter()
                .map(|(n, _)| (*n).to_string())
                .collect(),
            generation: 0,
            busy: false,
            message: None,
            message_of_result: None,
            show_times: true,
            embedded: false,
            watching: false,
            file_state: None,
            cursor: None,
            zoom: None,
            play: None,
            drive: None,
            why: None,
            stage: None,
            write_when_ready: None,
            written: None,
            written_text: None,
            overwrite_armed: false,
            alternative: None,
            written_decisions: None,
            quit_asked: false,
            log: Vec::new(),
            log_open: false,
            node_budget: crate::check::DEFAULT_NODE_BUDGET,
            state_budget: crate::session::DEFAULT_STATE_BUDGET,
        }
    }

    /// The map's size `(rows, cols)`, when there is a map.
    pub fn map_size(&self) -> Option<(usize, usize)> {
        let ws = self.analysis.as_ref()?.workspace.as_ref()?;
        Some((ws.rows, ws.cols))
    }

    /// A click on map cell `(row, col)`: selection mode on that cell (play mode stays on,
    /// help and the why view close).
    pub fn click_cell(&mut self, row: usize, col: usize) {
        self.help = false;
        self.why = None;
        if self.map_size().is_some() {
            self.cursor = Some((row, col));
        }
    }

    /// Selection mode: arrows move the cursor, esc or s leaves.
    fn cursor_key(&mut self, key: Key) -> Option<Effect> {
        let (row, col) = self.cursor?;
        let (rows, cols) = self.map_size()?;
        let moved = match key {
            Key::Up | Key::Char('k') => (row.saturating_sub(1), col),
            Key::Down | Key::Char('j') => ((row + 1).min(rows - 1), col),
            Key::Left | Key::Char('h') => (row, col.saturating_sub(1)),
            Key::Right | Key::Char('l') => (row, (col + 1).min(cols - 1)),
            // Ten cells at a time, and to the map's edges, for big maps.
            Key::Char('K') => (row.saturating_sub(10), col),
            Key::Char('J') => ((row + 10).min(rows - 1), col),
            Key::Char('H') => (row, col.saturating_sub(10)),
            Key::Char('L') => (row, (col + 10).min(cols - 1)),
            Key::Home => (row, 0),
            Key::End => (row, cols - 1),
            Key::Esc | Key::Char('s') | Key::Char('q') => {
                self.cursor = None;
                return Some(Effect::None);
            }
            _ => return None,
        };
        self.cursor = Some(moved);
        Some(Effect::None)
    }

    /// Zooms the map in (`-1`) or out (`+1`) from the level shown. Auto (`None`) counts as
    /// one character per cell, the level it picks for a map that does not fit.
    fn zoom_by(&mut self, by: isize) {
        let last = crate::tui::view::ZOOM_LEVELS.len() - 1;
        let now = self.zoom.unwrap_or(1);
        let next = now.saturating_add_signed(by).min(last);
        self.zoom = Some(next);
        let (width, scale) = crate::tui::view::ZOOM_LEVELS[next];
        self.message = Some(match (width, scale) {
            (2, _) => "zoom: two characters a cell".to_string(),
            (_, 1) => "zoom: one character a cell".to_string(),
            (_, k) => format!("zoom: a {k}×{k} block of cells a character"),
        });
    }

    /// Re-reads the file after a change on disk; `true` when its text changed (then the
    /// caller re-synthesizes). A missing file is survived: the last text and result stay.
    pub fn reload_from_disk(&mut self) -> bool {
        self.file_read(read_spec(&self.path))
    }

    /// Takes the file's text (or why it cannot be read) after a change on disk; `true` when
    /// the text changed.
    pub fn file_read(&mut self, read: Result<std::sync::Arc<str>, String>) -> bool {
        match read {
            Ok(text) => {
                self.file_state = None;
                if *text == *self.source {
                    return false;
                }
                self.source = text;
                self.message = Some(RELOADING.into());
                true
            }
            Err(state) => {
                self.file_state = Some(state);
                false
            }
        }
    }

    /// The round of Algorithm 1 on screen, as the session counts them: 1 for the task as read,
    /// one more for each new set of accepted revisions (1 while the first is computed).
    pub fn round(&self) -> usize {
        self.analysis.as_ref().map_or(1, |a| a.round)
    }

    /// Whether the result on screen was computed with the decisions the user has made (no
    /// toggle is still being synthesized): its revised text is theirs.
    pub fn result_is_current(&self) -> bool {
        !self.busy
            && self.analysis.as_ref().is_some_and(|a| {
                a.decisions.accepted == self.accepted && a.decisions.weakened == self.weakened
            })
    }

    /// `w`: the write of the result on screen's revised text, or, while the result for the
    /// current decisions is computed, the same write as soon as it is in.
    pub(super) fn write(&mut self, effect: Effect) -> Effect {
        if self.result_is_current() {
            return effect;
        }
        self.message = Some("synthesizing the accepted revisions: written when done".into());
        self.write_when_ready = Some(effect);
        Effect::None
    }

    /// Shows `text` in the status bar as a word on the result on screen, which the next job
    /// or result clears ([`Self::message_of_result`]).
    pub(super) fn say_of_result(&mut self, text: impl Into<String>) {
        let text = text.into();
        self.message = Some(text.clone());
        self.message_of_result = Some(text);
    }

    /// Clears a message that speaks of the result on screen, or says the file is being
    /// re-synthesized or was cancelled: a new job or result makes it stale.
    fn clear_stale_message(&mut self) {
        let of_result = self.message.is_some() && self.message == self.message_of_result;
        if of_result || matches!(self.message.as_deref(), Some(RELOADING | CANCELLED)) {
            self.message = None;
        }
        self.message_of_result = None;
    }

    /// The next synthesis job (and marks the UI busy).
    pub fn job(&mut self) -> Job {
        if self.message.as_deref() != Some(RELOADING) {
            self.clear_stale_message();
        }
        self.generation += 1;
        self.busy = true;
        Job {
            generation: self.generation,
            source: self.source.clone(),
            path: self.path.clone(),
            decisions: Decisions {
                accepted: self.accepted.clone(),
                rejected: self.rejected.clone(),
                weakened: self.weakened.clone(),
            },
            node_budget: self.node_budget,
            state_budget: self.state_budget,
        }
    }

    /// A worker update: shown when it answers the latest job. Play mode's expansions may ask
    /// for more ([`Effect::Expand`]).
    pub fn finished(&mut self, generation: u64, update: Update) -> Effect {
        let before = self.message.clone();
        let effect = self.finished_update(generation, update);
        self.log_message(before.as_deref());
        effect
    }

    fn finished_update(&mut self, generation: u64, update: Update) -> Effect {
        // Expansions belong to the counterstrategy on screen, whichever job made it.
        if let Update::Expanded { counter, result } = update {
            let shown = self.analysis.as_ref().and_then(|a| a.counter.as_ref());
            if !shown.is_some_and(|c| Arc::ptr_eq(c, &counter)) {
                return Effect::None;
            }
            return self.expanded_states(result);
        }
        if generation != self.generation {
            return Effect::None;
        }
        match update {
            Update::Stage(what) => {
                // A late progress report of a job whose result is already shown is dropped.
                let pending = self.analysis.as_ref().is_some_and(|a| a.pending);
                if self.busy || pending {
                    self.stage = Some(what);
                }
            }
            Update::Analysis(result) => {
                self.busy = false;
                self.stage = None;
                self.clear_stale_message();
                match result {
                    Ok(a) => {
                        self.play = None;
                        self.drive = None;
                        self.analysis = Some(*a);
                        self.show_why_of_new_analysis();
                        self.error = None;
                        self.step = 0;
                        let entries = self.entries();
                        let open = entries.iter().position(Entry::open);
                        self.selected = match open {
                            Some(i) if std::mem::take(&mut self.select_open) => i,
                            _ => self.selected.min(entries.len().saturating_sub(1)),
                        };
                    }
                    Err(e) => self.error = Some(e),
                }
                if self.result_is_current()
                    && let Some(write) = self.write_when_ready.take()
                {
                    return write;
                }
            }
            Update::Expanded { .. } => {}
            Update::Execution(result) => {
                self.stage = None;
                if let Some(a) = self.analysis.as_mut().filter(|a| a.pending) {
                    match result {
                        Ok(e) => a.add(e),
                        Err(e) => {
                            a.pending = false;
                            a.note = Some(format!("no execution: {e}"));
                        }
                    }
                }
            }
        }
        Effect::None
    }

    /// Stops the running job: the last result stays, and a toggle that started the job is
    /// undone (the accepted revisions go back to those of the result on screen).
    fn cancel(&mut self) -> Effect {
        let pending = self.analysis.as_ref().is_some_and(|a| a.pending);
        if !self.busy && !pending {
            self.say_of_result("nothing to cancel");
            return Effect::None;
        }
        // Updates of the cancelled job are dropped from now on.
        self.generation += 1;
        self.busy = false;
        self.stage = None;
        if let Some(shown) = self.analysis.as_ref().map(|a| a.decisions.clone())
            && (shown.accepted != self.accepted || shown.weakened != self.weakened)
        {
            self.accepted = shown.accepted;
            self.weakened = shown.weakened;
            self.select_open = false;
        }
        self.write_when_ready = None;
        if let Some(a) = self.analysis.as_mut().filter(|a| a.pending) {
            a.pending = false;
            a.note = Some("cancelled: press r to compute it again".into());
        }
        self.message = Some(CANCELLED.into());
        Effect::Cancel
    }

    /// The revisions list: accepted groups first, then this round's open proposals, then the
    /// rejected ones (so rejecting one selects the next open proposal in its place).
    pub fn entries(&self) -> Vec<Entry> {
        let entry = |p: &Proposal, accepted, rejected| Entry {
            proposal: p.clone(),
            accepted,
            rejected,
        };
        let mut out: Vec<Entry> = self
            .accepted
            .iter()
            .map(|p| entry(p, true, false))
            .collect();
        if let Some(a) = &self.analysis {
            // While the next round is computed, the shown proposals are the last round's: the
            // ones just accepted are listed once, as accepted.
            out.extend(
                a.proposals
                    .iter()
                    .filter(|p| !self.accepted.contains(p) && !self.is_rejected(p))
                    .map(|p| entry(p, false, false)),
            );
        }
        out.extend(self.rejected.iter().map(|p| entry(p, false, true)));
        out
    }

    /// `p` was rejected, as the session tells ([`crate::session::refused_by`]): each of its
    /// formulas belongs to a rejected proposal.
    fn is_rejected(&self, p: &Proposal) -> bool {
        crate::session::refused_by(&self.rejected, p)
    }

    /// Steps of the execution shown: the counterstrategy's, or the controller's.
    fn steps(&self) -> usize {
        let Some(a) = &self.analysis else {
            return 0;
        };
        match (&a.trace, &a.run) {
            (Some(t), _) => t.steps.len(),
            (None, Some(run)) => run.steps.len(),
            (None, None) => 0,
        }
    }

    /// The one entry point of the UI's state: applies `msg` and says what the runtime must
    /// do (start a job, write a file, open the editor, quit).
    pub fn update(&mut self, msg: Msg) -> Effect {
        match msg {
            Msg::Key(key) => self.key(key),
            Msg::ClickCell { row, col } => {
                self.click_cell(row, col);
                Effect::None
            }
            Msg::Worker(done) => self.finished(done.generation, done.update),
            Msg::FileChanged => self.update(Msg::FileRead(read_spec(&self.path))),
            Msg::FileRead(read) => {
                let before = self.message.clone();
                let changed = self.file_read(read);
                self.log_message(before.as_deref());
                if changed {
                    Effect::Synthesize
                } else {
                    Effect::None
                }
            }
        }
    }

    /// Handles one key.
    pub fn key(&mut self, key: Key) -> Effect {
        let before = self.message.clone();
        let effect = self.key_effect(key);
        self.log_message(before.as_deref());
        effect
    }

    fn key_effect(&mut self, key: Key) -> Effect {
        if let Some(effect) = self.log_key(key) {
            return effect;
        }
        if let Some(effect) = self.quit_key(key) {
            return effect;
        }
        if self.overwrite_armed && key == Key::Char('n') {
            self.overwrite_armed = false;
            return Effect::WriteAlternative;
        }
        if key != Key::Char('w') {
            self.overwrite_armed = false;
        }
        if self.help {
            // Any key closes the help; Ctrl-C still quits (asking first when work would be
            // lost), `q` and esc only leave the overlay.
            self.help = false;
            return match key {
                Key::CtrlC => self.request_quit(),
                _ => Effect::None,
            };
        }
        if let Some(effect) = self.why_key(key) {
            return effect;
        }
        if let Some(effect) = self.cursor_key(key) {
            return effect;
        }
        if let Some(effect) = self.play_key(key) {
            return effect;
        }
        if let Some(effect) = self.drive_key(key) {
            return effect;
        }
        let Some(action) = action_of(key) else {
            return Effect::None;
        };
        self.act(action)
    }

    /// Carries out an action of the main view ([`KEYMAP`]).
    fn act(&mut self, action: Action) -> Effect {
        let entries = self.entries().len();
        match action {
            Action::Play => {
                let controller = self.analysis.as_ref().and_then(|a| a.controller.clone());
                return match controller {
                    Some(c) => self.start_drive(&c),
                    None => self.start_play(),
                };
            }
            Action::SelectCell => {
                if let Some((_, cols)) = self.map_size() {
                    // Start on the robot's cell, or the top-left corner.
                    let at = self
                        .analysis
                        .as_ref()
                        .and_then(|a| a.placed.get(self.step))
                        .and_then(|p| p.square)
                        .map_or((0, 0), |k| (k as usize / cols, k as usize % cols));
                    self.cursor = Some(at);
                }
            }
            Action::Quit => return self.request_quit(),
            Action::Help => self.help = true,
            Action::Messages => self.log_open = true,
            Action::Collapse => self.expanded = false,
            Action::Up => self.selected = self.selected.saturating_sub(1),
            Action::Down => {
                self.selected = (self.selected + 1).min(entries.saturating_sub(1));
            }
            Action::Expand => self.expanded = !self.expanded,
            Action::NextStep => {
                self.step = (self.step + 1).min(self.steps().saturating_sub(1));
            }
            Action::PreviousStep => self.step = self.step.saturating_sub(1),
            Action::FirstStep => self.step = 0,
            Action::LastStep => self.step = self.steps().saturating_sub(1),
            Action::ZoomIn => self.zoom_by(-1),
            Action::ZoomOut => self.zoom_by(1),
            Action::Jump => {
                self.step = match self.analysis.as_ref().and_then(|a| a.trace.as_ref()) {
                    Some(t) => match &t.ending {
                        crate::strategy::trace::Ending::Livelock { cycle_start, .. } => {
                            *cycle_start
                        }
                        crate::strategy::trace::Ending::Deadlock { .. } => {
                            t.steps.len().saturating_sub(1)
                        }
                    },
                    None if self.analysis.as_ref().is_some_and(|a| a.run.is_some()) => {
                        self.say_of_result("the task is realizable: no failure to jump to");
                        self.step
                    }
                    None => 0,
                };
            }
            Action::Toggle => return self.toggle(),
            Action::Reject => return self.reject(),
            Action::Write => return self.write(Effect::Write),
            Action::Edit => return self.edit(None),
            Action::Why => self.open_why(),
            Action::Resynthesize => return Effect::Synthesize,
            Action::Cancel => return self.cancel(),
            Action::NextTheme => self.next_theme(),
        }
        Effect::None
    }

    /// Opens `$EDITOR` on the file, at `line` when given; the embedded example has no file.
    fn edit(&mut self, line: Option<usize>) -> Effect {
        if self.embedded {
            self.message = Some(
                "the embedded example has no file to edit: open a file with `specmend FILE`".into(),
            );
            return Effect::None;
        }
        Effect::Edit { line }
    }

    /// Accepts the selected proposal (a rejected one too) or takes an accepted one back; then
    /// re-synthesizes. After an accept, the next result selects its first open proposal.
    fn toggle(&mut self) -> Effect {
        let entries = self.entries();
        let Some(entry) = entries.get(self.selected) else {
            return Effect::None;
        };
        if entry.accepted {
            self.accepted.retain(|p| p != &entry.proposal);
        } else {
            self.rejected.retain(|p| p != &entry.proposal);
            self.accepted.push(entry.proposal.clone());
            self.select_open = true;
        }
        Effect::Synthesize
    }

    /// Rejects the selected proposal (an accepted one is taken back first: re-synthesizes),
    /// or takes a rejection back. When no proposal of the round is left open, the round goes
    /// on to its next candidates (Algorithm 1's livelock step): re-synthesizes.
    fn reject(&mut self) -> Effect {
        let entries = self.entries();
        let Some(entry) = entries.get(self.selected) else {
            return Effect::None;
        };
        if entry.rejected {
            self.rejected.retain(|p| p != &entry.proposal);
            return Effect::None;
        }
        self.rejected.push(entry.proposal.clone());
        if entry.accepted {
            self.accepted.retain(|p| p != &entry.proposal);
            return Effect::Synthesize;
        }
        if self.entries().iter().any(Entry::open) {
            Effect::None
        } else {
            Effect::Synthesize
        }
    }

    fn next_theme(&mut self) {
        let at = self
            .themes
            .iter()
            .position(|n| *n == self.theme.name)
            .map_or(0, |i| (i + 1) % self.themes.len());
        match super::theme::Theme::named(&self.themes[at]) {
            Ok(t) => {
                self.message = Some(format!("theme: {}", t.name));
                self.theme = t;
            }
            Err(e) => self.message = Some(e),
        }
    }

    /// The revised file's path: `FILE.revised.toml`.
    pub fn revised_path(&self) -> PathBuf {
        crate::save::revised_path(&self.path)
    }
}

/// Reads the watched file, or says why it cannot be (what the status bar shows, the last
/// version staying on screen). Any thread may run it: the UI's event loop reads on another
/// thread, so a large file never holds up the keys.
pub fn read_spec(path: &std::path::Path) -> Result<std::sync::Arc<str>, String> {
    // Only a regular file is read: a named pipe put in its place would block until some
    // program wrote to it.
    if let Ok(meta) = std::fs::metadata(path)
        && !meta.is_file()
    {
        let what = if meta.is_dir() {
            "is now a directory"
        } else {
            "is not a regular file (a pipe or a device)"
        };
        return Err(format!("the file {what}: last version shown"));
    }
    crate::load::read_text(path).map(Into::into).map_err(|e| {
        if e.kind() == std::io::ErrorKind::NotFound {
            format!("the file is gone ({e}): last version shown")
        } else {
            format!("the file cannot be read ({e}): last version shown")
        }
    })
}
