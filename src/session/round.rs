//! One round of the paper's Algorithm 1 ([`Session::round`]) and the counterstrategy
//! execution shown beside it ([`Session::execution`], [`Session::trace`]).

use super::Session;
use super::words::{self, Heading};
use crate::check::{CheckReport, Loaded};
use crate::diagnosis::{self, Blame, Diagnosis, Options};
use crate::game::counter_solve::EnvSolution;
use crate::game::{Solution, SymbolicGame};
use crate::revision::effect::{self, Effect};
use crate::revision::slugs_text::Syntax;
use crate::revision::{Cause, Proposal, Revision, mine, propose, redundant, zone};
use crate::strategy::counter::{CounterError, Explorer};
use crate::strategy::cuts;
use crate::strategy::trace::{self, Trace};
use std::collections::BTreeSet;
use std::sync::Arc;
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
    fn set_zone_proposals(&mut self, proposals: Vec<Proposal>) {
        let squares: BTreeSet<u32> = proposals
            .iter()
            .flat_map(|p| p.cells.iter().filter_map(|c| square_of_name(c)))
            .collect();
        self.committed_cells = squares.into_iter().collect();
        self.proposals = proposals;
    }

    /// Closes the stage that began at `since` (now the start of the next).
    fn lap(&mut self, what: &'static str, since: &mut Instant) {
        self.stages_ms
            .push((what, since.elapsed().as_secs_f64() * 1000.0));
        *since = Instant::now();
    }
}

/// A counterstrategy execution, with the explorer it was walked on (the UI's play mode goes
/// on from it).
pub struct Execution {
    pub trace: Option<Trace>,
    /// The task the explorer's states belong to (with the accepted revisions).
    pub loaded: Arc<Loaded>,
    pub explorer: Option<Explorer>,
    /// Why there is no trace, when there is none.
    pub note: Option<String>,
}

/// The counterstrategy of the last round, kept for its execution.
pub(super) struct Kept {
    loaded: Arc<Loaded>,
    explorer: Option<Explorer>,
    note: Option<String>,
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
                let (proposals, stats) = zone::zone_proposals(&loaded, &game, &solution)?;
                if proposals.is_empty() && stats.input_zones == 0 {
                    round.why_none = Some(zone::LIVELOCK_ONLY.to_string());
                }
                let proposals = self.unrefused(&mut round, proposals);
                paper_refused = round.refused > 0;
                round.set_zone_proposals(proposals);
                round.findings = Findings::Zones(stats);
                round.lap("deadlock zones and their revisions", &mut lap);
                if round.proposals.is_empty() && blame == Blame::Environment {
                    let places = mine::regions(&loaded);
                    let refused = self.refused_formulas();
                    let budget = mine::Budget::after(&solution);
                    let mined = mine::mined_proposal(
                        &loaded, &game, &solution, &places, false, &refused, budget,
                    )?;
                    round.proposals = self.unrefused(&mut round, mined.into_iter().collect());
                    round.lap("mined assumptions (vacuity guard)", &mut lap);
                }
                self.kept = Some(Kept {
                    loaded,
                    explorer: None,
                    note: None,
                });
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
                round.why_none = Some(words::ALL_REJECTED.to_string());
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

    /// A slugs file's round: no map, so no deadlock or livelock revision of the paper's
    /// kind; when the environment is to blame, an assumption mined from its inputs
    /// ([`mine::mined_slugs_proposal`]). The counterstrategy is walked on demand
    /// ([`Self::execution`]).
    fn slugs_round(
        &mut self,
        round: &mut Round,
        loaded: Arc<Loaded>,
        game: &SymbolicGame,
        solution: &Solution,
        blame: Blame,
        lap: &mut Instant,
    ) -> Result<(), crate::Error> {
        round.findings = Findings::OnDemand;
        if blame == Blame::Environment && round.report.initial_positions > 0.0 {
            let syntax = self.slugs_syntax().unwrap_or(Syntax::Prefix);
            let refused = self.refused_formulas();
            let budget = mine::Budget::after(solution);
            let mined =
                mine::mined_slugs_proposal(&loaded, game, solution, syntax, &refused, budget)?;
            round.proposals = self.unrefused(round, mined.into_iter().collect());
            round.lap("mined assumptions (vacuity guard)", lap);
        }
        self.kept = Some(Kept {
            loaded,
            explorer: None,
            note: None,
        });
        Ok(())
    }

