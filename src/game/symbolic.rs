//! A [`Game`] as BDDs: the safety relations, liveness goals, initial positions and the
//! abstraction `δa`, with the parts of the predecessors that never change precomputed.

use crate::game::GameError;
use crate::game::encoding::Encoding;
use crate::game::formula::FormulaCompiler;
use crate::game::motion;
use crate::game::ops::Ops;
use crate::game::partition::Partitioned;
use crate::ir::logic::{F, Game, InitRule, Owner};
use biodivine_lib_bdd::{Bdd, BddVariable};

/// The abstraction's part of the game, for tasks with a robot.
#[derive(Clone)]
pub struct MotionBdds {
    /// `δa(y, u', y')`.
    pub delta: Bdd,

    /// `avail(y, u')`: the command has at least one successor.
    pub avail: Bdd,
    /// `avail(y,u') ∧ ∀y'. δa → ρs`: commands that are safe whatever the abstraction does
    /// (the constant factor of `CPre`).
    pub avail_safe: Bdd,
    /// `∃y'. δa ∧ ¬ρs`: the abstraction can break system safety (the constant factor of
    /// `Pre^c`).
    pub can_break: Bdd,
}

/// Formulas added to a game after it was encoded: accepted revisions, or the candidates the
/// vacuity guard tries. Each list is appended to its section, as if the spec file had them
/// at the end of that section.
#[derive(Clone, Debug, Default)]
pub struct Extension {
    pub env_safety: Vec<F>,
    pub sys_safety: Vec<F>,
    pub env_liveness: Vec<F>,
}

impl Extension {
    pub fn is_empty(&self) -> bool {
        self.env_safety.is_empty() && self.sys_safety.is_empty() && self.env_liveness.is_empty()
    }
}

impl MotionBdds {
    /// The abstraction's constant factors of the predecessors under safety `ρs`.
    ///
    /// # Errors
    /// The node budget.
    pub(super) fn new(
        delta: Bdd,
        avail: Bdd,
        rho_s_parts: &Partitioned,
        y_next: &[BddVariable],
        ops: &Ops,
        one: Bdd,
    ) -> Result<MotionBdds, GameError> {
        // The monolithic `ρs` is needed only here (robot tasks are small next to slugs'
        // generated files).
        let rho_s = rho_s_parts.conjunction(ops, one)?;
        let safe_all = ops.imp_for_all(&delta, &rho_s, y_next)?;
        let avail_safe = ops.and(&avail, &safe_all)?;
        let can_break = ops.and_exists(&delta, &rho_s.not(), y_next)?;
        Ok(MotionBdds {
            delta,
            avail,
            avail_safe,
            can_break,
        })
    }
}

/// The whole game in BDDs.
#[derive(Clone)]
pub struct SymbolicGame {
    pub enc: Encoding,
    pub ops: Ops,
    /// `ρe` as parts scheduled for quantifying `x'`.
    pub rho_e_parts: Partitioned,
    /// `ρs` as parts scheduled for quantifying `u'`.
    pub rho_s_parts: Partitioned,
    /// Without an abstraction, and where it pays, `ρe ∧ ρs` scheduled for quantifying `u'`:
    /// the relation of the system step ([`Self::joint_relation`]).
    pub joint_parts: Option<Partitioned>,
    pub env_live: Vec<Bdd>,
    pub sys_live: Vec<Bdd>,
    pub env_init: Bdd,
    pub sys_init: Bdd,
    /// Current-state valuations that are positions (values inside their domains, robot in a
    /// free cell).
    pub valid: Bdd,
    /// The initial positions before the rule is applied: `θe ∧ θs ∧ valid` (and no command
    /// active, for robot tasks).
    pub init: Bdd,
    pub init_rule: InitRule,
    pub motion: Option<MotionBdds>,
    pub x_next: Vec<BddVariable>,
    pub u_next: Vec<BddVariable>,
    pub y_next: Vec<BddVariable>,
    /// Current-state bits of the environment inputs (slugs' initial rule quantifies them).
    pub x_current: Vec<BddVariable>,
    /// Largest BDD among the relations (for reports).
    pub relation_nodes: usize,
    /// The safety formulas one by one, before clustering: an [`Extension`] appends to them.
    pub(super) rho_e_list: Vec<Bdd>,
    pub(super) rho_s_list: Vec<Bdd>,
    /// How many of `env_live` are formulas of the game; after them comes the progress
    /// assumption, or the `true` that stands for "no assumption".
    pub(super) env_goal_count: usize,
    /// How many of `sys_live` are formulas of the game (0: `sys_live` is the one `true`).
    pub(super) sys_goal_count: usize,
    /// The init formulas one by one, and what the initial positions add to them (`valid`,
    /// and no command active): [`Self::restricted`] rebuilds `init` from them.
    pub(super) env_init_list: Vec<Bdd>,
    pub(super) sys_init_list: Vec<Bdd>,
    pub(super) init_rest: Bdd,
}

