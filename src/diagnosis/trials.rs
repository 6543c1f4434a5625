//! The solves of one diagnosis: the file with some of its written formulas left out, each
//! an early-stopping solve of the encoded game restricted to the rest, started from the
//! winning regions of solved trials that bound it. Every answer is remembered.

use super::FileVerdict;
use crate::game::starts::StartSet;
use crate::game::{GameError, Solution, SymbolicGame};
use crate::ir::logic::{InitRule, Part, Section};
use std::collections::{BTreeSet, HashMap};
use std::time::{Duration, Instant};

/// What a trial found: realizable or not, and once asked, the environment's side: whether
/// it is vacuous, the starts from which the environment forces its assumptions.
#[derive(Clone)]
struct Known {
    realizable: bool,
    vacuous: Option<bool>,
    forced: Option<StartSet>,
}

impl Known {
    fn solved(realizable: bool) -> Self {
        Known {
            realizable,
            vacuous: None,
            forced: None,
        }
    }
}

/// Most BDD nodes of the winning regions kept as bounds (besides the file's own), about 12
/// bytes a node: past it the oldest go.
const KEPT_WIN_NODES: usize = 4 << 20;

/// The trials of one diagnosis of `game`.
pub(super) struct Trials<'g> {
    pub game: &'g SymbolicGame,
    known: HashMap<BTreeSet<Part>, Known>,
    /// Winning regions of realizable trials (only `win` is kept), the file's own first,
    /// then the latest, up to [`KEPT_WIN_NODES`] nodes.
    wins: Vec<(BTreeSet<Part>, Solution)>,
    /// Forcing regions of the environment ([`SymbolicGame::env_can_force`]) of trials (in
    /// `win`), the latest up to [`KEPT_WIN_NODES`] nodes.
    forces: Vec<(BTreeSet<Part>, Solution)>,
    /// Solves run (answers not remembered).
    pub solves: usize,
    /// Whether the next trial runs its goals side by side (the last one took long).
    side_by_side: bool,
}

/// A trial this long makes the next run its goals side by side on the machine's cores.
const SIDE_BY_SIDE_FROM: Duration = Duration::from_millis(40);

