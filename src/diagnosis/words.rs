//! A diagnosis in words, in the file's own names: its sections, lines and formulas as
//! written. Every sentence and label a user reads about a diagnosis is made here; the front
//! ends (`specmend why`, `revise`, the terminal UI's why view) only lay them out.

use super::{
    Blame, CoreLine, CoreRole, Diagnosis, Dropping, FalseAssumptions, FileVerdict,
    InputConstraints, LineRef, SysInit, Verdict,
};
use crate::ir::logic::Section;
use crate::load::Loaded;

/// The name of `section` in the file's format: `sys.safety` for a TOML task, the slugs
/// section (`SYS_TRANS`) for a slugs file.
pub fn section_name(loaded: &Loaded, section: Section) -> &'static str {
    let toml = loaded.task.is_some();
    match (section, toml) {
        (Section::EnvInit, true) => "env.init",
        (Section::SysInit, true) => "sys.init",
        (Section::EnvSafety, true) => "env.safety",
        (Section::SysSafety, true) => "sys.safety",
        (Section::EnvLiveness, true) => "env.liveness",
        (Section::SysLiveness, true) => "sys.liveness",
        (Section::EnvInit, false) => "ENV_INIT",
        (Section::SysInit, false) => "SYS_INIT",
        (Section::EnvSafety, false) => "ENV_TRANS",
        (Section::SysSafety, false) => "SYS_TRANS",
        (Section::EnvLiveness, false) => "ENV_LIVENESS",
        (Section::SysLiveness, false) => "SYS_LIVENESS",
    }
}

/// The verdict in a few words: "unrealizable; the robot is to blame".
pub fn headline(d: &Diagnosis) -> String {
    match (d.verdict, d.blame) {
        (Verdict::Realizable, _) => "realizable".to_string(),
        (Verdict::Vacuous, _) => "realizable, but only vacuously".to_string(),
        (Verdict::NoInitialPosition, _) => "no initial position".to_string(),
        (Verdict::Unrealizable, Some(b)) => format!("unrealizable; the {} is to blame", b.word()),
        (Verdict::Unrealizable, None) => "unrealizable".to_string(),
    }
}

/// The heading of a core's list: "core (1 line)", "core 2 of 3 (4 lines)".
pub fn core_title(number: usize, of: usize, lines: usize) -> String {
    let which = if of > 1 {
        format!("core {number} of {of}")
    } else {
        "core".to_string()
    };
    format!("{which} ({})", plural(lines, "line", "lines"))
}

/// The heading of the cooperative core's list: "lost even if the environment helps (2 lines)".
pub fn together_title(lines: usize) -> String {
    format!(
        "lost even if the environment helps ({})",
        plural(lines, "line", "lines")
    )
}

/// "1 line", "4 lines".
pub fn plural(n: usize, one: &str, many: &str) -> String {
    if n == 1 {
        format!("1 {one}")
    } else {
        format!("{n} {many}")
    }
}

/// A count of positions or valuations: an integer while exact, else in exponent form.
pub fn count(x: f64) -> String {
    if x.fract() == 0.0 && x.abs() < 1e15 {
        format!("{x:.0}")
    } else {
        format!("{x:.3e}")
    }
}

/// `` `F` (line 12) ``.
pub fn quoted(line: &CoreLine) -> String {
    format!("`{}` (line {})", line.formula, line.line)
}

/// The lines of `refs`: "line 12", "lines 3, 7 and 12" in a slugs file (a formula a line);
/// in a TOML task, where a list may hold several formulas on one line, each with its place:
/// "sys.safety #1 and #2 (line 3)".
pub fn line_refs(refs: &[LineRef]) -> String {
    let mut numbers: Vec<usize> = refs.iter().map(|r| r.line).collect();
    numbers.dedup();
    if !refs.iter().any(|r| r.section.contains('.')) {
        return line_numbers(&numbers);
    }
    let named: Vec<String> = numbers
        .iter()
        .map(|&n| {
            let here: Vec<String> = refs
                .iter()
                .filter(|r| r.line == n)
                .map(|r| format!("{} #{}", r.section, r.index + 1))
                .collect();
            format!("{} (line {n})", join(&here))
        })
        .collect();
    join(&named)
}