impl SymbolicGame {
    /// Encodes `game` under a node budget, with a cancellation token of its own.
    ///
    /// # Errors
    /// The node budget, or too many variables.
    pub fn new(game: &Game, budget: usize) -> Result<Self, GameError> {
        Self::with_ops(game, Ops::new(budget, crate::game::ops::Control::new()))
    }

    /// Encodes `game` with `ops`: its node budget and the job's cancellation token, which
    /// every later operation on the game (the fixpoints, the strategies) honours.
    ///
    /// # Errors
    /// The node budget, cancellation, or too many variables.
    pub fn with_ops(game: &Game, ops: Ops) -> Result<Self, GameError> {
        let (smallest, others) = Safety::close(game, &ops)?;
        let small = smallest.nodes() <= SIFT_SMALL;
        if others.is_empty() && !(sifts(game) && small) {
            return Self::build(game, ops, smallest)?.with_joint_parts();
        }
        // Several orders with relations of about the same size: the one whose fixpoint
        // starts with the least work is kept (counted, not timed: the same on any machine,
        // so the same order every run). The smallest is built first, so its errors are the
        // game's; a later candidate past the node budget is only left out.
        // Each candidate its own step count.
        let probing = || Ops {
            control: ops.control.probing(PROBE_STEPS),
            ..ops.clone()
        };
        let mut best = Self::build(game, probing(), smallest)?.with_joint_parts()?;
        let mut best_work = best.probe_work(&ops.control)?;
        for safety in others {
            let candidate =
                match Self::build(game, probing(), safety).and_then(Self::with_joint_parts) {
                    Ok(g) => g,
                    Err(GameError::NodeBudget { .. }) => continue,
                    Err(e) => return Err(e),
                };
            let work = candidate.probe_work(&ops.control)?;
            if work < best_work {
                (best, best_work) = (candidate, work);
            }
        }
        if sifts(game)
            && worth_sifting(best_work, small)
            && let Some(order) = best.sifted_order()
        {
            let sifted = Self::rebuilt(game, &order, &probing());
            match sifted {
                Ok(candidate) => {
                    // By a margin: a probe's first steps are a sample, and the moving
                    // obstacles' sifted order probes 2% lighter yet solves 60% slower.
                    // Its probe stops once it cannot win by the margin; after a long probe
                    // the margin is wider, so a losing candidate costs at most half of one.
                    let (num, den) = match best_work >= SIFT_PROBE_WORK {
                        true => SIFT_MARGIN_LONG,
                        false => SIFT_MARGIN,
                    };
                    let cap = best_work / den * num;
                    let work = crate::game::relprod::with_work_cap(cap, || {
                        candidate.probe_work(&ops.control)
                    })?;
                    if work < cap {
                        best = candidate;
                    }
                }
                Err(GameError::NodeBudget { .. }) => {}
                Err(e) => return Err(e),
            }
        }
        best.ops = ops;
        Ok(best)
    }

    /// The order block sifting finds for this game's relations, goals and initial
    /// positions, starting from its own ([`crate::game::sift`]): each bit with its primed
    /// copy moves as one block. `None` when it is the order the game has.
    fn sifted_order(&self) -> Option<Vec<crate::game::order::Bit>> {
        let sifted = self.sifted(&[], SIFT_WORK, &|| false)?;
        (!sifted.unchanged).then_some(sifted.order)
    }

