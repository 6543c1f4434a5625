//! Bounded resources: inputs that used to hang, abort or eat gigabytes (a huge
//! `slip`, a tiny `mu`, a huge `tau`, a 1000×1000 map, 10⁶ `moves` or liveness entries, 200
//! slugs integers) end in a clean result of the real binary: exit 2 with a located error that
//! names the key, or a verdict. Each run has a watchdog (a hang fails the test); nothing here
//! asserts a time.

use std::path::PathBuf;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Longer than any of these runs takes in a debug build on a busy machine; only a hang
/// reaches it.
const WATCHDOG: Duration = Duration::from_secs(90);

fn manifest(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// Writes `text` as `name` in a fresh temporary directory of this test.
fn write(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!(
        "specmend-bounds-{}-{}",
        std::process::id(),
        name.replace('.', "-")
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join(name);
    std::fs::write(&file, text).unwrap();
    file
}

/// Runs the binary with `args`, killing it after [`WATCHDOG`] (then the test fails as hung).
fn run(args: &[&std::ffi::OsStr]) -> Output {
    run_program(env!("CARGO_BIN_EXE_specmend").as_ref(), args)
}

/// [`run`] of any program (`prlimit` wrapping specmend).
fn run_program(program: &std::ffi::OsStr, args: &[&std::ffi::OsStr]) -> Output {
    let mut child = Command::new(program)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run specmend");
    let started = Instant::now();
    loop {
        if child.try_wait().expect("wait for specmend").is_some() {
            return child.wait_with_output().expect("collect the output");
        }
        if started.elapsed() > WATCHDOG {
            let _ = child.kill();
            let out = child.wait_with_output().expect("collect the output");
            panic!(
                "hung: specmend {args:?} ran past {WATCHDOG:?}\n{}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn check(file: &std::path::Path, extra: &[&str]) -> Output {
    let mut args: Vec<&std::ffi::OsStr> = vec!["check".as_ref()];
    args.extend(extra.iter().map(|a| std::ffi::OsStr::new(*a)));
    args.push(file.as_os_str());
    run(&args)
}

/// Exit 2 (a clean error, not 101 panic, 134 abort or a kill), with a message on stderr that
/// names the file and `line`, and contains every one of `words`.
fn assert_clean_error(out: &Output, line: usize, words: &[&str]) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(2),
        "expected a clean error (exit 2), got {:?}\n{stderr}",
        out.status
    );
    assert!(
        stderr.contains(&format!(".toml:{line}:")),
        "the error is not located at line {line}:\n{stderr}"
    );
    for word in words {
        assert!(stderr.contains(word), "missing {word:?} in:\n{stderr}");
    }
}

/// The paper's factory unicycle with one `[robot]` line replaced: `key = value`.
fn unicycle_with(key: &str, value: &str) -> (String, usize) {
    let text = std::fs::read_to_string(manifest("specs/factory_unicycle.toml")).unwrap();
    let mut line = 0;
    let lines: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if l.starts_with(&format!("{key} = ")) {
                line = i + 1;
                format!("{key} = {value}")
            } else {
                l.to_string()
            }
        })
        .collect();
    assert!(line > 0, "no `{key}` in the factory unicycle");
    (lines.join("\n"), line)
}

/// A `side`×`side` free grid, one input, one region `a` of every cell; `robot` and `sys`
/// are appended to their sections.
fn grid(side: usize, robot: &str, sys: &str) -> String {
    let row = format!("  \"{}\",\n", ".".repeat(side));
    format!(
        "[workspace]\ncell = 1.0\nmap = [\n{}]\nregions = {{ a = \".\" }}\n\n[robot]\nmodel = \"grid\"\n{robot}\n\n[env]\ninputs = [\"s\"]\n\n[sys]\n{sys}\n",
        row.repeat(side)
    )
}

#[test]
fn a_huge_slip_ends_with_a_verdict() {
    // Every move would leave the map, so only `stay` is available: a verdict, and nothing
    // allocated per landing cell.
    let text = grid(4, "slip = 4294967295", "liveness = [\"a\"]");
    let file = write("slip.toml", &text);
    // Under an address-space limit (as on a machine without overcommit) the old 17 GB
    // allocation aborted; without `prlimit` the run is still checked for a verdict.
    let prlimit = std::path::Path::new("/usr/bin/prlimit");
    let out = if prlimit.exists() {
        run_program(
            prlimit.as_os_str(),
            &[
                "--as=8589934592".as_ref(),
                env!("CARGO_BIN_EXE_specmend").as_ref(),
                "check".as_ref(),
                file.as_os_str(),
            ],
        )
    } else {
        check(&file, &[])
    };
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("realizable"), "{stdout}");
}

