//! The GR(1) fixpoint, the environment's forcing fixpoint (vacuity) and the initial-position
//! rules (docs/SEMANTICS.md §4, §8, §6).

use crate::game::symbolic::SymbolicGame;
use crate::game::{GameError, trace};
use crate::ir::logic::InitRule;
use biodivine_lib_bdd::Bdd;

/// The winning region and what the strategy extraction needs from the last pass.
pub struct Solution {
    /// `Win`, over current-state bits.
    pub win: Bdd,
    /// For each system goal `i`: the increasing `Y` iterates of the last `Z` pass
    /// (`rings[i][r]`), and for each ring the `X` sets per environment goal `j`
    /// (`xs[i][r][j]`). Ring 0 is the first non-empty iterate.
    pub rings: Vec<Vec<Bdd>>,
    pub xs: Vec<Vec<Vec<Bdd>>>,
    /// Number of `CPre` applications.
    pub cpre_calls: usize,
}

impl SymbolicGame {
    /// `Win = νZ. ∧i μY. ∨j νX. CPre((Js_i ∧ Z') ∨ Y' ∨ (¬Je_j ∧ X'))`, docs/SEMANTICS.md (Win)
    /// with transition-based goals inside one `CPre` as slugs does.
    ///
    /// # Errors
    /// The node budget.
    pub fn solve(&self) -> Result<Solution, GameError> {
        self.fixpoint(&self.objective(), false)
            .map(|(solution, _)| solution)
    }

    /// The work of the first goal's first pass of (Win) (`Z` every position), on this
    /// thread, up to the step budget of the game's [`Control`] (a probe's): how an order
    /// compares with another on the fixpoint itself, not on the size of its relations. (The
    /// goals' chained passes, which would also sample a safety game's later passes, cost
    /// cinderella n6c1_14 seconds per candidate.)
    ///
    /// # Errors
    /// The node budget, or the job's cancellation.
    pub(crate) fn probe(&self, job: &crate::game::ops::Control) -> Result<u64, GameError> {
        let start = crate::game::relprod::work_done();
        let z = self.enc.set.mk_true();
        let z_next = self.enc.prime(&z);
        match self.goal_pass(&self.objective(), 0, &z, &z_next, None, None) {
            Ok(_) => {}
            Err(GameError::Cancelled) if !job.is_cancelled() => {}
            Err(e) => return Err(e),
        }
        Ok(crate::game::relprod::work_done() - start)
    }

    /// The system's objective of (Win): its goals against the environment's assumptions,
    /// the environment choosing the inputs.
    pub(super) fn objective(&self) -> Objective {
        Objective {
            goals: self.sys_live.clone(),
            not_fair: self.env_live.iter().map(Bdd::not).collect(),
            inputs: Inputs::Adversarial,
        }
    }

