//! The declared Boolean variables of a slugs file, found by their plain and primed names.

use super::lines::Section;
use crate::ir::logic::{F, Formula, Owner, VarId, Variable};
use std::collections::HashMap;

/// Variables in declaration order, each also reachable as `name'` (its next copy).
#[derive(Default)]
pub(super) struct Scope {
    pub(super) variables: Vec<Variable>,
    names: HashMap<String, (VarId, bool)>,
    /// The shared `[current, next]` leaf of each variable, so formulas share their leaves.
    leaves: Vec<[F; 2]>,
}

impl Scope {
    /// Declares a Boolean variable; slugs also reserves `name'`, so `a` and `a'` clash.
    pub(super) fn declare(&mut self, name: &str, owner: Owner) -> Result<VarId, String> {
        let primed = format!("{name}'");
        if self.names.contains_key(name) || self.names.contains_key(&primed) {
            return Err(format!(
                "variable `{name}` is declared twice (slugs names the next copy of every \
                 variable `{name}'`, so that counts too)"
            ));
        }
        let id = self.variables.len();
        self.variables.push(Variable::boolean(name, owner));
        self.names.insert(name.to_string(), (id, false));
        self.names.insert(primed, (id, true));
        self.leaves
            .push([Formula::bit(id, false), Formula::bit(id, true)]);
        Ok(id)
    }

    /// The variable a token names, and whether the token is its next copy.
    pub(super) fn lookup(&self, token: &str) -> Option<(VarId, bool)> {
        self.names.get(token).copied()
    }

    /// The leaf for `var` (primed or not), if `section` may use it.
    pub(super) fn leaf(&self, var: VarId, primed: bool, section: Section) -> Result<F, String> {
        let v = &self.variables[var];
        if !section.allows(v.owner, primed) {
            let kind = if v.owner == Owner::Env {
                "input"
            } else {
                "output"
            };
            let tick = if primed { "'" } else { "" };
            return Err(not_allowed(
                kind,
                &format!("{}{tick}", v.name),
                section.header(),
                section.allowed(),
            ));
        }
        Ok(self.leaves[var][usize::from(primed)].clone())
    }
}

/// "the input `a'` is not allowed in [ENV_INIT], which may use …": a variable its section
/// may not use.
pub(super) fn not_allowed(kind: &str, name: &str, section: &str, allowed: &str) -> String {
    format!("the {kind} `{name}` is not allowed in {section}, which may use {allowed}")
}
