//! The `--inputs` script: the environment's inputs sample by sample.
//!
//! ```text
//! # sample 0 is the initial position; `#` starts a comment
//! 0: alarm=0 door=1
//! alarm=1            # sample 1: names left out keep their value (door stays 1)
//! 5: alarm=0         # samples 2..4 hold the previous line's inputs
//! ```
//!
//! One line per sample: optional `K:` (the sample the line is for; without it, the sample
//! after the previous line's), then `name=value` pairs separated by blanks, with values `0`,
//! `1`, `true` or `false`. Names a line leaves out keep their previous value (false on the
//! first line). The first line is for sample 0; samples must increase; samples between two
//! lines, and every sample after the last line, hold the inputs of the line before. Blank
//! and comment-only lines are skipped. Every error names `path:line:column`.

/// A problem in a script, located (rendered as every reader's errors are).
pub type ScriptError = crate::diagnostic::SourceError;

/// One line of a script: the inputs from `sample` on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    pub sample: usize,
    /// 1-based line of the file.
    pub line: usize,
    /// The full valuation (carried over from the previous line), in `Task::inputs` order.
    pub values: Vec<bool>,
    /// The line's text, for messages.
    text: String,
}

/// A parsed script.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Script {
    pub path: String,
    /// Sorted by `sample`, strictly increasing, the first for sample 0.
    pub entries: Vec<Entry>,
}

impl Script {
    /// Reads a script for a task with inputs `names`.
    ///
    /// # Errors
    /// The first malformed line, unknown name, bad value, repeated name or out-of-order
    /// sample, located.
    pub fn parse(source: &str, path: &str, names: &[String]) -> Result<Script, ScriptError> {
        let mut entries: Vec<Entry> = Vec::new();
        let mut values = vec![false; names.len()];
        for (index, raw) in source.lines().enumerate() {
            let line = index + 1;
            let text = raw.trim_end_matches('\r');
            let fail = |column: usize, message: String| error_at(path, line, text, column, message);
            let body = text.split('#').next().unwrap_or("");
            if body.trim().is_empty() {
                continue;
            }
            let (sample, rest, rest_at) = match body.split_once(':') {
                Some((label, rest)) => {
                    let at = column_of(text, label.len() - label.trim_start().len());
                    let sample = label.trim().parse::<usize>().map_err(|_| {
                        fail(
                            at,
                            format!(
                                "expected a sample number before `:`, found `{}`",
                                label.trim()
                            ),
                        )
                    })?;
                    (sample, rest, label.len() + 1)
                }
                None => {
                    let next = match entries.last() {
                        None => 0,
                        Some(prev) => prev.sample.checked_add(1).ok_or_else(|| {
                            fail(
                                1,
                                format!(
                                    "no sample follows sample {} (line {}), the largest there is",
                                    prev.sample, prev.line
                                ),
                            )
                        })?,
                    };
                    (next, body, 0)
                }
            };
            match entries.last() {
                None if sample != 0 => {
                    return Err(fail(
                        1,
                        format!(
                            "the first line is for sample 0 (the initial inputs), but this one is \
                             for sample {sample}"
                        ),
                    ));
                }
                Some(prev) if sample <= prev.sample => {
                    return Err(fail(
                        1,
                        format!(
                            "sample {sample} comes after sample {} (line {}): samples must increase",
                            prev.sample, prev.line
                        ),
                    ));
                }
                _ => {}
            }
            assign(rest, names, &mut values)
                .map_err(|(offset, message)| fail(column_of(text, rest_at + offset), message))?;
            entries.push(Entry {
                sample,
                line,
                values: values.clone(),
                text: text.to_string(),
            });
        }
        if entries.is_empty() {
            return Err(error_at(
                path,
                1,
                source.lines().next().unwrap_or(""),
                1,
                "the script has no line: write at least the inputs of sample 0, e.g. `0: name=0`"
                    .to_string(),
            ));
        }
        Ok(Script {
            path: path.to_string(),
            entries,
        })
    }

    /// The line in force at sample `k` (the last one for a sample `≤ k`).
    pub fn at(&self, k: usize) -> &Entry {
        let i = self.entries.partition_point(|e| e.sample <= k);
        &self.entries[i.saturating_sub(1)]
    }

