//! The UI's state and what each key does. No terminal here: [`App::key`] takes a key and
//! returns what the event loop must do, so scripted sessions drive it headlessly.

use super::analysis::Analysis;
use super::theme::Theme;
use super::worker::{Job, Update};
use crate::revision::{Proposal, Revision};
use std::path::PathBuf;

/// The status message while a changed file is re-synthesized.
const RELOADING: &str = "file changed: re-synthesizing";

/// One key binding, as the help overlay lists it.
pub struct Binding {
    pub keys: &'static str,
    pub what: &'static str,
}

/// Every binding (the help overlay is generated from this list).
pub const KEYMAP: [Binding; 16] = [
    Binding {
        keys: "q, Ctrl-C",
        what: "quit",
    },
    Binding {
        keys: "?",
        what: "show or hide this help",
    },
    Binding {
        keys: "↑ ↓ / k j",
        what: "select a revision",
    },
    Binding {
        keys: "space",
        what: "accept or reject the selected revision (re-synthesizes)",
    },
    Binding {
        keys: "enter",
        what: "show or hide the selected revision's formulas",
    },
    Binding {
        keys: "→ ← / l h",
        what: "next / previous step of the execution",
    },
    Binding {
        keys: "g",
        what: "jump to the deadlock, or to the livelock cycle",
    },
    Binding {
        keys: "0",
        what: "back to the first step",
    },
    Binding {
        keys: "w",
        what: "write the accepted revisions to FILE.revised.toml",
    },
    Binding {
        keys: "e",
        what: "edit the file in $EDITOR, re-synthesize after",
    },
    Binding {
        keys: "s, click",
        what: "select a map cell to see what lives there",
    },
    Binding {
        keys: "p",
        what: "play the robot from this step: ← → pick, enter or 1-9 take",
    },
    Binding {
        keys: "o",
        what: "in play: another successor of the last command",
    },
    Binding {
        keys: "t",
        what: "next theme",
    },
    Binding {
        keys: "r",
        what: "re-synthesize",
    },
    Binding {
        keys: "c",
        what: "cancel the running synthesis (the last result stays)",
    },
];

/// A key, as the UI understands it (independent of the terminal library).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    Char(char),
    Up,
    Down,
    Left,
    Right,
    Enter,
    CtrlC,
    Esc,
}

/// What the event loop does after a key.
#[derive(Debug, PartialEq, Eq)]
pub enum Effect {
    None,
    Quit,
    /// Start a synthesis job.
    Synthesize,
    /// Write the revised spec.
    Write,
    /// Open the file in `$EDITOR`.
    Edit,
    /// Stop the running synthesis.
    Cancel,
}

/// An entry of the revisions list: an accepted revision group, or a proposal of this round.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub proposal: Proposal,
    pub accepted: bool,
}

/// Everything on screen.
pub struct App {
    /// The file as read (never modified by the UI).
    pub source: String,
    pub path: PathBuf,
    /// What the title bar calls the task.
    pub name: String,
    /// The last good analysis; kept on screen while a new one runs or when it fails.
    pub analysis: Option<Analysis>,
    /// A parse or engine error of the latest job (shown in its panel).
    pub error: Option<String>,
    /// Accepted proposals, in the order they were accepted (earlier rounds first).
    pub accepted: Vec<Proposal>,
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
    /// Rounds of Algorithm 1 so far (1 + number of accept/reject changes).
    pub round: usize,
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
    /// Play mode: the user is the robot, the environment plays its counterstrategy.
    pub play: Option<Play>,
    /// What the running job is computing.
    pub stage: Option<String>,
    /// The accepted proposals of the analysis on screen (a cancel goes back to them).
    pub shown_accepted: Vec<Proposal>,
    /// The revised copy this session wrote (it may be replaced without asking).
    pub written: Option<PathBuf>,
    /// The next `w` replaces a revised copy this session did not write.
    pub overwrite_armed: bool,
    /// Largest BDD a synthesis may build (`--node-budget`).
    pub node_budget: usize,
}

/// A game of the user (as the robot) against the counterstrategy.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Play {
    /// Counterstrategy states visited, the current one last.
    pub path: Vec<usize>,
    /// The commands taken: `(state, index of the move)`, one per step after the first.
    pub moves: Vec<(usize, usize)>,
    /// The command `enter` takes (index into the current state's moves; `← →` choose).
    pub choice: usize,
    /// What happened at the last key (a refused move and why, a deadlock, a goal).
    pub said: Option<String>,
}

