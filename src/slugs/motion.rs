//! Import of the paper authors' own input: a `.slugsin` file with motion sections plus the
//! abstraction `δa` as a DDDMP BDD, read as the paper's slugs fork reads them
//! (`slugs --nonDeterministicMotion SPEC.slugsin ABSTRACTION.bdd`), into a [`Game`] with an
//! explicit [`MoveTable`]. The way back, a TOML task written in this format, is
//! [`super::export`] (`specmend export --paper-code`).
//!
//! # What the fork does (and the sources)
//!
//! The paper (Section "Example") points to <https://github.com/jdc1177/slugs>; the fork is
//! stored today as `jadecastro/slugs` (same author). Read at commit `129d2014`:
//! `src/extensionNondeterministicMotion.hpp` (`XNonDeterministicMotion::init`,
//! `checkRealizability`, `addAutomaticallyGeneratedLivenessAssumption`) and `src/main.cpp`
//! (`--nonDeterministicMotion` is `XNonDeterministicMotion<GR1Context,false>`; adding
//! `--sysInitRoboticsSemantics` selects `<…,true>`, which throws "special robot init semantics
//! not yet supported"). The BDD loader is slugs' `BFBddManager::readBDDFromFile`
//! (`src/BFAbstractionLibrary/BFCuddManager.cpp`): `Dddmp_cuddBddLoad(mgr,
//! DDDMP_VAR_COMPOSEIDS, …, idMatcher, …)` with `idMatcher[k]` = the `k`-th BDD of a list, and
//! dddmp-2.0's `DddmpCuddDdArrayLoad` then maps file variable `.ids[i]` to
//! `idMatcher[.ids[i]]` (one root only: the first).
//!
//! 1. **Variables.** `[INPUT]` bits are inputs; `[MOTION STATE OUTPUT]` bits are the robot's
//!    configuration (our `y`), `[MOTION CONTROLLER OUTPUT]` bits its command (our `u`),
//!    `[OTHER OUTPUT]` bits plain outputs. There is no `[OUTPUT]` section (the fork rejects it
//!    as an unknown category). Each bit has a current and a next copy, as in slugs.
//! 2. **BDD variable ids.** The list handed to the loader is: the current state bits, then the
//!    next command bits, then the next state bits, **each block in reverse listing order**
//!    ("Invert all order to get the least significant bit first"). So with `n` state and `m`
//!    controller bits, BDD id `k < n` is state bit `n-1-k`, id `n+j` is command bit `m-1-j`
//!    (next copy), id `n+m+k` is state bit `n-1-k` (next copy). Files list bits least
//!    significant first (`xbit0 … xbit4`; the fork's unicycle example reads `xbit4 & ybit4` as
//!    "x > 3.4"), so id 0 is a most significant bit, as Pessoa and SCOTS write integers. (An
//!    older motion extension, `VerifiableRobotics/slugs` `main.cpp` at `0045b7b`, used
//!    declaration order without the reversal; the paper's fork reverses.)
//! 3. **One step** (`checkRealizability`): `∀x'. ρe → ∃u'. allowed(y,u') ∧ ∀y'. (δa(y,u',y') →
//!    ρs ∧ T)` with `allowed = ∃y'. δa`: exactly the three moves with availability of
//!    docs/SEMANTICS.md §2, which the engine's `CPre` implements.
//! 4. **Progress** (`addAutomaticallyGeneratedLivenessAssumption`, appended to the environment
//!    liveness): `GF(¬(∃y''. δa(y,u',y'') ∧ y'' ≠ y) ∨ y' ≠ y)`. On transitions that can happen
//!    (`u'` available) this is docs/SEMANTICS.md §5's `GF(δa(y,u') ⊆ {y} ∨ y' ≠ y)`:
//!    `progress: true`.
//! 5. **Initial positions** (non-robotics, the only rule the fork supports):
//!    `initEnv.Implies(winningPositions & initSys).ExistAbstract(PreMotionState)
//!    .ExistAbstract(PreControllerOutput).UnivAbstract(PreInput)`, i.e.
//!    `∀x. ∃y, u. (θe → θs ∧ Win)`. The implication inside the `∃` has vacuous witnesses:
//!    when `θe` fixes the start cell, any other cell satisfies it, so the fork calls every such
//!    specification realizable (`[OTHER OUTPUT]` bits are not quantified at all: when the
//!    formula depends on one, the result is not constant and the fork stops with an internal
//!    error). specmend uses [`InitRule::Slugs`] instead: every input valuation allowed by `θe`
//!    has a command, cell and other outputs allowed by `θe ∧ θs` that win; without vacuous
//!    witnesses this is the fork's formula.
//! 6. **Cells.** The fork has no notion of a free cell: every valuation of the state bits is a
//!    position, and one without an available command is a dead end. So `free_cells` is all
//!    `2^n` values.
//! 7. **Initial command.** The current command bits are state like any other; the formulas
//!    may constrain them (`[SYS_INIT]` may name them) and nothing else does: `no_command: None`.
//! 8. **Which bits each section may use** (the fork's `allowedTypes`), `'` = next copy:
//!
//!    | section | inputs | state | command | other outputs |
//!    |---|---|---|---|---|
//!    | `[ENV_INIT]` | `x` | `y` | — | `o` |
//!    | `[SYS_INIT]` | `x` | `y` | `u` | `o` |
//!    | `[ENV_TRANS]` | `x x'` | `y` (`y'`†) | `u` | `o` |
//!    | `[SYS_TRANS]`, `[SYS_LIVENESS]` | `x x'` | `y y'` | `u'` | `o o'` |
//!    | `[ENV_LIVENESS]` | `x x'` | `y y'` | `u u'` | `o` |
//!
//!    † The fork accepts `y'` in `[ENV_TRANS]`, but its fixpoint then leaves `y'` unquantified
//!    (`safetyEnv` sits outside `∀y'`), and the environment of docs/SEMANTICS.md §2 picks `x'`
//!    before the command and the cell exist; specmend refuses it.
//!
//! The corpus's `four_regions_with_coarse_abstraction/strategy.txt` and `counterstrategy.txt`
//! cannot confirm the bit order: they show a nondeterministic move (from `r1`, command `rc3`
//! reaches `r2` or `r3`), while the shipped `coarseTestAbstraction.bdd` is deterministic (each
//! cell and command has one successor, 24 moves on a 4×4 grid); no order of its three 4-id
//! blocks with any permutation of ids within them reproduces more than 2 of the 7 moves the
//! strategy shows, so they come from another abstraction. The corpus verdicts are the same
//! under the older declaration-order mapping.
//!
//! # The game
//!
//! `u` (owner [`Owner::Sys`], `2^m` values) and `y` ([`Owner::Abstraction`], `2^n` values)
//! replace the bits: value bit `i` is the `i`-th listed bit (first listed = least
//! significant), which is the BDD's ids read most significant first. A bit `b` in a formula
//! becomes `var ∈ {values with bit b set}`. Inputs and other outputs stay Boolean variables
//! as in the plain `.slugsin` import. A BDD whose ids reach past `2n+m` is an error (the fork
//! would read past its variable list); one over fewer variables leaves the missing bits
//! unconstrained, as the fork does, with a warning (the corpus's `three_regions` abstraction
//! has 12 variables for the spec's 14, so `xbit1'` and `xbit0'` are free).

