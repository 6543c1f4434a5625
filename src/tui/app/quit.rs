//! Quitting without losing work: with accepted revisions that no write holds, `q` asks first
//! (write them and quit, discard them and quit, or keep working), as editors do with an
//! unsaved buffer.

use super::{App, Effect, Key};

impl App {
    /// How many decisions (accepted revisions, dropped guarantees) the last successful write
    /// does not hold (0: quitting loses nothing).
    pub fn unwritten(&self) -> usize {
        let now = (self.accepted.clone(), self.weakened.clone());
        if self.written_decisions.as_ref() == Some(&now) {
            0
        } else {
            self.accepted.len() + self.weakened.len()
        }
    }

    /// "2 accepted revisions are not written." (the quit question's first line).
    pub fn unwritten_sentence(&self) -> String {
        let what = match (self.accepted.is_empty(), self.weakened.is_empty()) {
            (_, true) => "accepted revision",
            (true, false) => "dropped guarantee",
            (false, false) => "decision",
        };
        match self.unwritten() {
            1 => format!("1 {what} is not written."),
            n => format!("{n} {what}s are not written."),
        }
    }

    /// `q` or Ctrl-C in the main view: quits at once when nothing would be lost, otherwise
    /// opens the question.
    pub(super) fn request_quit(&mut self) -> Effect {
        let unwritten = self.unwritten();
        if unwritten == 0 {
            return Effect::Quit;
        }
        self.quit_asked = true;
        self.message = Some(format!(
            "{} w: write {} and quit · d: discard and quit · esc: keep working",
            self.unwritten_sentence(),
            self.revised_path().display()
        ));
        Effect::None
    }

    /// A key while the question of [`Self::request_quit`] is open: `w` writes and quits
    /// (when the write succeeds), `d` quits, any other key takes the question back.
    pub(super) fn quit_key(&mut self, key: Key) -> Option<Effect> {
        if !self.quit_asked {
            return None;
        }
        self.quit_asked = false;
        Some(match key {
            Key::Char('w') => self.write(Effect::WriteAndQuit),
            Key::Char('d') => Effect::Quit,
            _ => {
                self.message = Some("not quitting: the accepted revisions are kept".into());
                Effect::None
            }
        })
    }
}