#[test]
fn a_slip_with_too_many_moves_is_an_error_at_slip() {
    let text = grid(1000, "slip = 500", "liveness = [\"a\"]");
    let line = text.lines().position(|l| l.starts_with("slip")).unwrap() + 1;
    let out = check(&write("slip_moves.toml", &text), &[]);
    assert_clean_error(
        &out,
        line,
        &["`slip = 500` makes", "lower `slip` to at most 3"],
    );
}

#[test]
fn a_tiny_mu_is_an_error_at_mu() {
    let (text, line) = unicycle_with("mu", "[1e-9, 1e-9]");
    let out = check(&write("mu.toml", &text), &[]);
    assert_clean_error(
        &out,
        line,
        &["`mu` makes", "commands", "raise `mu` to about"],
    );
}

#[test]
fn a_fine_mu_with_many_headings_is_an_error_at_mu() {
    let (text, _) = unicycle_with("mu", "[0.02, 0.02]");
    let (text, line) = {
        let eta_line = text.lines().position(|l| l.starts_with("eta")).unwrap();
        let mu_line = text.lines().position(|l| l.starts_with("mu")).unwrap() + 1;
        let mut lines: Vec<&str> = text.lines().collect();
        lines[eta_line] = "eta = [0.15, 0.15, 0.01]";
        (lines.join("\n"), mu_line)
    };
    let out = check(&write("table.toml", &text), &[]);
    assert_clean_error(&out, line, &["successor table of", "raise `mu`"]);
}

#[test]
fn a_huge_tau_is_an_error_at_tau() {
    let (text, line) = unicycle_with("tau", "1e9");
    let text = text.replace("epsilon = 0.3", "epsilon = 1e12");
    let out = check(&write("tau.toml", &text), &[]);
    assert_clean_error(
        &out,
        line,
        &["`tau = 1000000000` needs", "lower `tau` to at most"],
    );
}