    /// Block sifting of this game's live BDDs (relations, goals, initial positions,
    /// `valid`) and `extra`, each bit with its primed copy as one block, for at most `work`
    /// times the table's size in swapped nodes, stopping between blocks when `stop` says
    /// so. `None` when the encoding's bits are not in pairs (nothing to sift as blocks).
    pub(super) fn sifted(
        &self,
        extra: &[&Bdd],
        work: usize,
        stop: &dyn Fn() -> bool,
    ) -> Option<Sifted> {
        let mut block_of: Vec<Option<(usize, usize)>> =
            vec![None; usize::from(self.enc.num_vars())];
        let mut blocks: Vec<Vec<u16>> = Vec::new();
        for (v, bits) in self.enc.vars.iter().enumerate() {
            for (bit, (c, n)) in bits.current.iter().zip(&bits.next).enumerate() {
                if n.to_index() != c.to_index() + 1 {
                    return None;
                }
                block_of[c.to_index()] = Some((v, bit));
                blocks.push(vec![c.to_index() as u16, n.to_index() as u16]);
            }
        }
        if blocks.iter().map(Vec::len).sum::<usize>() != usize::from(self.enc.num_vars()) {
            return None;
        }
        blocks.sort();
        let system = self.joint_parts.as_ref().unwrap_or(&self.rho_s_parts);
        let live: Vec<&Bdd> = (self.rho_e_parts.parts().iter())
            .chain(system.parts())
            .chain(&self.env_live)
            .chain(&self.sys_live)
            .chain([&self.init, &self.valid])
            .chain(extra.iter().copied())
            .collect();
        let started = std::time::Instant::now();
        let (mut forest, roots) = crate::game::sift::Forest::with_roots(&live);
        let before = forest.size();
        let sifted = crate::game::sift::sift(&mut forest, blocks.clone(), SIFT_GROWTH, work, stop);
        if crate::game::trace() {
            eprintln!(
                "sifting: {before} -> {} nodes in {:?}",
                forest.size(),
                started.elapsed()
            );
        }
        let order = sifted
            .iter()
            .map(|block| block_of[usize::from(block[0])])
            .collect::<Option<Vec<_>>>()?;
        Some(Sifted {
            unchanged: sifted == blocks,
            order,
            before,
            after: forest.size(),
            extra: roots[live.len() - extra.len()..]
                .iter()
                .map(|&root| forest.export(root))
                .collect(),
        })
    }

