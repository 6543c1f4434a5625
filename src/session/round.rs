//! One round of the paper's Algorithm 1 ([`Session::round`]) as plain data ([`Round`]).

use super::Session;
use super::words::{self, Heading};
use crate::check::CheckReport;
use crate::diagnosis::{self, Blame, Diagnosis, Options};
use crate::revision::{Proposal, redundant, zone};
use std::collections::BTreeSet;
use std::time::Instant;

/// What a round's counterstrategy analysis looked at.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case", tag = "kind")]
pub enum Findings {
    /// The task is realizable: nothing was analysed.
    Realizable,
    /// A grid task's counterstrategy, extracted whole.
    Counterstrategy {
        states: usize,
        deadlock_states: usize,
    },
    /// A continuous task's deadlock region, read symbolically.
    Zones(zone::ZoneStats),
    /// A grid task's counterstrategy has more states than the state budget.
    OverStateBudget { budget: usize },
    /// The environment wins, but there is no play to counter (no initial position).
    NoCounterstrategy { why: String },
    /// A slugs file: the paper's revisions (about a map) do not apply, so its
    /// counterstrategy is not listed; an execution is walked on demand.
    OnDemand,
}

/// One round of Algorithm 1, as plain data.
#[derive(Clone, Debug)]
pub struct Round {
    /// Which round of Algorithm 1: 1 for the task as written, then one more per new set of
    /// accepted revisions. A round run again with the same accepted revisions (after the
    /// user rejected its proposals) keeps its number: it goes on to the next candidates.
    pub number: usize,
    pub report: CheckReport,
    pub findings: Findings,
    /// The round's proposals, with their sentences and formulas (empty when realizable).
    /// Each changes the game it targets ([`effect`]): none would be accepted for nothing.
    pub proposals: Vec<Proposal>,
    /// What to print above the proposals (`None` without proposals).
    pub heading: Option<Heading>,
    /// Cells of the counterstrategy's deadlock states (grids).
    pub deadlock_cells: Vec<u32>,
    /// Deadlock-committed cells (Algorithm 2): a grid's, or the map squares of a continuous
    /// model's deadlock zones.
    pub committed_cells: Vec<u32>,
    /// Cells of the paper's cut states (a round without deadlocks).
    pub cut_cells: Vec<u32>,
    /// Why an unrealizable task has no proposals.
    pub why_none: Option<String>,
    /// Candidates found again that the user rejected already (never proposed again).
    pub refused: usize,
    /// Candidates of the paper's revisions not offered because accepting them would change
    /// nothing, leave the task realizable only vacuously, or leave it beyond any assumption
    /// ([`Effect`]).
    pub unhelpful: usize,
    /// Why the task fails, when the paper's revisions do not apply (the robot is to blame)
    /// or found nothing: who is to blame and the lines at fault ([`crate::diagnosis`]).
    pub diagnosis: Option<Diagnosis>,
    /// The whole round's milliseconds (the solve's are the report's `time_ms`).
    pub round_ms: f64,
    /// Where the round's time went, stage by stage (milliseconds).
    pub stages_ms: Vec<(&'static str, f64)>,
}

impl Round {
    /// The proposals read from the symbolic deadlock region, with the map squares of their
    /// deadlock-committed cells.
    pub(super) fn set_zone_proposals(&mut self, proposals: Vec<Proposal>) {
        let squares: BTreeSet<u32> = proposals
            .iter()
            .flat_map(|p| p.cells.iter().filter_map(|c| square_of_name(c)))
            .collect();
        self.committed_cells = squares.into_iter().collect();
        self.proposals = proposals;
    }

