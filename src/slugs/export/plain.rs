//! Any game specmend reads as a plain `.slugsin` that slugs solves as it is
//! (`specmend export --slugsin`), so a verdict can be checked with slugs.
//!
//! # The mapping
//!
//! * **Bits.** A Boolean keeps its name (made a slugs identifier, `names.rs`); a variable of
//!   `d > 2` values gets `⌈log2 d⌉` bits `{name}_0 …`, least significant first, value bit `i`
//!   being bit `i`, as the engine encodes it. Codes past `d` are excluded where the owner
//!   picks the value: `[ENV_INIT]`/`[ENV_TRANS]` for an input, `[SYS_INIT]`/`[SYS_TRANS]` for
//!   an output, one line each.
//! * **Games without a robot** (`.structuredslugs`, `.slugsin`, `.spectra`): each section
//!   goes to its slugs section, formulas in their own shape (`print.rs`).
//! * **Robot tasks.** specmend's step has three moves (inputs, then the command, then the
//!   abstraction's successor cell); a slugs step has two. The export plays one step of the
//!   task as two slugs steps, told apart by the output `robot_moves`:
//!   - step A (`!robot_moves`): the environment picks the inputs under `ρe` and keeps the
//!     cell; the system picks an available command and copies the position it leaves
//!     (`was_…` outputs);
//!   - step B (`robot_moves`): the environment, as the abstraction, picks a successor cell
//!     in `δa(cell, command)` and keeps the inputs; the system keeps its outputs and must
//!     keep `ρs`, read over the copies (the position left), the current inputs and command
//!     (the new ones) and the next cell. The goals (and the progress assumption) are read
//!     on B steps the same way, and hold on no A step.
//!
//!   So from an A position the environment wins in two slugs steps exactly where it wins
//!   the task's step (`CPre`, docs/SEMANTICS.md §2). The start positions' inputs and cell are
//!   slugs inputs, constrained in `[ENV_INIT]` by both init sections and the free cells, and the
//!   outputs are fixed in `[SYS_INIT]`: slugs' own initial rule (`∀ inputs. θe → ∃ outputs.
//!   θs ∧ Win`) is then specmend's robotics rule (every start position must win), except
//!   that slugs does not ask for one start position to exist (a note says so when none
//!   does).
//! * **Initial rule of games without a robot.** slugs' own rule is theirs; a game under the
//!   robotics rule is written with `--sysInitRoboticsSemantics` in [`Slugsin::flags`].

use super::super::lines::Section;
use super::names::Taken;
use super::print::{Graph, Term, emit};
use super::{ExportError, Text, bits_for, origin};
use crate::ir::logic::{self, F, Formula, Game, InitRule, Motion, Owner, Part, VarId};
use crate::slugs::dddmp::{DddmpBdd, Edge, Node};
use std::collections::HashMap;

/// A plain `.slugsin` and how to run it.
#[derive(Clone, Debug)]
pub struct Slugsin {
    /// The file's text.
    pub text: String,
    /// The slugs options that play specmend's game (empty, or `--sysInitRoboticsSemantics`).
    pub flags: Vec<&'static str>,
    /// Where slugs' verdict can differ from specmend's, one sentence each (also comments in
    /// the file).
    pub notes: Vec<String>,
}

/// The comment over the goal `true` of a side without goals, on step B.
const NO_GOAL: &str = "no goal: true (on step B)";

/// One exported variable: a slugs input or output and its bits.
struct Slot {
    /// The name in comments.
    name: String,
    /// Bit names, least significant first.
    bits: Vec<String>,
    domain: u32,
    input: bool,
}

/// Where a game variable, current or next, is read in one line: `(slot, primed)`.
type Place<'p> = &'p dyn Fn(VarId, bool) -> (usize, bool);

/// The export of any game (module docs).
///
/// # Errors
/// A robot game from the paper's own format (it has no "no command yet" value: it is a slugs
/// game already), a formula over a variable its slugs section may not use, or a `δa` with
/// more bits per move than its builder takes (`delta.rs`).
pub fn slugsin(game: &Game) -> Result<Slugsin, ExportError> {
    match &game.motion {
        None => flat(game),
        Some(motion) => phased(game, motion),
    }
}

