//! Play mode: the user is the robot against the environment's counterstrategy (like slugs'
//! interactive strategy and LTLMoP's Mopsy). The counterstrategy is expanded as the play
//! reaches its states.

use super::{App, Effect};
use crate::tui::keymap::Key;

/// What the play says when the environment's input leaves the robot no safe command.
const DEADLOCK: &str = "the environment sets its input: no possible system moves (a deadlock)";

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
    /// `p`: the user takes over the robot at the execution's current step (or the first
    /// initial state).
    pub(super) fn start_play(&mut self) {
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
                    said: deadlock.then(|| DEADLOCK.into()),
                });
            }
            None => {
                self.message = Some(
                    "nothing to play: the task is realizable, or its counterstrategy is not ready yet"
                        .into(),
                );
            }
        }
    }

    /// Play mode keys: `← →` choose a command and `enter` takes it (`1`–`9` take one
    /// directly), `o` lets the abstraction take the robot to another successor of the last
    /// command, `esc` or `p` leaves.
    pub(super) fn play_key(&mut self, key: Key) -> Option<Effect> {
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
                let followed: Vec<usize> = explorer.strategy().states[from].moves[index]
                    .successors()
                    .collect();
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
                match explorer.expand(next) {
                    Ok(s) => {
                        let deadlock = s.deadlock;
                        play.path.push(next);
                        play.moves.push((at, index));
                        play.choice = 0;
                        play.said = deadlock.then(|| DEADLOCK.into());
                    }
                    Err(e) => play.said = Some(format!("cannot follow: {e}")),
                }
                Some(Effect::None)
            }
            Key::Char('q') | Key::CtrlC => None,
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