    /// Whether the game is realizable, stopping as soon as an initial position leaves `Z`
    /// (each `Z` iterate contains `Win`, and the initial rule is monotone in it: early
    /// detection of unrealizability, Firman, Maoz and Ringert 2020). For the many solves of
    /// a diagnosis, where no strategy is read off.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn decide(&self) -> Result<bool, GameError> {
        let (solution, stopped) = self.fixpoint(&self.objective(), true)?;
        Ok(!stopped && self.initial_verdict(&solution.win)?.realizable)
    }

    /// [`Self::decide`], with the solution when realizable (`None` when not), `Z` started at
    /// `upper` instead of at every position, and each `μY` at `lower` instead of empty. A
    /// diagnosis's trials start where solved games left off instead of at the top and the
    /// bottom; only the winning region of the solution is meaningful then (its rings are
    /// those above `lower`). With `side_by_side` the goals of a pass run on the machine's
    /// cores ([`Self::fixpoint`], for games whose passes are long); without, one after
    /// another ([`Self::chained_fixpoint`]: fewer passes, no threads to start).
    ///
    /// `upper` must contain this game's `Win` and be mapped into itself by its operator, as
    /// the winning region of a game with the same encoding, fewer guarantees and more
    /// assumptions is (this game's operator is pointwise smaller than that game's, whose
    /// fixpoint `upper` is): the iterates then shrink from `upper` to `Win`, and the
    /// recycling of `X` sets stays sound. `lower` must lie in every goal's `μY` at every `Z`
    /// iterate, as the winning region `W` of a game with more guarantees and fewer
    /// assumptions does: `W ⊆ Y'_i(W) ⊆ Y_i(W) ⊆ Y_i(Z)` for every `Z ⊇ Win ⊇ W` (that game's
    /// `μY` at its own fixpoint holds its `Win`, this game's operator is pointwise larger,
    /// and `μY` grows with `Z`). Starting below the least fixpoint and growing, each `μY`
    /// still ends at it.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn decide_within(
        &self,
        upper: Option<&Bdd>,
        lower: Option<&Bdd>,
        side_by_side: bool,
    ) -> Result<Option<Solution>, GameError> {
        let bounds = Bounds { upper, lower };
        let (solution, stopped) = if side_by_side {
            self.fixpoint_from(&self.objective(), true, bounds)?
        } else {
            self.chained_fixpoint(&self.objective(), bounds)?
        };
        Ok((!stopped && self.initial_verdict(&solution.win)?.realizable).then_some(solution))
    }

    /// `νZ. ∧i μY. ∨j νX. Pre((G_i ∧ Z') ∨ Y' ∨ (¬A_j ∧ X'))` for `objective`'s goals `G`,
    /// assumptions `A` and predecessor ((Win) for [`Self::solve`]; the cooperative game of
    /// [`Self::cooperative_win`]). With `early`, it stops (returning `true`) at the first `Z`
    /// iterate under which the initial rule already fails.
    pub(crate) fn fixpoint(
        &self,
        objective: &Objective,
        early: bool,
    ) -> Result<(Solution, bool), GameError> {
        self.fixpoint_from(objective, early, Bounds::default())
    }

    /// [`Self::fixpoint`] with `Z` started at `bounds.upper` (every position when `None`)
    /// and each `μY` at `bounds.lower` (empty when `None`); see [`Self::decide_within`] for
    /// what they must be.
    fn fixpoint_from(
        &self,
        objective: &Objective,
        early: bool,
        bounds: Bounds<'_>,
    ) -> Result<(Solution, bool), GameError> {
        let (solution, end) = self.fixpoint_passes(objective, early, bounds, None)?;
        Ok((solution, end == End::Stopped))
    }

    /// [`Self::fixpoint_from`], pausing after the first pass whose `Z` iterate has more
    /// than `pause_above` nodes ([`End::Paused`], the iterate as `win`): a start for
    /// [`Self::fixpoint_from`] later (an iterate contains `Win` and is mapped into itself),
    /// in this order or another ([`crate::game::reorder`]).
    pub(super) fn fixpoint_passes(
        &self,
        objective: &Objective,
        early: bool,
        bounds: Bounds<'_>,
        pause_above: Option<usize>,
    ) -> Result<(Solution, End), GameError> {
        let ops = &self.ops;
        let mut cpre_calls = 0;
        if trace() {
            eprintln!(
                "rho_e {} nodes, rho_s {} nodes, {} BDD variables",
                self.rho_e_parts.nodes(),
                self.rho_s_parts.nodes(),
                self.enc.num_vars()
            );
        }
        let mut z = bounds
            .upper
            .cloned()
            .unwrap_or_else(|| self.enc.set.mk_true());
        // Fixed-point recycling: the `X` sets of the previous `Z` pass bound this pass's from
        // above (everything is monotone in `Z` and `Y`, and `Z` only shrinks), so each `νX`
        // starts there instead of at `Z`. `previous[i]` = (X per sub-step, the last X per `j`).
        let mut previous: Vec<Option<RecycledXs>> = vec![None; objective.goals.len()];
        loop {
            let z_next = self.enc.prime(&z);
            // Within a pass every goal's `μY` reads the same `Z`: they are independent and run
            // on the machine's cores (the BDDs are plain data; each thread builds its own).
            let passes = parallel_map(objective.goals.len(), |i| {
                self.goal_pass(
                    objective,
                    i,
                    &z,
                    &z_next,
                    previous[i].as_ref(),
                    bounds.lower,
                )
            });
            let mut new_z = self.valid.clone();
            let mut all_rings = Vec::with_capacity(objective.goals.len());
            let mut all_xs = Vec::with_capacity(objective.goals.len());
            for (i, pass) in passes.into_iter().enumerate() {
                let pass = pass?;
                cpre_calls += pass.cpre_calls;
                new_z = ops.and(&new_z, &pass.y)?;
                previous[i] = Some((pass.xs_of_steps, pass.last_xs));
                all_rings.push(pass.rings);
                all_xs.push(pass.xs_of_rings);
            }
            let end = if early && !self.initial_verdict(&new_z)?.realizable {
                Some(End::Stopped)
            } else if new_z == z {
                Some(End::Converged)
            } else if pause_above.is_some_and(|nodes| new_z.size() > nodes) {
                Some(End::Paused)
            } else {
                None
            };
            if let Some(end) = end {
                let solution = Solution {
                    win: new_z,
                    rings: all_rings,
                    xs: all_xs,
                    cpre_calls,
                };
                return Ok((solution, end));
            }
            z = new_z;
        }
    }

    /// The fixpoint of [`Self::decide_within`]: the goals' `μY` one after another, each
    /// against the `Z` the goals before it already shrank, stopping (returning `true`) as
    /// soon as the initial rule fails on that `Z`. A chaotic iteration of the same monotone
    /// operator from above: every iterate contains `Win`, and a `Z` that no goal shrinks is a
    /// post-fixpoint, so it is `Win`. Fewer goal passes than [`Self::fixpoint`] (which runs
    /// a pass's goals side by side on the machine's cores), and an unrealizable trial stops
    /// at the first goal that loses a start. Only the winning region is returned (no rings).
    fn chained_fixpoint(
        &self,
        objective: &Objective,
        bounds: Bounds<'_>,
    ) -> Result<(Solution, bool), GameError> {
        let ops = &self.ops;
        let goals = objective.goals.len();
        let mut z = match bounds.upper {
            Some(u) => ops.and(u, &self.valid)?,
            None => self.valid.clone(),
        };
        let mut previous: Vec<Option<RecycledXs>> = vec![None; goals];
        let mut cpre_calls = 0;
        let mut unchanged = 0;
        let mut stopped = false;
        for i in (0..goals).cycle() {
            if unchanged == goals {
                break;
            }
            let z_next = self.enc.prime(&z);
            let pass = self.goal_pass(
                objective,
                i,
                &z,
                &z_next,
                previous[i].as_ref(),
                bounds.lower,
            )?;
            cpre_calls += pass.cpre_calls;
            previous[i] = Some((pass.xs_of_steps, pass.last_xs));
            let new_z = ops.and(&z, &pass.y)?;
            if new_z == z {
                unchanged += 1;
                continue;
            }
            // The goal shrank `Z`; its own `μY` at the smaller `Z` may shrink it again.
            unchanged = 0;
            z = new_z;
            if !self.initial_verdict(&z)?.realizable {
                stopped = true;
                break;
            }
        }
        let solution = Solution {
            win: z,
            rings: Vec::new(),
            xs: Vec::new(),
            cpre_calls,
        };
        Ok((solution, stopped))
    }

    /// One goal's `μY. ∨j νX. CPre((Js_i ∧ Z') ∨ Y' ∨ (¬Je_j ∧ X'))` for the current `Z`.
    ///
    /// Chained (Gauss–Seidel) rather than all `j` at once: sub-step `s` solves the `νX` of
    /// `j = s mod J` against the `Y` that already holds every earlier sub-step's `X`, so a
    /// robot that must climb a workspace gains up to `J` layers per `J` predecessor steps
    /// instead of one. The least fixpoint is the same (any fair chaotic iteration of a
    /// monotone operator reaches it); the iteration stops after `J` sub-steps in a row add
    /// nothing. Each sub-step that grows `Y` is a ring, and its `X` is that ring's set for `j`
    /// (the other `j` of the ring are empty), which is what the controller reads: from ring
    /// `r`'s new positions, reach ring `r-1`, or the goal, or stay in `X` while `¬Je_j`.
    fn goal_pass(
        &self,
        objective: &Objective,
        i: usize,
        z: &Bdd,
        z_next: &Bdd,
        previous: Option<&RecycledXs>,
        lower: Option<&Bdd>,
    ) -> Result<GoalPass, GameError> {
        let ops = &self.ops;
        let not_je = &objective.not_fair;
        if objective.goals[i].is_true() {
            return self.safety_pass(objective, i, z, z_next);
        }
        let mut cpre_calls = 0;
        let goal = ops.and(&objective.goals[i], z_next)?;
        let empty = self.enc.set.mk_false();
        let mut y = match lower {
            Some(l) => ops.and(l, z)?,
            None => empty.clone(),
        };
        let mut rings = Vec::new();
        let mut xs_of_rings = Vec::new();
        let mut xs_of_steps = Vec::new();
        let mut last_xs = vec![empty.clone(); not_je.len()];
        let mut quiet = 0;
        for step in 0.. {
            let j = step % not_je.len();
            let nje = &not_je[j];
            let base = ops.or(&goal, &self.enc.prime(&y))?;
            // Without an abstraction the system step distributes over `∨`: its part for
            // `(Js_i ∧ Z') ∨ Y'` is computed once per sub-step, not per `X` iterate.
            let base_system = match self.motion {
                None => Some(self.system_step(&base)?),
                Some(_) => None,
            };
            // Fixed-point recycling: the same sub-step of the previous `Z` pass, or the
            // previous pass's final `X` for this `j`, bounds this `X` from above.
            let bound = previous.map(|(per_step, last)| per_step.get(step).unwrap_or(&last[j]));
            let mut x = match bound {
                Some(b) => ops.and(b, z)?,
                None => z.clone(),
            };
            loop {
                let stay = ops.and(nje, &self.enc.prime(&x))?;
                let t0 = std::time::Instant::now();
                let system = match &base_system {
                    Some(b) => ops.or(b, &self.system_step(&stay)?)?,
                    None => self.system_step(&ops.or(&base, &stay)?)?,
                };
                let t1 = t0.elapsed();
                let before_inputs = self.input_step(objective.inputs, &system)?;
                let new_x = ops.and(&before_inputs, z)?;
                cpre_calls += 1;
                if trace() {
                    eprintln!(
                        "cpre (goal {i}) #{cpre_calls}: X' {} nodes, system step {} nodes in {:?}, X {} nodes in {:?}",
                        stay.size(),
                        system.size(),
                        t1,
                        new_x.size(),
                        t0.elapsed() - t1
                    );
                }
                // With `Je_j = true` the target does not depend on `X`: one step is the
                // fixpoint (slugs files without env liveness halve their calls).
                if new_x == x || nje.is_false() {
                    x = new_x;
                    break;
                }
                x = new_x;
            }
            let new_y = ops.or(&y, &x)?;
            xs_of_steps.push(x.clone());
            if new_y == y {
                last_xs[j] = x;
                quiet += 1;
                if quiet == not_je.len() {
                    break;
                }
                continue;
            }
            quiet = 0;
            y = new_y;
            rings.push(y.clone());
            let mut ring_xs = vec![empty.clone(); not_je.len()];
            ring_xs[j] = x;
            xs_of_rings.push(ring_xs);
        }
        Ok(GoalPass {
            y,
            rings,
            xs_of_rings,
            xs_of_steps,
            last_xs,
            cpre_calls,
        })
    }

    /// [`Self::goal_pass`] for a goal that always holds (`G_i = true`, a spec without system
    /// liveness): the target `(Z') ∨ Y' ∨ (¬A_j ∧ X')` is `Z'` whatever `Y` and `X` are,
    /// since both lie in `Z`. So `μY` and every `νX` are the one step `Pre(Z') ∧ Z`, and the
    /// general loop would only confirm it: one call for the ring, one per `j` to see `Y` stay
    /// (and one more per `X` that already holds). The moving-obstacle files, safety games
    /// whose `Z` shrinks one ring per pass, halve their predecessor steps.
    fn safety_pass(
        &self,
        objective: &Objective,
        i: usize,
        z: &Bdd,
        z_next: &Bdd,
    ) -> Result<GoalPass, GameError> {
        let before_inputs = self.predecessor(objective.inputs, z_next)?;
        let x = self.ops.and(&before_inputs, z)?;
        if trace() {
            eprintln!("pre (goal {i}, safety): X {} nodes", x.size());
        }
        let goals_j = objective.not_fair.len();
        let mut ring_xs = vec![self.enc.set.mk_false(); goals_j];
        ring_xs[0] = x.clone();
        Ok(GoalPass {
            y: x.clone(),
            rings: vec![x.clone()],
            xs_of_rings: vec![ring_xs],
            xs_of_steps: vec![x.clone()],
            last_xs: vec![x; goals_j],
            cpre_calls: 1,
        })
    }

    /// `CPre(target)` for the adversarial environment, `∃x'. ρe ∧ (system step)` for the
    /// cooperative one.
    fn predecessor(&self, inputs: Inputs, target: &Bdd) -> Result<Bdd, GameError> {
        self.input_step(inputs, &self.system_step(target)?)
    }

    /// The inputs' half of a predecessor step on the system step's result `system`: every
    /// next input the assumptions allow (`∀x'. ρe → S`), or some (`∃x'. ρe ∧ S`).
    fn input_step(&self, inputs: Inputs, system: &Bdd) -> Result<Bdd, GameError> {
        match inputs {
            Inputs::Adversarial => self.environment_step(system),
            Inputs::Cooperative => self.rho_e_parts.and_exists(system, &self.ops),
        }
    }

    /// Where the environment can force all its liveness assumptions while keeping its safety:
    /// `νZ. ∧j μY. Pre^c((Je_j ∧ Z') ∨ Y')` (docs/SEMANTICS.md §8).
    ///
    /// # Errors
    /// The node budget.
    pub fn env_can_force(&self) -> Result<Bdd, GameError> {
        self.env_can_force_within(None, None)
    }

    /// [`Self::env_can_force`] with `Z` started at `upper` instead of at every position and
    /// each `μY` at `lower` instead of empty, the goals one after another, each against the
    /// `Z` the goals before it shrank (a chaotic iteration of the same monotone operator
    /// from above: the same greatest fixpoint). The environment's operator grows with the
    /// guarantees (the robot has fewer moves) and shrinks with the assumptions: `upper` may
    /// be the forcing region of a game with the same encoding, more guarantees and fewer
    /// assumptions, `lower` that of a game with fewer guarantees and more assumptions (as
    /// for [`Self::decide_within`]).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn env_can_force_within(
        &self,
        upper: Option<&Bdd>,
        lower: Option<&Bdd>,
    ) -> Result<Bdd, GameError> {
        let ops = &self.ops;
        let mut z = match upper {
            Some(u) => ops.and(u, &self.valid)?,
            None => self.valid.clone(),
        };
        let goals = self.env_live.len();
        let mut unchanged = 0;
        for je in self.env_live.iter().cycle() {
            if unchanged == goals {
                break;
            }
            let z_next = self.enc.prime(&z);
            let goal = ops.and(je, &z_next)?;
            let mut y = match lower {
                Some(l) => ops.and(l, &z)?,
                None => self.enc.set.mk_false(),
            };
            loop {
                let target = ops.or(&goal, &self.enc.prime(&y))?;
                let new_y = ops.and(&ops.or(&y, &self.pre_env(&target)?)?, &z)?;
                if new_y == y {
                    break;
                }
                y = new_y;
            }
            let new_z = ops.and(&z, &y)?;
            if new_z == z {
                unchanged += 1;
            } else {
                unchanged = 0;
                z = new_z;
            }
        }
        Ok(z)
    }

    /// The initial positions that decide realizability, and how many of them win.
    ///
    /// Robotics rule: every position in `init` must win, and there must be one.
    /// slugs' rule: every input valuation allowed by env init has a winning output valuation
    /// allowed by sys init.
    ///
    /// # Errors
    /// The node budget.
    pub fn initial_verdict(&self, win: &Bdd) -> Result<InitialVerdict, GameError> {
        let ops = &self.ops;
        match self.init_rule {
            InitRule::Robotics => {
                let winning = ops.and(&self.init, win)?;
                let total = self.count_current(&self.init);
                let won = self.count_current(&winning);
                let realizable = !self.init.is_false() && ops.and_not(&self.init, win)?.is_false();
                Ok(InitialVerdict {
                    realizable,
                    initial_positions: total,
                    winning_initial: won,
                })
            }
            InitRule::Slugs => {
                let non_inputs: Vec<_> = self
                    .enc
                    .current_bits()
                    .iter()
                    .copied()
                    .filter(|b| !self.x_current.contains(b))
                    .collect();
                let inputs_ok = ops.exists(&ops.and(&self.env_init, &self.valid)?, &non_inputs)?;
                let good = ops.and_exists(&self.init, win, &non_inputs)?;
                let n = self.x_current.len();
                let total = self.count_over(&inputs_ok, n);
                let won = self.count_over(&ops.and(&inputs_ok, &good)?, n);
                let realizable = ops.and_not(&inputs_ok, &good)?.is_false();
                Ok(InitialVerdict {
                    realizable,
                    initial_positions: total,
                    winning_initial: won,
                })
            }
        }
    }

    /// The paper authors' tool's realizability test for imported motion files (their slugs
    /// fork's `--nonDeterministicMotion`, see `src/slugs/motion.rs`):
    /// `∀x. ∃y, u. (θe → θs ∧ Win)`. A cell and command outside `θe` satisfy it vacuously, so
    /// it says "realizable" whenever `θe` pins the start cell, whatever happens from there;
    /// specmend reports it beside its own verdict, which does not accept such witnesses.
    ///
    /// # Errors
    /// The node budget.
    pub fn paper_code_verdict(&self, win: &Bdd) -> Result<bool, GameError> {
        let ops = &self.ops;
        let non_inputs: Vec<_> = self
            .enc
            .current_bits()
            .iter()
            .copied()
            .filter(|b| !self.x_current.contains(b))
            .collect();
        let body = ops.or(&self.env_init.not(), &ops.and(&self.sys_init, win)?)?;
        let some = ops.exists(&body, &non_inputs)?;
        Ok(ops.for_all(&some, &self.x_current)?.is_true())
    }

    /// Whether a realizable game is vacuous: from some initial position the controller may
    /// start in (every initial position for the robotics rule; for slugs' rule, any winning
    /// output choice), the environment cannot force its assumptions.
    ///
    /// # Errors
    /// The node budget.
    pub fn is_vacuous(&self, win: &Bdd, force: &Bdd) -> Result<bool, GameError> {
        let ops = &self.ops;
        let starts = match self.init_rule {
            InitRule::Robotics => self.init.clone(),
            InitRule::Slugs => ops.and(&self.init, win)?,
        };
        Ok(!ops.and_not(&starts, force)?.is_false())
    }

    /// The initial positions from which the environment can force its assumptions
    /// ([`Self::env_can_force`]): what a revision must not take away (docs/SEMANTICS.md §8).
    ///
    /// # Errors
    /// The node budget.
    pub fn forced_starts(&self) -> Result<ForcedStarts, GameError> {
        Ok(ForcedStarts(
            self.ops.and(&self.init, &self.env_can_force()?)?,
        ))
    }

    /// The environment of this game still forces its assumptions from every position of
    /// `starts` (the [`Self::forced_starts`] of the game before a revision, over the same
    /// variables).
    ///
    /// # Errors
    /// The node budget.
    pub fn still_forces(&self, starts: &ForcedStarts) -> Result<bool, GameError> {
        Ok(self
            .ops
            .and_not(&starts.0, &self.env_can_force()?)?
            .is_false())
    }
}

