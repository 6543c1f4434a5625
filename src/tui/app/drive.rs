//! Playing the environment against a realizable task's controller: the user sets the
//! inputs (among those `ρe` allows) and the robot answers with the synthesized controller's
//! command ([`Controller::answer`]). While it lasts, the map draws the play as the execution
//! (its path, the robot at its end); leaving it brings the controller's own execution back.

use super::{App, Effect};
use crate::tui::analysis::{Controller, ControllerStep};
use crate::tui::keymap::Key;
use std::sync::Arc;

/// The user as the environment, the robot on its controller.
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    /// The positions so far, the current one last: the execution up to the step the play
    /// started at, then the play's.
    pub path: Vec<ControllerStep>,
    /// Positions of `path` the execution gave; the play's own follow.
    pub given: usize,
    /// The inputs the environment may set next, in value order (each the current position
    /// with the new inputs written in).
    pub legal: Vec<Vec<u32>>,
    /// The inputs `enter` sets (an index of `legal`; `← →` choose).
    pub choice: usize,
    /// What happened at the last key.
    pub said: Option<String>,
    /// The execution's step when the play started, shown again when it ends.
    step: usize,
}

pub use crate::strategy::words::inputs_label;

impl App {
    /// `p` on a realizable task: the user takes over the environment at the execution's
    /// current step (or the controller's first position).
    pub(super) fn start_drive(&mut self, controller: &Arc<Controller>) -> Effect {
        let run = self.analysis.as_ref().and_then(|a| a.run.as_ref());
        let mut path: Vec<ControllerStep> = match run {
            Some(run) if !run.steps.is_empty() => {
                let upto = self.step.min(run.steps.len() - 1);
                run.steps[..=upto].to_vec()
            }
            _ => Vec::new(),
        };
        if path.is_empty() {
            match controller.start() {
                Ok(Some(first)) => path.push(first),
                Ok(None) => {
                    self.say_of_result("nothing to play: no initial position");
                    return Effect::None;
                }
                Err(e) => {
                    self.say_of_result(format!("nothing to play: {e}"));
                    return Effect::None;
                }
            }
        }
        let (legal, said) = legal_at(controller, &path[path.len() - 1]);
        self.drive = Some(Drive {
            given: path.len(),
            path,
            legal,
            choice: 0,
            said,
            step: self.step,
        });
        self.show_drive();
        Effect::None
    }

    /// The map shows the play: its positions are the execution drawn, the robot at the last.
    fn show_drive(&mut self) {
        let (Some(drive), Some(a)) = (&self.drive, self.analysis.as_mut()) else {
            return;
        };
        a.placed = drive.path.iter().map(|s| s.placed.clone()).collect();
        self.step = drive.path.len() - 1;
    }

    /// Leaves the play: the controller's own execution is shown again, at its step.
    fn end_drive(&mut self) {
        let Some(drive) = self.drive.take() else {
            return;
        };
        if let Some(a) = self.analysis.as_mut() {
            a.placed = a.run.as_ref().map_or_else(Vec::new, |run| {
                run.steps.iter().map(|s| s.placed.clone()).collect()
            });
        }
        self.step = drive.step;
    }