use super::SlugsError;
use super::lines::Section;
use super::report::Fault;
use crate::ir::logic::{
    F, Formula, Game, InitRule, Motion, MoveTable, Owner, VarId, Variable, for_each_leaf,
};
use crate::slugs::dddmp::{self, DddmpBdd, EnumerateError, Span};
use std::collections::{BTreeMap, HashMap, HashSet};

/// Largest number of `(cell, command, successor)` triples expanded from the BDD.
pub const MAX_TRANSITIONS: usize = 20_000_000;
/// Most state bits (the cell domain `2^n` is listed explicitly as the free cells).
pub const MAX_STATE_BITS: usize = 24;
/// Most controller bits.
pub const MAX_COMMAND_BITS: usize = 24;

/// Why `[OUTPUT]` is refused in a motion file.
pub(super) const NO_OUTPUT_SECTION: &str = "`[OUTPUT]` is not a section of the paper's motion \
     format (its slugs fork rejects it): with an abstraction, outputs are declared in \
     [MOTION STATE OUTPUT], [MOTION CONTROLLER OUTPUT] and [OTHER OUTPUT]";

/// One of the fork's declaration sections.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum MotionSection {
    State,
    Controller,
    Other,
}

impl MotionSection {
    /// The section a trimmed header line opens, if it is one of the fork's (exact match).
    pub(super) fn from_header(text: &str) -> Option<Self> {
        match text {
            "[MOTION STATE OUTPUT]" => Some(Self::State),
            "[MOTION CONTROLLER OUTPUT]" => Some(Self::Controller),
            "[OTHER OUTPUT]" => Some(Self::Other),
            _ => None,
        }
    }

