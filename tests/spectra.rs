//! The `.spectra` reader: the same game written in Spectra and in slugs' structured language
//! (read by specmend's other, independent reader) gets the same verdict and the same
//! positions; bad input gets a located error; and over the Spectra benchmark folders of the
//! external corpus (`spectra/`, skipped plainly when absent), the files read and the
//! verdicts that agree with their folder (`realizable` / `unrealizable`, Spectra's own
//! answers) are counted and bounded.

// The Spectra folder is skipped when absent, on CI too (a run must be green with and without
// it); its sample in `tests/corpus-sample/spectra/` is checked always.
#[allow(dead_code)]
mod external;

use specmend::check::{DEFAULT_NODE_BUDGET, check_game};
use std::path::{Path, PathBuf};

/// Writes `text` as `name` in a fresh folder of this test.
fn write(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-spectra-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, text).unwrap();
    file
}

/// Verdict and number of positions of a file, read by its extension.
fn verdict(path: &Path) -> (bool, f64) {
    let text = std::fs::read_to_string(path).unwrap();
    let loaded =
        specmend::load::load(&text, path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let report = check_game(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
    (report.realizable, report.positions)
}

/// The verdict and positions of one game written as `NAME.spectra` and as
/// `NAME.structuredslugs`, which must be the same.
fn twins(name: &str, spectra: &str, slugs: &str) -> (bool, f64) {
    let a = verdict(&write(&format!("{name}.spectra"), spectra));
    let b = verdict(&write(&format!("{name}.structuredslugs"), slugs));
    assert_eq!(a, b, "{name}: spectra {a:?}, structuredslugs {b:?}");
    a
}

/// A counter the system keeps in step with an input the environment sets infinitely often,
/// as Spectra (an `Int` range, `next`, arithmetic, an enumeration, `PREV` and a pattern with
/// its own variable, used by an assumption) and as structuredslugs (integers, the past and
/// the pattern's variable as explicit outputs): both readers give the same verdict and the
/// same number of positions. Counting to 3 the goal `c = 3` is met; stopped at 2 it never
/// is, and both say unrealizable.
#[test]
fn a_spectra_game_and_its_structuredslugs_twin_agree() {
    for (top, realizable) in [(3, true), (2, false)] {
        let spectra = format!(
            "module Counter\n\
             env boolean tick;\n\
             sys Int(0..3) c;\n\
             sys {{IDLE, BUSY}} mode;\n\
             pattern often(p) {{ var boolean s; !s; G next(s) iff p; GF s; }}\n\
             guarantee c = 0;\n\
             guarantee G (tick & c < {top}) -> next(c) = c + 1;\n\
             guarantee G !(tick & c < {top}) -> next(c) = c;\n\
             guarantee G (mode = BUSY) <-> PREV(tick);\n\
             guarantee GF c = 3;\n\
             assumption often(tick);\n"
        );
        let slugs = format!(
            "[INPUT]\ntick\n\n[OUTPUT]\nc:0...3\nmode\nprev\ns\n\n\
             [SYS_INIT]\nc = 0\n!prev\n!s\n\n\
             [SYS_TRANS]\n(tick & c < {top}) -> c' = c + 1\n!(tick & c < {top}) -> c' = c\n\
             mode <-> prev\nprev' <-> tick\ns' <-> tick\n\n\
             [SYS_LIVENESS]\nc = 3\n\n[ENV_LIVENESS]\ns\n"
        );
        let (won, _) = twins(&format!("counter{top}"), &spectra, &slugs);
        assert_eq!(won, realizable, "top {top}");
    }
}

/// A Spectra `counter` is the monitor Spectra's translation makes of it: against a
/// structuredslugs twin that writes each step out by hand (the counter an output, every
/// allowed move listed), the same verdict and positions for each of `overflow: keep`,
/// `modulo` and the default `false`, with and without a `reset` the environment controls.
/// Stepping always (`G go`), only `modulo` visits both 0 and 3 forever; a free `reset`
/// keeps the counter from 3. (The range is a power of two: slugs counts the unused values
/// of a narrower one among its positions, Spectra does not.)
#[test]
fn a_spectra_counter_is_its_translation() {
    // (overflow clause, the twin's moves at 3 on an increment, reset?, realizable)
    let cases = [
        ("overflow: modulo;", "| (c = 3 & c' = 0)", false, true),
        ("overflow: keep;", "| (c = 3 & c' = 3)", false, false),
        ("", "", false, false),
        ("overflow: modulo;", "| (c = 3 & c' = 0)", true, false),
    ];
    for (i, (overflow, wrap, reset, realizable)) in cases.into_iter().enumerate() {
        let (reset_clause, reset_env, reset_trans) = if reset {
            ("reset: clear;", "env boolean clear;\n", "clear -> c' = 0\n")
        } else {
            ("", "", "")
        };
        let idle = if reset { "!tick & !clear" } else { "!tick" };
        let spectra = format!(
            "module Count\n\
             env boolean tick;\n{reset_env}\
             sys boolean go;\n\
             counter c(0..3) {{ c = 0; inc: go & tick; dec: !go & tick; {reset_clause} {overflow} }}\n\
             gar G go;\n\
             gar GF c = 0;\n\
             gar GF c = 3;\n\
             asm GF tick;\n"
        );
        let clear_input = if reset { "clear\n" } else { "" };
        let slugs = format!(
            "[INPUT]\ntick\n{clear_input}\n[OUTPUT]\ngo\nc:0...3\n\n\
             [SYS_INIT]\nc = 0\n\n\
             [SYS_TRANS]\n\
             (go & tick) -> ((c = 0 & c' = 1) | (c = 1 & c' = 2) | (c = 2 & c' = 3) {wrap})\n\
             (!go & tick) -> ((c = 1 & c' = 0) | (c = 2 & c' = 1) | (c = 3 & c' = 2))\n\
             {reset_trans}\
             {idle} -> c' = c\n\
             go\n\n\
             [SYS_LIVENESS]\nc = 0\nc = 3\n\n[ENV_LIVENESS]\ntick\n"
        );
        let (won, _) = twins(&format!("count{i}"), &spectra, &slugs);
        assert_eq!(won, realizable, "case {i}");
    }
}

/// Every past-time operator written is its own variable, however the file is reached: a
/// file of guarantees that each read `Y(…)` of a different value (as SYNTECH15's
/// `HumanoidLTL_556` does) gets one `past#` variable per operator, and the same game by two
/// spellings of its path. (Operators keyed by address shared variables between lines, and
/// which ones depended on the path: `HumanoidLTL_556` was unrealizable by one path and
/// realizable by another.)
#[test]
fn each_past_operator_is_its_own_variable() {
    let mut text = String::from(
        "module M\nenv boolean blocked;\nsys {FWD, BWD, LEFT, RIGHT} mode;\nsys {A, B, C} motor;\n",
    );
    let values = ["FWD", "BWD", "LEFT", "RIGHT"];
    let mut operators = 0;
    for (i, a) in values.iter().enumerate() {
        for b in &values[i + 1..] {
            text.push_str(&format!(
                "guarantee\n  G ((Y(mode = {a}) & mode = {b}) <-> (motor = A));\n\
                 guarantee\n  G (Y(Y(mode = {b})) -> !(mode = {a}));\n"
            ));
            operators += 3;
        }
    }
    text.push_str("guarantee\n  GF motor = B;\n");
    let first = write("past.spectra", &text);
    let dir = first.parent().unwrap();
    let second = dir
        .join(".")
        .join("..")
        .join(dir.file_name().unwrap())
        .join("past.spectra");
    let load = |path: &Path| specmend::load::load(&text, path).unwrap().game;
    let (a, b) = (load(&first), load(&second));
    let past = |g: &specmend::ir::logic::Game| -> Vec<String> {
        g.variables
            .iter()
            .filter(|v| v.name.starts_with("past#"))
            .map(|v| v.name.clone())
            .collect()
    };
    assert_eq!(past(&a).len(), operators, "{:?}", past(&a));
    assert_eq!(past(&a), past(&b));
    assert_eq!(format!("{:?}", a.sys_safety), format!("{:?}", b.sys_safety));
}

/// A parametric constraint (`gar G1{Int(0..2) i}: …`, as Spectra's `amba_parametric`
/// writes them, with its `forall j in Int(a..b) .`) is one copy per value: the same verdict and positions as the copies written
/// out by hand; and a core names the copies by their values (`G1{i=0}`), at the line.
#[test]
fn a_parametric_constraint_is_one_copy_per_value() {
    let head = "module P\nenv boolean[3] req;\nsys boolean[3] grant;\n";
    // `in Int(a..b)`, the quantifier as `amba_parametric` writes it: `!(grant[0] & grant[1])`.
    let exclusive = "gar excl: G forall j in Int(0..0) . !(grant[j] & grant[j + 1]);\n";
    for (env, realizable) in [("asm G !(req[0] & req[1]);\n", true), ("", false)] {
        let parametric =
            format!("{head}{env}gar G1{{Int(0..2) i}}: G req[i] -> next(grant[i]);\n{exclusive}");
        let copies: String = (0..3)
            .map(|i| format!("gar G1_{i}: G req[{i}] -> next(grant[{i}]);\n"))
            .collect();
        let by_hand = format!("{head}{env}{copies}{exclusive}");
        let a = verdict(&write("parametric.spectra", &parametric));
        let b = verdict(&write("by_hand.spectra", &by_hand));
        assert_eq!(a, b, "parametric {a:?}, by hand {b:?}");
        assert_eq!(a.0, realizable, "{parametric}");
        if !realizable {
            let path = write("parametric.spectra", &parametric);
            let loaded = specmend::load::load(&parametric, &path).unwrap();
            let game =
                specmend::game::SymbolicGame::new(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
            let d = specmend::diagnosis::diagnose(&loaded, &game, Default::default()).unwrap();
            let quoted: Vec<&str> = d.core.iter().map(|l| l.formula.as_str()).collect();
            assert!(
                quoted.iter().any(|q| q.starts_with("G1{i=0}: "))
                    && quoted.iter().any(|q| q.starts_with("G1{i=1}: "))
                    && !quoted.iter().any(|q| q.starts_with("G1{i=2}: ")),
                "{quoted:?}"
            );
            // Every copy at the parametric line itself (the fourth: no assumption here).
            assert!(
                d.core
                    .iter()
                    .filter(|l| l.formula.starts_with("G1{"))
                    .all(|l| l.line == 4),
                "{:?}",
                d.core
                    .iter()
                    .map(|l| (l.line, &l.formula))
                    .collect::<Vec<_>>()
            );
        }
    }
}

/// Errors name the file, line and column, in the file they are in (an imported one too),
/// and constructs beyond GR(1) are refused by name.
#[test]
fn bad_spectra_is_a_located_error() {
    let cases = [
        (
            "module M\nsys boolean a;\ngar G a &;\n",
            3,
            "expected an expression",
        ),
        (
            "module M\nsys Int(0..3) c;\ngar G c = RED;\n",
            3,
            "no variable, define or value",
        ),
        ("module M\nweight w: 1 TRUE;\n", 2, "beyond GR(1)"),
        (
            "module M\nenv boolean p;\ncounter c(0..3) {\n  inc: p;\n  inc: !p;\n}\n",
            5,
            "one `inc:` clause",
        ),
        (
            "import \"missing.spectra\"\nmodule M\nsys boolean a;\n",
            1,
            "cannot read",
        ),
    ];
    for (i, (text, line, words)) in cases.iter().enumerate() {
        let path = write(&format!("bad{i}.spectra"), text);
        let e = specmend::load::load(text, &path).err().expect("an error");
        let shown = e.to_string();
        assert!(
            shown.contains(&format!("bad{i}.spectra:{line}:")) && shown.contains(words),
            "case {i}: {shown}"
        );
    }
}

/// The sample of the Spectra benchmarks (`tests/corpus-sample/spectra/`), in every clone: each
/// file reads (two through the Dwyer pattern library they import) and gets the verdict its
/// folder names, Spectra's own.
#[test]
fn the_spectra_sample_agrees_with_its_folders() {
    let files = external::spectra_files_under(&external::sample("spectra"));
    assert_eq!(files.len(), 4, "{files:?}");
    for file in &files {
        let name = file.display().to_string();
        let want = !name.contains("unrealizable");
        assert!(want || name.contains("/unrealizable/"), "{name}");
        let (realizable, _) = verdict(file);
        assert_eq!(realizable, want, "{name}: Spectra says realizable={want}");
    }
}

/// Over the Spectra benchmarks (SYNTECH15, SYNTECH17, and the debugging benchmarks): every
/// file is read or refused with an error at a line and column, at least 95% are read, and of
/// the 60 smallest files read that have a verdict in their folder name (solving them all
/// takes a release build many minutes; `benches/spectra.sh` does), at least 95% agree with
/// it.
#[test]
fn the_spectra_benchmarks_are_read_and_agree_with_their_folders() {
    let Some(files) = external::spectra_files() else {
        return;
    };
    let mut read = Vec::new();
    let mut refused = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        match specmend::load::load(&text, file) {
            Ok(loaded) => read.push((text.len(), file.clone(), loaded)),
            Err(e) => {
                let message = e.to_string();
                // `FILE:LINE:COL: error: …`, in this file or one it imports.
                let located = message
                    .split(": error:")
                    .next()
                    .and_then(|place| place.rsplit(':').nth(1))
                    .is_some_and(|line| line.parse::<usize>().is_ok());
                assert!(located, "{}: not located: {message}", file.display());
                refused.push(message);
            }
        }
    }
    assert!(
        read.len() * 100 >= files.len() * 95,
        "{} of {} read; refused: {refused:#?}",
        read.len(),
        files.len()
    );
    read.sort_by(|a, b| (a.0, &a.1).cmp(&(b.0, &b.1)));
    let (mut agree, mut decided) = (0usize, 0usize);
    let mut disagreements = Vec::new();
    for (_, file, loaded) in &read {
        if decided == 60 {
            break;
        }
        let name = file.display().to_string();
        let want = if name.contains("unrealizable") {
            false
        } else if name.contains("realizable") {
            // SYNTECH15's top level names no verdict, so it is no referee (its 61 files are
            // all realizable for specmend and for slugs on the exports, the 8 `_fixed` ones
            // since past-time operators stopped sharing variables).
            true
        } else {
            continue;
        };
        let report = check_game(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
        decided += 1;
        if report.realizable == want {
            agree += 1;
        } else {
            disagreements.push(name);
        }
    }
    eprintln!(
        "spectra corpus: {} of {} read; {agree} of {decided} verdicts agree with their folder; disagreeing: {disagreements:?}",
        read.len(),
        files.len()
    );
    assert!(
        decided == 60 && agree * 100 >= decided * 95,
        "{agree} of {decided} agree: {disagreements:?}"
    );
}

/// `revise --yes` on a Spectra file the environment is to blame for writes the mined
/// assumption back in Spectra's syntax, as an `asm` line with its comment at the end of the
/// file, into a new file that reads back realizable and not vacuous; the original is kept.
#[test]
fn revisions_are_written_back_as_spectra_assumptions() {
    let source = "module Rover\n\
                  env {CLEAR, BLOCKED} obstacle;\n\
                  sys boolean go;\n\
                  gar G obstacle = BLOCKED -> !go;\n\
                  gar GF go;\n";
    let file = write("rover.spectra", source);
    let out = file.with_file_name("rover_revised.spectra");
    let _ = std::fs::remove_file(&out);
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--yes", "-o"])
        .arg(&out)
        .arg(&file)
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(0), "{run:?}");
    let revised = std::fs::read_to_string(&out).unwrap();
    assert!(revised.starts_with(source), "{revised}");
    let added = &revised[source.len()..];
    assert!(added.contains("\n// "), "{added}");
    assert!(
        added
            .lines()
            .any(|l| l.starts_with("asm ") && l.contains("obstacle = CLEAR") && l.ends_with(';')),
        "{added}"
    );
    let loaded = specmend::load::load(&revised, &out).unwrap();
    let report = check_game(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
    assert!(report.realizable && !report.vacuous, "{revised}");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), source);
}