    /// `game` encoded in `order` under `ops` (the budget and the job), with the system
    /// step's relation as [`Self::with_ops`] builds it.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub(super) fn rebuilt(
        game: &Game,
        order: &[crate::game::order::Bit],
        ops: &Ops,
    ) -> Result<SymbolicGame, GameError> {
        let safety = Safety::compile(game, order, ops, None)?;
        Self::build(game, ops.clone(), safety)?.with_joint_parts()
    }

    /// This game with its system step's relation [`Self::joint_relation`] when it has no
    /// abstraction. Each probed candidate gets its own before the probe, so orders compare
    /// on the steps the fixpoint will run: on GenBuf `specs_G20wst1` a probe step falls from
    /// 15–25 ms on `ρs` alone to 3–5 ms, and the check from 1.43 s to 1.1 s.
    ///
    /// # Errors
    /// The node budget.
    fn with_joint_parts(mut self) -> Result<Self, GameError> {
        if self.motion.is_none() {
            self.joint_parts = Self::joint_relation(
                &self.rho_e_parts,
                &self.rho_s_parts,
                &self.u_next,
                &self.ops,
            )?;
        }
        Ok(self)
    }

    /// [`Self::probe`], a probe past the node budget counting as the most work.
    fn probe_work(&self, job: &crate::game::ops::Control) -> Result<u64, GameError> {
        let work = match self.probe(job) {
            Ok(work) => work,
            Err(GameError::NodeBudget { .. }) => u64::MAX,
            Err(e) => return Err(e),
        };
        if crate::game::trace() {
            eprintln!(
                "candidate order: {} relation nodes, probe work {work}",
                self.relation_nodes
            );
        }
        Ok(work)
    }

    /// The game in the encoding and relations of `safety`.
    fn build(game: &Game, ops: Ops, safety: Safety) -> Result<Self, GameError> {
        let Safety {
            enc,
            rho_e_list,
            rho_s_list,
            rho_e_parts,
            rho_s_parts,
        } = safety;
        let mut fc = FormulaCompiler::new(
            &enc,
            Ops {
                what: "the formulas",
                ..ops.clone()
            },
        );
        let mut env_init_list = Vec::with_capacity(game.env_init.len());
        for f in &game.env_init {
            env_init_list.push(fc.compile(f)?);
        }
        let mut sys_init_list = Vec::with_capacity(game.sys_init.len());
        for f in &game.sys_init {
            sys_init_list.push(fc.compile(f)?);
        }
        let mut env_live = Vec::new();
        for f in &game.env_liveness {
            env_live.push(fc.compile(f)?);
        }
        let mut sys_live = Vec::new();
        for f in &game.sys_liveness {
            sys_live.push(fc.compile(f)?);
        }
        drop(fc);
        let one = enc.set.mk_true();
        let env_init = ops.and_all(env_init_list.clone(), one.clone())?;
        let sys_init = ops.and_all(sys_init_list.clone(), one.clone())?;
        let sys_goal_count = sys_live.len();
        if sys_live.is_empty() {
            sys_live.push(one.clone());
        }

        let mut valid_parts = Vec::new();
        for (index, v) in enc.vars.iter().enumerate() {
            let is_cell = game.motion.as_ref().is_some_and(|m| m.cell == index);
            if is_cell {
                let free = &game
                    .motion
                    .as_ref()
                    .map(|m| m.free_cells.clone())
                    .unwrap_or_default();
                valid_parts.push(enc.value_set(&v.current, free));
            } else if v.domain != 1u32 << v.current.len() {
                let values: Vec<u32> = (0..v.domain).collect();
                valid_parts.push(enc.value_set(&v.current, &values));
            }
        }
        let valid = ops.and_all(valid_parts, one.clone())?;

        let x_next = enc.next_bits_of(Owner::Env);
        let u_next = enc.next_bits_of(Owner::Sys);
        let y_next = enc.next_bits_of(Owner::Abstraction);
        let x_current = enc.current_bits_of(Owner::Env);
        let env_goal_count = env_live.len();

        let mut init_rest = valid.clone();
        let mut relation_nodes = rho_e_parts.nodes().max(rho_s_parts.nodes());
        let motion = match &game.motion {
            None => None,
            Some(m) => {
                let u = &enc.vars[m.command];
                if let Some(none) = m.no_command {
                    init_rest = ops.and(&init_rest, &enc.value_set(&u.current, &[none]))?;
                }
                let ops_a = Ops {
                    what: "the abstraction",
                    ..ops.clone()
                };
                let (delta, avail) = motion::relation(&enc, &ops_a, m)?;
                if m.progress {
                    env_live.push(motion::progress(&enc, &ops_a, m, &delta, &avail)?);
                }
                let bdds =
                    MotionBdds::new(delta, avail, &rho_s_parts, &y_next, &ops_a, one.clone())?;
                relation_nodes = relation_nodes
                    .max(bdds.delta.size())
                    .max(bdds.avail_safe.size());
                Some(bdds)
            }
        };
        if env_live.is_empty() {
            env_live.push(one.clone());
        }
        let init = ops.and(&ops.and(&env_init, &sys_init)?, &init_rest)?;
        Ok(Self {
            enc,
            ops,
            rho_e_parts,
            rho_s_parts,
            // Built for the chosen order only ([`Self::with_ops`]).
            joint_parts: None,
            env_live,
            sys_live,
            env_init,
            sys_init,
            valid,
            init,
            init_rule: game.init_rule,
            motion,
            x_next,
            u_next,
            y_next,
            x_current,
            relation_nodes,
            rho_e_list,
            rho_s_list,
            env_goal_count,
            sys_goal_count,
            env_init_list,
            sys_init_list,
            init_rest,
        })
    }

    /// This game with `extension`'s formulas added, as the spec file with them at the end of
    /// their sections would encode it (the same BDDs, the same goal order), without
    /// re-reading the task or rebuilding the abstraction: the encoding, `δa` and the
    /// untouched relations are shared. The abstraction's constant factors are recomputed
    /// only when `ρs` grows.
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn extended(&self, extension: &Extension) -> Result<SymbolicGame, GameError> {
        if extension.is_empty() {
            return Ok(self.clone());
        }
        let ops = &self.ops;
        let mut fc = FormulaCompiler::new(
            &self.enc,
            Ops {
                what: "the revisions",
                ..ops.clone()
            },
        );
        let compile_all = |fc: &mut FormulaCompiler, list: &[F]| -> Result<Vec<Bdd>, GameError> {
            list.iter().map(|f| fc.compile(f)).collect()
        };
        let env_safety = compile_all(&mut fc, &extension.env_safety)?;
        let sys_safety = compile_all(&mut fc, &extension.sys_safety)?;
        let env_liveness = compile_all(&mut fc, &extension.env_liveness)?;
        drop(fc);
        let mut g = self.clone();
        let safety_grows = !env_safety.is_empty() || !sys_safety.is_empty();
        if !env_safety.is_empty() {
            g.rho_e_list.extend(env_safety);
            g.rho_e_parts = Partitioned::new(g.rho_e_list.clone(), &g.x_next, ops)?;
        }
        if !sys_safety.is_empty() {
            g.rho_s_list.extend(sys_safety);
            g.rho_s_parts = Partitioned::new(g.rho_s_list.clone(), &g.u_next, ops)?;
            if let Some(m) = &self.motion {
                let ops_a = Ops {
                    what: "the abstraction",
                    ..ops.clone()
                };
                let bdds = MotionBdds::new(
                    m.delta.clone(),
                    m.avail.clone(),
                    &g.rho_s_parts,
                    &g.y_next,
                    &ops_a,
                    self.enc.set.mk_true(),
                )?;
                g.motion = Some(bdds);
            }
        }
        if !env_liveness.is_empty() {
            let count = self.env_goal_count;
            let mut live: Vec<Bdd> = self.env_live[..count].to_vec();
            live.extend(env_liveness);
            // What followed the game's own goals: the progress assumption stays; the `true`
            // that stood for "no assumption" goes.
            let rest = &self.env_live[count..];
            if !(count == 0 && rest.len() == 1 && rest[0].is_true()) {
                live.extend(rest.iter().cloned());
            }
            g.env_goal_count = count + extension.env_liveness.len();
            g.env_live = live;
        }
        if g.motion.is_none() && safety_grows {
            g.joint_parts = Self::joint_relation(&g.rho_e_parts, &g.rho_s_parts, &g.u_next, ops)?;
        }
        g.relation_nodes = g.rho_e_parts.nodes().max(g.rho_s_parts.nodes()).max(
            g.motion
                .as_ref()
                .map_or(0, |m| m.delta.size().max(m.avail_safe.size())),
        );
        Ok(g)
    }

    /// `ρe ∧ ρs` as one BDD scheduled for quantifying `u'`, the relation of the system step
    /// of a game without an abstraction, when it pays. `ρe` does not read `u'`, so
    /// `ρe ∧ ∃u'. ρs ∧ T = ∃u'. ρe ∧ ρs ∧ T`, and the environment's step `∀x'. ρe → S` (or
    /// `∃x'. ρe ∧ S`) is the same whether or not `S` is cut to `ρe`: the same predecessor,
    /// whose product never builds `S` at next inputs the environment may not choose. On
    /// GenBuf (`specs_G20woef1`: `ρe` 28k nodes, `ρs` 38k, joint 65k) the system step's
    /// result falls from 12–40k nodes to 3k and the fixpoint from 34 s to 3.4 s.
    ///
    /// It pays only as one BDD (the same cut made by a first product with `ρe`'s clusters
    /// costs what it saves) and only when `ρe` is no larger than `ρs`: where the
    /// environment's relation dominates, the cut makes every `S` about as large as `ρe` and
    /// the environment's step squares it (slugs' factory files, `ρe` 48,775 nodes against
    /// `ρs` 83: 0.1 s to 8 s). `None` then, or when the conjunction outgrows twice the two
    /// relations.
    ///
    /// # Errors
    /// The node budget's other errors (cancellation).
    pub(super) fn joint_relation(
        rho_e_parts: &Partitioned,
        rho_s_parts: &Partitioned,
        u_next: &[BddVariable],
        ops: &Ops,
    ) -> Result<Option<Partitioned>, GameError> {
        if rho_e_parts.nodes() > rho_s_parts.nodes() {
            return Ok(None);
        }
        let separate = rho_e_parts.nodes() + rho_s_parts.nodes();
        let within = Ops {
            budget: (2 * separate).min(ops.budget),
            ..ops.clone()
        };
        let parts: Vec<&Bdd> = rho_e_parts
            .parts()
            .iter()
            .chain(rho_s_parts.parts())
            .collect();
        let Some((first, rest)) = parts.split_first() else {
            return Ok(None);
        };
        let mut joint = (*first).clone();
        for part in rest {
            joint = match within.and(&joint, part) {
                Ok(joint) => joint,
                Err(GameError::NodeBudget { .. }) => return Ok(None),
                Err(e) => return Err(e),
            };
        }
        if crate::game::trace() {
            eprintln!(
                "joint relation {} nodes (separate {separate})",
                joint.size()
            );
        }
        Partitioned::new(vec![joint], u_next, ops).map(Some)
    }

    /// `ρe` as one BDD (built on demand: it can be far larger than its parts).
    ///
    /// # Errors
    /// The node budget.
    pub fn rho_e(&self) -> Result<Bdd, GameError> {
        self.rho_e_parts
            .conjunction(&self.ops, self.enc.set.mk_true())
    }

    /// `ρs` as one BDD (built on demand).
    ///
    /// # Errors
    /// The node budget.
    pub fn rho_s(&self) -> Result<Bdd, GameError> {
        self.rho_s_parts
            .conjunction(&self.ops, self.enc.set.mk_true())
    }

    /// Number of current-state valuations in `set` (next-state bits ignored).
    pub fn count_current(&self, set: &Bdd) -> f64 {
        let next_bits = self.enc.num_vars() as usize - self.enc.current_bits().len();
        crate::game::count::of(set, next_bits)
    }

    /// Number of valuations of `over` in `set`, which must depend on no other bits.
    pub fn count_over(&self, set: &Bdd, over: usize) -> f64 {
        let others = self.enc.num_vars() as usize - over;
        crate::game::count::of(set, others)
    }
}