/// The slots of the game's own variables, in order (inputs for `Env` and the cell).
fn own_slots(game: &Game, taken: &mut Taken) -> Vec<Slot> {
    game.variables
        .iter()
        .map(|v| slot(&v.name, v.domain, v.owner != Owner::Sys, taken))
        .collect()
}

fn slot(name: &str, domain: u32, input: bool, taken: &mut Taken) -> Slot {
    let bits = if domain <= 2 {
        vec![taken.fresh(name)]
    } else {
        (0..bits_for(domain))
            .map(|k| taken.fresh(&format!("{name}_{k}")))
            .collect()
    };
    Slot {
        name: name.to_string(),
        bits,
        domain,
        input,
    }
}

/// A game without a robot: section to section.
fn flat(game: &Game) -> Result<Slugsin, ExportError> {
    let mut taken = Taken::default();
    let slots = own_slots(game, &mut taken);
    let mut w = Writer::new(&slots);
    let same: Place = &|v, p| (v, p);
    let mut notes = Vec::new();
    let mut flags = Vec::new();
    if game.init_rule == InitRule::Robotics {
        flags.push("--sysInitRoboticsSemantics");
        notes.push(
            "specmend's initial rule for this game is the robotics rule (every start position \
             must win, and one must exist); run slugs with --sysInitRoboticsSemantics, which \
             does not ask for a start position to exist"
                .into(),
        );
    }
    w.header("", &notes, &flags);
    w.declarations();
    for (s, slugs, input) in [
        (logic::Section::EnvInit, Section::EnvInit, true),
        (logic::Section::SysInit, Section::SysInit, false),
        (logic::Section::EnvSafety, Section::EnvTrans, true),
        (logic::Section::SysSafety, Section::SysTrans, false),
        (logic::Section::EnvLiveness, Section::EnvLiveness, true),
        (logic::Section::SysLiveness, Section::SysLiveness, false),
    ] {
        w.open(slugs);
        for (index, f) in game.section(s).iter().enumerate() {
            let part = Part { section: s, index };
            w.formula(&origin(game, part), f, slugs, same)?;
        }
        if matches!(slugs, Section::EnvInit | Section::SysInit) {
            w.domains(input, false);
        }
        if matches!(slugs, Section::EnvTrans | Section::SysTrans) {
            w.domains(input, true);
        }
        w.out.blank();
    }
    Ok(Slugsin {
        text: w.out.0,
        flags,
        notes,
    })
}

