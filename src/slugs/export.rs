//! Export of a robot game to the paper authors' own tool input, the reverse of
//! [`super::motion`]: a `.slugsin` file with the fork's motion sections and the abstraction
//! `δa` as a DDDMP BDD, so that `slugs --nonDeterministicMotion SPEC.slugsin ABSTRACTION.bdd`
//! (jadecastro/slugs) plays the game specmend plays.
//!
//! # The mapping
//!
//! * **Bits.** The cell `y` gets `n = ⌈log2 |domain|⌉` bits and the command `u` gets `m`, as
//!   the engine encodes them: value bit `i` is the `i`-th listed bit (least significant
//!   first), which is how the import reads them back (`motion.rs`, "The game"), so every
//!   cell and command keeps its code. A continuous model's cell bits are named by
//!   coordinate (`thetabit0 … xbit0 … ybit4`, the paper's unicycle file lists its bits so);
//!   a grid's are `ybit0 …`; the command's are `ubit0 …`. Inputs keep their names, made into
//!   slugs identifiers (`names.rs`).
//! * **Dead codes.** The fork has no free cells: every code is a position, and one without
//!   moves is a dead end. Codes that are not free cells, the "no command yet" code and the
//!   codes past the model's commands have no moves in the exported `δa`; no move leads to a
//!   non-free cell, and `[SYS_INIT]` puts the robot in a free cell with the "no command yet"
//!   code, so no dead code is ever reached.
//! * **Sections.** env init → `[ENV_INIT]`, sys init → `[SYS_INIT]`, env safety →
//!   `[ENV_TRANS]`, sys safety → `[SYS_TRANS]`, the livenesses one line each. Each formula is
//!   checked against the fork's table of which bits a section may use (`motion.rs`, point 8):
//!   a TOML formula the fork cannot read (a grid's sys safety naming the current command) is
//!   an error, not a changed game. An env-init formula that mentions the cell goes to
//!   `[SYS_INIT]`: in `[ENV_INIT]` the fork's initial test `∀x. ∃y, u. (θe → θs ∧ Win)` would
//!   be met by any cell outside it, vacuously; specmend's TOML rule conjoins the two sections
//!   anyway.
//! * **Progress.** The fork always adds the progress assumption, which is docs/SEMANTICS.md §5's
//!   (`motion.rs`, point 4). A task with `progress = true` is exported as it is; one without
//!   it only when no available move can both stay in its cell and leave it (then the
//!   assumption holds on every transition: deterministic grids); otherwise it is an error.
//! * **Initial rule.** The fork has only slugs' existential rule (`--sysInitRoboticsSemantics`
//!   throws "not yet supported"); specmend's TOML tasks use the robotics rule. Where they can
//!   differ ([`StartCount::rules_agree`]), the `.slugsin` says so in a comment and
//!   [`PaperCode::notes`] says so to the user.
//!
//! Formulas are printed in their own shape with memory buffers (`print.rs`); `δa`'s BDD
//! is built in the engine's variable order (`delta.rs`).

mod delta;
mod names;
mod plain;
mod print;
mod starts;

pub use plain::{Slugsin, slugsin};
pub use starts::StartCount;

use super::lines::Section;
use super::motion::{MAX_COMMAND_BITS, MAX_STATE_BITS};
use crate::ir::logic::{self, F, Formula, Game, Motion, Owner, Part, VarId, for_each_leaf};
use crate::slugs::dddmp;
use names::{Taken, bit_names, bits_read};
use print::{Printer, Role};
use std::fmt::Write as _;

/// How to name the exported bits and label the commands (all optional).
#[derive(Clone, Debug, Default)]
pub struct Naming {
    /// The cell code's fields, least significant first: `(name, bits)`, e.g. `theta`, `x`,
    /// `y` for a unicycle. Empty: one field `y`.
    pub cell_fields: Vec<(String, u32)>,
    /// A label per command code (`N`, `v 0.40, omega -0.20`), written as comments.
    pub command_labels: Vec<String>,
}

