//! Play mode: the user is the robot against the environment's counterstrategy (like slugs'
//! interactive strategy and LTLMoP's Mopsy). The counterstrategy is expanded as the play
//! reaches its states, never on the UI thread: a state not yet expanded is asked of the
//! worker's expander ([`Effect::Expand`]) and the key is replayed when it is; after each step
//! the next states are asked for ahead, so the play rarely waits.

use super::{App, Effect};
use crate::strategy::counter::Explorer;
use crate::tui::keymap::Key;

/// What the play says when the environment's input leaves the robot no safe command.
const DEADLOCK: &str = "the environment sets its input: no possible system moves (a deadlock)";

/// What the play says while the expander computes the environment's answer.
const WAITING: &str = "the environment is choosing its answer…";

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
    /// The key to replay once the states it needs are expanded.
    pub waiting: Option<Key>,
}

/// The followed successors of every move at `id` (expanded) that are not expanded yet: what
/// the next key may need.
fn ahead(explorer: &Explorer, id: usize) -> Effect {
    let cs = explorer.strategy();
    let mut next: Vec<usize> = cs.states[id]
        .moves
        .iter()
        .flat_map(|m| m.successors())
        .filter(|&s| !cs.states[s].expanded)
        .collect();
    next.sort_unstable();
    next.dedup();
    if next.is_empty() {
        Effect::None
    } else {
        Effect::Expand(next)
    }
}

impl App {
    /// `p`: the user takes over the robot at the execution's current step (or the first
    /// initial state).
    pub(super) fn start_play(&mut self) -> Effect {
        let start = self.analysis.as_ref().and_then(|a| {
            let counter = a.counter.as_ref()?;
            let explorer = counter.explorer.lock().ok()?;
            let id = match a.trace.as_ref().and_then(|t| t.steps.get(self.step)) {
                Some(step) => step.state,
                None => explorer.strategy().states.iter().find(|s| s.initial)?.id,
            };
            let state = &explorer.strategy().states[id];
            let effect = if state.expanded {
                ahead(&explorer, id)
            } else {
                Effect::Expand(vec![id])
            };
            Some((id, state.expanded.then_some(state.deadlock), effect))
        });
        match start {
            Some((id, deadlock, effect)) => {
                self.play = Some(Play {
                    path: vec![id],
                    moves: Vec::new(),
                    choice: 0,
                    said: match deadlock {
                        None => Some(WAITING.into()),
                        Some(true) => Some(DEADLOCK.into()),
                        Some(false) => None,
                    },
                    waiting: None,
                });
                effect
            }
            None => {
                self.say_of_result("nothing to play: the counterstrategy is not ready yet");
                Effect::None
            }
        }
    }

    /// The expander is done with the states the play asked for: the waiting key is replayed
    /// (or the start state's verdict shown).
    pub(in crate::tui) fn expanded_states(&mut self, result: Result<(), String>) -> Effect {
        let Some(play) = self.play.as_mut() else {
            return Effect::None;
        };
        if let Err(e) = result {
            play.waiting = None;
            play.said = Some(format!("cannot follow: {e}"));
            return Effect::None;
        }
        if let Some(key) = play.waiting.take() {
            return self.play_key(key).unwrap_or(Effect::None);
        }
        if play.said.as_deref() == Some(WAITING) {
            let deadlock = self
                .analysis
                .as_ref()
                .and_then(|a| a.counter.as_ref())
                .and_then(|c| {
                    let explorer = c.explorer.lock().ok()?;
                    let s = &explorer.strategy().states[*play.path.last()?];
                    s.expanded.then_some(s.deadlock)
                });
            play.said = match deadlock {
                Some(true) => Some(DEADLOCK.into()),
                Some(false) => None,
                None => Some(WAITING.into()),
            };
        }
        Effect::None
    }

    /// Play mode keys: `← →` choose a command and `enter` takes it (`1`–`9` take one
    /// directly), `o` lets the abstraction take the robot to another successor of the last
    /// command, `esc` or `p` leaves.
    pub(super) fn play_key(&mut self, key: Key) -> Option<Effect> {
        let play = self.play.as_mut()?;
        let counter = self.analysis.as_ref()?.counter.clone()?;
        let explorer = counter
            .explorer
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        match key {
            Key::Esc | Key::Char('p') | Key::Char('q') => {
                self.play = None;
                Some(Effect::None)
            }
            Key::Char('o') => {
                let (Some(&(from, index)), Some(&now)) = (play.moves.last(), play.path.last())
                else {
                    play.said = Some("no command taken yet: nothing to choose".into());
                    return Some(Effect::None);
                };
                let followed: Vec<usize> = explorer.strategy().states[from].moves[index]
                    .successors()
                    .collect();
                let at = followed.iter().position(|&s| s == now).unwrap_or(0);
                let next = followed[(at + 1) % followed.len()];
                if !explorer.strategy().states[next].expanded {
                    play.waiting = Some(key);
                    play.said = Some(WAITING.into());
                    return Some(Effect::Expand(vec![next]));
                }
                *play.path.last_mut()? = next;
                play.said = Some(format!(
                    "the abstraction takes the robot to outcome {} of {} of that command",
                    (at + 1) % followed.len() + 1,
                    followed.len()
                ));
                Some(ahead(&explorer, next))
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
                let index = match key {
                    Key::Char(c) => c as usize - '1' as usize,
                    _ => play.choice,
                };
                let Some(m) = explorer.strategy().states[at].moves.get(index).cloned() else {
                    play.said = Some(format!("there is no command {} here", index + 1));
                    return Some(Effect::None);
                };
                let loaded = &counter.loaded;
                if m.breaks_safety {
                    let broken = crate::strategy::trace::broken_at(
                        loaded,
                        &explorer.game(),
                        explorer.strategy(),
                        at,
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
                let Some(next) = m.successors().next() else {
                    play.said = Some(
                        "this move leaves the environment's winning region: the robot escapes"
                            .into(),
                    );
                    return Some(Effect::None);
                };
                let state = &explorer.strategy().states[next];
                if !state.expanded {
                    play.waiting = Some(key);
                    play.said = Some(WAITING.into());
                    return Some(Effect::Expand(vec![next]));
                }
                let deadlock = state.deadlock;
                play.path.push(next);
                play.moves.push((at, index));
                play.choice = 0;
                play.said = deadlock.then(|| DEADLOCK.into());
                Some(ahead(&explorer, next))
            }
            Key::CtrlC => None,
            _ => Some(Effect::None),
        }
    }
}

/// A command's name from the counterstrategy's command values: the task's command name, or
/// for a slugs file the outputs that are set (`up counter=2`, or `all off`).
pub fn command_label(
    loaded: &crate::check::Loaded,
    vars: &[crate::ir::logic::VarId],
    command: &[u32],
) -> String {
    if let (Some((task, layout)), Some(&v)) = (&loaded.task, command.first()) {
        return layout.command_name(task, v).unwrap_or_default();
    }
    let set: Vec<String> = vars
        .iter()
        .zip(command)
        .filter(|(v, x)| **x != 0 || loaded.game.labels.contains_key(v))
        .map(|(&v, &x)| {
            let name = &loaded.game.variables[v].name;
            if loaded.game.variables[v].domain == 2 && !loaded.game.labels.contains_key(&v) {
                name.clone()
            } else {
                loaded.game.value_text(v, x)
            }
        })
        .collect();
    if set.is_empty() {
        "all off".into()
    } else {
        set.join(" ")
    }
}
