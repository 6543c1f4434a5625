//! A game with some of its own formulas left out: the many solves of a diagnosis (an
//! unrealizable core is searched over subsets of the guarantees), each sharing the
//! encoding, the compiled formulas and the abstraction of the game it came from.

use crate::game::GameError;
use crate::game::partition::Partitioned;
use crate::game::symbolic::{MotionBdds, SymbolicGame};
use crate::ir::logic::{Part, Section};
use biodivine_lib_bdd::Bdd;
use std::collections::BTreeSet;

impl SymbolicGame {
    /// The number of formulas of `section` this game was built from (extensions included;
    /// built-in parts such as the progress assumption are not formulas of a section).
    pub fn formula_count(&self, section: Section) -> usize {
        match section {
            Section::EnvInit => self.env_init_list.len(),
            Section::SysInit => self.sys_init_list.len(),
            Section::EnvSafety => self.rho_e_list.len(),
            Section::SysSafety => self.rho_s_list.len(),
            Section::EnvLiveness => self.env_goal_count,
            Section::SysLiveness => self.sys_goal_count,
        }
    }

    /// This game without the formulas in `dropped`, as the spec file without those lines
    /// would encode it (a section left empty means `true`; the progress assumption stays).
    ///
    /// # Errors
    /// The node budget, or cancellation.
    pub fn restricted(&self, dropped: &BTreeSet<Part>) -> Result<SymbolicGame, GameError> {
        let ops = &self.ops;
        let one = self.enc.set.mk_true();
        let keep = |section: Section, list: &[Bdd]| -> Vec<Bdd> {
            list.iter()
                .enumerate()
                .filter(|(index, _)| {
                    !dropped.contains(&Part {
                        section,
                        index: *index,
                    })
                })
                .map(|(_, b)| b.clone())
                .collect()
        };
        let touches = |section: Section| dropped.iter().any(|p| p.section == section);
        let mut g = self.clone();
        if touches(Section::EnvInit) || touches(Section::SysInit) {
            g.env_init_list = keep(Section::EnvInit, &self.env_init_list);
            g.sys_init_list = keep(Section::SysInit, &self.sys_init_list);
            g.env_init = ops.and_all(g.env_init_list.clone(), one.clone())?;
            g.sys_init = ops.and_all(g.sys_init_list.clone(), one.clone())?;
            g.init = ops.and(&ops.and(&g.env_init, &g.sys_init)?, &g.init_rest)?;
        }
        if touches(Section::EnvSafety) {
            g.rho_e_list = keep(Section::EnvSafety, &self.rho_e_list);
            g.rho_e_parts = Partitioned::new(g.rho_e_list.clone(), &g.x_next, ops)?;
        }
        if touches(Section::SysSafety) {
            g.rho_s_list = keep(Section::SysSafety, &self.rho_s_list);
            g.rho_s_parts = Partitioned::new(g.rho_s_list.clone(), &g.u_next, ops)?;
            if let Some(m) = &self.motion {
                g.motion = Some(MotionBdds::new(
                    m.delta.clone(),
                    m.avail.clone(),
                    &g.rho_s_parts,
                    &g.y_next,
                    ops,
                    one.clone(),
                )?);
            }
        }
        if g.motion.is_none() && (touches(Section::EnvSafety) || touches(Section::SysSafety)) {
            g.joint_parts = Self::joint_relation(&g.rho_e_parts, &g.rho_s_parts, &g.u_next, ops)?;
        }
        if touches(Section::EnvLiveness) {
            let count = self.env_goal_count;
            let mut live = keep(Section::EnvLiveness, &self.env_live[..count]);
            g.env_goal_count = live.len();
            live.extend(self.built_in_env_goals().iter().cloned());
            if live.is_empty() {
                live.push(one.clone());
            }
            g.env_live = live;
        }
        if touches(Section::SysLiveness) {
            let mut live = keep(Section::SysLiveness, &self.sys_live[..self.sys_goal_count]);
            g.sys_goal_count = live.len();
            if live.is_empty() {
                live.push(one.clone());
            }
            g.sys_live = live;
        }
        Ok(g)
    }

    /// The environment goals that are no formula of the game: the progress assumption of a
    /// model (docs/SEMANTICS.md §5), or nothing.
    pub fn built_in_env_goals(&self) -> &[Bdd] {
        let rest = &self.env_live[self.env_goal_count..];
        if self.env_goal_count == 0 && rest.len() == 1 && rest[0].is_true() {
            &[]
        } else {
            rest
        }
    }

    /// The game's own environment and system goals (no built-in ones), in that order.
    pub fn own_goals(&self) -> Vec<Bdd> {
        let mut goals = self.env_live[..self.env_goal_count].to_vec();
        goals.extend(self.sys_live[..self.sys_goal_count].iter().cloned());
        goals
    }
}