    pub(super) fn header(self) -> &'static str {
        match self {
            Self::State => "[MOTION STATE OUTPUT]",
            Self::Controller => "[MOTION CONTROLLER OUTPUT]",
            Self::Other => "[OTHER OUTPUT]",
        }
    }

    /// The owner the reader gives the section's Boolean variables (before [`parse`] replaces
    /// the motion bits by `u` and `y`).
    pub(super) fn owner(self) -> Owner {
        match self {
            Self::State => Owner::Abstraction,
            Self::Controller | Self::Other => Owner::Sys,
        }
    }
}

/// What a variable of a motion file is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Kind {
    Input,
    State,
    Controller,
    Other,
}

impl Kind {
    pub(super) fn describe(self) -> &'static str {
        match self {
            Kind::Input => "input",
            Kind::State => "motion state bit",
            Kind::Controller => "motion controller bit",
            Kind::Other => "other output",
        }
    }
}

/// Whether `section` may use the current (`primed == false`) or next copy of a `kind` bit:
/// the fork's `allowedTypes` (table in the module docs), with `y'` refused in `[ENV_TRANS]`.
pub(super) fn allows(section: Section, kind: Kind, primed: bool) -> bool {
    use Kind::{Controller, Input, Other, State};
    match section {
        Section::EnvInit => !primed && kind != Controller,
        Section::SysInit => !primed,
        Section::EnvTrans => match kind {
            Input => true,
            State | Controller | Other => !primed,
        },
        Section::SysTrans | Section::SysLiveness => kind != Controller || primed,
        Section::EnvLiveness => kind != Other || !primed,
        Section::Input | Section::Output => false,
    }
}

/// [`allows`] in words.
pub(super) fn allowed(section: Section) -> &'static str {
    match section {
        Section::EnvInit => "unprimed inputs, motion state bits and other outputs",
        Section::SysInit => {
            "unprimed inputs, motion state bits, motion controller bits and other outputs"
        }
        Section::EnvTrans => {
            "inputs (primed or not) and unprimed motion state bits, motion controller bits and \
             other outputs (the paper's fork also accepts primed motion state bits here, but \
             leaves them unquantified; in specmend's game the environment moves before the \
             robot's command and cell are chosen)"
        }
        Section::SysTrans | Section::SysLiveness => {
            "inputs, motion state bits and other outputs (primed or not) and primed motion \
             controller bits"
        }
        Section::EnvLiveness => {
            "inputs, motion state bits and motion controller bits (primed or not) and unprimed \
             other outputs"
        }
        Section::Input | Section::Output => "no formulas",
    }
}

/// The variables the motion sections declared (reader ids, in listing order) and where their
/// headers are.
#[derive(Default)]
pub(super) struct MotionDecls {
    state: Vec<VarId>,
    controller: Vec<VarId>,
    other: Vec<VarId>,
    /// Line of the first header of each section (state, controller, other).
    header_lines: [Option<usize>; 3],
}

impl MotionDecls {
    pub(super) fn saw_header(&mut self, section: MotionSection, line: usize) {
        let slot = &mut self.header_lines[section as usize];
        slot.get_or_insert(line);
    }