impl App {
    pub fn new(source: String, path: PathBuf, name: String, theme: Theme) -> App {
        App {
            source,
            path,
            name,
            analysis: None,
            error: None,
            accepted: Vec::new(),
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
            round: 1,
            show_times: true,
            embedded: false,
            watching: false,
            file_state: None,
            cursor: None,
            play: None,
            stage: None,
            shown_accepted: Vec::new(),
            written: None,
            overwrite_armed: false,
            node_budget: crate::check::DEFAULT_NODE_BUDGET,
        }
    }

    /// Play mode keys: `1`–`9` take that command, `o` lets the abstraction take the robot to
    /// another successor of the last command, `esc` or `p` leaves.
    fn play_key(&mut self, key: Key) -> Option<Effect> {
        let play = self.play.as_mut()?;
        let counter = self.analysis.as_ref()?.counter.clone()?;
        let mut explorer = counter
            .explorer
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        match key {
            Key::Esc | Key::Char('p') => {
                self.play = None;
                Some(Effect::None)
            }
            Key::Char('o') => {
                let (Some(&(from, index)), Some(&now)) = (play.moves.last(), play.path.last())
                else {
                    play.said = Some("no command taken yet: nothing to choose".into());
                    return Some(Effect::None);
                };
                let followed = successors_of(&explorer.strategy().states[from].moves[index]);
                let at = followed.iter().position(|&s| s == now).unwrap_or(0);
                let next = followed[(at + 1) % followed.len()];
                if let Err(e) = explorer.expand(next) {
                    play.said = Some(format!("cannot follow: {e}"));
                    return Some(Effect::None);
                }
                *play.path.last_mut()? = next;
                play.said = Some(format!(
                    "the abstraction takes the robot to outcome {} of {} of that command",
                    (at + 1) % followed.len() + 1,
                    followed.len()
                ));
                Some(Effect::None)
            }
            Key::Left | Key::Right | Key::Char('h' | 'l') => {
                let at = *play.path.last()?;
                let n = explorer.strategy().states[at].moves.len().max(1);
                play.choice = if matches!(key, Key::Left | Key::Char('h')) {
                    (play.choice + n - 1) % n
                } else {
                    (play.choice + 1) % n
                };
                Some(Effect::None)
            }
            Key::Enter | Key::Char('1'..='9') => {
                let at = *play.path.last()?;
                let state = explorer.strategy().states[at].clone();
                let index = match key {
                    Key::Char(c) => c as usize - '1' as usize,
                    _ => play.choice,
                };
                let Some(m) = state.moves.get(index) else {
                    play.said = Some(format!("there is no command {} here", index + 1));
                    return Some(Effect::None);
                };
                let loaded = &counter.loaded;
                if m.breaks_safety {
                    let broken = crate::strategy::trace::broken_at(
                        loaded,
                        explorer.strategy(),
                        at,
                        self.node_budget,
                    )
                    .unwrap_or_default();
                    let name = command_label(loaded, &explorer.strategy().command_vars, &m.command);
                    let why = broken
                        .iter()
                        .find(|b| b.command == name)
                        .map(|b| format!("it may lead to {}, breaking `{}`", b.cell, b.guarantee))
                        .unwrap_or_else(|| "it breaks a guarantee".into());
                    play.said = Some(format!("refused: {name}: {why}"));
                    return Some(Effect::None);
                }
                // The abstraction answers as the counterstrategy does (`o` picks another).
                let Some(&next) = successors_of(m).first() else {
                    play.said = Some(
                        "this move leaves the environment's winning region: the robot escapes"
                            .into(),
                    );
                    return Some(Effect::None);
                };
                match explorer.expand(next) {
                    Ok(s) => {
                        let deadlock = s.deadlock;
                        play.path.push(next);
                        play.moves.push((at, index));
                        play.choice = 0;
                        play.said = deadlock.then(|| {
                            "the environment sets its input: no possible system moves (a deadlock)"
                                .into()
                        });
                    }
                    Err(e) => play.said = Some(format!("cannot follow: {e}")),
                }
                Some(Effect::None)
            }
            Key::Char('q') | Key::CtrlC => None,
            _ => Some(Effect::None),
        }
    }

    /// The map's size `(rows, cols)`, when there is a map.
    pub fn map_size(&self) -> Option<(usize, usize)> {
        let ws = self.analysis.as_ref()?.workspace.as_ref()?;
        Some((ws.rows, ws.cols))
    }

