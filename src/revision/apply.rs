//! Accepted revisions written into the spec text with toml_edit, keeping the user's comments
//! and layout (docs/FORMAT.md "Revisions written back").

use crate::revision::Revision;
use toml_edit::{Array, DocumentMut, Item, Table, Value};

/// Why revisions could not be written into a spec text.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ApplyError {
    #[error("the spec is not valid TOML: {0}")]
    Toml(String),
    #[error("`[{table}] {key}` is neither a string nor an array of strings")]
    NotAList { table: String, key: String },
}

/// What `specmend check` answers on a revised text, for its header comment.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    Realizable,
    Vacuous,
    Unrealizable,
}

impl Verdict {
    pub fn of(realizable: bool, vacuous: bool) -> Verdict {
        match (realizable, vacuous) {
            (true, false) => Verdict::Realizable,
            (true, true) => Verdict::Vacuous,
            (false, _) => Verdict::Unrealizable,
        }
    }

    /// The words of a `# specmend check:` comment (as `tests/specs.rs` reads them).
    fn words(self) -> &'static str {
        match self {
            Verdict::Realizable => "realizable",
            Verdict::Vacuous => "realizable, vacuous",
            Verdict::Unrealizable => "unrealizable",
        }
    }
}

/// The spec text with each revision appended to its section (`[env] safety`, `[sys] safety`,
/// `[env] liveness`), each on its own line with its comment above it. A single-string formula
/// key becomes an array; a missing table or key is created. The header's
/// `# specmend check: …` verdict comment, which the revisions make stale, is dropped
/// ([`with_verdict`] writes the new verdict instead, when it is known).
///
/// # Errors
/// Text that is not TOML, or a formula key of another type.
pub fn with_revisions(source: &str, revisions: &[Revision]) -> Result<String, ApplyError> {
    with_verdict(source, revisions, None)
}

/// [`with_revisions`], with the header's `# specmend check: …` comment (with the lines that
/// continue its parenthesis) replaced by `verdict`, or dropped when it is `None`. Without
/// revisions the text is returned as it is. Only the header is looked at: the comment lines
/// (and blank lines) before the first line of TOML.
///
/// # Errors
/// As [`with_revisions`].
pub fn with_verdict(
    source: &str,
    revisions: &[Revision],
    verdict: Option<Verdict>,
) -> Result<String, ApplyError> {
    if revisions.is_empty() {
        return Ok(source.to_string());
    }
    let text = appended(source, revisions)?;
    Ok(replace_verdict(&text, verdict))
}

/// The header's verdict comment of `text` replaced by `verdict` (dropped for `None`): the
/// `# specmend check: …` line among the comment lines before the first line of the spec,
/// with the lines that continue its parenthesis. A text without one is returned as it is.
pub fn replace_verdict(text: &str, verdict: Option<Verdict>) -> String {
    let lines: Vec<&str> = text.split('\n').collect();
    let header = lines
        .iter()
        .take_while(|l| {
            let t = l.trim();
            t.is_empty() || t.starts_with('#')
        })
        .count();
    let is_verdict = |l: &str| {
        l.trim()
            .trim_start_matches('#')
            .trim_start()
            .starts_with("specmend check:")
    };
    let Some(at) = lines[..header].iter().position(|l| is_verdict(l)) else {
        return text.to_string();
    };
    // A verdict whose parenthesis goes on over the next comment lines ends where it closes.
    let mut end = at + 1;
    let mut open = depth(lines[at]);
    while open > 0 && end < header && lines[end].trim().starts_with('#') {
        open += depth(lines[end]);
        end += 1;
    }
    let mut out: Vec<String> = lines[..at].iter().map(ToString::to_string).collect();
    if let Some(v) = verdict {
        out.push(format!(
            "# specmend check: {} (with the revisions specmend added below)",
            v.words()
        ));
    }
    out.extend(lines[end..].iter().map(ToString::to_string));
    out.join("\n")
}