/// The initial positions from which a game's environment forces its assumptions
/// ([`SymbolicGame::forced_starts`]), kept to judge revisions of that game.
pub struct ForcedStarts(Bdd);

/// The goals, assumptions and input player of one [`SymbolicGame::fixpoint`].
pub(crate) struct Objective {
    /// `G_i`, each must recur (at least one).
    pub goals: Vec<Bdd>,
    /// `¬A_j` (at least one; `false` when there is no assumption).
    pub not_fair: Vec<Bdd>,
    pub inputs: Inputs,
}

/// Who picks the next inputs in a predecessor step.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Inputs {
    /// The environment, against the system ([`SymbolicGame::cpre`]: `∀x'. ρe → …`).
    Adversarial,
    /// The two players together ([`SymbolicGame::cooperative_win`]: `∃x'. ρe ∧ …`).
    Cooperative,
}

/// Where a fixpoint may start instead of at the top and the bottom
/// ([`SymbolicGame::decide_within`]).
#[derive(Clone, Copy, Default)]
pub(super) struct Bounds<'a> {
    pub(super) upper: Option<&'a Bdd>,
    pub(super) lower: Option<&'a Bdd>,
}

/// Why [`SymbolicGame::fixpoint_passes`] returned.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(super) enum End {
    /// `Z` is the greatest fixpoint: `win` is `Win`.
    Converged,
    /// No initial position is left in the iterate `win` (an early exit).
    Stopped,
    /// The iterate `win` outgrew the pause size.
    Paused,
}