    /// Whether to offer `proposal` of this round (on `game`, solved as `solution`), with the
    /// revisions already kept for the round `before` it: it must change the game it targets
    /// ([`effect::effect`]), and with the others still not leave the task vacuous or beyond
    /// any assumption.
    fn helps(
        &self,
        loaded: &Loaded,
        game: &SymbolicGame,
        solution: &Solution,
        before: &[Revision],
        proposal: &Proposal,
    ) -> Result<bool, crate::Error> {
        let budget = self.limits.state_budget;
        let alone = effect::effect(
            loaded,
            game,
            solution,
            &proposal.revisions,
            &proposal.targeted,
            budget,
        )?;
        let mut helps = alone.offered();
        if helps && !before.is_empty() {
            let mut all = before.to_vec();
            all.extend(proposal.revisions.iter().cloned());
            let together = effect::effect(loaded, game, solution, &all, &[], budget)?;
            helps = !matches!(together, Effect::Vacuous | Effect::Blocks);
        }
        Ok(helps)
    }

    /// `candidates` without the ones the user rejected already (counted in `round.refused`).
    fn unrefused(&self, round: &mut Round, candidates: Vec<Proposal>) -> Vec<Proposal> {
        let before = candidates.len();
        let kept: Vec<Proposal> = candidates
            .into_iter()
            .filter(|p| !self.refuses(p))
            .collect();
        round.refused += before - kept.len();
        kept
    }

    /// The formulas of the rejected proposals: a search for further candidates skips them.
    fn refused_formulas(&self) -> BTreeSet<String> {
        self.rejected()
            .iter()
            .flat_map(|p| p.revisions.iter().map(|r| r.formula.clone()))
            .collect()
    }

    /// Proposals whose sentences read the same (among themselves or beside an accepted one)
    /// say what tells them apart ([`propose::tell_apart`]).
    fn tell_apart(&self, proposals: &mut [Proposal]) {
        propose::tell_apart(proposals, self.accepted());
    }

    /// The committed cells of the rounds whose deadlock revisions were accepted (the paper's
    /// `Q_commit` of earlier rounds, from which `P_cut` is chosen).
    fn previous_commit(&self) -> Vec<u32> {
        self.accepted
            .iter()
            .filter(|p| p.cause == Cause::Deadlock)
            .flat_map(|p| p.round_committed.iter().copied())
            .collect()
    }