/// A robot task: one task step as two slugs steps (module docs).
fn phased(game: &Game, motion: &Motion) -> Result<Slugsin, ExportError> {
    let Some(no_command) = motion.no_command else {
        return Err(ExportError(
            "this game came from the paper's own format (it has no \"no command yet\" value); \
             it is a slugs game already"
                .into(),
        ));
    };
    let mut taken = Taken::default();
    let mut slots = own_slots(game, &mut taken);
    let n = game.variables.len();
    let phase = slots.len();
    slots.push(slot("robot_moves", 2, false, &mut taken));
    // The copies of the position a step leaves: every variable but the cell.
    let mut copy: Vec<Option<usize>> = vec![None; n];
    for (var, v) in game.variables.iter().enumerate() {
        if var != motion.cell {
            copy[var] = Some(slots.len());
            slots.push(slot(
                &format!("was_{}", v.name),
                v.domain,
                false,
                &mut taken,
            ));
        }
    }
    let (cell, command) = (motion.cell, motion.command);
    let same: Place = &|v, p| (v, p);
    // Step B reads the position left from the copies and the new inputs and command as
    // current; the cell is read as it is.
    let left: Place = &|v, p| match (v == cell, p, copy.get(v).copied().flatten()) {
        (true, _, _) | (false, _, None) => (v, p),
        (false, false, Some(c)) => (c, false),
        (false, true, Some(_)) => (v, false),
    };
    let a = Formula::not(Formula::bit(phase, false));
    let b = Formula::bit(phase, false);
    let when = |step: &F, f: F| Formula::or(Formula::not(step.clone()), f);

    let mut w = Writer::new(&slots);
    let notes = vec![
        "slugs' initial rule does not ask for a start position to exist; specmend calls a \
         task without one unrealizable"
            .to_string(),
    ];
    w.header(
        "One step of the task is two slugs steps (robot_moves false: the inputs and the \
         command; true: the abstraction's successor cell), see `specmend export --help`.",
        &notes,
        &[],
    );
    w.declarations();

    w.open(Section::EnvInit);
    for (s, list) in [
        (logic::Section::EnvInit, &game.env_init),
        (logic::Section::SysInit, &game.sys_init),
    ] {
        for (index, f) in list.iter().enumerate() {
            let part = Part { section: s, index };
            w.formula(&origin(game, part), f, Section::EnvInit, same)?;
        }
    }
    let free = Formula::is_in(cell, false, motion.free_cells.clone());
    w.formula(
        "the start cell is a free cell",
        &free,
        Section::EnvInit,
        same,
    )?;
    w.domains(true, false);
    w.out.blank();

    w.open(Section::SysInit);
    w.formula("the first step is step A", &a, Section::SysInit, same)?;
    let none = Formula::is_in(command, false, vec![no_command]);
    w.formula("no command yet", &none, Section::SysInit, same)?;
    for (var, c) in copy.iter().enumerate() {
        if let Some(c) = *c {
            let zero = Formula::is_in(var, false, vec![0]);
            let at = |v: VarId, p: bool| if v == var { (c, p) } else { (v, p) };
            w.formula("the copies start at 0", &zero, Section::SysInit, &at)?;
        }
    }
    w.domains(false, false);
    w.out.blank();

    w.open(Section::EnvTrans);
    for (index, f) in game.env_safety.iter().enumerate() {
        let part = Part {
            section: logic::Section::EnvSafety,
            index,
        };
        w.formula(
            &origin(game, part),
            &when(&a, f.clone()),
            Section::EnvTrans,
            same,
        )?;
    }
    w.keep(
        "step A keeps the cell",
        (phase, false),
        (cell, true),
        (cell, false),
    );
    for (var, v) in game.variables.iter().enumerate() {
        if v.owner == Owner::Env {
            let comment = format!("step B keeps `{}`", v.name);
            w.keep(&comment, (phase, true), (var, true), (var, false));
        }
    }
    let (n_bits, m_bits) = (slots[cell].bits.len(), slots[command].bits.len());
    let (abstraction, _) =
        super::delta::abstraction(motion, n_bits, m_bits).map_err(ExportError)?;
    // The fork's ids (`delta.rs`): state bit `n−1−k`, next command bit `m−1−j` (on step B the
    // command is the current one), next state bit `n−1−k`.
    let bit_of = |id: usize| -> (usize, usize, bool) {
        if id < n_bits {
            (cell, n_bits - 1 - id, false)
        } else if id < n_bits + m_bits {
            (command, m_bits - 1 - (id - n_bits), false)
        } else {
            (cell, n_bits - 1 - (id - n_bits - m_bits), true)
        }
    };
    w.out
        .comment("step B: the successor cell is one of δa(cell, command), as a BDD");
    let line = w.relation(phase, &abstraction, &bit_of);
    w.out.line(&line);
    w.domains(true, true);
    w.out.blank();

    w.open(Section::SysTrans);
    let flip = Formula::iff(
        Formula::bit(phase, true),
        Formula::not(Formula::bit(phase, false)),
    );
    w.formula("the steps alternate", &flip, Section::SysTrans, same)?;
    w.formula(
        "step A: the command is available at the cell",
        &when(&a, available(motion)),
        Section::SysTrans,
        same,
    )?;
    for (var, v) in game.variables.iter().enumerate() {
        let Some(c) = copy[var] else { continue };
        // Step A copies the position it leaves; step B keeps the copies and the outputs.
        let name = &v.name;
        w.keep(
            &format!("step A copies `{name}`"),
            (phase, false),
            (c, true),
            (var, false),
        );
        let comment = format!("step B keeps the copy of `{name}`");
        w.keep(&comment, (phase, true), (c, true), (c, false));
        if v.owner == Owner::Sys {
            w.keep(
                &format!("step B keeps `{name}`"),
                (phase, true),
                (var, true),
                (var, false),
            );
        }
    }
    for (index, f) in game.sys_safety.iter().enumerate() {
        let part = Part {
            section: logic::Section::SysSafety,
            index,
        };
        let line = format!("{} (on step B)", origin(game, part));
        w.formula_split(&line, &b, f, Section::SysTrans, left)?;
    }
    w.domains(false, true);
    w.out.blank();

    w.open(Section::EnvLiveness);
    let env_goals: Vec<(String, F)> = game
        .env_liveness
        .iter()
        .enumerate()
        .map(|(index, f)| {
            let part = Part {
                section: logic::Section::EnvLiveness,
                index,
            };
            (origin(game, part), f.clone())
        })
        .collect();
    for (comment, f) in &env_goals {
        let line = format!("{comment} (on step B)");
        w.formula_split(&line, &b, f, Section::EnvLiveness, left)?;
    }
    if motion.progress {
        w.out.comment(
            "progress: the robot leaves its cell whenever its command allows leaving (on step B)",
        );
        let stuck = stuck(motion);
        let line = w.build(|w, g| {
            let stuck = w.term(g, &mut HashMap::new(), &mut HashMap::new(), &stuck, left);
            let stayed = w.equal(g, (cell, true), (cell, false));
            let moved = g.not(stayed);
            let either = g.push(Term::Op("|", stuck, moved));
            let step = g.name(w.slots[phase].bits[0].clone());
            g.push(Term::Op("&", step, either))
        });
        w.out.line(&line);
    }
    if env_goals.is_empty() && !motion.progress {
        w.formula_split(
            NO_GOAL,
            &b,
            &Formula::constant(true),
            Section::EnvLiveness,
            left,
        )?;
    }
    w.out.blank();

    w.open(Section::SysLiveness);
    for (index, f) in game.sys_liveness.iter().enumerate() {
        let part = Part {
            section: logic::Section::SysLiveness,
            index,
        };
        let line = format!("{} (on step B)", origin(game, part));
        w.formula_split(&line, &b, f, Section::SysLiveness, left)?;
    }
    if game.sys_liveness.is_empty() {
        w.formula_split(
            NO_GOAL,
            &b,
            &Formula::constant(true),
            Section::SysLiveness,
            left,
        )?;
    }
    Ok(Slugsin {
        text: w.out.0,
        flags: Vec::new(),
        notes,
    })
}