/// Opened minus closed parentheses on a line.
fn depth(line: &str) -> i64 {
    line.chars()
        .map(|c| match c {
            '(' => 1,
            ')' => -1,
            _ => 0,
        })
        .sum()
}

/// The spec text with the revisions appended (see [`with_revisions`]).
fn appended(source: &str, revisions: &[Revision]) -> Result<String, ApplyError> {
    let mut doc: DocumentMut = source
        .parse()
        .map_err(|e: toml_edit::TomlError| ApplyError::Toml(e.to_string()))?;
    for revision in revisions {
        let (table, key) = revision.kind.section();
        let section = doc
            .entry(table)
            .or_insert_with(|| Item::Table(Table::new()))
            .as_table_like_mut()
            .ok_or_else(|| ApplyError::NotAList {
                table: table.into(),
                key: key.into(),
            })?;
        let item = section
            .entry(key)
            .or_insert(Item::Value(Value::Array(Array::new())));
        let not_a_list = || ApplyError::NotAList {
            table: table.into(),
            key: key.into(),
        };
        let value = item.as_value_mut().ok_or_else(not_a_list)?;
        if let Value::String(s) = value {
            let mut array = Array::new();
            array.push(s.value().clone());
            *value = Value::Array(array);
        }
        let Value::Array(array) = value else {
            return Err(not_a_list());
        };
        let mut formula = Value::from(revision.formula.clone());
        let comment: String = revision
            .comment
            .lines()
            .map(|l| format!("\n  # {l}"))
            .collect::<String>();
        formula.decor_mut().set_prefix(format!("{comment}\n  "));
        array.push_formatted(formula);
        array.set_trailing("\n");
        array.set_trailing_comma(true);
    }
    Ok(doc.to_string())
}

