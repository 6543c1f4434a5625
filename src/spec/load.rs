//! The whole spec file, checked in a fixed order: TOML syntax, top-level keys, `[workspace]`,
//! `[robot]`, `[env] inputs`, the names, then every formula with its section's rule.

use toml::de::DeTable;

use super::ast::{Command, Located, Robot, Section, Span, Symbol, Task};
use super::formula;
use super::names::Names;
use super::report::Diagnostic;
use super::sections::{self, Rule};
use super::{robot, value, workspace};

/// Where a user reads the whole format: a file of this project, so every copy has it.
pub(crate) const FORMAT_POINTER: &str =
    "the format is described in docs/FORMAT.md; `specmend new FILE` writes a commented example";

const TOP_KEYS: [&str; 5] = ["name", "workspace", "robot", "env", "sys"];
const ENV_KEYS: [&str; 4] = ["inputs", "init", "safety", "liveness"];
const SYS_KEYS: [&str; 3] = ["init", "safety", "liveness"];

/// The task and the warnings, not yet rendered.
pub(crate) fn task(source: &str) -> Result<(Task, Vec<Diagnostic>), Diagnostic> {
    let document = DeTable::parse(source).map_err(|e| {
        let range = e.span().unwrap_or(0..0);
        Diagnostic::new(value::span(range), e.message().trim().to_string())
    })?;
    let top = document.get_ref();
    value::check_keys(top, &TOP_KEYS, "at the top level")?;

    let name = match value::get(top, "name") {
        None => String::new(),
        Some(v) => value::string(source, v, "`name`")?.text.to_string(),
    };

    let start = Span::default();
    let (ws_table, ws_header) = section_table(top, "workspace")?.ok_or_else(|| {
        Diagnostic::new(start, "missing [workspace]").note(format!(
            "a spec needs [workspace] with `cell` and `map`; {FORMAT_POINTER}"
        ))
    })?;
    let (workspace, region_names) = workspace::read(source, ws_table, ws_header)?;
    let cells = workspace.rows * workspace.cols;

    let (robot_table, robot_header) = section_table(top, "robot")?.ok_or_else(|| {
        Diagnostic::new(start, "missing [robot]")
            .note("expected [robot] with model = \"grid\", \"unicycle\" or \"double-integrator\"")
            .note(FORMAT_POINTER)
    })?;
    let robot = robot::read(source, robot_table, robot_header, &workspace)?;
    let commands: Vec<Command> = match &robot {
        Robot::Grid(grid) => grid.commands.clone(),
        Robot::Continuous { .. } => Vec::new(),
    };

    let env_table = section_table(top, "env")?;
    let sys_table = section_table(top, "sys")?;
    let mut inputs = Vec::new();
    if let Some((env, _)) = env_table {
        value::check_keys(env, &ENV_KEYS, "in [env]")?;
        if let Some(v) = value::get(env, "inputs") {
            for input in value::strings(source, v, "`inputs` in [env]")? {
                inputs.push((input.text.to_string(), input.content()));
            }
        }
    }
    if let Some((sys, _)) = sys_table {
        value::check_keys(sys, &SYS_KEYS, "in [sys]")?;
    }
    let names = Names::declare(&region_names, &inputs, commands, cells)?;
    let inputs: Vec<String> = inputs.into_iter().map(|(n, _)| n).collect();
    let spell = |symbol: Symbol| match symbol {
        Symbol::Input(i) => inputs.get(i).cloned().unwrap_or_default(),
        Symbol::Region(i) => workspace
            .regions
            .get(i)
            .map(|r| r.name.clone())
            .unwrap_or_default(),
        Symbol::Command(c) => c.name().to_string(),
        Symbol::Cell(k) => format!("x{}", u64::from(k) + 1),
        Symbol::Near {
            region,
            millimetres,
        } => format!(
            "near({}, {})",
            workspace
                .regions
                .get(region)
                .map(|r| r.name.clone())
                .unwrap_or_default(),
            f64::from(millimetres) / 1000.0
        ),
    };

    let mut warnings = Vec::new();
    let mut reader = SectionReader {
        source,
        names: &names,
        spell: &spell,
        warnings: &mut warnings,
    };
    let env = reader.read(env_table.map(|(t, _)| t), "env")?;
    let sys = reader.read(sys_table.map(|(t, _)| t), "sys")?;

    Ok((
        Task {
            name,
            workspace,
            robot,
            inputs,
            env,
            sys,
        },
        warnings,
    ))
}

/// A top-level table and the span of its header, if present.
fn section_table<'a, 'i>(
    top: &'a DeTable<'i>,
    key: &str,
) -> Result<Option<(&'a DeTable<'i>, Span)>, Diagnostic> {
    match value::get(top, key) {
        None => Ok(None),
        Some(v) => Ok(Some((
            value::table(v, &format!("`{key}`"))?,
            value::span(v.span()),
        ))),
    }
}

struct SectionReader<'a> {
    source: &'a str,
    names: &'a Names,
    spell: &'a dyn Fn(Symbol) -> String,
    warnings: &'a mut Vec<Diagnostic>,
}

impl SectionReader<'_> {
    fn read(&mut self, table: Option<&DeTable<'_>>, player: &str) -> Result<Section, Diagnostic> {
        let Some(table) = table else {
            return Ok(Section::default());
        };
        let safety_rule = if player == "env" {
            Rule::EnvSafety
        } else {
            Rule::Free
        };
        Ok(Section {
            init: self.formulas(table, player, "init", Rule::Init)?,
            safety: self.formulas(table, player, "safety", safety_rule)?,
            liveness: self.formulas(table, player, "liveness", Rule::Free)?,
        })
    }

    fn formulas(
        &mut self,
        table: &DeTable<'_>,
        player: &str,
        key: &str,
        rule: Rule,
    ) -> Result<Vec<Located>, Diagnostic> {
        let Some(v) = value::get(table, key) else {
            return Ok(Vec::new());
        };
        let section = format!("{player} {key}");
        let resolve = |name: &str, span: Span| self.names.resolve(name, span);
        let mut out = Vec::new();
        let texts = value::string_or_strings(self.source, v, &format!("`{key}` in [{player}]"))?;
        if let Some(extra) = texts.get(super::limits::MAX_ENTRIES) {
            return Err(super::limits::too_many_entries(
                extra.content(),
                &format!("[{player}] {key}"),
                texts.len(),
            ));
        }
        for text in texts {
            let expr = formula::parse(text.text, &text.origin, &resolve)?;
            let located = Located {
                expr,
                text: text.text.to_string(),
                span: text.content(),
            };
            if let Some(warning) = sections::check(&section, rule, &located, self.spell)? {
                self.warnings.push(warning);
            }
            out.push(located);
        }
        Ok(out)
    }
}