    /// A grid task's counterstrategy, extracted whole: its deadlock, committed and cut cells
    /// and the round's proposals, each checked to help ([`Self::helps`]); when no deadlock
    /// proposal is left (none found, all rejected, none helping), the livelock step; when
    /// nothing is left, mined assumptions. Over the state budget, the deadlocks are read from
    /// the symbolic deadlock region of `solution`, as a continuous model's are, and one
    /// execution is walked on demand. Whether the user had rejected candidates of the
    /// paper's kind.
    fn grid_round(
        &mut self,
        round: &mut Round,
        loaded: Arc<Loaded>,
        game: Arc<SymbolicGame>,
        solution: &Solution,
        blame: Blame,
        lap: &mut Instant,
    ) -> Result<bool, crate::Error> {
        let env = Arc::new(game.solve_env()?);
        round.lap("environment fixpoint", lap);
        let mut explorer = match Explorer::new(game.clone(), env.clone(), self.limits.state_budget)
        {
            Ok(e) => e,
            Err(CounterError::Game(g)) => return Err(g.into()),
            Err(e) => {
                let why = format!("no counterstrategy: {e}");
                round.findings = Findings::NoCounterstrategy { why: why.clone() };
                self.kept = Some(Kept {
                    loaded,
                    explorer: None,
                    note: Some(why),
                });
                return Ok(false);
            }
        };
        let expanded = explorer.expand_all();
        round.lap("counterstrategy extraction", lap);
        match expanded {
            Ok(()) => {}
            Err(CounterError::StateBudget(n)) => {
                round.findings = Findings::OverStateBudget { budget: n };
                let (proposals, stats) = zone::zone_proposals(&loaded, &game, solution)?;
                round.lap("deadlock zones and their revisions", lap);
                let proposals = self.unrefused(round, proposals);
                let refused = round.refused > 0;
                round.set_zone_proposals(proposals);
                if round.proposals.is_empty() && blame == Blame::Environment {
                    let places = mine::regions(&loaded);
                    let formulas = self.refused_formulas();
                    let budget = mine::Budget::after(solution);
                    let mined = mine::mined_proposal(
                        &loaded, &game, solution, &places, true, &formulas, budget,
                    )?;
                    round.proposals = self.unrefused(round, mined.into_iter().collect());
                    round.lap("mined assumptions (vacuity guard)", lap);
                }
                if round.proposals.is_empty() {
                    round.why_none = Some(format!(
                        "The counterstrategy has more than {n} states, so its deadlocks were read symbolically{}; livelock revisions need it whole: raise --state-budget.",
                        if stats.input_zones == 0 {
                            " and none is the environment's doing"
                        } else {
                            ", and every candidate was dropped"
                        }
                    ));
                }
                explorer.set_state_budget(usize::MAX);
                self.kept = Some(Kept {
                    loaded,
                    explorer: Some(explorer),
                    note: Some(format!(
                        "the counterstrategy has more than {n} states: one execution is walked on demand"
                    )),
                });
                return Ok(refused);
            }
            Err(e) => return Err(e.into()),
        }
        let cs = explorer.strategy();
        round.findings = Findings::Counterstrategy {
            states: cs.states.len(),
            deadlock_states: cs.states.iter().filter(|s| s.deadlock).count(),
        };
        let found = propose::deadlock_proposals(&loaded, &game, cs)?;
        let deadlocks_found = !found.is_empty();
        let unrefused = self.unrefused(round, found);
        let mut refused = round.refused > 0;
        let mut deadlocks: Vec<Proposal> = Vec::new();
        let mut kept_revisions: Vec<Revision> = Vec::new();
        if blame == Blame::Environment {
            for p in unrefused {
                if self.helps(&loaded, &game, solution, &kept_revisions, &p)? {
                    kept_revisions.extend(p.revisions.iter().cloned());
                    deadlocks.push(p);
                } else {
                    round.unhelpful += 1;
                }
            }
        } else {
            deadlocks = unrefused;
        }
        // No deadlock candidate left (all rejected, or none helps): Algorithm 1 goes on to
        // its livelock step.
        let skipped_deadlocks = deadlocks_found && deadlocks.is_empty();
        let committed = propose::committed_cells(&loaded, cs);
        round.lap("deadlock revisions (Algorithm 2, vacuity guard)", lap);
        if let Some((_, layout)) = &loaded.task {
            let dead: BTreeSet<u32> = cs
                .states
                .iter()
                .filter(|s| s.deadlock)
                .map(|s| s.values[layout.cell])
                .collect();
            round.deadlock_cells = dead.into_iter().collect();
        }
        round.committed_cells.clone_from(&committed);
        round.committed_cells.sort_unstable();
        round.committed_cells.dedup();
        round.proposals = if deadlocks.is_empty() {
            let cuts = cuts::paper_cuts(&loaded, &game, &env, cs)?;
            round.lap("cut states", lap);
            if let Some((_, layout)) = &loaded.task {
                let cells: BTreeSet<u32> = cuts::cut_states(&cuts)
                    .into_iter()
                    .map(|q| cs.states[q].values[layout.cell])
                    .collect();
                round.cut_cells = cells.into_iter().collect();
            }
            let mut commit = self.previous_commit();
            let formulas = self.refused_formulas();
            if skipped_deadlocks {
                // The paper's P_cut is chosen next to this round's Q_commit, whose deadlock
                // revisions the user turned down (or that would not help).
                commit.extend(&committed);
            }
            let this = &*self;
            let mut livelock_refused = 0;
            let mut unhelpful = 0;
            let livelock = propose::livelock_accepted(
                &loaded,
                &game,
                cs,
                &cuts,
                &commit,
                &formulas,
                skipped_deadlocks,
                &mut |p| {
                    if this.refuses(p) {
                        livelock_refused += 1;
                        return Ok(false);
                    }
                    if blame == Blame::Robot {
                        return Ok(true);
                    }
                    let helps = this.helps(&loaded, &game, solution, &[], p)?;
                    unhelpful += usize::from(!helps);
                    Ok(helps)
                },
            )?;
            round.refused += livelock_refused;
            round.unhelpful += unhelpful;
            refused |= livelock_refused > 0;
            round.lap("livelock revision (vacuity guard)", lap);
            livelock.into_iter().collect()
        } else {
            deadlocks
                .into_iter()
                .map(|mut p| {
                    p.round_committed.clone_from(&committed);
                    p
                })
                .collect()
        };
        // Mined assumptions can only help when a cooperating environment would let the
        // robot win.
        if round.proposals.is_empty() && blame == Blame::Environment {
            let places = mine::counterstrategy_cells(&loaded, cs);
            let formulas = self.refused_formulas();
            let budget = mine::Budget::after(solution);
            let mined =
                mine::mined_proposal(&loaded, &game, solution, &places, true, &formulas, budget)?;
            round.proposals = self.unrefused(round, mined.into_iter().collect());
            round.lap("mined assumptions (vacuity guard)", lap);
        }
        self.kept = Some(Kept {
            loaded,
            explorer: Some(explorer),
            note: None,
        });
        Ok(refused)
    }

