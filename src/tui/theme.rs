//! Themes: semantic roles (map, trace, highlights, revisions, chrome) mapped to styles, and
//! the glyphs of the map's highlights, read from `themes/*.toml`. The three shipped themes are
//! embedded; `--theme` also takes a path. A theme with an unknown key, role or colour is an
//! error naming it (never a silent fallback).

pub mod pick;

use ratatui::style::{Color, Modifier, Style};
use std::collections::BTreeMap;

/// The themes in `themes/`, embedded (the first is the default).
pub const BUILT_IN: [(&str, &str); 3] = [
    ("dark", include_str!("../../themes/dark.toml")),
    ("light", include_str!("../../themes/light.toml")),
    (
        "high-contrast",
        include_str!("../../themes/high-contrast.toml"),
    ),
];

/// A semantic role of the UI, styled by the theme (a misspelt role does not compile).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Role {
    Free,
    Obstacle,
    TraceOff,
    TraceOn,
    Robot,
    Deadlock,
    Committed,
    Cut,
    /// A square the why view's selected line mentions.
    Mentioned,
    Selected,
    Accepted,
    Title,
    Chrome,
    Error,
    Good,
    Bad,
}

impl Role {
    /// Every role, in the order theme files list them.
    pub const ALL: [Role; 16] = [
        Role::Free,
        Role::Obstacle,
        Role::TraceOff,
        Role::TraceOn,
        Role::Robot,
        Role::Deadlock,
        Role::Committed,
        Role::Cut,
        Role::Mentioned,
        Role::Selected,
        Role::Accepted,
        Role::Title,
        Role::Chrome,
        Role::Error,
        Role::Good,
        Role::Bad,
    ];

    /// The role's key in a theme file's `[roles]`.
    pub fn key(self) -> &'static str {
        match self {
            Role::Free => "free",
            Role::Obstacle => "obstacle",
            Role::TraceOff => "trace_off",
            Role::TraceOn => "trace_on",
            Role::Robot => "robot",
            Role::Deadlock => "deadlock",
            Role::Committed => "committed",
            Role::Cut => "cut",
            Role::Mentioned => "mentioned",
            Role::Selected => "selected",
            Role::Accepted => "accepted",
            Role::Title => "title",
            Role::Chrome => "chrome",
            Role::Error => "error",
            Role::Good => "good",
            Role::Bad => "bad",
        }
    }
}

/// A map highlight's glyph, set by the theme.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Glyph {
    Robot,
    /// A path step with every input off.
    TraceOff,
    /// A path step with an input on (a different glyph, so the path does not depend on
    /// colour alone).
    TraceOn,
    Deadlock,
    Committed,
    Cut,
    /// A square the why view's selected line mentions.
    Mentioned,
}

impl Glyph {
    /// Every glyph, in the order theme files list them.
    pub const ALL: [Glyph; 7] = [
        Glyph::Robot,
        Glyph::TraceOff,
        Glyph::TraceOn,
        Glyph::Deadlock,
        Glyph::Committed,
        Glyph::Cut,
        Glyph::Mentioned,
    ];

    /// The glyph's key in a theme file's `[glyphs]`.
    pub fn key(self) -> &'static str {
        match self {
            Glyph::Robot => "robot",
            Glyph::TraceOff => "trace_off",
            Glyph::TraceOn => "trace_on",
            Glyph::Deadlock => "deadlock",
            Glyph::Committed => "committed",
            Glyph::Cut => "cut",
            Glyph::Mentioned => "mentioned",
        }
    }
}

/// The key of the list of region colours in `[roles]`.
const REGIONS: &str = "regions";

/// A loaded theme.
#[derive(Clone, Debug, PartialEq)]
pub struct Theme {
    pub name: String,
    styles: BTreeMap<Role, Style>,
    /// One colour per region, cycled.
    pub regions: Vec<Color>,
    glyphs: BTreeMap<Glyph, char>,
}

impl Theme {
    /// The style of a role.
    pub fn style(&self, role: Role) -> Style {
        self.styles.get(&role).copied().unwrap_or_default()
    }

    /// The glyph of a map highlight.
    pub fn glyph(&self, what: Glyph) -> char {
        self.glyphs.get(&what).copied().unwrap_or('?')
    }

    /// The colour of region number `index`.
    pub fn region(&self, index: usize) -> Style {
        match self.regions.len() {
            0 => Style::default(),
            n => Style::default().fg(self.regions[index % n]),
        }
    }

    /// A built-in theme by name, or a theme file.
    ///
    /// # Errors
    /// An unknown name, an unreadable file or a bad theme.
    pub fn named(name: &str) -> Result<Theme, String> {
        if let Some((_, text)) = BUILT_IN.iter().find(|(n, _)| *n == name) {
            return parse(text, name);
        }
        match crate::load::read_text(std::path::Path::new(name)) {
            Ok(text) => parse(&text, name),
            Err(e) => Err(format!(
                "theme `{name}`: not one of {} and not a readable file ({e})",
                BUILT_IN.map(|(n, _)| n).join(", ")
            )),
        }
    }

    /// The default theme.
    pub fn default_theme() -> Theme {
        // The embedded themes are tested to parse.
        parse(BUILT_IN[0].1, BUILT_IN[0].0).unwrap_or_else(|_| Theme {
            name: "plain".into(),
            styles: BTreeMap::new(),
            regions: Vec::new(),
            glyphs: Glyph::ALL.iter().map(|&g| (g, '?')).collect(),
        })
    }
}

