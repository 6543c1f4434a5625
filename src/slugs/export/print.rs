//! Game formulas as slugs prefix lines (docs/SLUGS.md §2), over the exported bits.
//!
//! The formula keeps its own shape (`!`, `&`, `|`, `^`; `a <-> b` is `! ^ a b`); a leaf
//! `cell ∈ S` or `command ∈ S` becomes the BDD of `S` over that variable's bits (most
//! significant first, so a region's box of cells stays small), printed as nested
//! if-then-else: a node `v ? T : E` is `| & v T & ! v E`, shortened when a child is a
//! constant. Whatever is used twice in a line, a shared subformula or a shared BDD node, is
//! written once in one slugs memory buffer (`$ N f0 … f(N−1)`, the line's value is the last
//! entry) and referred to as `? i`, so a line is linear in the size of the formula DAG and the
//! BDDs. Recursion follows the formula's depth and the BDDs' (at most 48 bits): TOML formulas
//! are shallow.

use super::super::lines::Section;
use super::super::motion::{self, Kind};
use crate::ir::logic::{F, Formula, VarId};
use crate::slugs::dddmp::{Builder, Ref, View};
use std::collections::HashMap;

/// What a game variable is in the export.
#[derive(Clone, Debug)]
pub(super) enum Role {
    /// A Boolean input and its slugs name.
    Input(String),
    /// The robot's cell `y` (the `[MOTION STATE OUTPUT]` bits).
    Cell,
    /// The robot's command `u` (the `[MOTION CONTROLLER OUTPUT]` bits).
    Command,
}

impl Role {
    fn kind(&self) -> Kind {
        match self {
            Role::Input(_) => Kind::Input,
            Role::Cell => Kind::State,
            Role::Command => Kind::Controller,
        }
    }
}

/// A formula that uses a variable its section may not (the fork's table, `motion.rs`).
pub(super) struct NotAllowed {
    pub(super) what: String,
}

/// One printed term: a constant, a (possibly primed) bit name, or an operator.
pub(super) enum Term {
    Const(bool),
    Name(String),
    Not(usize),
    Op(&'static str, usize, usize),
}

/// The terms of one line, children before parents, each distinct term once.
#[derive(Default)]
pub(super) struct Graph {
    terms: Vec<Term>,
    formulas: HashMap<*const Formula, usize>,
    nodes: HashMap<(Ref, bool), usize>,
    names: HashMap<String, usize>,
    nots: HashMap<usize, usize>,
}

impl Graph {
    pub(super) fn push(&mut self, t: Term) -> usize {
        self.terms.push(t);
        self.terms.len() - 1
    }

    pub(super) fn name(&mut self, name: String) -> usize {
        if let Some(&t) = self.names.get(&name) {
            return t;
        }
        let t = self.push(Term::Name(name.clone()));
        self.names.insert(name, t);
        t
    }

    /// The value of term `t` when it is a constant.
    pub(super) fn constant(&self, t: usize) -> Option<bool> {
        match self.terms[t] {
            Term::Const(v) => Some(v),
            _ => None,
        }
    }

    pub(super) fn not(&mut self, a: usize) -> usize {
        if let Term::Not(inner) = self.terms[a] {
            return inner;
        }
        if let Some(&t) = self.nots.get(&a) {
            return t;
        }
        let t = self.push(Term::Not(a));
        self.nots.insert(a, t);
        t
    }
}

/// Prints formulas of one game; the value-set BDDs are shared by all its lines.
pub(super) struct Printer<'a> {
    roles: &'a [Option<Role>],
    cell_bits: &'a [String],
    command_bits: &'a [String],
    sets: Builder,
    memo: HashMap<(bool, Vec<u32>), Ref>,
}

impl<'a> Printer<'a> {
    /// `roles[var]` for every game variable (`None`: not exported); bit names least
    /// significant first.
    pub(super) fn new(
        roles: &'a [Option<Role>],
        cell_bits: &'a [String],
        command_bits: &'a [String],
    ) -> Self {
        let levels = cell_bits.len() + command_bits.len();
        Self {
            roles,
            cell_bits,
            command_bits,
            sets: Builder::new((0..levels).collect()),
            memo: HashMap::new(),
        }
    }

    /// Level of value bit `bit` of the cell (`cell`) or the command: most significant first,
    /// the cell's bits above the command's.
    fn level(&self, cell: bool, bit: usize) -> usize {
        let n = self.cell_bits.len();
        if cell {
            n - 1 - bit
        } else {
            n + self.command_bits.len() - 1 - bit
        }
    }