    /// The execution to show beside the last round: a grid task's shortest path to a
    /// deadlock (or a lasso around a livelock) in its extracted counterstrategy; for a
    /// continuous model, or a counterstrategy over the state budget, one execution walked
    /// on demand after the environment's fixpoint. `None` after a realizable round.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn execution(&mut self) -> Result<Option<Execution>, crate::Error> {
        let Some(kept) = self.kept.take() else {
            return Ok(None);
        };
        let Kept {
            loaded,
            explorer,
            note,
        } = kept;
        if let Some(mut explorer) = explorer {
            let complete = note.is_none();
            let trace = if complete {
                trace::trace(&loaded, &mut explorer)?
            } else {
                trace::explored_trace(&loaded, &mut explorer)?
            };
            return Ok(Some(Execution {
                trace,
                loaded,
                explorer: Some(explorer),
                note,
            }));
        }
        if note.is_some() {
            return Ok(Some(Execution {
                trace: None,
                loaded,
                explorer: None,
                note,
            }));
        }
        let game = self.solve()?.game;
        let env = Arc::new(game.solve_env()?);
        Ok(Some(walked(loaded, game, env)?))
    }

    /// One counterstrategy execution of the task with the accepted revisions, without solving
    /// the GR(1) game first (the environment's fixpoint decides the verdict too: the game is
    /// determined). `None` when realizable. A grid counterstrategy within the state budget is
    /// extracted whole; a larger one, or a continuous model's, is walked on demand.
    ///
    /// # Errors
    /// The node budget, cancellation, or a game without initial positions.
    pub fn trace(&mut self) -> Result<Option<Trace>, crate::Error> {
        let (loaded, game) = self.revised(&self.accepted_revisions())?;
        let env = Arc::new(game.solve_env()?);
        let mut explorer = match Explorer::new(game, env, self.limits.state_budget) {
            Ok(e) => e,
            Err(CounterError::Realizable) => return Ok(None),
            Err(e) => return Err(e.into()),
        };
        if !loaded.is_continuous() {
            match explorer.expand_all() {
                Ok(()) => return trace::trace(&loaded, &mut explorer),
                Err(CounterError::StateBudget(_)) => {}
                Err(e) => return Err(e.into()),
            }
        }
        explorer.set_state_budget(usize::MAX);
        trace::explored_trace(&loaded, &mut explorer)
    }
}

/// One execution walked on demand ([`trace::explored_trace`]).
fn walked(
    loaded: Arc<Loaded>,
    game: Arc<SymbolicGame>,
    env: Arc<EnvSolution>,
) -> Result<Execution, crate::Error> {
    let mut explorer = match Explorer::new(game, env, usize::MAX) {
        Ok(e) => e,
        Err(CounterError::Game(g)) => return Err(g.into()),
        Err(e) => {
            return Ok(Execution {
                trace: None,
                loaded,
                explorer: None,
                note: Some(format!("no counterstrategy: {e}")),
            });
        }
    };
    let trace = trace::explored_trace(&loaded, &mut explorer)?;
    let note = trace
        .is_none()
        .then(|| "no execution found within the walk's limit".to_string());
    Ok(Execution {
        trace,
        loaded,
        explorer: Some(explorer),
        note,
    })
}

/// `x12` → square 11.
fn square_of_name(name: &str) -> Option<u32> {
    name.strip_prefix('x')?.parse::<u32>().ok()?.checked_sub(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::revision::{Revision, RevisionKind};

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