/// A goal's `X` sets of one `Z` pass, per sub-step, and per `j` the last one (computed
/// against the pass's final `Y`).
type RecycledXs = (Vec<Bdd>, Vec<Bdd>);

/// One goal's result of a `Z` pass.
struct GoalPass {
    y: Bdd,
    rings: Vec<Bdd>,
    xs_of_rings: Vec<Vec<Bdd>>,
    xs_of_steps: Vec<Bdd>,
    last_xs: Vec<Bdd>,
    cpre_calls: usize,
}

/// Worker threads for the fixpoint: `SPECMEND_THREADS`, or the machine's cores.
fn threads() -> usize {
    std::env::var("SPECMEND_THREADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| {
            std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
        })
        .max(1)
}

/// `f(0), …, f(n − 1)` on up to as many threads as the machine has cores, in order.
fn parallel_map<T: Send>(n: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    let threads = threads().min(n);
    if threads <= 1 {
        return (0..n).map(&f).collect();
    }
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<T>>> =
        (0..n).map(|_| std::sync::Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                loop {
                    let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    if k >= n {
                        break;
                    }
                    let value = f(k);
                    if let Ok(mut slot) = results[k].lock() {
                        *slot = Some(value);
                    }
                }
            });
        }
    });
    results
        .into_iter()
        .map(|m| m.into_inner().ok().flatten())
        .collect::<Option<Vec<T>>>()
        .unwrap_or_else(|| (0..n).map(&f).collect())
}

/// Outcome of the initial-position rule.
#[derive(Clone, Copy, Debug)]
pub struct InitialVerdict {
    pub realizable: bool,
    pub initial_positions: f64,
    pub winning_initial: f64,
}

impl SymbolicGame {
    /// Whether the initial rule has something to quantify: an initial position (robotics
    /// rule), or an input valuation allowed by env init (slugs' rule; without one, slugs
    /// calls the file realizable).
    ///
    /// # Errors
    /// The node budget.
    pub fn has_initial_position(&self) -> Result<bool, GameError> {
        Ok(match self.init_rule {
            InitRule::Robotics => !self.init.is_false(),
            InitRule::Slugs => !self.ops.and(&self.env_init, &self.valid)?.is_false(),
        })
    }
}