    pub(super) fn declare(&mut self, section: MotionSection, id: VarId) {
        match section {
            MotionSection::State => self.state.push(id),
            MotionSection::Controller => self.controller.push(id),
            MotionSection::Other => self.other.push(id),
        }
    }

    fn kind(&self, var: VarId) -> Kind {
        if self.state.contains(&var) {
            Kind::State
        } else if self.controller.contains(&var) {
            Kind::Controller
        } else if self.other.contains(&var) {
            Kind::Other
        } else {
            Kind::Input
        }
    }

    /// Checks a parsed formula line of `section` against the fork's variable rules; the fault
    /// points at the first offending token of `raw`.
    pub(super) fn check_line(
        &self,
        raw: &str,
        formula: &F,
        section: Section,
        variables: &[Variable],
    ) -> Result<(), Fault> {
        let mut bad: HashSet<(VarId, bool)> = HashSet::new();
        for_each_leaf(formula, |var, primed| {
            if !allows(section, self.kind(var), primed) {
                bad.insert((var, primed));
            }
        });
        if bad.is_empty() {
            return Ok(());
        }
        let names: HashMap<String, (VarId, bool)> = bad
            .iter()
            .map(|&(var, primed)| {
                let tick = if primed { "'" } else { "" };
                (format!("{}{tick}", variables[var].name), (var, primed))
            })
            .collect();
        let mut column = 0;
        let mut after_space = true;
        for (i, c) in raw.char_indices() {
            column += 1;
            let space = c.is_ascii_whitespace();
            if after_space && !space {
                let token = raw[i..]
                    .split(|c: char| c.is_ascii_whitespace())
                    .next()
                    .unwrap_or("");
                if let Some(&(var, _)) = names.get(token) {
                    return Err(Fault::new(
                        column,
                        super::scope::not_allowed(
                            self.kind(var).describe(),
                            token,
                            section.header(),
                            allowed(section),
                        ),
                    ));
                }
            }
            after_space = space;
        }
        // Every leaf comes from a token of the line, so the loop above returns.
        Err(Fault::new(
            1,
            "this formula uses a variable its section does not allow",
        ))
    }
}

/// Rebuilds a formula DAG with every `In` leaf replaced by `leaf(var, primed, values)`,
/// iteratively (formulas may be thousands deep) and keeping the sharing.
fn substitute(
    root: &F,
    memo: &mut HashMap<*const Formula, F>,
    leaf: &mut impl FnMut(VarId, bool, &[u32]) -> F,
) -> F {
    let mut stack: Vec<(F, bool)> = vec![(root.clone(), false)];
    while let Some((f, expanded)) = stack.pop() {
        let key = F::as_ptr(&f);
        if memo.contains_key(&key) {
            continue;
        }
        let children: Vec<F> = match &*f {
            Formula::Const(_) | Formula::In { .. } => vec![],
            Formula::Not(a) => vec![a.clone()],
            Formula::And(a, b) | Formula::Or(a, b) | Formula::Xor(a, b) | Formula::Iff(a, b) => {
                vec![a.clone(), b.clone()]
            }
        };
        if !expanded && !children.is_empty() {
            stack.push((f.clone(), true));
            stack.extend(children.into_iter().map(|c| (c, false)));
            continue;
        }
        let get = |x: &F| memo[&F::as_ptr(x)].clone();
        let new = match &*f {
            Formula::Const(v) => Formula::constant(*v),
            Formula::In {
                var,
                primed,
                values,
            } => leaf(*var, *primed, values),
            Formula::Not(a) => Formula::not(get(a)),
            Formula::And(a, b) => Formula::and(get(a), get(b)),
            Formula::Or(a, b) => Formula::or(get(a), get(b)),
            Formula::Xor(a, b) => Formula::xor(get(a), get(b)),
            Formula::Iff(a, b) => Formula::iff(get(a), get(b)),
        };
        memo.insert(key, new);
    }
    memo[&F::as_ptr(root)].clone()
}

