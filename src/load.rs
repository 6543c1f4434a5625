//! A spec file, whatever its format, read into the game IR: TOML tasks through [`spec`] and
//! [`lower`] (a continuous model's abstraction is built here), slugs files through
//! [`slugs`].

use crate::ir::logic::{Game, InitRule, Origin, Origins, Part, Section};
use crate::ir::lower::{self, Layout};
use crate::slugs;
use crate::spec::{self, Task};
use std::path::Path;
use std::time::Instant;

/// A spec file turned into a game, whatever its format.
#[derive(Clone)]
pub struct Loaded {
    pub game: Game,
    pub warnings: Vec<String>,
    /// Present for TOML tasks.
    pub task: Option<(Task, Layout)>,
    /// Milliseconds spent computing a continuous model's abstraction.
    pub abstraction_ms: Option<f64>,
}

impl Loaded {
    /// The robot has continuous dynamics (its abstraction is too large to list states of).
    pub fn is_continuous(&self) -> bool {
        self.task.as_ref().is_some_and(|(_, layout)| {
            matches!(layout.geometry, crate::ir::lower::Geometry::Continuous(_))
        })
    }
}

/// How a slugs file's initial positions are quantified (`--sys-init`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SysInitRule {
    /// slugs' default: every input valuation `ENV_INIT` allows has an output valuation
    /// `SYS_INIT` allows that wins (`∀i. θe(i) → ∃o. θs(i,o) ∧ Win(i,o)`).
    Slugs,
    /// slugs' `--sysInitRoboticsSemantics`, as LTLMoP runs slugs: every position `ENV_INIT`
    /// and `SYS_INIT` allow wins (`∀i,o. θe ∧ θs → Win`), and there is one (without one,
    /// specmend says there is no initial position where slugs says realizable). What a TOML
    /// task's rule always is: its `sys.init` says where the robot starts.
    Robotics,
}

/// `loaded` with its initial positions quantified by `rule` (`None`: the format's own rule,
/// slugs' default for slugs files). A TOML task is always read by the robotics rule.
///
/// # Errors
/// `Some(SysInitRule::Slugs)` for a TOML task, located at the start of `path`.
pub fn with_sys_init(
    mut loaded: Loaded,
    rule: Option<SysInitRule>,
    path: &Path,
) -> Result<Loaded, crate::Error> {
    match (rule, loaded.task.is_some()) {
        (None, _) | (Some(SysInitRule::Robotics), true) => {}
        (Some(SysInitRule::Slugs), true) => {
            let message = "--sys-init slugs applies to slugs files: a TOML task's sys.init \
                           says where the robot starts, and every such start must win";
            return Err(crate::slugs::SlugsError::of_file(path, message).into());
        }
        (Some(SysInitRule::Slugs), false) => loaded.game.init_rule = InitRule::Slugs,
        (Some(SysInitRule::Robotics), false) => loaded.game.init_rule = InitRule::Robotics,
    }
    Ok(loaded)
}

/// Reads a spec file's text into a game; the format is chosen by `path`'s extension
/// (`.toml` tasks, `.structuredslugs`, `.slugsin`, slugs' `.txt` examples, `.spectra`).
///
/// # Errors
/// A located parse error, or a task the engine cannot take yet.
pub fn load(source: &str, path: &Path) -> Result<Loaded, crate::Error> {
    load_with_progress(source, path, &mut |_, _| true)
}

/// [`load`], reporting a continuous model's abstraction progress to `progress` (commands
/// done, commands), which cancels it by returning `false`.
///
/// # Errors
/// As [`load`], and cancellation.
pub fn load_with_progress(
    source: &str,
    path: &Path,
    progress: crate::abstraction::continuous::Progress<'_>,
) -> Result<Loaded, crate::Error> {
    if crate::spectra::is_spectra(path) {
        let game = crate::spectra::parse(source, path)?;
        return Ok(Loaded {
            game,
            warnings: Vec::new(),
            task: None,
            abstraction_ms: None,
        });
    }
    if let Some(dialect) = slugs::Dialect::from_path(path) {
        let game = slugs::parse(source, path, dialect)?;
        return Ok(Loaded {
            game,
            warnings: Vec::new(),
            task: None,
            abstraction_ms: None,
        });
    }
    let (task, warnings) = spec::parse(source, path)?;
    let started = Instant::now();
    let (mut game, layout) =
        lower::compile_with_progress(&task, progress).map_err(|source| crate::Error::Compile {
            path: path.display().to_string(),
            source,
        })?;
    game.origins = task_origins(&task, source);
    let abstraction_ms = matches!(layout.geometry, lower::Geometry::Continuous(_))
        .then(|| started.elapsed().as_secs_f64() * 1000.0);
    Ok(Loaded {
        game,
        warnings: warnings.into_iter().map(|w| w.message).collect(),
        task: Some((task, layout)),
        abstraction_ms,
    })
}

/// The line and text of each formula of a TOML task (its spans are byte offsets into
/// `source`).
fn task_origins(task: &Task, source: &str) -> Origins {
    let mut origins = Origins::new();
    // Byte offsets of the line starts: a formula's line is a binary search, not a count of
    // the newlines before it (quadratic: 10⁶ liveness entries ran for minutes).
    let line_starts: Vec<usize> = std::iter::once(0)
        .chain(source.match_indices('\n').map(|(i, _)| i + 1))
        .collect();
    let sections = [
        (Section::EnvInit, &task.env.init),
        (Section::SysInit, &task.sys.init),
        (Section::EnvSafety, &task.env.safety),
        (Section::SysSafety, &task.sys.safety),
        (Section::EnvLiveness, &task.env.liveness),
        (Section::SysLiveness, &task.sys.liveness),
    ];
    for (section, list) in sections {
        for (index, located) in list.iter().enumerate() {
            let start = located.span.start.min(source.len());
            let line = line_starts.partition_point(|&l| l <= start);
            let text = located.text.clone();
            origins.insert(Part { section, index }, Origin { line, text });
        }
    }
    origins
}

/// The largest file read as a task, a slugs file, an abstraction or a theme: far above any
/// real one (a 1000×1000 map is about 1 MB, the corpus's largest file 25 kB), far below what
/// would exhaust memory (`/dev/zero` given as a file).
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// Reads a file as text, naming it in the error, up to [`MAX_FILE_BYTES`].
///
/// # Errors
/// I/O errors, files that are not UTF-8, and files larger than [`MAX_FILE_BYTES`].
pub fn read(path: &Path) -> Result<String, crate::Error> {
    read_text(path).map_err(|source| crate::Error::Io {
        path: path.display().to_string(),
        source,
    })
}

/// [`read`] with the plain I/O error: "not UTF-8" and "too large" are errors of kind
/// `InvalidData`, a missing file `NotFound`.
///
/// # Errors
/// As [`read`].
pub fn read_text(path: &Path) -> std::io::Result<String> {
    use std::io::Read;
    let mut bytes = Vec::new();
    std::fs::File::open(path)?
        .take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "larger than {} MiB: not a task file (a task is text of a few kilobytes)",
                MAX_FILE_BYTES >> 20
            ),
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!(
                "not UTF-8 text (a byte that is not UTF-8 at offset {}): not a task file",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}
