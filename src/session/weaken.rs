//! Weakening: dropping a guarantee of the unrealizable core when the robot is to blame (no
//! assumption about the environment can help). A session records the dropped lines beside
//! the accepted and rejected proposals; its game is the encoded game restricted to the
//! lines kept ([`SymbolicGame::restricted`]), never a task read again from text, and its
//! revised text leaves those lines out.

use crate::check::Loaded;
use crate::diagnosis::CoreLine;
use crate::ir::logic::{Origins, Part, Section};
use std::collections::BTreeSet;

/// One guarantee the user agreed to drop: where it is in the file as written.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Weakening {
    /// The section as `why` names it (`sys.liveness`, `SYS_TRANS`).
    pub section: String,
    /// 0-based position in that section as written.
    pub index: usize,
    /// 1-based line in the file.
    pub line: usize,
    /// The formula as written.
    pub formula: String,
    /// Its place in the task as written.
    #[serde(skip)]
    pub part: Part,
}

impl Weakening {
    /// The weakening of a core line of a game without the formulas `dropped` (the line's
    /// part counts the formulas of that game, which `dropped` shifted).
    pub(super) fn of(line: &CoreLine, dropped: &BTreeSet<Part>) -> Weakening {
        let part = original(line.part, dropped);
        Weakening {
            section: line.section.clone(),
            index: part.index,
            line: line.line,
            formula: line.formula.clone(),
            part,
        }
    }

    /// The weakening of `line`, a core line of the diagnosis of a session whose guarantees
    /// `weakened` are dropped already (the diagnosis the UI's why view shows): what a front
    /// end passes to [`super::Session::set_weakened`] to drop the line the user chose.
    pub fn of_core_line(line: &CoreLine, weakened: &[Weakening]) -> Weakening {
        let dropped: BTreeSet<Part> = weakened.iter().map(|w| w.part).collect();
        Weakening::of(line, &dropped)
    }

    /// What the user is asked, or told.
    pub fn sentence(&self) -> String {
        format!(
            "Weakening (this changes what the robot promises): drop line {} ({} #{}) `{}`.",
            self.line,
            self.section,
            self.index + 1,
            self.formula
        )
    }
}

/// The part of the task as written that is `part` of the task without `dropped`.
fn original(part: Part, dropped: &BTreeSet<Part>) -> Part {
    let mut index = 0;
    let mut kept = 0;
    loop {
        let here = Part {
            section: part.section,
            index,
        };
        if !dropped.contains(&here) {
            if kept == part.index {
                return here;
            }
            kept += 1;
        }
        index += 1;
    }
}

/// The index `part` has once the formulas `dropped` of its section are gone.
fn shifted(part: Part, dropped: &BTreeSet<Part>) -> Part {
    let before = dropped
        .iter()
        .filter(|d| d.section == part.section && d.index < part.index)
        .count();
    Part {
        section: part.section,
        index: part.index - before,
    }
}

/// `written` without the formulas `dropped`: its game's lists and a TOML task's sections
/// lose them, and the origins of the others are renumbered (their lines stay).
pub(super) fn restricted_loaded(written: &Loaded, dropped: &BTreeSet<Part>) -> Loaded {
    let mut loaded = written.clone();
    if dropped.is_empty() {
        return loaded;
    }
    fn retain<T>(list: &mut Vec<T>, section: Section, dropped: &BTreeSet<Part>) {
        let mut index = 0;
        list.retain(|_| {
            let keep = !dropped.contains(&Part { section, index });
            index += 1;
            keep
        });
    }
    let game = &mut loaded.game;
    retain(&mut game.env_init, Section::EnvInit, dropped);
    retain(&mut game.sys_init, Section::SysInit, dropped);
    retain(&mut game.env_safety, Section::EnvSafety, dropped);
    retain(&mut game.sys_safety, Section::SysSafety, dropped);
    retain(&mut game.env_liveness, Section::EnvLiveness, dropped);
    retain(&mut game.sys_liveness, Section::SysLiveness, dropped);
    let origins: Origins = written
        .game
        .origins
        .iter()
        .filter(|(part, _)| !dropped.contains(part))
        .map(|(part, origin)| (shifted(*part, dropped), origin.clone()))
        .collect();
    game.origins = origins;
    if let Some((task, _)) = loaded.task.as_mut() {
        retain(&mut task.env.init, Section::EnvInit, dropped);
        retain(&mut task.sys.init, Section::SysInit, dropped);
        retain(&mut task.env.safety, Section::EnvSafety, dropped);
        retain(&mut task.sys.safety, Section::SysSafety, dropped);
        retain(&mut task.env.liveness, Section::EnvLiveness, dropped);
        retain(&mut task.sys.liveness, Section::SysLiveness, dropped);
    }
    loaded
}

/// Renumbers a diagnosis of the game without `dropped` to the file as written: each core
/// line's `index` (its `part` stays the restricted game's, which
/// [`crate::diagnosis::weakening`] takes).
pub(super) fn renumbered(d: &mut crate::diagnosis::Diagnosis, dropped: &BTreeSet<Part>) {
    if dropped.is_empty() {
        return;
    }
    let fix = |line: &mut CoreLine| line.index = original(line.part, dropped).index;
    d.core.iter_mut().for_each(fix);
    d.together_core.iter_mut().for_each(fix);
    if let Some(cores) = d.cores.as_mut() {
        cores.iter_mut().flatten().for_each(fix);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_are_renumbered_both_ways() {
        let p = |index| Part {
            section: Section::SysSafety,
            index,
        };
        let dropped: BTreeSet<Part> = [p(0), p(2)].into_iter().collect();
        // Written 0 1 2 3 4 → kept 1 3 4 → restricted 0 1 2.
        assert_eq!(original(p(0), &dropped), p(1));
        assert_eq!(original(p(1), &dropped), p(3));
        assert_eq!(original(p(2), &dropped), p(4));
        assert_eq!(shifted(p(3), &dropped), p(1));
        assert_eq!(shifted(p(4), &dropped), p(2));
        let other = Part {
            section: Section::SysLiveness,
            index: 1,
        };
        assert_eq!(original(other, &dropped), other);
    }
}