/// Candidate orders whose relations are within this factor of the smallest are probed
/// ([`SymbolicGame::with_ops`]): relation size alone picked, on Spectra's SelfParkingSmartCar
/// 947, a 1,738-node order whose fixpoint took 1.9 s over the declared order's 2,720 nodes
/// and 0.7 s.
const PROBE_FACTOR: (usize, usize) = (5, 4);

/// The most relation nodes a candidate may have to be probed beside one of `smallest`.
fn close_to(smallest: usize) -> usize {
    smallest * PROBE_FACTOR.0 / PROBE_FACTOR.1
}

/// At most this many candidates are probed, the smallest.
const MAX_PROBED: usize = 4;

/// The predecessor steps of a probe: enough for the first rings of the first goal.
const PROBE_STEPS: u64 = 12;

/// How far sifting lets the table grow past the best it has seen before it turns back.
const SIFT_GROWTH: f64 = 1.2;

/// Sifting swaps at most this many times the table's nodes.
const SIFT_WORK: usize = 400;

/// Whether sifting pays: the relations are small (at most [`SIFT_SMALL`] nodes: it takes
/// milliseconds; cinderella, whose fixpoint sets blow up later), or the first pass's probe
/// did [`SIFT_PROBE_WORK`] work (a long solve: GenBuf). A factory file's 46,000–96,000
/// relation nodes sift in a quarter second for no gain on a solve of one (5x5_2_0 0.62 s →
/// 1.57 s with sifting always on), and a game with one candidate order and large relations
/// is not even probed (its probe would be about its whole solve: factory 5x4_1_0 0.26 s →
/// 0.40 s). `SPECMEND_SIFT=1` sifts every probed game (for measurements).
fn worth_sifting(probe_work: u64, small: bool) -> bool {
    std::env::var_os("SPECMEND_SIFT").is_some() || small || probe_work >= SIFT_PROBE_WORK
}