/// The spec text without the written formulas `parts` (a weakening: the robot promises
/// less). A TOML task loses their entries in its lists (a single-string key becomes `[]`);
/// comments and layout elsewhere are kept. A slugs file loses their lines (left empty, so
/// the other lines keep their numbers).
///
/// # Errors
/// Text that is not TOML, or a formula key of another type.
pub fn without_formulas(
    source: &str,
    origins: &crate::ir::logic::Origins,
    parts: &[crate::ir::logic::Part],
    toml: bool,
) -> Result<String, ApplyError> {
    use crate::ir::logic::Section;
    if !toml {
        let lines: Vec<usize> = parts
            .iter()
            .filter_map(|p| origins.get(p).map(|o| o.line))
            .collect();
        return Ok(source
            .split('\n')
            .enumerate()
            .map(|(i, l)| if lines.contains(&(i + 1)) { "" } else { l })
            .collect::<Vec<_>>()
            .join("\n"));
    }
    let mut doc: DocumentMut = source
        .parse()
        .map_err(|e: toml_edit::TomlError| ApplyError::Toml(e.to_string()))?;
    for section in Section::ALL {
        let (table, key) = match section {
            Section::EnvInit => ("env", "init"),
            Section::SysInit => ("sys", "init"),
            Section::EnvSafety => ("env", "safety"),
            Section::SysSafety => ("sys", "safety"),
            Section::EnvLiveness => ("env", "liveness"),
            Section::SysLiveness => ("sys", "liveness"),
        };
        let mut indices: Vec<usize> = parts
            .iter()
            .filter(|p| p.section == section)
            .map(|p| p.index)
            .collect();
        if indices.is_empty() {
            continue;
        }
        indices.sort_unstable();
        let not_a_list = || ApplyError::NotAList {
            table: table.into(),
            key: key.into(),
        };
        let value = doc
            .get_mut(table)
            .and_then(|t| t.as_table_like_mut())
            .and_then(|t| t.get_mut(key))
            .and_then(Item::as_value_mut)
            .ok_or_else(not_a_list)?;
        match value {
            Value::String(_) => *value = Value::Array(Array::new()),
            Value::Array(array) => {
                for i in indices.into_iter().rev() {
                    if i < array.len() {
                        array.remove(i);
                    }
                }
            }
            _ => return Err(not_a_list()),
        }
    }
    Ok(doc.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::revision::RevisionKind;
    use std::path::Path;

    const EXAMPLE: &str = include_str!("../../specs/paper_example1.toml");

    fn rev(kind: RevisionKind, formula: &str) -> Revision {
        Revision::new(kind, formula, format!("because {formula}"))
    }

    #[test]
    fn revisions_land_in_their_sections_and_keep_the_users_text() {
        let out = with_revisions(
            EXAMPLE,
            &[
                rev(RevisionKind::EnvSafety, "x5 & S -> !sen'"),
                rev(RevisionKind::SysSafety, "sen' -> !(x5 & S)'"),
                rev(RevisionKind::EnvLiveness, "x7 & W & !sen'"),
            ],
        )
        .unwrap();
        // Every original line survives, comments included, but the stale verdict.
        for line in EXAMPLE.lines().filter(|l| l.starts_with('#')) {
            if line.starts_with("# specmend check:") {
                assert!(!out.contains(line), "kept the stale {line:?}");
            } else {
                assert!(out.contains(line), "lost {line:?}");
            }
        }
        assert!(out.contains("# because x5 & S -> !sen'"));
        let (task, _) = crate::spec::parse(&out, Path::new("revised.toml")).unwrap();
        assert_eq!(task.env.safety.len(), 2);
        assert_eq!(task.env.safety[1].text, "x5 & S -> !sen'");
        assert_eq!(task.sys.safety[1].text, "sen' -> !(x5 & S)'");
        assert_eq!(task.env.liveness[1].text, "x7 & W & !sen'");
    }

    #[test]
    fn the_header_verdict_is_brought_up_to_date_or_dropped() {
        let src = "# A task.\n# specmend check: unrealizable (the door can close when the robot,\n#   one cell away, cannot stop)\n# specmend revise --yes: one round\nname = \"t\"\n\n[workspace]\ncell = 1.0\nmap = [\"..\"]\n[robot]\nmodel = \"grid\"\n[env]\ninputs = [\"a\"]\n# specmend check: not the header\n";
        let revisions = [rev(RevisionKind::EnvSafety, "!a'")];
        let out = with_verdict(src, &revisions, Some(Verdict::Realizable)).unwrap();
        assert!(
            out.starts_with("# A task.\n# specmend check: realizable (with the revisions specmend added below)\n# specmend revise --yes: one round\nname"),
            "{out}"
        );
        assert!(!out.contains("cannot stop"), "{out}");
        assert!(out.contains("# specmend check: not the header"), "{out}");
        let out = with_verdict(src, &revisions, Some(Verdict::Vacuous)).unwrap();
        assert!(
            out.contains("# specmend check: realizable, vacuous (with"),
            "{out}"
        );
        let dropped = with_revisions(src, &revisions).unwrap();
        assert!(
            dropped.starts_with("# A task.\n# specmend revise --yes"),
            "{dropped}"
        );
        // Without revisions nothing changes, the verdict included.
        assert_eq!(
            with_verdict(src, &[], Some(Verdict::Realizable)).unwrap(),
            src
        );
    }

    #[test]
    fn missing_sections_are_created_and_strings_become_lists() {
        let src = "[workspace]\ncell = 1.0\nmap = [\"..\"]\n[robot]\nmodel = \"grid\"\n[env]\ninputs = [\"a\"]\nsafety = \"a'\"\n";
        let out = with_revisions(
            src,
            &[
                rev(RevisionKind::EnvSafety, "!a'"),
                rev(RevisionKind::SysSafety, "a' -> x1'"),
            ],
        )
        .unwrap();
        let (task, _) = crate::spec::parse(&out, Path::new("t.toml")).unwrap();
        assert_eq!(task.env.safety.len(), 2);
        assert_eq!(task.sys.safety.len(), 1);
    }
}
