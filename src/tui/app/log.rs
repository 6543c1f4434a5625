//! The session's message log: every status message, kept in order, so a message the status
//! bar replaced (or could not show whole) can still be read; `m` opens it.

use super::{App, Effect, Key};

/// Messages kept; older ones are dropped first.
const KEPT: usize = 500;

impl App {
    /// Records the status message if it is new since `before` (called after every message
    /// the app handles, and by the runtime after a write).
    pub fn log_message(&mut self, before: Option<&str>) {
        let Some(now) = self.message.as_deref() else {
            return;
        };
        if before == Some(now) {
            return;
        }
        if self.log.len() == KEPT {
            self.log.remove(0);
        }
        self.log.push(now.to_string());
    }

    /// A key while the log is open: any key closes it (Ctrl-C then quits, asking first).
    pub(super) fn log_key(&mut self, key: Key) -> Option<Effect> {
        if !self.log_open {
            return None;
        }
        self.log_open = false;
        Some(match key {
            Key::CtrlC => self.request_quit(),
            _ => Effect::None,
        })
    }
}
