//! slugs' report analyses (Ehlers and Raman, "Low-Effort Specification Debugging and
//! Analysis", SYNT 2014), in sentences: which assumptions a realizable task needs at all
//! (`--analyzeAssumptions`), and how the four parts of the specification interact
//! (`--analyzeSafetyLivenessInteraction`: the task's verdict with each of the environment's
//! safety and liveness and the robot's safety and liveness switched on or off).

use super::{CoreLine, Dropping, FileVerdict};
use crate::game::{GameError, SymbolicGame};
use crate::ir::logic::{Part, Section};
use crate::load::Loaded;
use serde::Serialize;
use std::collections::BTreeSet;

/// The analyses of one task.
#[derive(Clone, Debug, Serialize)]
pub struct Analyses {
    /// Realizable tasks: the assumptions that can be dropped with the task staying
    /// realizable and not vacuous (the others are needed).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub unneeded_assumptions: Option<Vec<CoreLine>>,
    /// The realizability matrix over the four parts.
    pub interaction: Vec<Interaction>,
    pub sentences: Vec<String>,
}

/// One row of the matrix: which parts are on, and the verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Interaction {
    pub env_safety: bool,
    pub env_liveness: bool,
    pub sys_safety: bool,
    pub sys_liveness: bool,
    pub realizable: bool,
}

impl Interaction {
    fn parts(self) -> [(bool, Section, &'static str); 4] {
        [
            (
                self.env_safety,
                Section::EnvSafety,
                "the environment's safety assumptions",
            ),
            (
                self.env_liveness,
                Section::EnvLiveness,
                "the environment's liveness assumptions",
            ),
            (
                self.sys_safety,
                Section::SysSafety,
                "the robot's safety guarantees",
            ),
            (
                self.sys_liveness,
                Section::SysLiveness,
                "the robot's liveness guarantees",
            ),
        ]
    }

    /// Whether every part on here is on in `other` too.
    fn within(self, other: Interaction) -> bool {
        self.parts()
            .iter()
            .zip(other.parts())
            .all(|(a, b)| !a.0 || b.0)
    }
}

/// Runs both analyses on `game` (the task of `loaded`), which is `realizable` (and not
/// vacuous) or not.
///
/// # Errors
/// The node budget, or cancellation.
pub fn analyse(
    loaded: &Loaded,
    game: &SymbolicGame,
    realizable: bool,
) -> Result<Analyses, GameError> {
    let mut interaction = Vec::with_capacity(16);
    for bits in 0..16u8 {
        let row = Interaction {
            env_safety: bits & 8 != 0,
            env_liveness: bits & 4 != 0,
            sys_safety: bits & 2 != 0,
            sys_liveness: bits & 1 != 0,
            realizable: false,
        };
        let dropped: BTreeSet<Part> = row
            .parts()
            .iter()
            .filter(|(on, _, _)| !on)
            .flat_map(|&(_, section, _)| {
                (0..game.formula_count(section)).map(move |index| Part { section, index })
            })
            .collect();
        let realizable = game.restricted(&dropped)?.decide()?;
        interaction.push(Interaction { realizable, ..row });
    }
    let mut sentences = Vec::new();
    let failing: Vec<Interaction> = interaction
        .iter()
        .copied()
        .filter(|r| !r.realizable)
        .collect();
    let minimal: Vec<Interaction> = failing
        .iter()
        .copied()
        .filter(|r| !failing.iter().any(|o| o != r && o.within(*r)))
        .collect();
    for row in &minimal {
        let on: Vec<&str> = row.parts().iter().filter(|p| p.0).map(|p| p.2).collect();
        sentences.push(if on.is_empty() {
            "The task is unrealizable even with every assumption and guarantee switched off: \
             the starts or the dynamics alone lose."
                .to_string()
        } else {
            format!(
                "The task first becomes unrealizable with {} (the other parts switched off).",
                join(&on)
            )
        });
    }
    let unneeded_assumptions = if realizable {
        let mut unneeded = Vec::new();
        for section in Section::ASSUMPTIONS {
            for index in 0..game.formula_count(section) {
                let part = Part { section, index };
                if !loaded.game.origins.contains_key(&part) {
                    continue;
                }
                let smaller = game.restricted(&BTreeSet::from([part]))?;
                let solution = smaller.solve()?;
                if smaller.initial_verdict(&solution.win)?.realizable
                    && !smaller.is_vacuous(&solution.win, &smaller.env_can_force()?)?
                {
                    // Realizable and not vacuous without it: what `check` says of the file
                    // with the line deleted.
                    let mut line = super::lines::line_of(loaded, part, Dropping::Realizable);
                    line.dropping_from_file = FileVerdict::Realizable;
                    unneeded.push(line);
                }
            }
        }
        sentences.push(if unneeded.is_empty() {
            "Every assumption is needed: without any one of them the task is unrealizable \
             (or vacuous)."
                .to_string()
        } else {
            let lines: Vec<String> = unneeded.iter().map(super::words::quoted).collect();
            format!(
                "Not needed (the task stays realizable without any one of them): {}.",
                lines.join(", ")
            )
        });
        Some(unneeded)
    } else {
        None
    };
    Ok(Analyses {
        unneeded_assumptions,
        interaction,
        sentences,
    })
}

fn join(items: &[&str]) -> String {
    match items {
        [] => String::new(),
        [one] => (*one).to_string(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}
