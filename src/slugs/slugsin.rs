//! The `.slugsin` reader: section headers, Boolean declarations and prefix formula lines,
//! checked as the slugs binary checks them (`GR1Context::init`).

use super::SlugsError;
use super::lines::{HEADERS, Properties, Section, numbered};
use super::prefix;
use super::report::{Fault, locate};
use super::scope::Scope;
use crate::logic::{Game, Owner};

/// Reads a whole `.slugsin` file; `path` is only used in messages.
pub(super) fn parse(source: &str, path: &str) -> Result<Game, SlugsError> {
    let mut scope = Scope::default();
    let mut properties = Properties::default();
    let mut section: Option<Section> = None;
    for (number, raw) in numbered(source) {
        let text = raw.trim_matches(|c: char| c.is_ascii_whitespace());
        if text.is_empty() || text.starts_with('#') {
            continue;
        }
        let column = raw.chars().take_while(char::is_ascii_whitespace).count() + 1;
        let fail = |fault: Fault| locate(path, number, raw, fault);
        if text.starts_with('[') {
            section = Some(Section::from_header(text).ok_or_else(|| {
                fail(Fault::new(
                    column,
                    format!("slugs does not know the section `{text}`; it knows {HEADERS}"),
                ))
            })?);
            continue;
        }
        match section {
            None => {
                return Err(fail(Fault::new(
                    column,
                    "this line comes before the first section header, so it belongs to no section",
                )));
            }
            Some(Section::Input) => {
                scope
                    .declare(text, Owner::Env)
                    .map_err(|m| fail(Fault::new(column, m)))?;
            }
            Some(Section::Output) => {
                scope
                    .declare(text, Owner::Sys)
                    .map_err(|m| fail(Fault::new(column, m)))?;
            }
            Some(s) => properties.push(s, prefix::parse(raw, &scope, s).map_err(fail)?),
        }
    }
    Ok(properties.into_game(scope.variables))
}