    /// Keys while playing the environment: `← →` choose the inputs and `enter` sets them
    /// (`1`–`9` set one directly), `o` lands the robot in another cell the abstraction allows
    /// after its last command, `esc`, `q` or `p` leaves.
    pub(super) fn drive_key(&mut self, key: Key) -> Option<Effect> {
        self.drive.as_ref()?;
        let controller = self.analysis.as_ref()?.controller.clone()?;
        let drive = self.drive.as_mut()?;
        match key {
            Key::Esc | Key::Char('p' | 'q') => {
                self.end_drive();
                return Some(Effect::None);
            }
            Key::Left | Key::Right | Key::Char('h' | 'l') => {
                let n = drive.legal.len().max(1);
                drive.choice = if matches!(key, Key::Left | Key::Char('h')) {
                    (drive.choice + n - 1) % n
                } else {
                    (drive.choice + 1) % n
                };
            }
            Key::Enter | Key::Char('1'..='9') => {
                let index = match key {
                    Key::Char(c) => c as usize - '1' as usize,
                    _ => drive.choice,
                };
                let Some(inputs) = drive.legal.get(index).cloned() else {
                    drive.said = Some(match drive.legal.len() {
                        0 => "the environment has no legal input here".into(),
                        n => format!("there is no input choice {} here (1 to {n})", index + 1),
                    });
                    return Some(Effect::None);
                };
                let from = &drive.path[drive.path.len() - 1];
                match controller.answer(from, &inputs, None) {
                    Ok(next) => {
                        drive.said = Some(answered(&next));
                        let (legal, stuck) = legal_at(&controller, &next);
                        // The same inputs stay chosen when they are still legal.
                        let set = controller.inputs_of(&inputs);
                        drive.choice = legal
                            .iter()
                            .position(|p| controller.inputs_of(p) == set)
                            .unwrap_or(0);
                        drive.legal = legal;
                        if stuck.is_some() {
                            drive.said = stuck;
                        }
                        drive.path.push(next);
                    }
                    Err(e) => drive.said = Some(no_answer(&e)),
                }
            }
            Key::Char('o') => {
                let n = drive.path.len();
                if n < 2 {
                    drive.said = Some("no inputs set yet: nothing to choose".into());
                    return Some(Effect::None);
                }
                let (prev, last) = (&drive.path[n - 2], &drive.path[n - 1]);
                if last.outcomes < 2 {
                    drive.said = Some(
                        "the abstraction allows one cell only after that command: nothing to choose"
                            .into(),
                    );
                    return Some(Effect::None);
                }
                let inputs = controller.inputs_before(prev, last);
                match controller.answer(prev, &inputs, Some(last.outcome + 1)) {
                    Ok(other) => {
                        drive.said = Some(answered(&other));
                        (drive.legal, _) = legal_at(&controller, &other);
                        drive.choice = drive.choice.min(drive.legal.len().saturating_sub(1));
                        drive.path[n - 1] = other;
                    }
                    Err(e) => drive.said = Some(no_answer(&e)),
                }
            }
            Key::CtrlC => return None,
            _ => return Some(Effect::None),
        }
        self.show_drive();
        Some(Effect::None)
    }
}

/// "the controller has no answer: …".
fn no_answer(e: &dyn std::fmt::Display) -> String {
    format!("the controller has no answer: {e}")
}

/// The legal inputs at `at`, and what to say when there are none (or they cannot be had).
fn legal_at(controller: &Controller, at: &ControllerStep) -> (Vec<Vec<u32>>, Option<String>) {
    match controller.legal_inputs(at) {
        Ok(legal) if legal.is_empty() => (
            legal,
            Some(crate::tui::analysis::controller::ENV_STUCK.into()),
        ),
        Ok(legal) => (legal, None),
        Err(e) => (Vec::new(), Some(format!("no legal inputs: {e}"))),
    }
}

/// "you set sen: the robot takes S to x3; here the robot fulfils GF r2".
fn answered(next: &ControllerStep) -> String {
    let answer = match &next.outputs {
        Some(outputs) => format!("the controller sets {outputs}"),
        None => format!(
            "the robot takes {} to {}",
            next.command.as_deref().unwrap_or("no command"),
            next.cell
        ),
    };
    let mut said = format!("you set {}: {answer}", inputs_label(&next.inputs));
    if next.outcomes > 1 {
        said.push_str(&format!(
            " (cell {} of {} the abstraction allows: o for another)",
            next.outcome + 1,
            next.outcomes
        ));
    }
    if let Some(fulfilled) = &next.reached {
        said.push_str(&format!("; {}", fulfilled.sentence()));
    }
    said
}