/// The disjunction of `cases` as a balanced tree (a chain over a map's cells would be as
/// deep as the map is large); `empty` when there are none.
fn any(mut cases: Vec<F>, empty: bool) -> F {
    if cases.is_empty() {
        return Formula::constant(empty);
    }
    while cases.len() > 1 {
        let mut pairs = Vec::with_capacity(cases.len().div_ceil(2));
        let mut it = cases.into_iter();
        while let Some(a) = it.next() {
            pairs.push(match it.next() {
                Some(b) => Formula::or(a, b),
                None => a,
            });
        }
        cases = pairs;
    }
    cases.pop().unwrap_or_else(|| Formula::constant(empty))
}

/// `avail(y, u')`: the next command has a move at the cell.
fn available(motion: &Motion) -> F {
    let mut by_commands: HashMap<Vec<u32>, Vec<u32>> = HashMap::new();
    for &c in &motion.free_cells {
        let commands: Vec<u32> = motion.moves.at(c).into_iter().map(|(u, _)| u).collect();
        by_commands.entry(commands).or_default().push(c);
    }
    let mut groups: Vec<(Vec<u32>, Vec<u32>)> = by_commands.into_iter().collect();
    groups.sort();
    let cases = groups
        .into_iter()
        .map(|(commands, cells)| {
            Formula::and(
                Formula::is_in(motion.cell, false, cells),
                Formula::is_in(motion.command, true, commands),
            )
        })
        .collect();
    any(cases, false)
}