/// The two files of an export and what the user should know about them.
#[derive(Clone, Debug)]
pub struct PaperCode {
    /// The `.slugsin` text.
    pub slugsin: String,
    /// The DDDMP text of `δa`.
    pub abstraction: String,
    /// `n`, `m`.
    pub state_bits: usize,
    pub command_bits: usize,
    /// Nodes of `δa`'s BDD (the terminal included).
    pub abstraction_nodes: usize,
    /// The start positions per input valuation (`None`: too many to count).
    pub starts: Option<StartCount>,
    /// Where the fork's game or verdict can differ from specmend's, one sentence each
    /// (also in the `.slugsin`, as comments).
    pub notes: Vec<String>,
}

/// A game the fork's format cannot carry; the message names the formula's line.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ExportError(pub String);

/// Bits of a domain of `domain` values, at least 1 (the fork's sections need a bit).
fn bits_for(domain: u32) -> usize {
    let bits = 32 - domain.saturating_sub(1).leading_zeros();
    (bits as usize).max(1)
}

/// The export of a robot game (module docs); `stem` names the files in the run command the
/// `.slugsin` shows.
///
/// # Errors
/// A game without a robot or with variables the format has no place for, a formula a
/// section of the fork may not hold, too many bits, a progress assumption the fork would add
/// to a game without it.
pub fn paper_code(game: &Game, naming: &Naming, stem: &str) -> Result<PaperCode, ExportError> {
    let err = |m: String| ExportError(m);
    let motion = game
        .motion
        .as_ref()
        .ok_or_else(|| err("only a robot task has an abstraction to export".into()))?;
    let no_command = motion.no_command.ok_or_else(|| {
        err(
            "this game came from the paper's own format (it has no \"no command yet\" value); \
             it needs no export"
                .into(),
        )
    })?;
    let n = bits_for(game.variables[motion.cell].domain);
    let m = bits_for(game.variables[motion.command].domain);
    if n > MAX_STATE_BITS || m > MAX_COMMAND_BITS {
        return Err(err(format!(
            "the cell needs {n} bits and the command {m}; the export takes at most \
             {MAX_STATE_BITS} and {MAX_COMMAND_BITS}"
        )));
    }
    let mut taken = Taken::default();
    let mut roles: Vec<Option<Role>> = vec![None; game.variables.len()];
    let mut inputs: Vec<VarId> = Vec::new();
    for (var, v) in game.variables.iter().enumerate() {
        roles[var] = Some(if var == motion.cell {
            Role::Cell
        } else if var == motion.command {
            Role::Command
        } else if v.owner == Owner::Env && v.domain == 2 {
            inputs.push(var);
            Role::Input(taken.fresh(&v.name))
        } else {
            return Err(err(format!(
                "variable `{}` ({:?}, {} values) has no place in the fork's format, which has \
                 Boolean inputs, the robot's cell and its command",
                v.name, v.owner, v.domain
            )));
        });
    }
    let cell_fields = if naming.cell_fields.is_empty() {
        vec![("y".to_string(), u32::try_from(n).unwrap_or(0))]
    } else {
        naming.cell_fields.clone()
    };
    if cell_fields.iter().map(|(_, w)| *w as usize).sum::<usize>() != n {
        return Err(err(format!(
            "the cell's named fields do not add up to its {n} bits"
        )));
    }
    let cell_bits = bit_names(&cell_fields, &mut taken);
    let command_bits = bit_names(
        &[("u".to_string(), u32::try_from(m).unwrap_or(0))],
        &mut taken,
    );
    let mut notes = Vec::new();
    check_progress(motion, &mut notes)?;

    let mut out = Text::default();
    header(
        &mut out,
        game,
        motion,
        naming,
        stem,
        (&cell_bits, &command_bits),
    );
    // Declarations.
    out.line("[INPUT]");
    for &var in &inputs {
        if let Some(Role::Input(name)) = &roles[var] {
            out.line(name);
        }
    }
    out.blank();
    out.line("[MOTION STATE OUTPUT]");
    cell_bits.iter().for_each(|b| out.line(b));
    out.blank();
    out.line("[MOTION CONTROLLER OUTPUT]");
    command_bits.iter().for_each(|b| out.line(b));
    out.blank();
    out.line("[OTHER OUTPUT]");
    out.blank();

    // Env init: the formulas over inputs only; the others move to sys init.
    let only_inputs = |f: &F| {
        let mut ok = true;
        for_each_leaf(f, |var, _| ok &= matches!(roles[var], Some(Role::Input(_))));
        ok
    };
    let mut env_init: Vec<(Part, &F)> = Vec::new();
    let mut moved: Vec<(Part, &F)> = Vec::new();
    for (index, f) in game.env_init.iter().enumerate() {
        let part = Part {
            section: logic::Section::EnvInit,
            index,
        };
        if only_inputs(f) {
            env_init.push((part, f));
        } else {
            notes.push(format!(
                "{}: an [env] init formula that names the cell is written in [SYS_INIT]: in \
                 [ENV_INIT], the fork's initial test would be met vacuously by any other cell",
                origin(game, part)
            ));
            moved.push((part, f));
        }
    }
    let mut printer = Printer::new(&roles, &cell_bits, &command_bits);
    let mut section = |out: &mut Text,
                       header: &str,
                       slugs: Section,
                       list: &[(Part, &F)],
                       extra: &[(String, F)]|
     -> Result<(), ExportError> {
        out.line(header);
        for (part, f) in list {
            out.comment(&origin(game, *part));
            let line = printer.line(f, slugs).map_err(|e| {
                err(format!(
                    "{}: the paper's fork cannot read this formula: {}",
                    origin(game, *part),
                    e.what
                ))
            })?;
            out.line(&line);
        }
        for (comment, f) in extra {
            out.comment(comment);
            let line = printer
                .line(f, slugs)
                .map_err(|e| err(format!("{comment}: {}", e.what)))?;
            out.line(&line);
        }
        out.blank();
        Ok(())
    };
    let listed = |s: logic::Section| -> Vec<(Part, &F)> {
        game.section(s)
            .iter()
            .enumerate()
            .map(|(index, f)| (Part { section: s, index }, f))
            .collect()
    };
    let domain = 1u64 << n;
    let mut sys_extra: Vec<(String, F)> = vec![(
        "the robot starts with no command: the \"no command yet\" code, which has no moves"
            .to_string(),
        Formula::is_in(motion.command, false, vec![no_command]),
    )];
    if (motion.free_cells.len() as u64) < domain {
        sys_extra.push((
            format!(
                "the robot starts in a free cell ({} of the {domain} codes; the others have no \
                 moves)",
                motion.free_cells.len()
            ),
            Formula::is_in(motion.cell, false, motion.free_cells.clone()),
        ));
    }
    let mut sys_init = listed(logic::Section::SysInit);
    sys_init.extend(moved.iter().copied());

    let counter = starts::Starts {
        inputs: &inputs,
        cell: motion.cell,
        command: motion.command,
        no_command,
        free_cells: &motion.free_cells,
    };
    let env_only: Vec<F> = env_init.iter().map(|(_, f)| (*f).clone()).collect();
    let all_init: Vec<F> = game
        .env_init
        .iter()
        .chain(&game.sys_init)
        .cloned()
        .collect();
    let start_count = counter.count(&env_only, &all_init);
    init_notes(start_count, &mut notes);
    for note in &notes {
        out.comment(&format!("note: {note}"));
    }
    out.blank();

    section(&mut out, "[ENV_INIT]", Section::EnvInit, &env_init, &[])?;
    section(
        &mut out,
        "[SYS_INIT]",
        Section::SysInit,
        &sys_init,
        &sys_extra,
    )?;
    section(
        &mut out,
        "[ENV_TRANS]",
        Section::EnvTrans,
        &listed(logic::Section::EnvSafety),
        &[],
    )?;
    section(
        &mut out,
        "[SYS_TRANS]",
        Section::SysTrans,
        &listed(logic::Section::SysSafety),
        &[],
    )?;
    section(
        &mut out,
        "[ENV_LIVENESS]",
        Section::EnvLiveness,
        &listed(logic::Section::EnvLiveness),
        &[],
    )?;
    section(
        &mut out,
        "[SYS_LIVENESS]",
        Section::SysLiveness,
        &listed(logic::Section::SysLiveness),
        &[],
    )?;

    let (bdd, abstraction_nodes) = delta::abstraction(motion, n, m).map_err(err)?;
    Ok(PaperCode {
        slugsin: out.0,
        abstraction: dddmp::write(&bdd),
        state_bits: n,
        command_bits: m,
        abstraction_nodes,
        starts: start_count,
        notes,
    })
}