fn join(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// "line 12", "lines 3, 7 and 12".
pub fn line_numbers(lines: &[usize]) -> String {
    let numbers: Vec<String> = lines.iter().map(ToString::to_string).collect();
    match numbers.as_slice() {
        [] => String::new(),
        [one] => format!("line {one}"),
        [rest @ .., last] => format!("lines {} and {last}", rest.join(", ")),
    }
}

impl CoreLine {
    /// `line 12 (sys.safety #1): F`.
    pub fn summary(&self) -> String {
        format!("line {} ({}): {}", self.line, self.place(), self.formula)
    }

    /// `sys.safety #1`: the section and 1-based position.
    pub fn place(&self) -> String {
        format!("{} #{}", self.section, self.index + 1)
    }

    /// The line's role in its core, as a label: "conflict", "keeps assumptions", or empty.
    pub fn role_label(&self) -> &'static str {
        match self.role {
            Some(CoreRole::Conflict) => "conflict",
            Some(CoreRole::KeepsAssumptions) => "keeps assumptions",
            None => "",
        }
    }

    /// What the core becomes without the line, as a label.
    pub fn core_label(&self) -> &'static str {
        match self.dropping {
            Dropping::Realizable => "core → realizable",
            Dropping::Vacuous => "core → vacuous",
            Dropping::Conflicting => "core → still fails",
        }
    }

    /// What the file becomes with the line deleted, as a label, for a line of a diagnosis
    /// whose verdict is `failing`: "delete → fixes the task", "delete → vacuous: no fix",
    /// "delete → still unrealizable" (another conflict remains), "delete → still no start".
    pub fn file_label(&self, failing: Verdict) -> &'static str {
        let still = !self.another_conflict.is_empty();
        match (self.dropping_from_file, still) {
            _ if still && failing == Verdict::NoInitialPosition => "delete → still no start",
            (FileVerdict::Realizable, _) => "delete → fixes the task",
            (FileVerdict::Vacuous, _) => "delete → vacuous: no fix",
            (FileVerdict::Unrealizable, true) => "delete → still unrealizable",
            (FileVerdict::Unrealizable, false) => "delete → unrealizable",
        }
    }
}

fn list(lines: &[&CoreLine]) -> String {
    let quoted: Vec<String> = lines.iter().map(|l| quoted(l)).collect();
    match quoted.as_slice() {
        [] => String::new(),
        [one] => one.clone(),
        [rest @ .., last] => format!("{} and {last}", rest.join(", ")),
    }
}

/// "initial positions", or for slugs' rule "initial input valuations".
fn start_word(d: &Diagnosis) -> &'static str {
    match d.sys_init {
        SysInit::Robotics => "initial positions",
        SysInit::Slugs => "initial input valuations",
    }
}

/// "from 3 of 4 initial positions (in x1, x5, x9)".
fn starts(d: &Diagnosis, losing: f64) -> String {
    let cells = if d.starts.cells.is_empty() {
        String::new()
    } else {
        let shown: Vec<&str> = d.starts.cells.iter().take(8).map(String::as_str).collect();
        let more = if d.starts.cells.len() > shown.len() {
            ", …"
        } else {
            ""
        };
        format!(" (in {}{more})", shown.join(", "))
    };
    format!(
        "from {} of {} {}{cells}",
        count(losing),
        count(d.starts.total),
        start_word(d)
    )
}

/// What the conflict's lines are, by kind: "the robot cannot reach G again and again while
/// keeping S", or "the robot cannot keep S1 and S2 together".
fn cause(lines: &[&CoreLine]) -> String {
    let of = |sections: &[Section]| -> Vec<&CoreLine> {
        lines
            .iter()
            .copied()
            .filter(|l| sections.contains(&l.part.section))
            .collect()
    };
    let goals = of(&[Section::SysLiveness]);
    let rules = of(&[Section::SysInit, Section::SysSafety]);
    let keeping = match rules.len() {
        0 => String::new(),
        _ => list(&rules),
    };
    match (goals.is_empty(), rules.len()) {
        (true, 0) => "the robot loses with no guarantee at all".to_string(),
        (true, n) => {
            let together = if n == 1 { "" } else { " together" };
            format!("the robot cannot keep {keeping}{together}")
        }
        (false, n) => {
            let keeping = if n == 0 {
                String::new()
            } else {
                format!(" while keeping {keeping}")
            };
            format!(
                "the robot cannot reach {} again and again{keeping}",
                list(&goals)
            )
        }
    }
}