    /// The bit name at a level, primed or not.
    fn bit_name(&self, level: usize, primed: bool) -> String {
        let n = self.cell_bits.len();
        let name = if level < n {
            &self.cell_bits[n - 1 - level]
        } else {
            &self.command_bits[self.command_bits.len() - 1 - (level - n)]
        };
        if primed {
            format!("{name}'")
        } else {
            name.clone()
        }
    }

    /// The set `{values}` of the cell (`cell`) or the command, as a BDD over its bits.
    fn set(&mut self, cell: bool, values: &[u32]) -> Ref {
        let key = (cell, values.to_vec());
        if let Some(&r) = self.memo.get(&key) {
            return r;
        }
        let width = if cell {
            self.cell_bits.len()
        } else {
            self.command_bits.len()
        };
        let levels: Vec<usize> = (0..width).rev().map(|bit| self.level(cell, bit)).collect();
        let mut keys: Vec<u64> = values
            .iter()
            .filter(|&&v| width >= 32 || v >> width == 0)
            .map(|&v| u64::from(v))
            .collect();
        let r = self.sets.rows(&levels, &mut keys);
        self.memo.insert(key, r);
        r
    }

    /// `f` as one prefix line of `section`, or the variable the section does not allow.
    pub(super) fn line(&mut self, f: &F, section: Section) -> Result<String, NotAllowed> {
        let mut g = Graph::default();
        let root = self.formula(&mut g, f, section)?;
        Ok(emit(&g, root))
    }

    fn formula(&mut self, g: &mut Graph, f: &F, section: Section) -> Result<usize, NotAllowed> {
        let key = F::as_ptr(f);
        if let Some(&t) = g.formulas.get(&key) {
            return Ok(t);
        }
        let binary = |s: &mut Self, g: &mut Graph, op, a, b| -> Result<usize, NotAllowed> {
            let a = s.formula(g, a, section)?;
            let b = s.formula(g, b, section)?;
            Ok(g.push(Term::Op(op, a, b)))
        };
        let t = match &**f {
            Formula::Const(v) => g.push(Term::Const(*v)),
            Formula::In {
                var,
                primed,
                values,
            } => self.leaf(g, *var, *primed, values, section)?,
            Formula::Not(a) => {
                let a = self.formula(g, a, section)?;
                g.not(a)
            }
            Formula::And(a, b) => binary(self, g, "&", a, b)?,
            Formula::Or(a, b) => binary(self, g, "|", a, b)?,
            Formula::Xor(a, b) => binary(self, g, "^", a, b)?,
            Formula::Iff(a, b) => {
                let x = binary(self, g, "^", a, b)?;
                g.not(x)
            }
        };
        g.formulas.insert(key, t);
        Ok(t)
    }

    fn leaf(
        &mut self,
        g: &mut Graph,
        var: VarId,
        primed: bool,
        values: &[u32],
        section: Section,
    ) -> Result<usize, NotAllowed> {
        let role = self.roles.get(var).cloned().flatten();
        let Some(role) = role else {
            return Err(NotAllowed {
                what: format!("game variable {var}, which the export has no bits for"),
            });
        };
        let domain = match role {
            Role::Input(_) => 2,
            Role::Cell => 1u64 << self.cell_bits.len(),
            Role::Command => 1u64 << self.command_bits.len(),
        };
        let count = values.iter().filter(|&&v| u64::from(v) < domain).count() as u64;
        if count == 0 || count == domain {
            return Ok(g.push(Term::Const(count != 0)));
        }
        if !motion::allows(section, role.kind(), primed) {
            let tick = if primed { "next" } else { "current" };
            let what = match &role {
                Role::Input(name) => format!("the input `{name}`"),
                Role::Cell => format!(
                    "the robot's cell (motion state bits {} … {})",
                    self.cell_bits[0],
                    self.cell_bits[self.cell_bits.len() - 1]
                ),
                Role::Command => format!(
                    "the robot's command (motion controller bits {} … {})",
                    self.command_bits[0],
                    self.command_bits[self.command_bits.len() - 1]
                ),
            };
            return Err(NotAllowed {
                what: format!(
                    "it uses the {tick} value of {what}, and the paper's fork allows in {} only {}",
                    section.header(),
                    motion::allowed(section)
                ),
            });
        }
        Ok(match role {
            Role::Input(name) => {
                let name = if primed { format!("{name}'") } else { name };
                let t = g.name(name);
                if values.contains(&1) { t } else { g.not(t) }
            }
            Role::Cell | Role::Command => {
                let r = self.set(matches!(role, Role::Cell), values);
                self.bdd(g, r, primed)
            }
        })
    }