/// `line 12: \`text\`` of a formula, or its section and number when no line is known.
fn origin(game: &Game, part: Part) -> String {
    match game.origins.get(&part) {
        Some(o) => format!("line {}: `{}`", o.line, o.text),
        None => format!("{:?} formula {}", part.section, part.index + 1),
    }
}

/// Refuses a game without the progress assumption unless the fork's would hold anyway
/// (module docs).
fn check_progress(motion: &Motion, notes: &mut Vec<String>) -> Result<(), ExportError> {
    if motion.progress {
        return Ok(());
    }
    for &cell in &motion.free_cells {
        for (command, successors) in motion.moves.at(cell) {
            if successors.len() > 1 && successors.contains(&cell) {
                return Err(ExportError(format!(
                    "this task has no progress assumption, but the paper's fork always adds \
                     one, and it would matter here: command {command} at cell {cell} may stay \
                     or leave; set `progress = true` to export the game the fork plays"
                )));
            }
        }
    }
    notes.push(
        "the fork adds its progress assumption, which this task does not have; no move can \
         both stay in its cell and leave it, so the assumption holds on every transition"
            .into(),
    );
    Ok(())
}

/// The initial-rule note (module docs, [`StartCount`]).
fn init_notes(starts: Option<StartCount>, notes: &mut Vec<String>) {
    let rule = "the fork's initial rule is slugs' (for every input valuation its [ENV_INIT] \
                allows, some start position its [SYS_INIT] allows must win), specmend's is \
                the robotics rule (every start position must win, and one must exist)";
    match starts {
        Some(s) if s.rules_agree() => {}
        Some(s) if s.valuations == 0 => notes.push(format!(
            "{rule}; [ENV_INIT] allows no input valuation, so the fork calls the task \
             realizable, and specmend, finding no start position, unrealizable"
        )),
        Some(s) => {
            let per = if s.fewest == s.most {
                format!("{}", s.most)
            } else {
                format!("{} to {}", s.fewest, s.most)
            };
            let mut text = format!(
                "{rule}; this task has {} start positions, {per} per input valuation, so the \
                 fork can say realizable where specmend says unrealizable",
                s.total
            );
            if s.fewest == 0 {
                text.push_str(
                    ", and an input valuation without a start position makes the fork say \
                     unrealizable where specmend passes over it",
                );
            }
            notes.push(text);
        }
        None => notes.push(format!(
            "{rule}; this task has too many input valuations and cells to count its start \
             positions, so the two may differ"
        )),
    }
}