/// `δa(y, u') ⊆ {y}`: the command cannot leave the cell (the progress assumption,
/// docs/SEMANTICS.md §5, is `δa(y, u') ⊆ {y} ∨ y' ≠ y`).
fn stuck(motion: &Motion) -> F {
    let mut stuck = Vec::new();
    for &c in &motion.free_cells {
        for (u, successors) in motion.moves.at(c) {
            if successors.iter().all(|&s| s == c) {
                stuck.push(Formula::and(
                    Formula::is_in(motion.cell, false, vec![c]),
                    Formula::is_in(motion.command, true, vec![u]),
                ));
            }
        }
    }
    any(stuck, false)
}

/// The `.slugsin` text being built, and the printer of its formulas.
struct Writer<'s> {
    slots: &'s [Slot],
    out: Text,
    /// Whether value sets are printed exactly (the domain lines) or with the codes past a
    /// domain as don't-cares.
    exact: bool,
}

impl<'s> Writer<'s> {
    fn new(slots: &'s [Slot]) -> Self {
        Self {
            slots,
            out: Text::default(),
            exact: false,
        }
    }

    fn header(&mut self, how: &str, notes: &[String], flags: &[&str]) {
        self.out.comment(
            "A game exported by specmend (`specmend export --slugsin`), for slugs as it is.",
        );
        self.out.comment(&format!(
            "Run: slugs {}FILE.slugsin",
            flags.iter().map(|f| format!("{f} ")).collect::<String>()
        ));
        if !how.is_empty() {
            self.out.comment(how);
        }
        for s in self.slots.iter().filter(|s| s.bits.len() > 1) {
            self.out.comment(&format!(
                "`{}`: {} values, {} bits least significant first ({} … {})",
                s.name,
                s.domain,
                s.bits.len(),
                s.bits[0],
                s.bits[s.bits.len() - 1]
            ));
        }
        for note in notes {
            self.out.comment(&format!("note: {note}"));
        }
        self.out.blank();
    }

    fn declarations(&mut self) {
        for (header, input) in [("[INPUT]", true), ("[OUTPUT]", false)] {
            self.out.line(header);
            for s in self.slots.iter().filter(|s| s.input == input) {
                s.bits.iter().for_each(|b| self.out.line(b));
            }
            self.out.blank();
        }
    }

    fn open(&mut self, section: Section) {
        self.out.line(section.header());
    }

    /// The domain constraints of the inputs (`input`) or the outputs, current or next.
    fn domains(&mut self, input: bool, primed: bool) {
        for (k, s) in self.slots.iter().enumerate() {
            let codes = 1u64 << s.bits.len();
            if s.input != input || u64::from(s.domain) >= codes {
                continue;
            }
            let f = Formula::is_in(k, primed, (0..s.domain.max(1)).collect());
            let place: Place = &|v, p| (v, p);
            self.out
                .comment(&format!("`{}` has {} values", s.name, s.domain.max(1)));
            self.exact = true;
            let line = self.print(&f, place);
            self.exact = false;
            self.out.line(&line);
        }
    }

    /// Writes `f` as one line of `section`, with `comment` above it.
    fn formula(
        &mut self,
        comment: &str,
        f: &F,
        section: Section,
        place: Place,
    ) -> Result<(), ExportError> {
        self.check(comment, f, section, place)?;
        self.out.comment(comment);
        let line = self.print(f, place);
        self.out.line(&line);
        Ok(())
    }

    /// Writes `step → f` (safety) or `step ∧ f` (liveness), `f` placed by `place` and the
    /// step bit as it is.
    fn formula_split(
        &mut self,
        comment: &str,
        step: &F,
        f: &F,
        section: Section,
        place: Place,
    ) -> Result<(), ExportError> {
        // The step bit is the phase slot, which every place leaves where it is.
        let g = if section == Section::SysTrans {
            Formula::or(Formula::not(step.clone()), f.clone())
        } else {
            Formula::and(step.clone(), f.clone())
        };
        self.formula(comment, &g, section, place)
    }