impl<'g> Trials<'g> {
    /// The trials of `game`, whose own solution is `solution`: its winning region bounds
    /// every trial that leaves out assumptions only.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn new(game: &'g SymbolicGame, solution: &Solution) -> Result<Self, GameError> {
        let realizable = game.initial_verdict(&solution.win)?.realizable;
        let whole = BTreeSet::new();
        let mut known = HashMap::new();
        known.insert(whole.clone(), Known::solved(realizable));
        Ok(Trials {
            game,
            known,
            wins: vec![(whole, stripped(solution))],
            forces: Vec::new(),
            solves: 0,
            side_by_side: false,
        })
    }

    /// Whether the file without `dropped` is realizable (by `check`'s rule, vacuously or
    /// not): one early-stopping solve unless known.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn realizable_without(&mut self, dropped: &BTreeSet<Part>) -> Result<bool, GameError> {
        if let Some(known) = self.known.get(dropped) {
            return Ok(known.realizable);
        }
        let smaller = self.game.restricted(dropped)?;
        if !smaller.has_initial_position()? {
            // As `check` says: slugs' rule calls a file without initial inputs realizable
            // (and not vacuous: there is no start), the robotics rule unrealizable.
            let realizable = smaller.init_rule == InitRule::Slugs;
            let mut known = Known::solved(realizable);
            known.vacuous = Some(false);
            self.known.insert(dropped.clone(), known);
            return Ok(realizable);
        }
        self.solve(&smaller, dropped)
    }

    /// Solves `smaller`, the game without `dropped`, and remembers what it found.
    fn solve(
        &mut self,
        smaller: &SymbolicGame,
        dropped: &BTreeSet<Part>,
    ) -> Result<bool, GameError> {
        let (upper, lower) = self.bounds_for(dropped)?;
        self.solves += 1;
        let started = Instant::now();
        let found = smaller.decide_within(
            upper.as_ref().map(|b| &b.win),
            lower.as_ref().map(|b| &b.win),
            self.side_by_side,
        )?;
        // A trial that takes long is worth the threads of the side-by-side fixpoint for the
        // next; a quick one loses more to starting them than it gains.
        self.side_by_side = started.elapsed() > SIDE_BY_SIDE_FROM;
        let realizable = found.is_some();
        self.known
            .insert(dropped.clone(), Known::solved(realizable));
        if let Some(solution) = found {
            keep(&mut self.wins, dropped, stripped(&solution));
        }
        Ok(realizable)
    }

    /// Where the environment of the file without `dropped` can force its assumptions
    /// ([`SymbolicGame::env_can_force`], in `win`), started from the kept forcing regions
    /// that bound it ([`SymbolicGame::env_can_force_within`]).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn force_without(&mut self, dropped: &BTreeSet<Part>) -> Result<Solution, GameError> {
        if let Some((_, force)) = self.forces.iter().find(|(d, _)| d == dropped) {
            return Ok(stripped(force));
        }
        let ops = &self.game.ops;
        let mut upper: Option<Solution> = None;
        let mut lower: Option<Solution> = None;
        for (other, force) in &self.forces {
            // The environment's operator grows as the system's shrinks: a game whose system
            // operator is below this one's has an environment operator above it.
            if dominates(dropped, other) {
                upper = Some(match upper {
                    None => stripped(force),
                    Some(mut b) => {
                        b.win = ops.and(&b.win, &force.win)?;
                        b
                    }
                });
            } else if dominates(other, dropped) {
                lower = Some(match lower {
                    None => stripped(force),
                    Some(mut b) => {
                        b.win = ops.or(&b.win, &force.win)?;
                        b
                    }
                });
            }
        }
        let smaller = self.game.restricted(dropped)?;
        self.solves += 1;
        let force = Solution {
            win: smaller.env_can_force_within(
                upper.as_ref().map(|b| &b.win),
                lower.as_ref().map(|b| &b.win),
            )?,
            rings: Vec::new(),
            xs: Vec::new(),
            cpre_calls: 0,
        };
        keep(&mut self.forces, dropped, stripped(&force));
        Ok(force)
    }

    /// What `check` says of the file without `dropped`.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn verdict_without(&mut self, dropped: &BTreeSet<Part>) -> Result<FileVerdict, GameError> {
        if !self.realizable_without(dropped)? {
            return Ok(FileVerdict::Unrealizable);
        }
        Ok(if self.vacuous_if_realizable(dropped)? {
            FileVerdict::Vacuous
        } else {
            FileVerdict::Realizable
        })
    }

    /// Whether the file without `dropped`, known to be realizable, is vacuous (`check`'s
    /// test: some start the robot may take is outside the environment's forcing region).
    /// The robotics rule's starts are all of `init`: its winning region is not needed.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn vacuous_if_realizable(&mut self, dropped: &BTreeSet<Part>) -> Result<bool, GameError> {
        if let Some(v) = self.known.get(dropped).and_then(|k| k.vacuous) {
            return Ok(v);
        }
        let force = self.force_without(dropped)?;
        let smaller = self.game.restricted(dropped)?;
        let vacuous = match smaller.init_rule {
            InitRule::Robotics => smaller.is_vacuous(&smaller.init, &force.win)?,
            InitRule::Slugs => self.vacuous_by_slugs_rule(&smaller, dropped, &force)?,
        };
        let forced = smaller.starts_only_in(&smaller.all_starts()?, &force.win)?;
        let known = self
            .known
            .entry(dropped.clone())
            .or_insert(Known::solved(true));
        known.vacuous = Some(vacuous);
        known.forced = Some(forced);
        Ok(vacuous)
    }

    /// slugs' rule's vacuity of `smaller`, the realizable file without `dropped` whose
    /// forcing region is `force`: a start the robot may take (in `init ∧ Win`) outside it.
    /// Known without a solve when a bound of `Win` settles it (a start outside `force` in a
    /// region below `Win`, or none in a region above); else `Win` is solved.
    fn vacuous_by_slugs_rule(
        &mut self,
        smaller: &SymbolicGame,
        dropped: &BTreeSet<Part>,
        force: &Solution,
    ) -> Result<bool, GameError> {
        let force = &force.win;
        if let Some((_, win)) = self.wins.iter().find(|(d, _)| d == dropped) {
            return smaller.is_vacuous(&win.win, force);
        }
        let (upper, lower) = self.bounds_for(dropped)?;
        if let Some(lower) = &lower
            && smaller.is_vacuous(&lower.win, force)?
        {
            return Ok(true);
        }
        if let Some(upper) = &upper
            && !smaller.is_vacuous(&upper.win, force)?
        {
            return Ok(false);
        }
        self.solve(smaller, dropped)?;
        match self.wins.iter().find(|(d, _)| d == dropped) {
            Some((_, win)) => smaller.is_vacuous(&win.win, force),
            None => Ok(false),
        }
    }

    /// The starts of the file without `dropped` from which the environment can force its
    /// assumptions whatever start the robot takes ([`SymbolicGame::starts_only_in`] its
    /// forcing region).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn forced_without(&mut self, dropped: &BTreeSet<Part>) -> Result<StartSet, GameError> {
        if let Some(forced) = self.known.get(dropped).and_then(|k| k.forced.clone()) {
            return Ok(forced);
        }
        let force = self.force_without(dropped)?.win;
        let smaller = self.game.restricted(dropped)?;
        let forced = smaller.starts_only_in(&smaller.all_starts()?, &force)?;
        if let Some(known) = self.known.get_mut(dropped) {
            known.forced = Some(forced.clone());
        }
        Ok(forced)
    }

    /// Bounds of the winning region of the file without `dropped`, from the kept winning
    /// regions (see [`SymbolicGame::decide_within`]): above, the intersection of those of
    /// trials whose operator is pointwise above its own (they left out every guarantee
    /// `dropped` leaves out, and no assumption it keeps); below, the union of those whose
    /// operator is pointwise below (the file's own, for every trial that leaves out
    /// guarantees only).
    fn bounds_for(
        &self,
        dropped: &BTreeSet<Part>,
    ) -> Result<(Option<Solution>, Option<Solution>), GameError> {
        let ops = &self.game.ops;
        let mut upper: Option<Solution> = None;
        let mut lower: Option<Solution> = None;
        for (other, win) in &self.wins {
            if other == dropped {
                continue;
            }
            if dominates(other, dropped) {
                upper = Some(match upper {
                    None => stripped(win),
                    Some(mut b) => {
                        b.win = ops.and(&b.win, &win.win)?;
                        b
                    }
                });
            } else if dominates(dropped, other) {
                lower = Some(match lower {
                    None => stripped(win),
                    Some(mut b) => {
                        b.win = ops.or(&b.win, &win.win)?;
                        b
                    }
                });
            }
        }
        Ok((upper, lower))
    }
}