/// The diagnosis in sentences, most important first: what cannot hold whatever the robot
/// does, then the conflict, then who is to blame, then what deleting each line does.
pub(super) fn sentences(loaded: &Loaded, d: &Diagnosis) -> Vec<String> {
    let mut out = Vec::new();
    match d.verdict {
        Verdict::Realizable => out.push("The specification is realizable.".to_string()),
        Verdict::Vacuous => {
            out.push(
                "The specification is realizable, but only vacuously: the robot can make the \
                 environment break its assumptions instead of meeting its guarantees."
                    .to_string(),
            );
            out.extend(
                d.false_assumptions
                    .as_ref()
                    .map(|f| false_assumptions(d, f)),
            );
            let core: Vec<&CoreLine> = d.core.iter().collect();
            out.push(format!(
                "The robot can always make {} false; without any one of them the environment \
                 could keep the rest.",
                list(&core)
            ));
        }
        Verdict::NoInitialPosition => {
            out.push(if d.realizable {
                "No input valuation satisfies ENV_INIT: slugs calls such a file realizable, \
                 trivially (there is no play at all)."
                    .to_string()
            } else {
                "No position satisfies the init sections, so there is nothing to win from."
                    .to_string()
            });
            let core: Vec<&CoreLine> = d.core.iter().collect();
            out.push(format!(
                "These init lines contradict each other: {}.",
                list(&core)
            ));
        }
        Verdict::Unrealizable => unrealizable(loaded, d, &mut out),
    }
    if d.sys_init == SysInit::Robotics && loaded.task.is_none() {
        out.push(
            "SYS_INIT is read with --sys-init robotics (slugs' --sysInitRoboticsSemantics): \
             every start ENV_INIT and SYS_INIT allow must win."
                .to_string(),
        );
    }
    out
}

/// The sentences of an unrealizable task's diagnosis.
fn unrealizable(loaded: &Loaded, d: &Diagnosis, out: &mut Vec<String>) {
    out.extend(
        d.false_assumptions
            .as_ref()
            .map(|f| false_assumptions(d, f)),
    );
    if let Some(c) = &d.input_constraints {
        out.extend(input_constraints(d, c));
    }
    let robot = d.blame == Some(Blame::Robot);
    let conflict: Vec<&CoreLine> = if robot && !d.together_core.is_empty() {
        d.together_core.iter().collect()
    } else {
        d.core
            .iter()
            .filter(|l| l.role != Some(CoreRole::KeepsAssumptions))
            .collect()
    };
    let only_inputs = !conflict.is_empty() && conflict.iter().all(|l| l.constrains_inputs);
    if robot && d.together_core.is_empty() && d.false_assumptions.is_some() {
        out.push(
            "Even with no guarantee at all the robot and a helping environment lose from some \
             start: the assumptions above cannot hold there."
                .to_string(),
        );
    } else if !only_inputs {
        let how = match (robot, loaded.game.motion.is_some()) {
            (true, true) => ", with this robot's dynamics, even when the environment helps",
            (true, false) => ", even when the environment helps",
            (false, _) => " when the environment works against it",
        };
        let empty = conflict.is_empty() && loaded.game.motion.is_some();
        out.push(if empty {
            "The conflict: the robot loses with no guarantee at all, from these starts it can \
             be driven where no command is available."
                .to_string()
        } else {
            format!("The conflict: {}{how}.", cause(&conflict))
        });
    }
    let keeps: Vec<&CoreLine> = d
        .core
        .iter()
        .filter(|l| l.role == Some(CoreRole::KeepsAssumptions))
        .collect();
    if !keeps.is_empty() {
        let (are, them) = if keeps.len() == 1 {
            ("is", "it")
        } else {
            ("are", "them")
        };
        let broken: Vec<&CoreLine> = d.breakable_assumptions.iter().collect();
        let what = if broken.is_empty() {
            "its assumptions".to_string()
        } else {
            list(&broken)
        };
        out.push(format!(
            "{} {are} in the core only because without {them} the robot could make the \
             environment break {what}.",
            capitalised(&list(&keeps))
        ));
    }
    match d.blame {
        Some(Blame::Robot) => out.push(format!(
            "Even if the environment helps, the robot cannot win {}: no assumption about the \
             environment can make this task realizable without making it vacuous; a guarantee \
             of the core below must change.",
            starts(d, d.starts.losing_together)
        )),
        _ => out.push(format!(
            "The environment is to blame: if it cooperated the robot could meet every \
             guarantee from every start, but it can defeat the robot {}. Only assumptions \
             about the environment can fix this without changing what the robot promises.",
            starts(d, d.starts.losing)
        )),
    }
}