const SIFT_SMALL: usize = 8_000;
const SIFT_PROBE_WORK: u64 = 1_000_000;

/// The sifted order replaces the probed one when its probe needs at most this fraction
/// (4/5) of the work.
const SIFT_MARGIN: (u64, u64) = (4, 5);

/// The same after a probe of [`SIFT_PROBE_WORK`] or more: at most half (Elevator_55's sifted
/// order probes at a tenth, GenBuf `G20wst1`'s at a fiftieth; a roboticarm order that loses
/// stops at half of its probe instead of four fifths).
const SIFT_MARGIN_LONG: (u64, u64) = (1, 2);

/// Games whose order may be sifted: no robot (its order is fixed), three variables or more
/// (as for the candidate orders), and not turned off by `SPECMEND_NO_SIFT`.
pub(super) fn sifts(game: &Game) -> bool {
    game.motion.is_none()
        && game.variables.len() >= 3
        && std::env::var_os("SPECMEND_NO_SIFT").is_none()
}

/// What [`SymbolicGame::sifted`] found.
pub(super) struct Sifted {
    /// The sifting left the order as it was.
    pub unchanged: bool,
    /// The bits in their new order (each with its primed copy right after it).
    pub order: Vec<crate::game::order::Bit>,
    /// The table's nodes before and after.
    pub before: usize,
    pub after: usize,
    /// The `extra` BDDs in the new order, numbered as a game encoded in `order` numbers
    /// its bits (the `l`-th variable of the order is variable `l`).
    pub extra: Vec<Bdd>,
}