/// Whether the game without `other` has an operator pointwise above the game without
/// `dropped`'s: it leaves out every guarantee `dropped` leaves out (and perhaps more), and
/// only assumptions `dropped` leaves out too. Init formulas do not enter the operator.
fn dominates(other: &BTreeSet<Part>, dropped: &BTreeSet<Part>) -> bool {
    let in_operator = |p: &&Part| !matches!(p.section, Section::EnvInit | Section::SysInit);
    let guarantees_left_out = dropped
        .iter()
        .filter(in_operator)
        .filter(|p| p.section.is_guarantee())
        .all(|p| other.contains(p));
    let assumptions_within = other
        .iter()
        .filter(in_operator)
        .filter(|p| !p.section.is_guarantee())
        .all(|p| dropped.contains(p));
    guarantees_left_out && assumptions_within
}

/// Adds `region` (of the trial without `dropped`) to `kept`, dropping the oldest after the
/// first past [`KEPT_WIN_NODES`] nodes.
fn keep(kept: &mut Vec<(BTreeSet<Part>, Solution)>, dropped: &BTreeSet<Part>, region: Solution) {
    kept.push((dropped.clone(), region));
    let mut nodes: usize = kept.iter().map(|(_, w)| w.win.size()).sum();
    while nodes > KEPT_WIN_NODES && kept.len() > 2 {
        nodes -= kept.remove(1).1.win.size();
    }
}

/// `solution` with its winning region only.
fn stripped(solution: &Solution) -> Solution {
    Solution {
        win: solution.win.clone(),
        rings: Vec::new(),
        xs: Vec::new(),
        cpre_calls: solution.cpre_calls,
    }
}
