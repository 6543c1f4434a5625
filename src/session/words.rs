//! Every sentence a session tells its user, written once: the front ends (`specmend revise`,
//! the terminal UI) print these, and lay them out, but never word them themselves.

use crate::revision::Cause;

/// Above a round's proposals: what kind of revision they are and, for mined assumptions,
/// why the paper's revisions gave way to them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Heading {
    /// The paper's deadlock revisions (eqs. envSafety, sysSafety).
    Deadlock,
    /// The paper's livelock revision (eq. envLiveness).
    Livelock,
    /// Mined assumptions: the paper's revisions found no candidate.
    MinedWhereNoneFound,
    /// Mined assumptions: the user rejected every candidate of the paper's revisions.
    MinedAfterRejections,
    /// Mined assumptions: the paper's candidates would change nothing (or make the task
    /// vacuous, or put it out of reach of any assumption), so none was offered.
    MinedWhereNoneHelps,
    /// Mined assumptions: some of the paper's candidates were rejected, the others would
    /// not help.
    MinedAfterRejectionsWhereNoneHelps,
    /// Mined assumptions for a slugs file, which the paper's revisions (about a map) do not
    /// apply to.
    MinedForSlugs,
}

impl Heading {
    /// The heading of proposals of `cause`, for a slugs file or not, given whether the
    /// paper's revisions had candidates the user rejected, and candidates dropped because
    /// they would not help.
    pub fn of(cause: Cause, slugs: bool, rejected: bool, unhelpful: bool) -> Heading {
        match cause {
            Cause::Deadlock => Heading::Deadlock,
            Cause::Livelock => Heading::Livelock,
            Cause::Mined if slugs => Heading::MinedForSlugs,
            Cause::Mined => match (rejected, unhelpful) {
                (true, true) => Heading::MinedAfterRejectionsWhereNoneHelps,
                (true, false) => Heading::MinedAfterRejections,
                (false, true) => Heading::MinedWhereNoneHelps,
                (false, false) => Heading::MinedWhereNoneFound,
            },
        }
    }

    /// The sentence.
    pub fn sentence(self) -> &'static str {
        match self {
            Heading::Deadlock => "Deadlock revisions found.",
            Heading::Livelock => "Livelock revisions found.",
            Heading::MinedWhereNoneFound => {
                "Assumptions mined where the paper's revisions found none."
            }
            Heading::MinedAfterRejections => {
                "Assumptions mined, since every revision of the paper's kind was rejected."
            }
            Heading::MinedWhereNoneHelps => {
                "Assumptions mined, since none of the paper's revisions would change the game \
                 (or each would leave it vacuous)."
            }
            Heading::MinedAfterRejectionsWhereNoneHelps => {
                "Assumptions mined, since the paper's revisions were rejected or would not \
                 change the game (or would leave it vacuous)."
            }
            Heading::MinedForSlugs => {
                "Assumptions mined from the environment's inputs (the paper's revisions are \
                 about a map, which a slugs or Spectra file does not have)."
            }
        }
    }
}

/// What a round says when no revision is found for a map task whose environment is to
/// blame: no candidate of the paper's revisions changes the game without making it vacuous,
/// and no mined assumption makes the task realizable without making it vacuous.
pub const NONE_FOUND: &str = "No paper revision or mined assumption helps.";

/// What a round says when no assumption mined for a slugs file helps.
pub const NONE_FOUND_SLUGS: &str = "No assumption mined from the environment's inputs makes this \
     file realizable without making it vacuous.";

/// What a round says when every candidate it found was rejected already.
pub const ALL_REJECTED: &str = "Every revision found for this round was rejected, and there is \
     no other candidate to propose.";

/// What a round says when every candidate it found was rejected already or would not help
/// (change nothing, or leave the task vacuous or beyond any assumption).
pub const REJECTED_OR_UNHELPFUL: &str = "Every revision found for this round was rejected or \
     would not change the game, and no mined assumption helps.";

/// What a round says when no position satisfies the init sections.
pub const NO_START: &str = "No position satisfies the init sections, so there is nothing to win \
     from and nothing to revise: change `init` so that some start is allowed.";

/// What a round says when the robot is to blame (its diagnosis says why).
pub const ROBOT_TO_BLAME: &str = "No revision of the environment can fix this: even if the \
     environment helps, the robot cannot win, so what the robot promises must change.";

/// After a round whose proposals were all answered no.
pub const NOTHING_ACCEPTED: &str =
    "No revision accepted: looking for the next candidates of this round.";

/// When the robot is to blame and weakening was not asked for.
pub const WEAKEN_HINT: &str = "Pass --weaken to have revise drop a guarantee of the core (this \
     changes what the robot promises).";

/// When no single guarantee of the core can be dropped.
pub const NO_WEAKENING: &str = "No single guarantee of the core can be dropped to fix the task.";

/// When weakening ended unrealizable: nothing is written.
pub const WEAKENED_STILL_UNREALIZABLE: &str = "Even with the guarantees dropped so far the \
     specification is still unrealizable, so no file was written.";

/// When nothing was revised and an output was asked for.
pub const NOTHING_WRITTEN: &str = "Nothing was revised, so no file was written.";

/// How a session ended, in a sentence: `already` when the task as written was realizable.
pub fn outcome(realizable: bool, vacuous: bool, already: bool) -> &'static str {
    match (realizable, vacuous, already) {
        (true, true, true) => {
            "The specification is already realizable, but VACUOUSLY: the robot can make the \
             environment break its assumptions. Nothing to revise."
        }
        (true, false, true) => "The specification is already realizable: nothing to revise.",
        (true, true, false) => {
            "The specification is now realizable, but VACUOUSLY: the robot can make the \
             environment break its assumptions."
        }
        (true, false, false) => "The specification is now realizable.",
        (false, _, _) => "The specification is still unrealizable.",
    }
}

/// After `rounds` rounds without a realizable task.
pub fn gave_up(rounds: usize) -> String {
    format!("Gave up after {rounds} rounds: the specification is still unrealizable.")
}

/// Where the revised file went.
pub fn written_to(path: &std::path::Path) -> String {
    format!("Revised specification written to {}.", path.display())
}

/// The comment left where a weakened line of a slugs file was.
pub fn dropped_line(formula: &str) -> String {
    format!("Dropped by specmend revise --weaken (the robot promises less): {formula}")
}