    /// An error located at the start of `entry`'s line.
    pub fn error(&self, entry: &Entry, message: String) -> ScriptError {
        error_at(&self.path, entry.line, &entry.text, 1, message)
    }
}

/// Applies the `name=value` pairs of `rest` to `values`; on error, the byte offset in `rest`
/// of the offending text and what is wrong.
fn assign(rest: &str, names: &[String], values: &mut [bool]) -> Result<(), (usize, String)> {
    let mut set_here: Vec<usize> = Vec::new();
    for (at, token) in tokens(rest) {
        let Some((name, value)) = token.split_once('=') else {
            return Err((at, format!("expected `name=value`, found `{token}`")));
        };
        let Some(i) = names.iter().position(|n| n == name) else {
            let known = if names.is_empty() {
                "the task has no inputs".to_string()
            } else {
                format!("the task's inputs are: {}", names.join(", "))
            };
            return Err((at, format!("unknown input `{name}`; {known}")));
        };
        if set_here.contains(&i) {
            return Err((at, format!("`{name}` is set twice on this line")));
        }
        set_here.push(i);
        values[i] = match value {
            "1" | "true" => true,
            "0" | "false" => false,
            _ => {
                return Err((
                    at + name.len() + 1,
                    format!("expected 0, 1, true or false for `{name}`, found `{value}`"),
                ));
            }
        };
    }
    Ok(())
}

/// Blank-separated tokens of `s` with their byte offsets.
fn tokens(s: &str) -> Vec<(usize, &str)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in s.char_indices() {
        if c.is_whitespace() {
            if let Some(at) = start.take() {
                out.push((at, &s[at..i]));
            }
        } else if start.is_none() {
            start = Some(i);
        }
    }
    if let Some(at) = start {
        out.push((at, &s[at..]));
    }
    out
}

/// The 1-based character column of byte `offset` in `text`.
fn column_of(text: &str, offset: usize) -> usize {
    let offset = offset.min(text.len());
    text.char_indices().take_while(|(i, _)| *i < offset).count() + 1
}

fn error_at(path: &str, line: usize, text: &str, column: usize, message: String) -> ScriptError {
    ScriptError::at(path, line, column, text, message)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Vec<String> {
        vec!["alarm".into(), "door".into()]
    }

    #[test]
    fn reads_labels_holds_and_carries() {
        let s = Script::parse(
            "# a comment\n0: alarm=0 door=1\nalarm=1   # one\n\n5: alarm=false\n",
            "s.txt",
            &names(),
        )
        .unwrap();
        assert_eq!(s.entries.len(), 3);
        assert_eq!(s.at(0).values, vec![false, true]);
        assert_eq!(s.at(1).values, vec![true, true]);
        assert_eq!(s.at(4).values, vec![true, true]);
        assert_eq!(s.at(5).values, vec![false, true]);
        assert_eq!(s.at(99).line, 5);
    }

    #[test]
    fn locates_errors() {
        let e = Script::parse("0: alarm=0\n1: alarm=2", "s.txt", &names()).unwrap_err();
        assert_eq!((e.line, e.column), (2, 10), "{}", e.rendered);
        let e = Script::parse("0: alrm=0", "s.txt", &names()).unwrap_err();
        assert_eq!((e.line, e.column), (1, 4));
        assert!(e.message.contains("alarm, door"), "{}", e.message);
        let e = Script::parse("alarm=1 alarm=0", "s.txt", &names()).unwrap_err();
        assert_eq!((e.line, e.column), (1, 9));
        let e = Script::parse("0: alarm\n", "s.txt", &names()).unwrap_err();
        assert_eq!((e.line, e.column), (1, 4));
        let e = Script::parse("  x2: alarm=1\n", "s.txt", &names()).unwrap_err();
        assert_eq!((e.line, e.column), (1, 3));
        let e = Script::parse("3: alarm=1\n", "s.txt", &names()).unwrap_err();
        assert_eq!(e.line, 1);
        let e = Script::parse("0: alarm=1\n4: door=1\n2: door=0", "s.txt", &names()).unwrap_err();
        assert_eq!(e.line, 3);
        assert!(
            e.rendered
                .starts_with("s.txt:3:1: error: sample 2 comes after sample 4")
        );
        assert!(Script::parse("# nothing\n", "s.txt", &names()).is_err());
    }
}
