//! Which theme the UI starts with, and remembering the user's `t` choice: `--theme` first,
//! then the choice remembered in the user's config directory, then the terminal's own
//! background when it says (`COLORFGBG`, set by rxvt, Konsole, iTerm2 and others), then the
//! dark default.

use super::{BUILT_IN, Theme};
use std::path::{Path, PathBuf};

/// Where the last `t` choice is kept: `$XDG_CONFIG_HOME/specmend/theme`, else
/// `$HOME/.config/specmend/theme`.
pub fn config_file() -> Option<PathBuf> {
    let base = std::env::var_os("XDG_CONFIG_HOME")
        .filter(|d| !d.is_empty())
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".config")))?;
    Some(base.join("specmend").join("theme"))
}

/// Whether the terminal's background is light, from `COLORFGBG` (`"fg;bg"` or
/// `"fg;default;bg"`, colours 0–15): 7 and 9–15 are light, 0–6 and 8 dark; anything else
/// says nothing.
pub fn background_is_light(colorfgbg: &str) -> Option<bool> {
    let bg: u8 = colorfgbg.rsplit(';').next()?.trim().parse().ok()?;
    match bg {
        7 | 9..=15 => Some(true),
        0..=6 | 8 => Some(false),
        _ => None,
    }
}

/// The theme to start with, and a note of where it came from when that is not obvious.
///
/// # Errors
/// A `--theme` that is neither a built-in name nor a good theme file: the UI does not start
/// on a theme the user did not ask for.
pub fn starting(
    flag: Option<&str>,
    remembered: Option<&str>,
    colorfgbg: Option<&str>,
) -> Result<(Theme, Option<String>), String> {
    if let Some(name) = flag {
        return Theme::named(name).map(|t| (t, None));
    }
    if let Some(name) = remembered {
        return Ok(match builtin(name) {
            Some(t) => (t, None),
            None => (
                Theme::default_theme(),
                Some(format!(
                    "the remembered theme `{name}` is not one of {}: using the default",
                    names()
                )),
            ),
        });
    }
    let light = colorfgbg.and_then(background_is_light) == Some(true);
    let theme = if light { builtin("light") } else { None };
    Ok(match theme {
        Some(t) => (
            t,
            Some("light theme: the terminal's background is light".into()),
        ),
        None => (Theme::default_theme(), None),
    })
}

/// The remembered choice in `file`, if there is one.
pub fn remembered(file: &Path) -> Option<String> {
    let text = crate::load::read_text(file).ok()?;
    let name = text.trim();
    (!name.is_empty() && name.len() < 256).then(|| name.to_string())
}

/// Remembers `name` in `file` (a built-in theme only: a theme file may move), by
/// [`crate::save`]: a crash leaves the old choice or the new.
///
/// # Errors
/// The directory cannot be made or the file written.
pub fn remember(file: &Path, name: &str) -> std::io::Result<()> {
    if !is_builtin(name) {
        return Ok(());
    }
    if let Some(dir) = file.parent() {
        std::fs::create_dir_all(dir)?;
    }
    crate::save::save(file, &format!("{name}\n"), crate::save::Expect::Anything)
        .map_err(|e| std::io::Error::other(e.to_string()))
}

fn is_builtin(name: &str) -> bool {
    BUILT_IN.iter().any(|(n, _)| *n == name)
}

fn builtin(name: &str) -> Option<Theme> {
    is_builtin(name).then(|| Theme::named(name).ok()).flatten()
}

fn names() -> String {
    BUILT_IN.map(|(n, _)| n).join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_terminals_background_picks_light_or_dark() {
        assert_eq!(background_is_light("0;15"), Some(true));
        assert_eq!(background_is_light("15;0"), Some(false));
        assert_eq!(background_is_light("0;default;7"), Some(true));
        assert_eq!(background_is_light("12;8"), Some(false));
        assert_eq!(background_is_light("default;default"), None);
        assert_eq!(background_is_light(""), None);
        let pick = |f: Option<&str>, r: Option<&str>, c: Option<&str>| {
            starting(f, r, c).map(|(t, _)| t.name)
        };
        assert_eq!(pick(None, None, Some("0;15")).unwrap(), "light");
        assert_eq!(pick(None, None, Some("15;0")).unwrap(), "dark");
        assert_eq!(pick(None, None, None).unwrap(), "dark");
        // A remembered choice beats the terminal; --theme beats both.
        assert_eq!(
            pick(None, Some("high-contrast"), Some("0;15")).unwrap(),
            "high-contrast"
        );
        assert_eq!(
            pick(Some("dark"), Some("light"), Some("0;15")).unwrap(),
            "dark"
        );
        // A bad --theme is an error, a bad remembered name a note.
        assert!(pick(Some("no-such-theme"), None, None).is_err());
        let (t, note) = starting(None, Some("nonsense"), None).unwrap();
        assert_eq!(t.name, "dark");
        assert!(note.unwrap().contains("nonsense"));
    }

    #[test]
    fn a_choice_is_remembered_across_runs() {
        let dir = std::env::temp_dir().join(format!("specmend-theme-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let file = dir.join("specmend").join("theme");
        assert_eq!(remembered(&file), None);
        remember(&file, "light").unwrap();
        assert_eq!(remembered(&file).as_deref(), Some("light"));
        remember(&file, "high-contrast").unwrap();
        assert_eq!(remembered(&file).as_deref(), Some("high-contrast"));
        // A theme file is not remembered; the last built-in choice stays.
        remember(&file, "/some/where/mine.toml").unwrap();
        assert_eq!(remembered(&file).as_deref(), Some("high-contrast"));
        let leftovers = std::fs::read_dir(file.parent().unwrap()).unwrap().count();
        assert_eq!(leftovers, 1, "no temporary file is left behind");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
