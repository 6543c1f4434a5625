//! The names a formula may use (inputs, regions, commands, cells), checked for clashes where
//! they are declared and resolved to [`Symbol`]s.
//!
//! Reserved everywhere, whatever the model: `true`, `false`, the five command names
//! (`N S E W stay`) and every `x` followed by digits (cell names), so a name never changes
//! meaning when the map grows or a command is added.

use super::ast::{Command, Span, Symbol};
use super::report::{Diagnostic, clip};

/// At most this many names of one kind are listed in an "unknown name" note.
const MAX_LISTED: usize = 20;

pub(crate) struct Names {
    inputs: Vec<String>,
    regions: Vec<String>,
    /// The commands a formula may name (the grid's `commands`; none for continuous models).
    commands: Vec<Command>,
    cells: usize,
}

fn is_identifier(name: &str) -> bool {
    let mut bytes = name.bytes();
    matches!(bytes.next(), Some(b) if b.is_ascii_alphabetic() || b == b'_')
        && bytes.all(|b| b.is_ascii_alphanumeric() || b == b'_')
}

fn is_cell_pattern(name: &str) -> bool {
    name.strip_prefix('x')
        .is_some_and(|digits| !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()))
}

/// The 0-based cell a name `x1..xN` stands for.
pub(crate) fn cell_index(name: &str, cells: usize) -> Option<u32> {
    let digits = name.strip_prefix('x')?;
    if digits.starts_with('0') || digits.len() > 10 || !is_cell_pattern(name) {
        return None;
    }
    let k: usize = digits.parse().ok()?;
    if (1..=cells).contains(&k) {
        u32::try_from(k - 1).ok()
    } else {
        None
    }
}

fn command_named(name: &str) -> Option<Command> {
    Command::ALL.into_iter().find(|c| c.name() == name)
}

/// Why `name` cannot be declared as a `kind` ("input", "region"), if it cannot.
fn reserved(name: &str, kind: &str) -> Option<String> {
    let shown = clip(name);
    if !is_identifier(name) {
        return Some(format!(
            "{kind} name `{shown}` is not a name formulas can use ([A-Za-z_][A-Za-z0-9_]*)"
        ));
    }
    if name == "true" || name == "false" {
        return Some(format!(
            "{kind} cannot be called `{shown}`: it is a constant"
        ));
    }
    if command_named(name).is_some() {
        return Some(format!(
            "{kind} cannot be called `{shown}`: it is a command name"
        ));
    }
    if is_cell_pattern(name) {
        return Some(format!(
            "{kind} cannot be called `{shown}`: names x<number> are cell names"
        ));
    }
    None
}

impl Names {
    /// Checks the region names (with their key spans) and the input names (with their string
    /// spans) for clashes.
    pub fn declare(
        regions: &[(String, Span)],
        inputs: &[(String, Span)],
        commands: Vec<Command>,
        cells: usize,
    ) -> Result<Names, Diagnostic> {
        for (name, span) in regions {
            if let Some(why) = reserved(name, "a region") {
                return Err(Diagnostic::new(*span, why));
            }
        }
        for (i, (name, span)) in inputs.iter().enumerate() {
            if let Some(why) = reserved(name, "an input") {
                return Err(Diagnostic::new(*span, why));
            }
            if regions.iter().any(|(r, _)| r == name) {
                return Err(Diagnostic::new(
                    *span,
                    format!("input `{}` has the name of a region", clip(name)),
                )
                .note("a name must mean one thing; rename the input or the region"));
            }
            if inputs[..i].iter().any(|(other, _)| other == name) {
                return Err(Diagnostic::new(
                    *span,
                    format!("input `{}` is listed twice", clip(name)),
                ));
            }
        }
        Ok(Names {
            inputs: inputs.iter().map(|(n, _)| n.clone()).collect(),
            regions: regions.iter().map(|(n, _)| n.clone()).collect(),
            commands,
            cells,
        })
    }

    pub fn resolve(&self, name: &str, span: Span) -> Result<Symbol, Diagnostic> {
        if let Some(i) = self.inputs.iter().position(|n| n == name) {
            return Ok(Symbol::Input(i));
        }
        if let Some(i) = self.regions.iter().position(|n| n == name) {
            return Ok(Symbol::Region(i));
        }
        if let Some(c) = command_named(name) {
            if self.commands.contains(&c) {
                return Ok(Symbol::Command(c));
            }
            let why = if self.commands.is_empty() {
                "this robot model has no command names".to_string()
            } else {
                "it is not in [robot] commands".to_string()
            };
            return Err(Diagnostic::new(
                span,
                format!("command `{name}` cannot be used here: {why}"),
            )
            .note(self.known()));
        }
        if let Some(cell) = cell_index(name, self.cells) {
            return Ok(Symbol::Cell(cell));
        }
        let message = if is_cell_pattern(name) {
            format!(
                "no cell `{}`: the map has cells x1..x{}",
                clip(name),
                self.cells
            )
        } else {
            format!("unknown name `{}`", clip(name))
        };
        let d = Diagnostic::new(span, message);
        let d = match name {
            "G" | "F" | "X" | "GF" | "FG" | "always" | "eventually" | "next" => {
                d.note(crate::spec::formula::LTL_OPERATORS)
            }
            _ => d,
        };
        Err(d.note(self.known()))
    }

    /// "expected one of: inputs sen; regions r2, r1; commands N, S, E, W; cells x1..x16".
    fn known(&self) -> String {
        fn list<T: AsRef<str>>(kind: &str, names: &[T]) -> Option<String> {
            if names.is_empty() {
                return None;
            }
            let shown: Vec<_> = names
                .iter()
                .take(MAX_LISTED)
                .map(|n| clip(n.as_ref()))
                .collect();
            let more = names.len().saturating_sub(MAX_LISTED);
            let tail = if more > 0 {
                format!(" and {more} more")
            } else {
                String::new()
            };
            Some(format!("{kind} {}{tail}", shown.join(", ")))
        }
        let commands: Vec<&str> = self.commands.iter().map(|c| c.name()).collect();
        let groups: Vec<String> = [
            list("inputs", &self.inputs),
            list("regions", &self.regions),
            list("commands", &commands),
            (self.cells > 0).then(|| format!("cells x1..x{}", self.cells)),
        ]
        .into_iter()
        .flatten()
        .collect();
        if groups.is_empty() {
            "no names are declared".to_string()
        } else {
            format!("expected one of: {}", groups.join("; "))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells() {
        assert_eq!(cell_index("x1", 16), Some(0));
        assert_eq!(cell_index("x16", 16), Some(15));
        assert_eq!(cell_index("x17", 16), None);
        assert_eq!(cell_index("x0", 16), None);
        assert_eq!(cell_index("x01", 16), None);
        assert_eq!(cell_index("x99999999999999999999", 16), None);
        assert!(is_cell_pattern("x0") && !is_cell_pattern("x") && !is_cell_pattern("xa"));
    }
}
