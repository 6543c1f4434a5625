//! The why view's keys: the diagnosis of a round without revisions to try (who is to blame,
//! the lines at fault, what dropping each gives) in the side panel, with the map
//! highlighting what the selected line mentions. It opens by itself when a round has a
//! diagnosis, and with `y`.

use super::{App, Effect};
use crate::diagnosis::Blame;
use crate::session::Weakening;
use crate::tui::keymap::Key;
use crate::tui::why::Why;

impl App {
    /// The diagnosis on screen and the selected line of its core, when the why view is open.
    pub fn why_shown(&self) -> Option<(&Why, usize)> {
        let line = self.why?;
        let why = self.analysis.as_ref()?.why.as_ref()?;
        Some((why, line))
    }

    /// A new analysis is on screen: the why view opens (on the core's first line) when it
    /// has a diagnosis and no revisions to decide on (with revisions it waits for `y`), and
    /// closes when it has none.
    pub(super) fn show_why_of_new_analysis(&mut self) {
        let diagnosed = self
            .analysis
            .as_ref()
            .is_some_and(|a| a.why.is_some() && a.proposals.is_empty());
        self.why = diagnosed.then_some(0);
        if diagnosed {
            self.cursor = None;
        }
    }

    /// `y`: opens the why view, or says why there is none to show.
    pub(super) fn open_why(&mut self) {
        let refusal = match &self.analysis {
            Some(a) if a.why.is_some() => None,
            None => Some("still synthesizing: the why view opens when the result has a diagnosis"),
            Some(a) if a.report.realizable => Some("the task is realizable: nothing to explain"),
            Some(a) if !a.proposals.is_empty() => Some(
                "the environment is to blame: the revisions listed are assumptions about it that can fix the task",
            ),
            Some(_) => Some("this round has no diagnosis"),
        };
        match refusal {
            Some(why_not) => self.say_of_result(why_not),
            None => {
                self.why = Some(0);
                self.cursor = None;
                self.play = None;
            }
        }
    }

    /// Why view keys: `↑ ↓` (`k j`) select a line of the core, `e` opens the editor at it,
    /// `d` drops it (weakening: only a guarantee, only when the robot is to blame), `u` puts
    /// the last dropped line back, `esc`, `q` or `y` close the view. `?`, `t` and Ctrl-C keep it open and do what they do
    /// in the main view; any other key closes it, then does what it does in the main view.
    pub(super) fn why_key(&mut self, key: Key) -> Option<Effect> {
        let (why, line) = self.why_shown()?;
        let last = why.diagnosis.core.len().saturating_sub(1);
        let file_line = why
            .diagnosis
            .core
            .get(line)
            .map(|l| l.line)
            .filter(|&n| n > 0);
        match key {
            Key::Up | Key::Char('k') => self.why = Some(line.saturating_sub(1)),
            Key::Down | Key::Char('j') => self.why = Some((line + 1).min(last)),
            Key::Char('e') => return Some(self.edit(file_line)),
            Key::Char('d') => return Some(self.weaken(line)),
            Key::Char('u') => return Some(self.unweaken()),
            Key::Esc | Key::Char('y') | Key::Char('q') => self.why = None,
            Key::Char('?' | 't') | Key::CtrlC => return None,
            _ => {
                self.why = None;
                return None;
            }
        }
        Some(Effect::None)
    }

    /// `d` in the why view: drops line `line` of the core (the session's weakening; the
    /// revised text leaves it out), when it is a guarantee and the robot is to blame: no
    /// assumption about the environment can fix the task then, so what the robot promises
    /// must change.
    fn weaken(&mut self, line: usize) -> Effect {
        let Some((why, _)) = self.why_shown() else {
            return Effect::None;
        };
        let d = &why.diagnosis;
        let Some(core_line) = d.core.get(line) else {
            return Effect::None;
        };
        let refusal = if d.blame != Some(Blame::Robot) {
            Some(
                "only when the robot is to blame is a guarantee dropped: here assumptions about the environment can fix the task",
            )
        } else if !core_line.part.section.is_guarantee() {
            Some("only a guarantee (what the robot promises) can be dropped")
        } else {
            None
        };
        if let Some(why_not) = refusal {
            self.say_of_result(why_not);
            return Effect::None;
        }
        let weakening = Weakening::of_core_line(core_line, &self.weakened);
        self.message = Some(weakening.sentence());
        self.weakened.push(weakening);
        Effect::Synthesize
    }

    /// `u` in the why view: the last dropped guarantee is put back.
    fn unweaken(&mut self) -> Effect {
        match self.weakened.pop() {
            Some(w) => {
                self.message = Some(format!("line {} is back: `{}`", w.line, w.formula));
                Effect::Synthesize
            }
            None => {
                self.say_of_result("no dropped guarantee to put back");
                Effect::None
            }
        }
    }
}
