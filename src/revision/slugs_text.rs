//! Revisions written into a slugs file, in the file's own syntax: each formula goes into its
//! section (`[ENV_LIVENESS]`, `[ENV_TRANS]`, `[SYS_TRANS]`; created at the end of the file if
//! missing), after the section's last line, with its comment above it as `#` lines (slugs
//! and its compiler skip a line that starts with `#`). Every other byte of the file is kept.
//!
//! `.slugsin` and slugs' `.txt` examples take prefix formulas (`| ! a b'`);
//! `.structuredslugs` takes infix ones (`!a | b'`), which slugs' compiler translates.

use super::apply::Verdict;
use super::{Revision, RevisionKind};
use std::path::Path;

/// How a slugs file writes its formulas.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Syntax {
    /// `.slugsin` and `.txt`: prefix (Polish) notation.
    Prefix,
    /// `.structuredslugs` (and the corpus's `.structureslugs`): infix, with integer
    /// comparisons.
    Infix,
    /// `.spectra`: infix with `next(x)` for a next value and `x = VALUE` for an enumeration
    /// or integer; a revision is an `asm`/`gar` line at the end of the file.
    Spectra,
}

impl Syntax {
    /// The syntax of a slugs file by its extension (the extensions `crate::slugs` reads), or
    /// `None` for any other file.
    pub fn of_path(path: &Path) -> Option<Syntax> {
        match path.extension()?.to_str()? {
            "structuredslugs" | "structureslugs" => Some(Syntax::Infix),
            "slugsin" | "txt" => Some(Syntax::Prefix),
            "spectra" => Some(Syntax::Spectra),
            _ => None,
        }
    }
}

/// The section header a revision of `kind` goes under.
pub fn header(kind: RevisionKind) -> &'static str {
    match kind {
        RevisionKind::EnvSafety => "[ENV_TRANS]",
        RevisionKind::SysSafety => "[SYS_TRANS]",
        RevisionKind::EnvLiveness => "[ENV_LIVENESS]",
    }
}

/// The Spectra constraint a revision of `kind` is written as.
fn spectra_keyword(kind: RevisionKind) -> &'static str {
    match kind {
        RevisionKind::EnvSafety => "asm G",
        RevisionKind::SysSafety => "gar G",
        RevisionKind::EnvLiveness => "asm GF",
    }
}

/// `source` with each revision written into its section (see the module docs), in order, and
/// the header's `# specmend check:` comment brought up to date with `verdict` (dropped when
/// `None`), as for a TOML task. A Spectra file gets each revision as an `asm`/`gar` line at
/// its end, under `//` comments. Without revisions the text is returned as it is.
pub fn with_revisions(
    source: &str,
    syntax: Syntax,
    revisions: &[Revision],
    verdict: Option<Verdict>,
) -> String {
    if revisions.is_empty() {
        return source.to_string();
    }
    if syntax == Syntax::Spectra {
        return with_spectra_revisions(source, revisions);
    }
    let newline = if source.contains("\r\n") {
        "\r\n"
    } else {
        "\n"
    };
    let mut lines: Vec<String> = split_lines(source);
    for revision in revisions {
        let mut block: Vec<String> = revision
            .comment
            .lines()
            .map(|l| format!("# {l}").trim_end().to_string())
            .collect();
        block.push(revision.formula.clone());
        let head = header(revision.kind);
        match insertion_point(&lines, head) {
            Some(at) => {
                lines.splice(at..at, block);
            }
            None => {
                // A missing section is opened at the end, after a blank line.
                if lines.last().is_some_and(|l| l.trim().is_empty()) {
                    lines.pop();
                }
                lines.push(String::new());
                lines.push(head.to_string());
                lines.extend(block);
                lines.push(String::new());
            }
        }
    }
    let text = lines.join(newline);
    super::apply::replace_verdict(&text, verdict)
}

/// A Spectra file with the revisions appended (see [`with_revisions`]).
fn with_spectra_revisions(source: &str, revisions: &[Revision]) -> String {
    let newline = if source.contains("\r\n") {
        "\r\n"
    } else {
        "\n"
    };
    let mut text = source.trim_end().to_string();
    text.push_str(newline);
    for revision in revisions {
        text.push_str(newline);
        for l in revision.comment.lines() {
            text.push_str(format!("// {l}").trim_end());
            text.push_str(newline);
        }
        text.push_str(&format!(
            "{} {};",
            spectra_keyword(revision.kind),
            revision.formula
        ));
        text.push_str(newline);
    }
    text
}

/// `source` with the formulas on `lines` (1-based) replaced by a comment saying they were
/// dropped (`note` of the formula), so every other line keeps its number. In a Spectra file
/// a constraint runs to its `;`, so every line up to the one that ends it is commented out
/// with `//`.
pub fn without_lines(
    source: &str,
    syntax: Syntax,
    dropped: &[usize],
    note: &dyn Fn(&str) -> String,
) -> String {
    let newline = if source.contains("\r\n") {
        "\r\n"
    } else {
        "\n"
    };
    let lines = split_lines(source);
    let mut out_of_use = vec![false; lines.len()];
    for &line in dropped {
        let first = line.saturating_sub(1);
        let mut last = first;
        if syntax == Syntax::Spectra {
            while last + 1 < lines.len() && !code_of(&lines[last]).contains(';') {
                last += 1;
            }
        }
        for flag in out_of_use.iter_mut().take(last + 1).skip(first) {
            *flag = true;
        }
    }
    let comment = if syntax == Syntax::Spectra { "//" } else { "#" };
    lines
        .into_iter()
        .enumerate()
        .map(|(i, l)| {
            if dropped.contains(&(i + 1)) {
                format!("{comment} {}", note(l.trim()))
            } else if out_of_use[i] {
                format!("{comment} {l}")
            } else {
                l
            }
        })
        .collect::<Vec<_>>()
        .join(newline)
}