/// The header comments: what the file is, how to run it, what the bits and codes mean.
fn header(
    out: &mut Text,
    game: &Game,
    motion: &Motion,
    naming: &Naming,
    stem: &str,
    (cell_bits, command_bits): (&[String], &[String]),
) {
    let n = cell_bits.len();
    out.comment(
        "The paper authors' tool input, exported by specmend (`specmend export --paper-code`).",
    );
    out.comment(&format!(
        "Run: slugs --nonDeterministicMotion {stem}.slugsin {stem}.bdd"
    ));
    let codes = 1u64 << n;
    let free = if motion.free_cells.len() as u64 == codes {
        format!("all {codes} codes are free cells")
    } else {
        format!(
            "{} of the {codes} codes are free cells, the others have no moves",
            motion.free_cells.len()
        )
    };
    out.comment(&format!("Cell: {}; {free}.", bits_read(cell_bits)));
    let commands = motion
        .no_command
        .unwrap_or(game.variables[motion.command].domain);
    out.comment(&format!(
        "Command: {}; codes 0 … {} are the robot's commands, {commands} is \"no command yet\" \
         (the start) and, like any code above it, has no moves.",
        bits_read(command_bits),
        commands.saturating_sub(1)
    ));
    for (code, label) in naming.command_labels.iter().enumerate() {
        out.comment(&format!("  command {code}: {label}"));
    }
    out.comment(
        "The fork adds the progress assumption itself: always eventually, the robot leaves its \
         cell whenever its command allows leaving.",
    );
}

/// The `.slugsin` text being written.
#[derive(Default)]
struct Text(String);

impl Text {
    fn line(&mut self, s: &str) {
        self.0.push_str(s);
        self.0.push('\n');
    }
    fn blank(&mut self) {
        self.0.push('\n');
    }
    /// A comment line (slugs skips lines starting with `#`); newlines in `s` stay comments.
    fn comment(&mut self, s: &str) {
        for l in s.lines() {
            let _ = writeln!(self.0, "# {l}");
        }
    }
}