/// Reads a motion `.slugsin` file and its abstraction (see the module docs); also returns
/// warnings about the pair (an abstraction over another number of variables than the spec's
/// bits, whose missing bits the fork, and specmend, leave unconstrained).
pub(super) fn parse(
    source: &str,
    path: &str,
    abstraction: &str,
    abstraction_path: &str,
) -> Result<(Game, Vec<String>), SlugsError> {
    let (plain, decls) = super::slugsin::parse_motion(source, path)?;
    let in_spec = |line: usize, message: String| dddmp::error_at(source, path, line, 1, &message);
    for (section, bits, most) in [
        (MotionSection::State, decls.state.len(), MAX_STATE_BITS),
        (
            MotionSection::Controller,
            decls.controller.len(),
            MAX_COMMAND_BITS,
        ),
    ] {
        let line = decls.header_lines[section as usize].unwrap_or(1);
        if bits == 0 {
            return Err(in_spec(
                line,
                format!(
                    "{} declares no bits; a file with an abstraction needs at least one motion \
                     state bit and one motion controller bit",
                    section.header()
                ),
            ));
        }
        if bits > most {
            return Err(in_spec(
                line,
                format!(
                    "{} declares {bits} bits; specmend lists the abstraction explicitly and takes \
                     at most {most}",
                    section.header()
                ),
            ));
        }
    }
    let n = decls.state.len();
    let m = decls.controller.len();
    let bdd = dddmp::parse(abstraction, abstraction_path)?;
    let in_bdd = |span: Span, message: String| {
        dddmp::error_at(
            abstraction,
            abstraction_path,
            span.line,
            span.column,
            &message,
        )
    };
    let expected = 2 * n + m;
    for (&id, &span) in bdd.ids.iter().zip(&bdd.id_spans) {
        if id >= expected {
            return Err(in_bdd(
                span,
                format!(
                    "the abstraction uses BDD variable {id}, but {path} declares {n} motion state \
                     and {m} motion controller bits, so the paper's code reads {expected} \
                     variables (ids 0..{expected}: current state, next command, next state)"
                ),
            ));
        }
    }
    let moves = transitions(&bdd, n, m).map_err(|e| {
        in_bdd(
            bdd.root_span,
            match e {
                EnumerateError::TooMany { count, .. } => format!(
                    "the abstraction has about {count:.3e} transitions (cell, command, successor), \
                     more than the {MAX_TRANSITIONS} specmend expands into an explicit table"
                ),
                EnumerateError::Unlisted { var } => format!(
                    "the abstraction depends on BDD variable {var}, outside ids 0..{expected}"
                ),
            },
        )
    })?;
    let mut warnings = Vec::new();
    if bdd.nvars != expected {
        let support: HashSet<usize> = bdd.ids.iter().copied().collect();
        let missing: Vec<String> = (0..expected)
            .filter(|id| !support.contains(id))
            .map(|id| bit_name(&plain.variables, &decls, n, m, id))
            .collect();
        warnings.push(format!(
            "warning: {abstraction_path}: the abstraction has {} BDD variables (`.nvars`), but \
             {path} declares {n} motion state and {m} motion controller bits, which make \
             {expected} (current state, next command, next state); the abstraction does not \
             constrain {}, as in the paper's code",
            bdd.nvars,
            if missing.is_empty() {
                "any further bit".to_string()
            } else {
                missing.join(", ")
            }
        ));
    }
    Ok((into_game(plain, &decls, n, m, moves), warnings))
}

/// The spec's name for BDD variable `id` (module docs, point 2).
fn bit_name(variables: &[Variable], decls: &MotionDecls, n: usize, m: usize, id: usize) -> String {
    let (list, index, tick) = if id < n {
        (&decls.state, n - 1 - id, "")
    } else if id < n + m {
        (&decls.controller, m - 1 - (id - n), "'")
    } else {
        (&decls.state, n - 1 - (id - n - m), "'")
    };
    format!("{}{tick}", variables[list[index]].name)
}