/// A Spectra line without its `//` or `--` comment.
fn code_of(line: &str) -> &str {
    let cut = [line.find("//"), line.find("--")]
        .into_iter()
        .flatten()
        .min()
        .unwrap_or(line.len());
    &line[..cut]
}

/// The lines of `source` without their terminators (`\n` or `\r\n`); joined back with the
/// file's terminator they give `source` again.
fn split_lines(source: &str) -> Vec<String> {
    let newline = if source.contains("\r\n") {
        "\r\n"
    } else {
        "\n"
    };
    source.split(newline).map(ToString::to_string).collect()
}

/// Where a formula of section `head` goes: after the last formula of the last block under
/// that header (sections may repeat; slugs appends them), or right after the header when the
/// block has none (a comment or blank line before the next header stays with that header).
/// `None` when the file has no such section.
fn insertion_point(lines: &[String], head: &str) -> Option<usize> {
    let start = lines.iter().rposition(|l| l.trim() == head)?;
    let end = lines[start + 1..]
        .iter()
        .position(|l| l.trim_start().starts_with('['))
        .map_or(lines.len(), |k| start + 1 + k);
    let last = lines[start + 1..end]
        .iter()
        .rposition(|l| {
            let t = l.trim();
            !t.is_empty() && !t.starts_with('#')
        })
        .map_or(start, |k| start + 1 + k);
    Some(last + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn liveness(formula: &str, comment: &str) -> Revision {
        Revision::new(RevisionKind::EnvLiveness, formula, comment)
    }

    #[test]
    fn a_revision_goes_after_the_last_line_of_its_section() {
        let src = "[INPUT]\na\n\n[ENV_LIVENESS]\na'\n\n[SYS_LIVENESS]\n! a\n";
        let out = with_revisions(
            src,
            Syntax::Prefix,
            &[liveness("! a'", "Assume a is false.")],
            None,
        );
        assert_eq!(
            out,
            "[INPUT]\na\n\n[ENV_LIVENESS]\na'\n# Assume a is false.\n! a'\n\n[SYS_LIVENESS]\n! a\n"
        );
    }

    #[test]
    fn a_missing_section_is_opened_at_the_end() {
        let src = "[INPUT]\na\n[OUTPUT]\nb\n";
        let out = with_revisions(
            src,
            Syntax::Prefix,
            &[Revision::new(RevisionKind::EnvSafety, "!a'", "Two\nlines.")],
            None,
        );
        assert_eq!(
            out,
            "[INPUT]\na\n[OUTPUT]\nb\n\n[ENV_TRANS]\n# Two\n# lines.\n!a'\n"
        );
        // Without a final newline, and with Windows line ends, the rest is kept as it is.
        let out = with_revisions("[INPUT]\r\na", Syntax::Prefix, &[liveness("a'", "c")], None);
        assert_eq!(out, "[INPUT]\r\na\r\n\r\n[ENV_LIVENESS]\r\n# c\r\na'\r\n");
    }

    #[test]
    fn an_empty_section_gets_the_formula_under_its_header_and_repeats_take_the_last() {
        let src = "[ENV_LIVENESS]\n\n[INPUT]\na\n[ENV_LIVENESS]\n[SYS_TRANS]\n1\n";
        let out = with_revisions(src, Syntax::Prefix, &[liveness("a'", "c")], None);
        assert_eq!(
            out,
            "[ENV_LIVENESS]\n\n[INPUT]\na\n[ENV_LIVENESS]\n# c\na'\n[SYS_TRANS]\n1\n"
        );
    }

    #[test]
    fn dropped_lines_become_comments_and_keep_the_numbering() {
        let src = "[SYS_LIVENESS]\na\n! a\n";
        let out = without_lines(src, Syntax::Prefix, &[3], &|f| format!("dropped: {f}"));
        assert_eq!(out, "[SYS_LIVENESS]\na\n# dropped: ! a\n");
    }

    #[test]
    fn a_spectra_file_gets_asm_lines_at_its_end_and_drops_whole_constraints() {
        let src = "module M\nenv boolean a;\ngar G a |\n  !a;\ngar GF a;\n";
        let out = with_revisions(
            src,
            Syntax::Spectra,
            &[
                Revision::new(RevisionKind::EnvSafety, "!next(a)", "Two\nlines."),
                liveness("a", "c"),
            ],
            None,
        );
        assert_eq!(
            out,
            "module M\nenv boolean a;\ngar G a |\n  !a;\ngar GF a;\n\n// Two\n// lines.\n\
             asm G !next(a);\n\n// c\nasm GF a;\n"
        );
        let out = without_lines(src, Syntax::Spectra, &[3], &|f| format!("dropped: {f}"));
        assert_eq!(
            out,
            "module M\nenv boolean a;\n// dropped: gar G a |\n//   !a;\ngar GF a;\n"
        );
    }

    #[test]
    fn the_syntax_follows_the_extension() {
        assert_eq!(
            Syntax::of_path(Path::new("a.slugsin")),
            Some(Syntax::Prefix)
        );
        assert_eq!(Syntax::of_path(Path::new("a.txt")), Some(Syntax::Prefix));
        assert_eq!(
            Syntax::of_path(Path::new("a.structuredslugs")),
            Some(Syntax::Infix)
        );
        assert_eq!(Syntax::of_path(Path::new("a.toml")), None);
    }
}
