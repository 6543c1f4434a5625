//! The keys the UI understands (independent of the terminal library) and every binding as
//! data: the key dispatch and the help overlay both read [`KEYMAP`].

/// What a key of the main view does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    Quit,
    Help,
    Messages,
    Up,
    Down,
    Toggle,
    Reject,
    Expand,
    Collapse,
    NextStep,
    PreviousStep,
    Jump,
    FirstStep,
    LastStep,
    ZoomIn,
    ZoomOut,
    Write,
    Edit,
    Why,
    SelectCell,
    Play,
    NextTheme,
    Resynthesize,
    Cancel,
}

/// One row of the keymap: the keys that trigger an action (none for a row that only
/// documents keys of a mode, such as `o` in play mode) and how the help overlay lists it
/// (`label` empty: the row before it already describes it).
pub struct Binding {
    pub keys: &'static [Key],
    pub action: Option<Action>,
    pub label: &'static str,
    pub what: &'static str,
}

impl Binding {
    /// Shown in the help overlay (a row of its own).
    pub fn listed(&self) -> bool {
        !self.label.is_empty()
    }
}

/// Every binding of the main view: the key dispatch reads it ([`action_of`]) and the help
/// overlay lists it, so the two cannot disagree.
pub const KEYMAP: [Binding; 26] = [
    Binding {
        keys: &[Key::Char('q'), Key::CtrlC],
        action: Some(Action::Quit),
        label: "q, Ctrl-C",
        what: "quit (asks first when accepted revisions are not written)",
    },
    Binding {
        keys: &[Key::Char('?')],
        action: Some(Action::Help),
        label: "?",
        what: "show or hide this help",
    },
    Binding {
        keys: &[Key::Char('m')],
        action: Some(Action::Messages),
        label: "m",
        what: "every message of this session, in full",
    },
    Binding {
        keys: &[Key::Up, Key::Char('k')],
        action: Some(Action::Up),
        label: "↑ ↓ / k j",
        what: "select a revision",
    },
    Binding {
        keys: &[Key::Down, Key::Char('j')],
        action: Some(Action::Down),
        label: "",
        what: "",
    },
    Binding {
        keys: &[Key::Char(' ')],
        action: Some(Action::Toggle),
        label: "space",
        what: "accept or un-accept the selected revision (re-synthesizes)",
    },
    Binding {
        keys: &[Key::Char('x')],
        action: Some(Action::Reject),
        label: "x",
        what: "reject the selected revision (not proposed again)",
    },
    Binding {
        keys: &[Key::Enter],
        action: Some(Action::Expand),
        label: "enter",
        what: "show or hide the selected revision's formulas",
    },
    Binding {
        keys: &[Key::Esc],
        action: Some(Action::Collapse),
        label: "",
        what: "",
    },
    Binding {
        keys: &[Key::Right, Key::Char('l')],
        action: Some(Action::NextStep),
        label: "→ ← / l h",
        what: "next / previous step of the execution",
    },
    Binding {
        keys: &[Key::Left, Key::Char('h')],
        action: Some(Action::PreviousStep),
        label: "",
        what: "",
    },
    Binding {
        keys: &[Key::Home, Key::Char('g'), Key::Char('0')],
        action: Some(Action::FirstStep),
        label: "Home, g, 0",
        what: "first step of the execution",
    },
    Binding {
        keys: &[Key::End, Key::Char('G')],
        action: Some(Action::LastStep),
        label: "End, G",
        what: "last step of the execution",
    },
    Binding {
        keys: &[Key::Char('f')],
        action: Some(Action::Jump),
        label: "f",
        what: "jump to the deadlock, or to the livelock cycle",
    },
    Binding {
        keys: &[Key::Char('+'), Key::Char('=')],
        action: Some(Action::ZoomIn),
        label: "+ -",
        what: "zoom the map in / out",
    },
    Binding {
        keys: &[Key::Char('-')],
        action: Some(Action::ZoomOut),
        label: "",
        what: "",
    },
    Binding {
        keys: &[Key::Char('w')],
        action: Some(Action::Write),
        label: "w",
        what: "write the accepted revisions to FILE.revised.toml",
    },
    Binding {
        keys: &[Key::Char('e')],
        action: Some(Action::Edit),
        label: "e",
        what: "edit the file in $EDITOR, re-synthesize after",
    },
    Binding {
        keys: &[Key::Char('y')],
        action: Some(Action::Why),
        label: "y",
        what: "why it fails: who is to blame, the lines at fault",
    },
    Binding {
        keys: &[Key::Char('s')],
        action: Some(Action::SelectCell),
        label: "s, click",
        what: "select a map cell to see what lives there",
    },
    Binding {
        keys: &[Key::Char('p')],
        action: Some(Action::Play),
        label: "p",
        what: "play the robot (the environment if realizable): ← → enter",
    },
    Binding {
        keys: &[],
        action: None,
        label: "d, u",
        what: "in why: drop the selected guarantee / put it back",
    },
    Binding {
        keys: &[],
        action: None,
        label: "o",
        what: "in play: another successor of the last command",
    },
    Binding {
        keys: &[Key::Char('t')],
        action: Some(Action::NextTheme),
        label: "t",
        what: "next theme",
    },
    Binding {
        keys: &[Key::Char('r')],
        action: Some(Action::Resynthesize),
        label: "r",
        what: "re-synthesize",
    },
    Binding {
        keys: &[Key::Char('c')],
        action: Some(Action::Cancel),
        label: "c",
        what: "cancel the running synthesis (the last result stays)",
    },
];

/// The action `key` triggers in the main view, from [`KEYMAP`].
pub fn action_of(key: Key) -> Option<Action> {
    KEYMAP
        .iter()
        .find(|b| b.keys.contains(&key))
        .and_then(|b| b.action)
}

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
    Home,
    End,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_means_one_action_and_every_action_is_documented() {
        let mut seen: Vec<Key> = Vec::new();
        for (i, b) in KEYMAP.iter().enumerate() {
            for &k in b.keys {
                assert!(!seen.contains(&k), "{k:?} is bound twice");
                seen.push(k);
                assert_eq!(action_of(k), b.action, "{k:?}");
            }
            // A row the overlay does not list is documented by the listed row before it.
            if !b.listed() && b.action != Some(Action::Collapse) {
                assert!(i > 0 && KEYMAP[i - 1].listed(), "row {i} is undocumented");
            }
        }
        assert_eq!(action_of(Key::Char(' ')), Some(Action::Toggle));
        assert_eq!(action_of(Key::Char('z')), None);
    }
}