    /// The term of a value-set BDD edge.
    fn bdd(&self, g: &mut Graph, r: Ref, primed: bool) -> usize {
        if let Some(&t) = g.nodes.get(&(r, primed)) {
            return t;
        }
        let t = match self.sets.view(r) {
            View::Constant(v) => g.push(Term::Const(v)),
            View::Branch {
                complemented: true, ..
            } => {
                let regular = self.bdd(g, !r, primed);
                g.not(regular)
            }
            View::Branch {
                level,
                then_edge,
                else_edge,
                complemented: false,
            } => {
                let v = g.name(self.bit_name(level, primed));
                // `then_edge` is regular: never the constant 0.
                match (then_edge == Ref::ONE, else_edge) {
                    (true, Ref::ZERO) => v,
                    (true, e) => {
                        let e = self.bdd(g, e, primed);
                        g.push(Term::Op("|", v, e))
                    }
                    (false, Ref::ZERO) => {
                        let t = self.bdd(g, then_edge, primed);
                        g.push(Term::Op("&", v, t))
                    }
                    (false, Ref::ONE) => {
                        let t = self.bdd(g, then_edge, primed);
                        let nv = g.not(v);
                        g.push(Term::Op("|", nv, t))
                    }
                    (false, e) => {
                        let t = self.bdd(g, then_edge, primed);
                        let e = self.bdd(g, e, primed);
                        let on = g.push(Term::Op("&", v, t));
                        let nv = g.not(v);
                        let off = g.push(Term::Op("&", nv, e));
                        g.push(Term::Op("|", on, off))
                    }
                }
            }
        };
        g.nodes.insert((r, primed), t);
        t
    }
}

/// The line of `root`: plain prefix when nothing is shared, else one memory buffer whose
/// entries are the shared terms (children first) and, last, the root.
pub(super) fn emit(g: &Graph, root: usize) -> String {
    let mut uses = vec![0usize; g.terms.len()];
    let mut seen = vec![false; g.terms.len()];
    let mut stack = vec![root];
    while let Some(t) = stack.pop() {
        if std::mem::replace(&mut seen[t], true) {
            continue;
        }
        let mut child = |c: usize, stack: &mut Vec<usize>| {
            uses[c] += 1;
            stack.push(c);
        };
        match g.terms[t] {
            Term::Const(_) | Term::Name(_) => {}
            Term::Not(a) => child(a, &mut stack),
            Term::Op(_, a, b) => {
                child(a, &mut stack);
                child(b, &mut stack);
            }
        }
    }
    // A term earns a buffer entry when it is used twice and is more than a name or `! name`.
    let worth = |t: usize| match g.terms[t] {
        Term::Const(_) | Term::Name(_) => false,
        Term::Not(a) => !matches!(g.terms[a], Term::Const(_) | Term::Name(_)),
        Term::Op(..) => true,
    };
    let mut entry: Vec<Option<usize>> = vec![None; g.terms.len()];
    let mut entries = Vec::new();
    // Children have smaller indices than their parents, so index order is a valid order.
    for t in 0..g.terms.len() {
        if seen[t] && t != root && uses[t] >= 2 && worth(t) {
            entry[t] = Some(entries.len());
            entries.push(t);
        }
    }
    let mut out = String::new();
    if !entries.is_empty() {
        out.push_str(&format!("$ {}", entries.len() + 1));
        for &t in &entries {
            out.push(' ');
            write_term(g, t, &entry, true, &mut out);
        }
        out.push(' ');
    }
    write_term(g, root, &entry, true, &mut out);
    out
}

/// Appends term `t` (its own text when `own`, else its buffer reference if it has one).
fn write_term(g: &Graph, t: usize, entry: &[Option<usize>], own: bool, out: &mut String) {
    if !own && let Some(i) = entry[t] {
        out.push_str(&format!("? {i}"));
        return;
    }
    match &g.terms[t] {
        Term::Const(v) => out.push(if *v { '1' } else { '0' }),
        Term::Name(n) => out.push_str(n),
        Term::Not(a) => {
            out.push_str("! ");
            write_term(g, *a, entry, false, out);
        }
        Term::Op(op, a, b) => {
            out.push_str(op);
            out.push(' ');
            write_term(g, *a, entry, false, out);
            out.push(' ');
            write_term(g, *b, entry, false, out);
        }
    }
}