    /// Closes the stage that began at `since` (now the start of the next).
    pub(super) fn lap(&mut self, what: &'static str, since: &mut Instant) {
        self.stages_ms
            .push((what, since.elapsed().as_secs_f64() * 1000.0));
        *since = Instant::now();
    }
}

impl Session {
    /// One round of Algorithm 1 on the task with the accepted revisions: the verdict and,
    /// when unrealizable, the counterstrategy's deadlocks and the states committed to them
    /// (Algorithm 2) with the deadlock revisions (eqs. envSafety, sysSafety); without
    /// deadlocks, the cut states and one liveness revision (eq. envLiveness), `P_cut` taken
    /// from the committed cells of the rounds whose deadlock revisions were accepted. A
    /// continuous model's deadlocks are read from the symbolic deadlock region instead.
    /// `stage` hears what is being computed.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn round(&mut self, stage: &dyn Fn(&str)) -> Result<Round, crate::Error> {
        let started = Instant::now();
        let mut lap = started;
        self.kept = None;
        stage("solving the game");
        let super::Solved {
            decided,
            loaded,
            game,
            report,
            solution,
        } = self.solve()?;
        if self.last_round.as_ref() != Some(&decided) {
            self.rounds += 1;
            self.last_round = Some(decided);
        }
        let mut round = Round {
            number: self.rounds,
            report,
            findings: Findings::Realizable,
            proposals: Vec::new(),
            heading: None,
            deadlock_cells: Vec::new(),
            committed_cells: Vec::new(),
            cut_cells: Vec::new(),
            why_none: None,
            refused: 0,
            unhelpful: 0,
            diagnosis: None,
            round_ms: 0.0,
            stages_ms: Vec::new(),
        };
        round.lap("solve", &mut lap);
        let no_start = !round.report.realizable && round.report.initial_positions == 0.0;
        let together = if round.report.realizable {
            None
        } else {
            stage("deciding who is to blame");
            let together = game.together()?;
            round.lap("blame (the cooperative game)", &mut lap);
            Some(together)
        };
        let blame = match &together {
            Some(t) => Some(diagnosis::blame(&game, t)?),
            None => None,
        };
        if let Some(blame) = blame {
            stage("finding revisions");
            let slugs = loaded.task.is_none();
            // Whether candidates of the paper's kind were rejected by the user before.
            let mut paper_refused = false;
            if slugs {
                self.slugs_round(&mut round, loaded, &game, &solution, blame, &mut lap)?;
            } else if loaded.is_continuous() {
                paper_refused =
                    self.continuous_round(&mut round, loaded, &game, &solution, blame, &mut lap)?;
            } else {
                paper_refused =
                    self.grid_round(&mut round, loaded, game, &solution, blame, &mut lap)?;
            }
            if blame == Blame::Robot {
                // No assumption about the environment can fix it (the counterstrategy
                // stays, to show how the robot loses): say why instead.
                round.proposals.clear();
                round.why_none = None;
            }
            if no_start {
                round.why_none = Some(words::NO_START.to_string());
            } else if round.proposals.is_empty() && round.refused > 0 && blame == Blame::Environment
            {
                round.why_none = Some(
                    if round.unhelpful > 0 {
                        words::REJECTED_OR_UNHELPFUL
                    } else {
                        words::ALL_REJECTED
                    }
                    .to_string(),
                );
            }
            self.tell_apart(&mut round.proposals);
            let accepted = self.accepted_revisions();
            if !accepted.is_empty() {
                let (written, base) = self.restricted()?;
                for p in &mut round.proposals {
                    p.covers = redundant::covered_by(&written, &base, &p.revisions, &accepted)?;
                }
            }
            round.heading = round
                .proposals
                .first()
                .map(|p| Heading::of(p.cause, slugs, paper_refused, round.unhelpful > 0));
            if round.proposals.is_empty() {
                stage("finding the lines at fault");
                let solved = self.solve()?;
                let mut d = diagnosis::diagnose_solved(
                    &solved.loaded,
                    &solved.game,
                    &solved.solution,
                    together.as_ref(),
                    Options::default(),
                )?;
                super::weaken::renumbered(&mut d, &self.weakened_parts());
                round.lap("unrealizable core", &mut lap);
                if round.why_none.is_none() {
                    round.why_none = Some(
                        match (blame, slugs) {
                            (Blame::Robot, _) => words::ROBOT_TO_BLAME,
                            (Blame::Environment, true) => words::NONE_FOUND_SLUGS,
                            (Blame::Environment, false) => words::NONE_FOUND,
                        }
                        .to_string(),
                    );
                }
                round.diagnosis = Some(d);
            }
        }
        round.round_ms = started.elapsed().as_secs_f64() * 1000.0;
        Ok(round)
    }
}

/// `x12` → square 11.
fn square_of_name(name: &str) -> Option<u32> {
    name.strip_prefix('x')?.parse::<u32>().ok()?.checked_sub(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::revision::{Cause, Revision, RevisionKind};

    fn proposal(cells: &[&str], formula: &str) -> Proposal {
        Proposal {
            cause: Cause::Deadlock,
            explanation: "When within 1.0 m of door, never set door_closed to true.".into(),
            region: Some("door".into()),
            inputs: vec![("door_closed".into(), true)],
            distance_m: Some(1.0),
            cells: cells.iter().map(ToString::to_string).collect(),
            revisions: vec![Revision::new(RevisionKind::EnvSafety, formula, "")],
            covers: Vec::new(),
            round_committed: Vec::new(),
            targeted: Vec::new(),
        }
    }

    /// Two proposals that read the same say where they differ: the cells only each names,
    /// or else their formulas; a proposal that reads like no other is left as it is.
    #[test]
    fn sentences_that_read_the_same_say_what_tells_them_apart() {
        let source = include_str!("../../specs/paper_example1.toml").to_string();
        let session = Session::open(
            source,
            "paper_example1.toml".into(),
            super::super::Limits::default(),
            &mut |_, _| {},
        )
        .unwrap();
        let mut ps = vec![
            proposal(&["x3", "x4"], "x3 -> !sen'"),
            proposal(&["x4", "x9"], "x9 -> !sen'"),
            proposal(&["x4"], "x4 -> !sen'"),
        ];
        let mut alone = proposal(&["x1"], "x1 -> !sen'");
        alone.explanation = "Something else.".into();
        ps.push(alone);
        session.tell_apart(&mut ps);
        assert!(
            ps[0]
                .explanation
                .ends_with("(this one for the robot at x3)"),
            "{}",
            ps[0].explanation
        );
        assert!(
            ps[1]
                .explanation
                .ends_with("(this one for the robot at x9)"),
            "{}",
            ps[1].explanation
        );
        assert!(
            ps[2].explanation.ends_with("(this one: `x4 -> !sen'`)"),
            "{}",
            ps[2].explanation
        );
        assert_eq!(ps[3].explanation, "Something else.");
    }
}