    /// Refuses a formula whose section may not use one of its variables (slugs' table).
    fn check(
        &self,
        comment: &str,
        f: &F,
        section: Section,
        place: Place,
    ) -> Result<(), ExportError> {
        let mut bad = None;
        logic::for_each_leaf(f, |var, primed| {
            let (slot, primed) = place(var, primed);
            let owner = if self.slots[slot].input {
                Owner::Env
            } else {
                Owner::Sys
            };
            if bad.is_none() && !section.allows(owner, primed) {
                bad = Some((slot, primed));
            }
        });
        match bad {
            None => Ok(()),
            Some((slot, primed)) => Err(ExportError(format!(
                "{comment}: slugs allows in {} {}, and this formula reads the {} value of `{}`",
                section.header(),
                section.allowed(),
                if primed { "next" } else { "current" },
                self.slots[slot].name
            ))),
        }
    }

    /// `step → R` for a relation given as a BDD over the bits `bit_of(id)` gives
    /// (`(slot, bit, primed)`), each node an if-then-else term, shared ones in the buffer.
    fn relation(
        &self,
        step: usize,
        bdd: &DddmpBdd,
        bit_of: &dyn Fn(usize) -> (usize, usize, bool),
    ) -> String {
        let mut g = Graph::default();
        let mut memo: HashMap<usize, usize> = HashMap::new();
        let r = self.node(&mut g, &mut memo, bdd, bdd.root(), bit_of);
        let s = g.name(self.slots[step].bits[0].clone());
        let ns = g.not(s);
        let root = g.push(Term::Op("|", ns, r));
        emit(&g, root)
    }

    fn node(
        &self,
        g: &mut Graph,
        memo: &mut HashMap<usize, usize>,
        bdd: &DddmpBdd,
        edge: Edge,
        bit_of: &dyn Fn(usize) -> (usize, usize, bool),
    ) -> usize {
        let regular = if let Some(&t) = memo.get(&edge.node) {
            t
        } else {
            let t = match bdd.nodes[edge.node - 1] {
                Node::One => g.push(Term::Const(true)),
                Node::Branch {
                    var,
                    then_edge,
                    else_edge,
                    ..
                } => {
                    let (slot, bit, primed) = bit_of(var);
                    let name = &self.slots[slot].bits[bit];
                    let v = g.name(if primed {
                        format!("{name}'")
                    } else {
                        name.clone()
                    });
                    let on = self.node(g, memo, bdd, then_edge, bit_of);
                    let off = self.node(g, memo, bdd, else_edge, bit_of);
                    ite(g, v, on, off)
                }
            };
            memo.insert(edge.node, t);
            t
        };
        if edge.complemented {
            g.not(regular)
        } else {
            regular
        }
    }

    /// One line built on a fresh term graph.
    fn build(&self, make: impl FnOnce(&Self, &mut Graph) -> usize) -> String {
        let mut g = Graph::default();
        let root = make(self, &mut g);
        emit(&g, root)
    }

    /// `a = b` bit by bit (slots of the same width, each `(slot, primed)`).
    fn equal(&self, g: &mut Graph, a: (usize, bool), b: (usize, bool)) -> usize {
        let bit = |g: &mut Graph, (slot, primed): (usize, bool), k: usize| {
            let name = &self.slots[slot].bits[k];
            g.name(if primed {
                format!("{name}'")
            } else {
                name.clone()
            })
        };
        let mut all = g.push(Term::Const(true));
        for k in 0..self.slots[a.0].bits.len() {
            let (x, y) = (bit(g, a, k), bit(g, b, k));
            let differ = g.push(Term::Op("^", x, y));
            let same = g.not(differ);
            all = if k == 0 {
                same
            } else {
                g.push(Term::Op("&", all, same))
            };
        }
        all
    }

    /// `(step = when) → target = source`: a value kept or copied on one kind of step. Every
    /// use is one slugs allows (inputs kept in `[ENV_TRANS]`, outputs in `[SYS_TRANS]`).
    fn keep(
        &mut self,
        comment: &str,
        (step, when): (usize, bool),
        target: (usize, bool),
        source: (usize, bool),
    ) {
        self.out.comment(comment);
        let line = self.build(|w, g| {
            let s = g.name(w.slots[step].bits[0].clone());
            let other = if when { g.not(s) } else { s };
            let eq = w.equal(g, target, source);
            g.push(Term::Op("|", other, eq))
        });
        self.out.line(&line);
    }