#[test]
fn a_long_tau_within_the_steps_ends_with_a_verdict() {
    // Within the integration limit, but a growth bound of e^(L·τ): the reach boxes cover the
    // whole grid, and the successor table must stay as long as the axes.
    let (text, _) = unicycle_with("tau", "5");
    let text = text.replace("epsilon = 0.3", "epsilon = 100");
    let out = check(&write("tau5.toml", &text), &[]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_tiny_eta_is_an_error_at_eta() {
    let (text, line) = unicycle_with("eta", "[1e-9, 1e-9, 1e-9]");
    let out = check(&write("eta.toml", &text), &[]);
    assert_clean_error(&out, line, &["`eta` asks for", "abstract states"]);
}

#[test]
fn nan_or_inf_in_any_float_is_an_error_at_that_key() {
    for (key, value) in [
        ("tau", "nan"),
        ("tau", "inf"),
        ("eta", "[nan, 0.15, 0.15]"),
        ("eta", "[0.15, inf, 0.15]"),
        ("mu", "[0.2, nan]"),
        ("mu", "[inf, 0.2]"),
        ("v", "[0.2, nan]"),
        ("v", "[0.2, inf]"),
        ("omega", "[nan, 1.0]"),
        ("omega", "[-inf, 1.0]"),
        ("epsilon", "nan"),
        ("epsilon", "-inf"),
    ] {
        let (text, line) = unicycle_with(key, value);
        let out = check(&write(&format!("nan_{key}.toml"), &text), &[]);
        assert_clean_error(&out, line, &[&format!("`{key}`")]);
    }
    let text = grid(4, "", "").replace("cell = 1.0", "cell = nan");
    assert_clean_error(&check(&write("cell.toml", &text), &[]), 2, &["`cell`"]);
}

#[test]
fn counts_past_f64_print_inf_and_null_not_nan() {
    // 200 integers of 8 bits: 800 input bits (2^800 starts, an `f64`) and 1600 bits of
    // positions (past `f64`: inf in text, null in JSON).
    let mut text = String::from("[INPUT]\n");
    for i in 0..100 {
        text.push_str(&format!("a{i}:0...255\n"));
    }
    text.push_str("\n[OUTPUT]\n");
    for i in 0..100 {
        text.push_str(&format!("b{i}:0...255\n"));
    }
    text.push_str("\n[SYS_LIVENESS]\nb0 = 1\n");
    let file = write("ints.structuredslugs", &text);
    let out = check(&file, &[]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(!stdout.contains("NaN"), "{stdout}");
    assert!(stdout.contains("initial positions: 6.668e240"), "{stdout}");
    assert!(stdout.contains("positions: inf"), "{stdout}");
    let out = check(&file, &["--json"]);
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["positions"], serde_json::Value::Null, "{json}");
    assert!(
        json["initial_positions"].as_f64().unwrap() > 6e240,
        "{json}"
    );
    assert!(json["winning_initial"].as_f64().unwrap() > 6e240, "{json}");
}

#[test]
fn a_1000_by_1000_map_ends_with_a_verdict() {
    let text = grid(1000, "", "liveness = [\"a\"]");
    let out = check(&write("grid1000.toml", &text), &[]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("realizable"), "{stdout}");
}

#[test]
fn a_million_moves_entries_end_with_a_verdict() {
    let mut text = grid(1000, "", "liveness = [\"a\"]");
    text.push_str("\n[robot.moves]\n");
    for cell in 1..=1_000_000 {
        text.push_str(&format!("x{cell} = [\"N\"]\n"));
    }
    // `[robot.moves]` after `[sys]` is still the robot's table in TOML.
    let out = check(&write("moves.toml", &text), &[]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("unrealizable"), "{stdout}");
}

#[test]
fn a_million_liveness_entries_are_an_error_at_the_first_extra_one() {
    let mut text = String::from(
        "[workspace]\ncell = 1.0\nmap = [\"....\"]\nregions = { a = \".\" }\n\n[robot]\nmodel = \"grid\"\n\n[sys]\nliveness = [\n",
    );
    let first = text.lines().count() + 1;
    text.push_str(&"  \"a\",\n".repeat(1_000_000));
    text.push_str("]\n");
    let out = check(&write("liveness.toml", &text), &[]);
    assert_clean_error(
        &out,
        first + 10_000,
        &[
            "[sys] liveness has 1000000 entries; at most 10000",
            "entry 10001",
        ],
    );
}

#[test]
fn a_memory_cap_stops_a_large_map_with_an_error_naming_what_was_built() {
    // The 1000×1000 map needs some hundreds of MiB; under a cap of 0.05 GiB the move table
    // stops with exit 2 and says what to change, and the allocator never aborts (134).
    let text = grid(1000, "", "liveness = [\"a\"]");
    let out = check(&write("cap.toml", &text), &["--memory-cap", "0.05"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{:?}\n{stderr}", out.status);
    for word in [
        "past the cap of 51 MiB",
        "the grid's move table",
        "--memory-cap",
    ] {
        assert!(stderr.contains(word), "missing {word:?} in:\n{stderr}");
    }
}

#[test]
fn cancelling_session_open_stops_the_abstraction_within_a_command() {
    use specmend::game::ops::Control;
    use specmend::session::{Limits, Session};
    // One command (v and omega fixed) and 6284 headings: a single command of several seconds
    // of integration, within the limits. Cancelled 200 ms in, the abstraction must stop
    // inside that command: it never reports its end (done == total), and `open` is
    // cancelled.
    let (text, _) = unicycle_with("eta", "[0.15, 0.15, 0.001]");
    let text = [
        ("v", "[0.2, 0.2]"),
        ("omega", "[0.0, 0.0]"),
        ("tau", "1.5"),
        ("epsilon", "0.5"),
    ]
    .iter()
    .fold(text, |t, (key, value)| {
        let line = t
            .lines()
            .find(|l| l.starts_with(&format!("{key} = ")))
            .unwrap()
            .to_string();
        t.replace(&line, &format!("{key} = {value}"))
    });
    let path = write("cancel.toml", &text);
    let control = Control::new();
    let limits = Limits {
        control: control.clone(),
        ..Limits::new(specmend::check::DEFAULT_NODE_BUDGET, 1000)
    };
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let mut finished = false;
        let result = Session::open(text, path, limits, &mut |done, total| {
            finished |= done == total;
        });
        let _ = tx.send((result.err().map(|e| e.to_string()), finished));
    });
    std::thread::sleep(Duration::from_millis(200));
    control.cancel();
    let (error, finished) = rx
        .recv_timeout(WATCHDOG)
        .expect("hung: Session::open was not cancelled");
    let error = error.expect("a cancelled open is an error");
    assert!(error.contains("cancelled"), "{error}");
    assert!(
        !finished,
        "the abstraction ran to its end before stopping: {error}"
    );
}

/// The paper's Example 1 with `n` more inputs `h0 … h{n-1}`; `held` adds `hK'` to its
/// environment safety (the environment must keep each on), otherwise nothing mentions them.
fn example1_with_inputs(n: usize, held: bool) -> String {
    let text = std::fs::read_to_string(manifest("specs/paper_example1.toml")).unwrap();
    let names: Vec<String> = (0..n).map(|k| format!("\"h{k}\"")).collect();
    let mut text = text.replace(
        "inputs = [\"sen\"]",
        &format!("inputs = [\"sen\", {}]", names.join(", ")),
    );
    if held {
        let kept: Vec<String> = (0..n).map(|k| format!("\"h{k}'\"")).collect();
        text = text.replace(
            "safety = [\"r2 -> !sen'\"]",
            &format!("safety = [\"r2 -> !sen'\", {}]", kept.join(", ")),
        );
    }
    assert!(text.contains("\"h0\""), "Example 1's inputs line moved");
    text
}

/// `revise --yes` of `text` ends with a realizable file (re-read from disk by `check`);
/// the revisions it printed are returned.
fn revised_to_realizable(name: &str, text: &str) -> String {
    let path = write(name, text);
    let out_path = path.with_extension("revised.toml");
    let out = run(&[
        "revise".as_ref(),
        path.as_os_str(),
        "--yes".as_ref(),
        "-o".as_ref(),
        out_path.as_os_str(),
        "--force".as_ref(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success() && stdout.contains("now realizable"),
        "{name}: {:?}\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let again = check(&out_path, &[]);
    let verdict = String::from_utf8_lossy(&again.stdout);
    assert!(
        again.status.success() && verdict.contains(": realizable"),
        "{name}: the written file is not realizable:\n{verdict}"
    );
    stdout
}

/// Ten inputs nothing mentions multiply the counterstrategy's states by 2^10 at the start,
/// and each state used to list up to 4096 inputs in `M_X(q)` and weigh every input valuation
/// at each cut state (92 s, then a 4 GiB abort). Now `revise` proposes what it proposes for
/// Example 1 itself: the livelock assumption on `sen` alone.
#[test]
fn inputs_nothing_mentions_do_not_multiply_the_revision_work() {
    let stdout = revised_to_realizable("free10.toml", &example1_with_inputs(10, false));
    assert!(stdout.contains("sen must be off"), "{stdout}");
    assert!(
        !stdout.contains("h0'"),
        "an unused input is named:\n{stdout}"
    );
}

/// Inputs the environment must hold on were enumerated as `0..1 << n` at every cut and
/// deadlock: 64 wrapped the shift into a wrong "nothing to propose", 300 hung. Held on, they
/// are no choice of the environment's, so no revision names them: with 6 the livelock
/// revision is Example 1's (`!sen'`, not `!sen' & h0' & … & h5'`), and with 64 and 300 (more
/// initial positions than the state budget) the deadlock read symbolically is revised on
/// `sen`, never by forbidding an `h` the environment must set.
#[test]
fn inputs_held_on_are_never_enumerated_nor_forbidden() {
    for n in [6, 64, 300] {
        let stdout =
            revised_to_realizable(&format!("held{n}.toml"), &example1_with_inputs(n, true));
        assert!(
            stdout.contains("never set sen") || stdout.contains("sen must be off"),
            "{n}: {stdout}"
        );
        let revisions: Vec<&str> = stdout.lines().filter(|l| l.contains("[env]")).collect();
        assert!(
            revisions.iter().all(|l| !l.contains("h0")),
            "{n}: a revision names an input held on:\n{stdout}"
        );
    }
}

/// A slugs file whose 22 outputs nothing constrains has 2^22 moves out of every
/// counterstrategy state; the state budget counted states only, so each state listed four
/// million moves. The budget now counts moves, and they are counted before any is listed.
#[test]
fn the_state_budget_counts_the_moves_out_of_a_state() {
    let outputs: Vec<String> = (0..22).map(|k| format!("o{k}")).collect();
    let text = format!(
        "[INPUT]\na\n\n[OUTPUT]\n{}\n\n[SYS_LIVENESS]\na\n",
        outputs.join("\n")
    );
    let path = write("free_outputs.slugsin", &text);
    let out = run(&["trace".as_ref(), path.as_os_str()]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("states and moves") && stderr.contains("--state-budget"),
        "{stderr}"
    );
}

/// `near(a, 1.0)` compared every free cell with every cell of the region: on a 500×500 map
/// whose every other column is `a` (but the last hundred), 2·10^10 distances (a 200×200 map
/// took 19.8 s in a release build). Now each cell looks at the rows within a metre: a
/// verdict, and the near cells are right (the robot must stay within a metre of `a` and
/// visit cells beside it, which it can; were `near(a, 1.0)` empty or `near(a, 0.2)` every
/// cell, it could not).
#[test]
fn near_on_a_large_map_is_linear_in_the_map() {
    let side = 500;
    let row = format!(
        "  \"{}{}\",\n",
        "a.".repeat(side * 2 / 5),
        ".".repeat(side / 5)
    );
    let text = format!(
        "[workspace]\ncell = 1.0\nmap = [\n{}]\nregions = {{ a = \"a\" }}\n\n[robot]\nmodel = \"grid\"\n\n[env]\ninputs = [\"s\"]\n\n[sys]\ninit = [\"a\"]\nsafety = [\"near(a, 1.0)\"]\nliveness = [\"!near(a, 0.2)\"]\n",
        row.repeat(side)
    );
    let out = check(&write("near.toml", &text), &[]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains(": realizable"),
        "{:?}\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `epsilon = 1000` grows every cell's box over the whole map, and each box listed every map
/// square it met (90,000 squares per box on this 300×300 map). Now a box costs four prefix
/// sums.
#[test]
fn a_huge_epsilon_ends_with_a_verdict() {
    let door = std::fs::read_to_string(manifest("specs/door_unicycle.toml")).unwrap();
    let (map_at, map_end) = (
        door.find("map = [").unwrap(),
        door.find("]\nregions").unwrap(),
    );
    let side = 300;
    let rows: String = (0..side)
        .map(|r| {
            let row: String = (0..side)
                .map(|c| match (r, c) {
                    (r, c) if r >= side - 40 && c < 40 => 'H',
                    (r, c) if r < 40 && c >= side - 40 => 'R',
                    _ => '.',
                })
                .collect();
            format!("  \"{row}\",\n")
        })
        .collect();
    let text = format!("{}map = [\n{rows}{}", &door[..map_at], &door[map_end..])
        .replace("cell = 0.2", "cell = 0.02")
        .replace("epsilon = 0.4", "epsilon = 1000.0");
    assert!(
        text.contains("epsilon = 1000.0"),
        "the door unicycle's epsilon moved"
    );
    let out = check(&write("epsilon.toml", &text), &[]);
    assert!(
        matches!(out.status.code(), Some(0 | 1)),
        "{:?}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Regions had no count limit: 10,000 regions of every cell of a large map are tens of
/// gigabytes of cell lists. Their cells together are bounded, and the error is at the
/// region past the bound.
#[test]
fn regions_covering_too_many_cells_are_an_error_at_the_region() {
    let side = 1000;
    let row = format!("  \"{}\",\n", ".".repeat(side));
    let regions: Vec<String> = (0..25).map(|k| format!("r{k} = \".\"")).collect();
    let text = format!(
        "[workspace]\ncell = 1.0\nmap = [\n{}]\nregions = {{ {} }}\n\n[robot]\nmodel = \"grid\"\n\n[sys]\nliveness = [\"r0\"]\n",
        row.repeat(side),
        regions.join(", ")
    );
    let out = check(&write("regions.toml", &text), &[]);
    assert_clean_error(&out, side + 5, &["`r20`", "20000000"]);
}

/// `simulate --inputs` kept every input's value for every line of the script: 2,001 inputs
/// and a 63 MB script aborted ("memory allocation of 2001 bytes failed"), and each sample
/// listed every legal valuation of the free inputs (2^2000). Now a line keeps what it sets
/// and a sample draws from the legal set: the door unicycle with 2,000 more inputs runs a
/// 600,000-line script under a 1 GiB address-space limit (the old copies alone were 1.2 GB).
#[test]
fn a_long_input_script_over_many_inputs_is_simulated() {
    let door = std::fs::read_to_string(manifest("specs/door_unicycle.toml")).unwrap();
    let names: Vec<String> = (0..2000).map(|k| format!("\"h{k}\"")).collect();
    let text = door.replace(
        "inputs = [\"door_closed\"]",
        &format!("inputs = [\"door_closed\", {}]", names.join(", ")),
    );
    assert!(
        text.contains("\"h1999\""),
        "the door unicycle's inputs line moved"
    );
    let task = write("many_inputs.toml", &text);
    let mut script = String::from("0: h0=0\n");
    for k in 1..600_000 {
        script.push_str(&format!("h{}={}\n", k % 2000, k % 2));
    }
    let script_path = task.with_extension("txt");
    std::fs::write(&script_path, script).unwrap();
    let specmend = std::ffi::OsStr::new(env!("CARGO_BIN_EXE_specmend"));
    let mut args: Vec<&std::ffi::OsStr> = vec![
        "simulate".as_ref(),
        task.as_os_str(),
        "--inputs".as_ref(),
        script_path.as_os_str(),
        "--steps".as_ref(),
        "3".as_ref(),
    ];
    let prlimit = std::path::Path::new("/usr/bin/prlimit");
    let out = if prlimit.exists() {
        args.splice(0..0, ["--as=1073741824".as_ref(), specmend]);
        run_program(prlimit.as_os_str(), &args)
    } else {
        run(&args)
    };
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("h1=1"),
        "{:?}\n{}\n{}",
        out.status,
        stdout.chars().take(2000).collect::<String>(),
        String::from_utf8_lossy(&out.stderr)
    );
}