/// Parses a theme file; `origin` names it in errors.
///
/// # Errors
/// TOML syntax, unknown keys, roles or glyphs, missing ones, bad colours.
pub fn parse(text: &str, origin: &str) -> Result<Theme, String> {
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| format!("theme {origin}: {}", e.message()))?;
    let bad = |what: String| format!("theme {origin}: {what}");
    for key in table.keys() {
        if !["name", "roles", "glyphs"].contains(&key.as_str()) {
            return Err(bad(format!(
                "unknown key `{key}` (expected name, roles, glyphs)"
            )));
        }
    }
    let name = table
        .get("name")
        .and_then(toml::Value::as_str)
        .ok_or_else(|| bad("needs `name = \"...\"`".into()))?
        .to_string();
    let roles = table
        .get("roles")
        .and_then(toml::Value::as_table)
        .ok_or_else(|| bad("needs a [roles] table".into()))?;
    let mut styles = BTreeMap::new();
    let mut regions = Vec::new();
    for (key, value) in roles {
        if key == REGIONS {
            let not_a_list = || bad("`regions` must be a list of colours".into());
            let list = value.as_array().ok_or_else(not_a_list)?;
            for c in list {
                let c = c.as_str().ok_or_else(not_a_list)?;
                regions.push(color(c).map_err(&bad)?);
            }
            continue;
        }
        let Some(role) = Role::ALL.into_iter().find(|r| r.key() == key) else {
            let known: Vec<&str> = Role::ALL.iter().map(|r| r.key()).chain([REGIONS]).collect();
            return Err(bad(format!(
                "unknown role `{key}` (roles: {})",
                known.join(", ")
            )));
        };
        styles.insert(role, style(key, value).map_err(&bad)?);
    }
    for role in Role::ALL {
        if !styles.contains_key(&role) {
            return Err(bad(format!("role `{}` is missing", role.key())));
        }
    }
    if regions.is_empty() {
        return Err(bad("`regions` needs at least one colour".into()));
    }
    let glyph_table = table
        .get("glyphs")
        .and_then(toml::Value::as_table)
        .ok_or_else(|| bad("needs a [glyphs] table".into()))?;
    let mut glyphs = BTreeMap::new();
    for (what, value) in glyph_table {
        let Some(glyph) = Glyph::ALL.into_iter().find(|g| g.key() == what) else {
            let known: Vec<&str> = Glyph::ALL.iter().map(|g| g.key()).collect();
            return Err(bad(format!(
                "unknown glyph `{what}` (glyphs: {})",
                known.join(", ")
            )));
        };
        let text = value.as_str().unwrap_or_default();
        let mut chars = text.chars();
        match (chars.next(), chars.next()) {
            (Some(c), None) if !c.is_control() => {
                glyphs.insert(glyph, c);
            }
            _ => return Err(bad(format!("glyph `{what}` must be one character"))),
        }
    }
    for glyph in Glyph::ALL {
        if !glyphs.contains_key(&glyph) {
            return Err(bad(format!("glyph `{}` is missing", glyph.key())));
        }
    }
    let distinct: std::collections::BTreeSet<char> = glyphs.values().copied().collect();
    if distinct.len() != glyphs.len() {
        return Err(bad(
            "the glyphs must differ from each other (highlights must not depend on colour alone)"
                .into(),
        ));
    }
    Ok(Theme {
        name,
        styles,
        regions,
        glyphs,
    })
}

fn style(role: &str, value: &toml::Value) -> Result<Style, String> {
    let table = value
        .as_table()
        .ok_or_else(|| format!("role `{role}` must be a table like {{ fg = \"red\" }}"))?;
    let mut s = Style::default();
    for (key, v) in table {
        match key.as_str() {
            "fg" => s = s.fg(color(v.as_str().unwrap_or_default())?),
            "bg" => s = s.bg(color(v.as_str().unwrap_or_default())?),
            "bold" => {
                if v.as_bool() == Some(true) {
                    s = s.add_modifier(Modifier::BOLD);
                }
            }
            other => {
                return Err(format!(
                    "role `{role}`: unknown key `{other}` (expected fg, bg, bold)"
                ));
            }
        }
    }
    Ok(s)
}

fn color(name: &str) -> Result<Color, String> {
    let named = match name {
        "black" => Some(Color::Black),
        "red" => Some(Color::Red),
        "green" => Some(Color::Green),
        "yellow" => Some(Color::Yellow),
        "blue" => Some(Color::Blue),
        "magenta" => Some(Color::Magenta),
        "cyan" => Some(Color::Cyan),
        "gray" => Some(Color::Gray),
        "darkgray" => Some(Color::DarkGray),
        "lightred" => Some(Color::LightRed),
        "lightgreen" => Some(Color::LightGreen),
        "lightyellow" => Some(Color::LightYellow),
        "lightblue" => Some(Color::LightBlue),
        "lightmagenta" => Some(Color::LightMagenta),
        "lightcyan" => Some(Color::LightCyan),
        "white" => Some(Color::White),
        _ => None,
    };
    if let Some(c) = named {
        return Ok(c);
    }
    let hex = name.strip_prefix('#').filter(|h| h.len() == 6);
    let parsed = hex.and_then(|h| {
        let n = u32::from_str_radix(h, 16).ok()?;
        Some(Color::Rgb((n >> 16) as u8, (n >> 8) as u8, n as u8))
    });
    parsed.ok_or_else(|| format!("unknown colour `{name}` (a name like `red` or `#rrggbb`)"))
}