/// `δa` as an explicit table: `(cell, command, sorted successors)` per available pair, sorted.
fn transitions(
    bdd: &DddmpBdd,
    n: usize,
    m: usize,
) -> Result<Vec<(u32, u32, Vec<u32>)>, EnumerateError> {
    let vars: Vec<usize> = (0..2 * n + m).collect();
    let mut table: BTreeMap<(u32, u32), Vec<u32>> = BTreeMap::new();
    // BDD ids read most significant first within each block (module docs, point 2).
    let number = |bits: &[bool]| bits.iter().fold(0u32, |acc, &b| acc << 1 | u32::from(b));
    bdd.for_each_assignment(bdd.root(), &vars, MAX_TRANSITIONS, |row| {
        let cell = number(&row[..n]);
        let command = number(&row[n..n + m]);
        let next = number(&row[n + m..]);
        table.entry((cell, command)).or_default().push(next);
    })?;
    Ok(table
        .into_iter()
        .map(|((cell, command), mut next)| {
            next.sort_unstable();
            next.dedup();
            (cell, command, next)
        })
        .collect())
}

/// A name for a new variable that no declared one has.
fn fresh(base: &str, variables: &[Variable]) -> String {
    let mut name = base.to_string();
    while variables.iter().any(|v| v.name == name) {
        name.push('_');
    }
    name
}

/// Replaces the motion bits of `plain` by `u` and `y` and attaches the abstraction.
fn into_game(
    plain: Game,
    decls: &MotionDecls,
    n: usize,
    m: usize,
    moves: Vec<(u32, u32, Vec<u32>)>,
) -> Game {
    let mut variables = Vec::new();
    let mut new_id: Vec<Option<VarId>> = vec![None; plain.variables.len()];
    for (old, v) in plain.variables.iter().enumerate() {
        if matches!(decls.kind(old), Kind::Input | Kind::Other) {
            new_id[old] = Some(variables.len());
            variables.push(v.clone());
        }
    }
    let command = variables.len();
    variables.push(Variable {
        name: fresh("command", &plain.variables),
        owner: Owner::Sys,
        domain: 1 << m,
    });
    let cell = variables.len();
    variables.push(Variable {
        name: fresh("cell", &plain.variables),
        owner: Owner::Abstraction,
        domain: 1 << n,
    });
    let with_bit = |width: usize, bit: usize| -> Vec<u32> {
        (0..1u32 << width).filter(|v| v >> bit & 1 == 1).collect()
    };
    let mut leaves: HashMap<(VarId, bool, Vec<u32>), F> = HashMap::new();
    let mut leaf = |var: VarId, primed: bool, values: &[u32]| -> F {
        leaves
            .entry((var, primed, values.to_vec()))
            .or_insert_with(|| {
                let bit =
                    |target: VarId, set: Vec<u32>| match (values.contains(&0), values.contains(&1))
                    {
                        (false, true) => Formula::is_in(target, primed, set),
                        (true, false) => Formula::not(Formula::is_in(target, primed, set)),
                        (has_zero, _) => Formula::constant(has_zero),
                    };
                if let Some(i) = decls.state.iter().position(|&s| s == var) {
                    bit(cell, with_bit(n, i))
                } else if let Some(j) = decls.controller.iter().position(|&c| c == var) {
                    bit(command, with_bit(m, j))
                } else {
                    // Inputs and other outputs keep their Boolean leaf, renumbered.
                    Formula::is_in(new_id[var].unwrap_or(var), primed, values.to_vec())
                }
            })
            .clone()
    };
    let mut memo = HashMap::new();
    let mut convert = |list: &[F]| -> Vec<F> {
        list.iter()
            .map(|f| substitute(f, &mut memo, &mut leaf))
            .collect()
    };
    Game {
        env_init: convert(&plain.env_init),
        sys_init: convert(&plain.sys_init),
        env_safety: convert(&plain.env_safety),
        sys_safety: convert(&plain.sys_safety),
        env_liveness: convert(&plain.env_liveness),
        sys_liveness: convert(&plain.sys_liveness),
        variables,
        motion: Some(Motion {
            command,
            no_command: None,
            cell,
            free_cells: (0..1u32 << n).collect(),
            moves: MoveTable::Explicit(moves),
            progress: true,
        }),
        init_rule: InitRule::Slugs,
        origins: plain.origins,
        labels: plain.labels,
    }
}