    /// A click on map cell `(row, col)`: selection mode on that cell (play mode stays on,
    /// help closes).
    pub fn click_cell(&mut self, row: usize, col: usize) {
        self.help = false;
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
            Key::Esc | Key::Char('s') => {
                self.cursor = None;
                return Some(Effect::None);
            }
            _ => return None,
        };
        self.cursor = Some(moved);
        Some(Effect::None)
    }

    /// Re-reads the file after a change on disk; `true` when its text changed (then the
    /// caller re-synthesizes). A missing file is survived: the last text and result stay.
    pub fn reload_from_disk(&mut self) -> bool {
        match std::fs::read_to_string(&self.path) {
            Ok(text) => {
                self.file_state = None;
                if text == self.source {
                    return false;
                }
                self.source = text;
                self.message = Some(RELOADING.into());
                true
            }
            Err(e) => {
                self.file_state = Some(format!("the file is gone ({e}): last version shown"));
                false
            }
        }
    }

    /// The revisions the next job adds to the file.
    pub fn accepted_revisions(&self) -> Vec<Revision> {
        self.accepted
            .iter()
            .flat_map(|p| p.revisions.iter().cloned())
            .collect()
    }

    /// The next synthesis job (and marks the UI busy).
    pub fn job(&mut self) -> Job {
        self.generation += 1;
        self.busy = true;
        Job {
            generation: self.generation,
            source: self.source.clone(),
            path: self.path.clone(),
            accepted: self.accepted_revisions(),
            node_budget: self.node_budget,
        }
    }

    /// A worker update: shown when it answers the latest job.
    pub fn finished(&mut self, generation: u64, update: Update) {
        if generation != self.generation {
            return;
        }
        match update {
            Update::Stage(what) => self.stage = Some(what),
            Update::Analysis(result) => {
                self.busy = false;
                self.stage = None;
                if self.message.as_deref() == Some(RELOADING) {
                    self.message = None;
                }
                match result {
                    Ok(a) => {
                        self.play = None;
                        self.analysis = Some(*a);
                        self.error = None;
                        self.step = 0;
                        self.shown_accepted = self.accepted.clone();
                        self.selected = self.selected.min(self.entries().len().saturating_sub(1));
                    }
                    Err(e) => self.error = Some(e),
                }
            }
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
    }

    /// Stops the running job: the last result stays, and a toggle that started the job is
    /// undone (the accepted revisions go back to those of the result on screen).
    fn cancel(&mut self) -> Effect {
        let pending = self.analysis.as_ref().is_some_and(|a| a.pending);
        if !self.busy && !pending {
            self.message = Some("nothing to cancel".into());
            return Effect::None;
        }
        // Updates of the cancelled job are dropped from now on.
        self.generation += 1;
        self.busy = false;
        self.stage = None;
        if self.accepted != self.shown_accepted {
            self.accepted = self.shown_accepted.clone();
            self.round = self.round.saturating_sub(1).max(1);
        }
        if let Some(a) = self.analysis.as_mut().filter(|a| a.pending) {
            a.pending = false;
            a.note = Some("cancelled: press r to compute it again".into());
        }
        self.message = Some("cancelled: the last result is shown".into());
        Effect::Cancel
    }

    /// The revisions list: accepted groups first, then this round's proposals.
    pub fn entries(&self) -> Vec<Entry> {
        let mut out: Vec<Entry> = self
            .accepted
            .iter()
            .map(|p| Entry {
                proposal: p.clone(),
                accepted: true,
            })
            .collect();
        if let Some(a) = &self.analysis {
            // While the next round is computed, the shown proposals are the last round's: the
            // ones just accepted are listed once, as accepted.
            out.extend(
                a.proposals
                    .iter()
                    .filter(|p| !self.accepted.contains(p))
                    .map(|p| Entry {
                        proposal: p.clone(),
                        accepted: false,
                    }),
            );
        }
        out
    }

    fn steps(&self) -> usize {
        self.analysis
            .as_ref()
            .and_then(|a| a.trace.as_ref())
            .map_or(0, |t| t.steps.len())
    }

    /// Handles one key.
    pub fn key(&mut self, key: Key) -> Effect {
        if key != Key::Char('w') {
            self.overwrite_armed = false;
        }
        if self.help {
            return match key {
                Key::Char('q') | Key::CtrlC => Effect::Quit,
                _ => {
                    self.help = false;
                    Effect::None
                }
            };
        }
        if let Some(effect) = self.cursor_key(key) {
            return effect;
        }
        if let Some(effect) = self.play_key(key) {
            return effect;
        }
        let entries = self.entries().len();
        match key {
            Key::Char('p') => {
                // From the execution's current step (or the first initial state).
                let start = self.analysis.as_ref().and_then(|a| {
                    let counter = a.counter.as_ref()?;
                    let mut explorer = counter.explorer.lock().ok()?;
                    let id = match a.trace.as_ref().and_then(|t| t.steps.get(self.step)) {
                        Some(step) => step.state,
                        None => explorer.strategy().states.iter().find(|s| s.initial)?.id,
                    };
                    let deadlock = explorer.expand(id).ok()?.deadlock;
                    Some((id, deadlock))
                });
                match start {
                    Some((id, deadlock)) => {
                        self.play = Some(Play {
                            path: vec![id],
                            moves: Vec::new(),
                            choice: 0,
                            said: deadlock.then(|| {
                                "the environment sets its input: no possible system moves (a deadlock)"
                                    .into()
                            }),
                        });
                    }
                    None => {
                        self.message = Some(
                            "nothing to play: the task is realizable, or has no explicit counterstrategy"
                                .into(),
                        );
                    }
                }
            }
            Key::Char('s') if self.map_size().is_some() => {
                // Start on the robot's cell, or the top-left corner.
                let (_, cols) = self.map_size().unwrap_or((1, 1));
                let at = self
                    .analysis
                    .as_ref()
                    .and_then(|a| a.placed.get(self.step))
                    .and_then(|p| p.square)
                    .map_or((0, 0), |k| (k as usize / cols, k as usize % cols));
                self.cursor = Some(at);
            }
            Key::Char('q') | Key::CtrlC => return Effect::Quit,
            Key::Char('?') => self.help = true,
            Key::Esc => self.expanded = false,
            Key::Up | Key::Char('k') => self.selected = self.selected.saturating_sub(1),
            Key::Down | Key::Char('j') => {
                self.selected = (self.selected + 1).min(entries.saturating_sub(1));
            }
            Key::Enter => self.expanded = !self.expanded,
            Key::Right | Key::Char('l') => {
                self.step = (self.step + 1).min(self.steps().saturating_sub(1));
            }
            Key::Left | Key::Char('h') => self.step = self.step.saturating_sub(1),
            Key::Char('0') => self.step = 0,
            Key::Char('g') => {
                self.step = match self.analysis.as_ref().and_then(|a| a.trace.as_ref()) {
                    Some(t) => match &t.ending {
                        crate::strategy::trace::Ending::Livelock { cycle_start, .. } => {
                            *cycle_start
                        }
                        crate::strategy::trace::Ending::Deadlock { .. } => {
                            t.steps.len().saturating_sub(1)
                        }
                    },
                    None => 0,
                };
            }
            Key::Char(' ') => return self.toggle(),
            Key::Char('w') => return Effect::Write,
            Key::Char('e') => return Effect::Edit,
            Key::Char('r') => return Effect::Synthesize,
            Key::Char('c') => return self.cancel(),
            Key::Char('t') => self.next_theme(),
            _ => {}
        }
        Effect::None
    }

    /// Accepts the selected proposal or rejects an accepted one; then re-synthesizes.
    fn toggle(&mut self) -> Effect {
        let entries = self.entries();
        let Some(entry) = entries.get(self.selected) else {
            return Effect::None;
        };
        if entry.accepted {
            self.accepted.retain(|p| p != &entry.proposal);
        } else {
            self.accepted.push(entry.proposal.clone());
        }
        self.round += 1;
        Effect::Synthesize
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
        let stem = self
            .path
            .file_stem()
            .map_or_else(|| "task".into(), |s| s.to_string_lossy().into_owned());
        self.path.with_file_name(format!("{stem}.revised.toml"))
    }
}

/// A command's name from the counterstrategy's command values.
/// A command's name from the counterstrategy's command values: the task's command name, or
/// for a slugs file the outputs that are set (`up counter=2`, or `all off`).
pub fn command_label(
    loaded: &crate::check::Loaded,
    vars: &[crate::logic::VarId],
    command: &[u32],
) -> String {
    if let (Some((task, layout)), Some(&v)) = (&loaded.task, command.first()) {
        return layout.command_name(task, v).unwrap_or_default();
    }
    let set: Vec<String> = vars
        .iter()
        .zip(command)
        .filter(|(_, x)| **x != 0)
        .map(|(&v, &x)| {
            let name = &loaded.game.variables[v].name;
            if loaded.game.variables[v].domain == 2 {
                name.clone()
            } else {
                format!("{name}={x}")
            }
        })
        .collect();
    if set.is_empty() {
        "all off".into()
    } else {
        set.join(" ")
    }
}

/// The followed successors of a counterstrategy move.
fn successors_of(m: &crate::strategy::counter::CounterMove) -> Vec<usize> {
    m.outcomes
        .iter()
        .filter_map(|o| match o.kind {
            crate::strategy::counter::OutcomeKind::Successor(t) => Some(t),
            _ => None,
        })
        .collect()
}
