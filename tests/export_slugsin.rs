//! `specmend export --slugsin`: every game specmend reads, written as a plain `.slugsin`,
//! read back by specmend's own `.slugsin` reader (a different reader, with one Boolean per
//! bit), gives the same verdict and the same number of initial positions. The robot tasks
//! of `specs/` are played there as two slugs steps per task step (`plain.rs`), so this
//! checks the encoding of the three-move game as well as the bits.

#[allow(dead_code)]
mod external;

use specmend::check::{DEFAULT_NODE_BUDGET, check_game};
use specmend::slugs::export::slugsin;
use std::path::Path;
use std::process::Command;

/// Verdict and initial positions of `text` read as `name` (its extension picks the reader).
fn verdict_of(text: &str, name: &str) -> (bool, f64) {
    let loaded =
        specmend::load::load(text, Path::new(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let report = check_game(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
    (report.realizable, report.initial_positions)
}

/// The verdict of a file and of its export read back, which must agree; returns the first.
fn round_trip(text: &str, name: &str) -> (bool, f64) {
    let loaded =
        specmend::load::load(text, Path::new(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
    let exported = slugsin(&loaded.game).unwrap_or_else(|e| panic!("{name}: {e}"));
    let original = verdict_of(text, name);
    let back = verdict_of(&exported.text, "exported.slugsin");
    assert_eq!(
        original, back,
        "{name}: (realizable, initial positions) of the file {original:?}, of its export {back:?}"
    );
    original
}

/// The grid tasks of `specs/` (the continuous ones are exported the same way, but their
/// plain read-back takes minutes in a debug build; the note measures them with slugs).
#[test]
fn the_grid_tasks_of_specs_keep_their_verdicts_through_the_export() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs");
    let mut verdicts = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap().flatten() {
        let path = entry.path();
        let text = std::fs::read_to_string(&path).unwrap();
        if path.extension().is_none_or(|e| e != "toml") || !text.contains("model = \"grid\"") {
            continue;
        }
        let name = path.display().to_string();
        verdicts.push((name.clone(), round_trip(&text, &name).0));
    }
    // Both verdicts occur, so a export that made every game lose (or win) would fail.
    assert!(verdicts.len() >= 4, "{verdicts:?}");
    assert!(verdicts.iter().any(|(_, r)| *r), "{verdicts:?}");
    assert!(verdicts.iter().any(|(_, r)| !*r), "{verdicts:?}");
}

/// A door two cells long that the environment may close while the robot is in it: the robot
/// wins when the door stays open under it (it enters only when it sees the door open), and
/// loses when it may close at any step (it is sent back every time); both verdicts survive
/// the export.
#[test]
fn a_door_that_closes_under_the_robot_is_played_the_same() {
    for (door_rule, realizable) in [("door -> open'", true), ("true", false)] {
        let task = format!(
            "name = \"door\"\n\n[workspace]\ncell = 1.0\nmap = [\"LDDR\"]\n\
             regions = {{ left = \"L\", door = \"D\", right = \"R\" }}\n\n\
             [robot]\nmodel = \"grid\"\ncommands = [\"E\", \"W\", \"stay\"]\nslip = 0\n\n\
             [env]\ninputs = [\"open\"]\nsafety = [\"{door_rule}\"]\nliveness = [\"open\"]\n\n\
             [sys]\ninit = [\"left\"]\nsafety = [\"!open' -> !door'\"]\n\
             liveness = [\"right\", \"left\"]\n"
        );
        let (got, _) = round_trip(&task, "door.toml");
        assert_eq!(got, realizable, "door rule {door_rule}");
    }
}

/// Spectra's integers and enumerations of sizes that are not powers of two: the codes past
/// the domain are excluded by the owner's lines, so the counts agree.
#[test]
fn spectra_integers_and_enumerations_keep_their_verdicts() {
    for (top, realizable) in [(4, true), (3, false)] {
        let spectra = format!(
            "module Counter\n\
             env {{CALM, WINDY, STORM}} weather;\n\
             sys Int(0..4) c;\n\
             asm GF weather = CALM;\n\
             gar c = 0;\n\
             gar G (weather = CALM & c < {top}) -> next(c) = c + 1;\n\
             gar G !(weather = CALM & c < {top}) -> next(c) = c;\n\
             gar GF c = 4;\n"
        );
        let (got, _) = round_trip(&spectra, "counter.spectra");
        assert_eq!(got, realizable, "top {top}");
    }
}

/// The Spectra benchmarks (the smallest files), when the corpus is present.
#[test]
fn the_spectra_benchmarks_keep_their_verdicts_through_the_export() {
    let Some(mut files) = external::spectra_files() else {
        return;
    };
    // The 25 smallest (a debug build solves each game twice).
    files.sort_by_key(|f| {
        (
            std::fs::metadata(f).map_or(u64::MAX, |m| m.len()),
            f.clone(),
        )
    });
    let mut compared = 0;
    for file in &files {
        if compared == 25 {
            break;
        }
        let text = std::fs::read_to_string(file).unwrap();
        let Ok(loaded) = specmend::load::load(&text, file) else {
            continue;
        };
        let Ok(report) = check_game(&loaded.game, 200_000) else {
            continue;
        };
        let exported = slugsin(&loaded.game).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let back = specmend::load::load(&exported.text, Path::new("exported.slugsin")).unwrap();
        let again = check_game(&back.game, 2_000_000).unwrap();
        assert_eq!(
            (report.realizable, report.initial_positions),
            (again.realizable, again.initial_positions),
            "{}",
            file.display()
        );
        compared += 1;
    }
    eprintln!("{compared} Spectra files compared through the export");
    assert!(compared >= 20, "only {compared} files compared");
}

/// The command writes the file, says how to run slugs on it, and never overwrites unasked.
#[test]
fn the_command_writes_once_and_refuses_to_overwrite() {
    let dir = std::env::temp_dir().join(format!("specmend-export-slugsin-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("example1.slugsin");
    let _ = std::fs::remove_file(&out);
    let spec = Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/paper_example1.toml");
    let run = || {
        Command::new(env!("CARGO_BIN_EXE_specmend"))
            .args(["export", "--slugsin"])
            .arg(&out)
            .arg(&spec)
            .output()
            .unwrap()
    };
    let first = run();
    assert_eq!(first.status.code(), Some(0), "{first:?}");
    let said = String::from_utf8_lossy(&first.stdout);
    assert!(
        said.contains("slugs ") && said.contains("example1.slugsin"),
        "{said}"
    );
    let written = std::fs::read_to_string(&out).unwrap();
    assert!(written.contains("[INPUT]") && written.contains("robot_moves"));
    std::fs::write(&out, "mine").unwrap();
    let second = run();
    assert_eq!(second.status.code(), Some(2), "{second:?}");
    assert!(String::from_utf8_lossy(&second.stderr).contains("already exists"));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "mine");
}