    fn print(&self, f: &F, place: Place) -> String {
        let mut g = Graph::default();
        let mut memo = HashMap::new();
        let mut leaves = HashMap::new();
        let root = self.term(&mut g, &mut memo, &mut leaves, f, place);
        emit(&g, root)
    }

    fn term(
        &self,
        g: &mut Graph,
        memo: &mut HashMap<*const Formula, usize>,
        leaves: &mut HashMap<(usize, bool, Vec<u32>), usize>,
        f: &F,
        place: Place,
    ) -> usize {
        let key = F::as_ptr(f);
        if let Some(&t) = memo.get(&key) {
            return t;
        }
        let mut two = |g: &mut Graph, op, a: &F, b: &F| {
            let a = self.term(g, memo, leaves, a, place);
            let b = self.term(g, memo, leaves, b, place);
            g.push(Term::Op(op, a, b))
        };
        let t = match &**f {
            Formula::Const(v) => g.push(Term::Const(*v)),
            Formula::In {
                var,
                primed,
                values,
            } => {
                let (slot, primed) = place(*var, *primed);
                let key = (slot, primed, values.to_vec());
                if let Some(&t) = leaves.get(&key) {
                    t
                } else {
                    let s = &self.slots[slot];
                    let t = set(g, (s, primed, self.exact), values, s.bits.len(), 0);
                    leaves.insert(key, t);
                    t
                }
            }
            Formula::Not(a) => {
                let a = self.term(g, memo, leaves, a, place);
                g.not(a)
            }
            Formula::And(a, b) => two(g, "&", a, b),
            Formula::Or(a, b) => two(g, "|", a, b),
            Formula::Xor(a, b) => two(g, "^", a, b),
            Formula::Iff(a, b) => {
                let x = two(g, "^", a, b);
                g.not(x)
            }
        };
        memo.insert(key, t);
        t
    }
}

/// The term of `value ∈ values` over the low `width` bits of a slot, the bits above fixed to
/// `high`: split on the highest bit. Codes past the domain are don't-cares (never a value:
/// the domain lines exclude them), except in those lines themselves (`exact`).
fn set(
    g: &mut Graph,
    (s, primed, exact): (&Slot, bool, bool),
    values: &[u32],
    width: usize,
    high: u64,
) -> usize {
    let lo = high << width;
    let end = lo + (1u64 << width);
    let hi = if exact {
        end
    } else {
        end.min(u64::from(s.domain.max(1)))
    };
    let inside: Vec<u32> = values
        .iter()
        .copied()
        .filter(|&v| u64::from(v) >= lo && u64::from(v) < hi)
        .collect();
    if inside.is_empty() {
        return g.push(Term::Const(false));
    }
    if hi <= lo || inside.len() as u64 == hi - lo {
        return g.push(Term::Const(true));
    }
    let bit = width - 1;
    let name = if primed {
        format!("{}'", s.bits[bit])
    } else {
        s.bits[bit].clone()
    };
    let v = g.name(name);
    let on = set(g, (s, primed, exact), &inside, bit, high * 2 + 1);
    let off = set(g, (s, primed, exact), &inside, bit, high * 2);
    ite(g, v, on, off)
}

/// `v ? on : off`, shortened when a branch is a constant.
fn ite(g: &mut Graph, v: usize, on: usize, off: usize) -> usize {
    match (g.constant(on), g.constant(off)) {
        (Some(true), Some(false)) => v,
        (Some(false), Some(true)) => g.not(v),
        (Some(true), _) => g.push(Term::Op("|", v, off)),
        (Some(false), _) => {
            let nv = g.not(v);
            g.push(Term::Op("&", nv, off))
        }
        (_, Some(true)) => {
            let nv = g.not(v);
            g.push(Term::Op("|", nv, on))
        }
        (_, Some(false)) => g.push(Term::Op("&", v, on)),
        (None, None) => {
            let a = g.push(Term::Op("&", v, on));
            let nv = g.not(v);
            let b = g.push(Term::Op("&", nv, off));
            g.push(Term::Op("|", a, b))
        }
    }
}
