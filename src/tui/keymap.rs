//! The keys the UI understands (independent of the terminal library) and every binding as
//! data: the help overlay is generated from [`KEYMAP`].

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