/// "From 2 of 4 initial input valuations the environment cannot keep its assumptions even
/// if the robot helps: …".
fn false_assumptions(d: &Diagnosis, f: &FalseAssumptions) -> String {
    let lines: Vec<&CoreLine> = f.lines.iter().collect();
    let from = if f.starts >= d.starts.total && d.starts.total > 0.0 {
        format!(
            "From every one of the {} {}",
            count(f.starts),
            start_word(d)
        )
    } else {
        format!(
            "From {} of {} {}",
            count(f.starts),
            count(d.starts.total),
            start_word(d)
        )
    };
    let hold = if lines.len() == 1 {
        format!("{} cannot hold there", list(&lines))
    } else {
        format!("{} cannot all hold there", list(&lines))
    };
    format!(
        "{from} the environment cannot keep its assumptions, even if the robot helps: {hold}. \
         Fix this first: an assumption is wrong, or the init sections allow starts they should \
         not."
    )
}

/// What slugs' default rule makes of sys init lines that constrain the inputs.
fn input_constraints(d: &Diagnosis, c: &InputConstraints) -> Vec<String> {
    let mut out = Vec::new();
    if c.inputs_without_start > 0.0 {
        out.push(format!(
            "For {} of the {} input valuations ENV_INIT allows, no output valuation satisfies \
             SYS_INIT: under slugs' default rule (for every allowed input, some output SYS_INIT \
             allows must win) that alone makes the file unrealizable.",
            count(c.inputs_without_start),
            count(d.starts.total)
        ));
    }
    if !c.lines.is_empty() {
        let lines: Vec<&CoreLine> = c.lines.iter().collect();
        let verb = if lines.len() == 1 {
            "constrains"
        } else {
            "constrain"
        };
        out.push(format!(
            "{} {verb} the inputs, not only the robot's outputs. LTLMoP runs slugs with \
             --sysInitRoboticsSemantics, under which only the starts SYS_INIT allows count: \
             `--sys-init robotics` reads the file that way.",
            capitalised(&list(&lines))
        ));
    }
    out
}

/// What deleting each line of `d`'s core from the file gives, in sentences: the fixes
/// first, then the lines that leave the file failing, grouped by the other conflict each
/// leaves.
pub(super) fn deletions(d: &Diagnosis) -> Vec<String> {
    let core = &d.core;
    let mut groups: Vec<(FileVerdict, &[LineRef], Vec<LineRef>)> = Vec::new();
    for line in core {
        let key = (line.dropping_from_file, line.another_conflict.as_slice());
        let at = LineRef {
            line: line.line,
            section: line.section.clone(),
            index: line.index,
        };
        match groups.iter_mut().find(|g| (g.0, g.1) == key) {
            Some(group) => group.2.push(at),
            None => groups.push((key.0, key.1, vec![at])),
        }
    }
    for group in &mut groups {
        group.2.sort();
    }
    groups.sort_by_key(|g| g.0);
    groups
        .into_iter()
        .map(|(verdict, another, lines)| deletion(d.verdict, verdict, another, &lines))
        .collect()
}

/// One group of [`deletions`]: deleting any one of `lines` alone from a file diagnosed as
/// `failing` gives `verdict`, and keeps the failing set `another`.
fn deletion(
    failing: Verdict,
    verdict: FileVerdict,
    another: &[LineRef],
    lines: &[LineRef],
) -> String {
    let which = if lines.len() == 1 {
        format!("Deleting {} alone", line_refs(lines))
    } else {
        format!("Deleting any one of {} alone", line_refs(lines))
    };
    let remains = line_refs(another);
    if failing == Verdict::NoInitialPosition && !another.is_empty() {
        return format!(
            "{which} still leaves no initial position: {remains} contradict each other too."
        );
    }
    match verdict {
        FileVerdict::Realizable => {
            format!("{which} fixes the task: it is realizable and not vacuous.")
        }
        FileVerdict::Vacuous => format!(
            "{which} leaves the task realizable only vacuously (the robot could then make the \
             environment break its assumptions): no fix."
        ),
        FileVerdict::Unrealizable if !another.is_empty() => {
            format!("{which} leaves the task unrealizable: another conflict remains ({remains}).")
        }
        FileVerdict::Unrealizable => format!("{which} makes the task unrealizable."),
    }
}

fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}
