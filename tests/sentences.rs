//! Every sentence a user reads is written in one place: the front ends lay out what the
//! library says instead of each saying it again (so no two front ends word one fact
//! differently). This reads every string literal
//! of `src/` (comments and test modules aside) and finds the runs of words between format
//! placeholders; a run of four words or more that appears in two places is a sentence written
//! twice, which drifts apart the first time one copy is mended and the other is not.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Shorter runs ("the robot at", "no inputs") are phrases, not sentences.
const WORDS: usize = 4;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a file without its comments and its `#[cfg(test)]` module.
fn code_lines(text: &str) -> Vec<(usize, String)> {
    let body = match text.find("#[cfg(test)]") {
        Some(at) => &text[..at],
        None => text,
    };
    body.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim_start().starts_with("//"))
        .map(|(k, l)| (k + 1, l.to_string()))
        .collect()
}

/// The string literals of a line of code (`"…"`, with escapes), joined when a literal goes on
/// over several lines with a trailing `\`.
fn literals(code: &[(usize, String)]) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut open: Option<(usize, String)> = None;
    for (line, text) in code {
        let mut chars = text.chars().peekable();
        while let Some(c) = chars.next() {
            match &mut open {
                Some((_, lit)) => match c {
                    '\\' => {
                        let next = chars.next();
                        if next.is_some_and(|n| n != '\n') {
                            lit.push(' ');
                        }
                    }
                    '"' => out.push(open.take().unwrap()),
                    _ => lit.push(c),
                },
                None => {
                    // A char literal such as '"' is not a string.
                    if c == '\'' && chars.peek() == Some(&'"') {
                        chars.next();
                        continue;
                    }
                    if c == '"' {
                        open = Some((*line, String::new()));
                    }
                }
            }
        }
        if let Some((_, lit)) = &mut open {
            lit.push(' ');
        }
    }
    out
}

/// The runs of words of a literal between its `{…}` placeholders, whitespace folded.
fn runs(literal: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut depth = 0;
    let mut run = String::new();
    for c in literal.chars() {
        match c {
            '{' => {
                depth += 1;
                out.push(std::mem::take(&mut run));
            }
            '}' => depth = 0_i32.max(depth - 1),
            _ if depth == 0 => run.push(c),
            _ => {}
        }
    }
    out.push(run);
    out.into_iter()
        .map(|r| r.split_whitespace().collect::<Vec<_>>().join(" "))
        .map(|r| r.trim_matches(|c: char| !c.is_alphanumeric()).to_string())
        .filter(|r| {
            let words = r
                .split(' ')
                .filter(|w| w.chars().filter(|c| c.is_alphabetic()).count() >= 2)
                .count();
            // Paths and code (`crate::…`, attributes) are not sentences.
            words >= WORDS && !r.contains("::")
        })
        .collect()
}

#[test]
fn each_user_facing_sentence_is_written_once() {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    files.sort();
    let mut seen: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let name = file
            .strip_prefix(env!("CARGO_MANIFEST_DIR"))
            .unwrap()
            .display()
            .to_string();
        for (line, literal) in literals(&code_lines(&text)) {
            for run in runs(&literal) {
                seen.entry(run).or_default().push(format!("{name}:{line}"));
            }
        }
    }
    assert!(seen.len() > 200, "only {} sentences found", seen.len());
    let twice: Vec<String> = seen
        .iter()
        .filter(|(_, places)| places.len() > 1)
        .map(|(run, places)| format!("{run:?} in {}", places.join(", ")))
        .collect();
    assert!(
        twice.is_empty(),
        "sentences written in more than one place:\n{}",
        twice.join("\n")
    );
}

#[test]
fn the_reader_finds_sentences_between_placeholders() {
    assert_eq!(
        runs("deadlock at step {last}: the environment sets {sets} and every command breaks"),
        ["and every command breaks"]
    );
    let code = vec![(
        1,
        r#"let s = format!("no such cell: {x} in the map here", '"');"#.to_string(),
    )];
    assert_eq!(
        literals(&code),
        [(1, "no such cell: {x} in the map here".to_string())]
    );
}