/// The encoding and the compiled safety relations of one variable order.
struct Safety {
    enc: Encoding,
    rho_e_list: Vec<Bdd>,
    rho_s_list: Vec<Bdd>,
    rho_e_parts: Partitioned,
    rho_s_parts: Partitioned,
}

impl Safety {
    /// The safety relations in the orders of [`crate::game::order::candidate_orders`] whose
    /// clustered relations have at most [`PROBE_FACTOR`] (5/4) times the fewest nodes: the
    /// smallest (the earlier candidate on ties) and the others, smallest first. A later candidate stops compiling as soon as
    /// it outgrows that bound, so a bad candidate costs about as much as a good one.
    ///
    /// # Errors
    /// The node budget in every candidate, cancellation, or too many variables.
    fn close(game: &Game, ops: &Ops) -> Result<(Safety, Vec<Safety>), GameError> {
        let mut kept: Vec<Safety> = Vec::new();
        // Before any candidate: none fits (`candidate_orders` always has one).
        let mut failure = GameError::NodeBudget {
            what: "the safety formulas".into(),
            budget: ops.budget,
        };
        for order in crate::game::order::candidate_orders(game) {
            let limit = kept.first().map(|s| close_to(s.nodes()) + 1);
            match Safety::compile(game, &order, ops, limit) {
                // Under a limit, `compile` fails rather than return a candidate as large.
                Ok(safety) => {
                    if crate::game::trace() {
                        eprintln!("candidate order: {} relation nodes", safety.nodes());
                    }
                    kept.push(safety);
                    kept.sort_by_key(Safety::nodes);
                    let bound = close_to(kept[0].nodes());
                    kept.retain(|s| s.nodes() <= bound);
                    kept.truncate(MAX_PROBED);
                }
                Err(e @ GameError::NodeBudget { .. }) => failure = e,
                Err(e) => return Err(e),
            }
        }
        let mut kept = kept.into_iter();
        match kept.next() {
            Some(smallest) => Ok((smallest, kept.collect())),
            None => Err(failure),
        }
    }

    /// The clustered relations' nodes, by which candidates compare.
    fn nodes(&self) -> usize {
        self.rho_e_parts.nodes() + self.rho_s_parts.nodes()
    }

    /// Compiles the safety formulas in `order` and clusters them. With a `limit` (the best
    /// candidate's total), it gives up with the node budget's error as soon as one BDD
    /// outgrows it, or when the clusters' total does not stay below it.
    fn compile(
        game: &Game,
        order: &[crate::game::order::Bit],
        ops: &Ops,
        limit: Option<usize>,
    ) -> Result<Safety, GameError> {
        let budget = limit.map_or(ops.budget, |l| l.min(ops.budget));
        let enc = Encoding::new(&game.variables, order)?;
        let within = Ops {
            what: "the safety formulas",
            budget,
            ..ops.clone()
        };
        let mut fc = FormulaCompiler::new(&enc, within.clone());
        let rho_e_list = game
            .env_safety
            .iter()
            .map(|f| fc.compile(f))
            .collect::<Result<Vec<_>, _>>()?;
        let rho_s_list = game
            .sys_safety
            .iter()
            .map(|f| fc.compile(f))
            .collect::<Result<Vec<_>, _>>()?;
        drop(fc);
        let env_next = enc.next_bits_of(Owner::Env);
        let sys_next = enc.next_bits_of(Owner::Sys);
        let rho_e_parts = Partitioned::new(rho_e_list.clone(), &env_next, &within)?;
        let rho_s_parts = Partitioned::new(rho_s_list.clone(), &sys_next, &within)?;
        let safety = Safety {
            enc,
            rho_e_list,
            rho_s_list,
            rho_e_parts,
            rho_s_parts,
        };
        // A later candidate must be strictly under the limit.
        if limit.is_some_and(|l| safety.nodes() >= l) {
            return Err(GameError::NodeBudget {
                what: within.what.into(),
                budget,
            });
        }
        Ok(safety)
    }
}
