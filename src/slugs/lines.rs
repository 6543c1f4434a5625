//! Source lines and the sections of a slugs file, with the variables each section may use
//! (docs/SLUGS.md §1.3).

use crate::ir::logic::{self, F, Game, InitRule, Origin, Origins, Owner, Part, Variable};

/// The 1-based numbered lines of `source` (split on `\n`; a trailing `\r` stays in the text
/// and is trimmed with the other whitespace).
pub(super) fn numbered(source: &str) -> impl Iterator<Item = (usize, &str)> {
    source
        .split('\n')
        .enumerate()
        .map(|(i, line)| (i + 1, line))
}

/// A section slugs itself reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Section {
    Input,
    Output,
    EnvInit,
    SysInit,
    EnvTrans,
    SysTrans,
    EnvLiveness,
    SysLiveness,
}

/// The section headers slugs knows, in the order its documentation lists them.
pub(super) const HEADERS: &str =
    "[INPUT] [OUTPUT] [ENV_INIT] [SYS_INIT] [ENV_TRANS] [SYS_TRANS] [ENV_LIVENESS] [SYS_LIVENESS]";

impl Section {
    /// The section a trimmed header line opens, if slugs knows it (exact match).
    pub(super) fn from_header(text: &str) -> Option<Section> {
        Some(match text {
            "[INPUT]" => Section::Input,
            "[OUTPUT]" => Section::Output,
            "[ENV_INIT]" => Section::EnvInit,
            "[SYS_INIT]" => Section::SysInit,
            "[ENV_TRANS]" => Section::EnvTrans,
            "[SYS_TRANS]" => Section::SysTrans,
            "[ENV_LIVENESS]" => Section::EnvLiveness,
            "[SYS_LIVENESS]" => Section::SysLiveness,
            _ => return None,
        })
    }

    pub(super) fn header(self) -> &'static str {
        match self {
            Section::Input => "[INPUT]",
            Section::Output => "[OUTPUT]",
            Section::EnvInit => "[ENV_INIT]",
            Section::SysInit => "[SYS_INIT]",
            Section::EnvTrans => "[ENV_TRANS]",
            Section::SysTrans => "[SYS_TRANS]",
            Section::EnvLiveness => "[ENV_LIVENESS]",
            Section::SysLiveness => "[SYS_LIVENESS]",
        }
    }

    /// The game's formula list this section's lines go to (`None` for declarations).
    pub(super) fn formulas(self) -> Option<logic::Section> {
        Some(match self {
            Section::EnvInit => logic::Section::EnvInit,
            Section::SysInit => logic::Section::SysInit,
            Section::EnvTrans => logic::Section::EnvSafety,
            Section::SysTrans => logic::Section::SysSafety,
            Section::EnvLiveness => logic::Section::EnvLiveness,
            Section::SysLiveness => logic::Section::SysLiveness,
            Section::Input | Section::Output => return None,
        })
    }

    /// Whether a formula in this section may use the current (`primed == false`) or next copy of
    /// a variable picked by `owner`; the slugs binary checks exactly this.
    pub(super) fn allows(self, owner: Owner, primed: bool) -> bool {
        let input = owner == Owner::Env;
        match self {
            Section::EnvInit => input && !primed,
            Section::SysInit => !primed,
            Section::EnvTrans => input || !primed,
            Section::SysTrans | Section::EnvLiveness | Section::SysLiveness => true,
            Section::Input | Section::Output => false,
        }
    }

    /// What [`Section::allows`] admits, in words.
    pub(super) fn allowed(self) -> &'static str {
        match self {
            Section::EnvInit => "only unprimed inputs",
            Section::SysInit => "only unprimed inputs and outputs",
            Section::EnvTrans => {
                "unprimed inputs and outputs and primed inputs, but no primed outputs"
            }
            Section::SysTrans | Section::EnvLiveness | Section::SysLiveness => {
                "every variable, primed or not"
            }
            Section::Input | Section::Output => "no formulas (it declares variables)",
        }
    }
}

/// The formulas read so far, by section.
#[derive(Default)]
pub(super) struct Properties {
    env_init: Vec<F>,
    sys_init: Vec<F>,
    env_safety: Vec<F>,
    sys_safety: Vec<F>,
    env_liveness: Vec<F>,
    sys_liveness: Vec<F>,
    origins: Origins,
}

impl Properties {
    /// Adds one formula line of a property section (declaration sections hold no formulas),
    /// written on `line` as `text`.
    pub(super) fn push_written(&mut self, section: Section, formula: F, line: usize, text: &str) {
        if let Some(list) = section.formulas() {
            let part = Part {
                section: list,
                index: self.count(section),
            };
            let text = text.trim().to_string();
            self.origins.insert(part, Origin { line, text });
        }
        self.push(section, formula);
    }

    fn count(&self, section: Section) -> usize {
        match section {
            Section::EnvInit => self.env_init.len(),
            Section::SysInit => self.sys_init.len(),
            Section::EnvTrans => self.env_safety.len(),
            Section::SysTrans => self.sys_safety.len(),
            Section::EnvLiveness => self.env_liveness.len(),
            Section::SysLiveness => self.sys_liveness.len(),
            Section::Input | Section::Output => 0,
        }
    }

    /// Adds one formula a reader made up (no line of the file).
    pub(super) fn push(&mut self, section: Section, formula: F) {
        match section {
            Section::EnvInit => self.env_init.push(formula),
            Section::SysInit => self.sys_init.push(formula),
            Section::EnvTrans => self.env_safety.push(formula),
            Section::SysTrans => self.sys_safety.push(formula),
            Section::EnvLiveness => self.env_liveness.push(formula),
            Section::SysLiveness => self.sys_liveness.push(formula),
            Section::Input | Section::Output => {}
        }
    }

    /// The game slugs solves: no abstraction, slugs' own initial-state rule.
    pub(super) fn into_game(self, variables: Vec<Variable>) -> Game {
        Game {
            variables,
            env_init: self.env_init,
            sys_init: self.sys_init,
            env_safety: self.env_safety,
            sys_safety: self.sys_safety,
            env_liveness: self.env_liveness,
            sys_liveness: self.sys_liveness,
            motion: None,
            init_rule: InitRule::Slugs,
            origins: self.origins,
            labels: Default::default(),
        }
    }
}
