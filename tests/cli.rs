//! The real binary: verdicts, exit codes, JSON, errors on stderr.

mod common;

use common::specmend;
use std::process::Command;

#[test]
fn paper_example_is_unrealizable_with_exit_1() {
    let out = specmend(&["check", "specs/paper_example1.toml"]);
    assert_eq!(out.status.code(), Some(1));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("unrealizable"), "{stdout}");
}

#[test]
fn no_arguments_checks_the_embedded_example() {
    let out = specmend(&[]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stdout).contains("embedded"));
}

#[test]
fn json_report_has_the_documented_fields() {
    let out = specmend(&["check", "--json", "specs/patrol_grid.toml"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "realizable",
        "vacuous",
        "initial_positions",
        "winning_initial",
        "time_ms",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["realizable"], serde_json::Value::Bool(true));
    assert!(v["winning_initial"].as_f64().unwrap() >= 1.0);
}

#[test]
fn a_bad_file_is_exit_2_with_a_located_message() {
    let dir = std::env::temp_dir().join(format!("specmend-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/specs/paper_example1.toml"
    ))
    .unwrap()
    .replace("liveness = [\"r2\"]", "liveness = [\"r3\"]");
    std::fs::write(&file, &text).unwrap();
    let out = specmend(&["check", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    let line = text.lines().position(|l| l.contains("\"r3\"")).unwrap() + 1;
    assert!(stderr.contains(&format!("bad.toml:{line}:")), "{stderr}");
    assert!(stderr.contains('^') && stderr.contains("r3"), "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_missing_file_is_exit_2() {
    let out = specmend(&["check", "no/such/file.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no/such/file.toml"));
}

#[test]
fn trace_names_the_deadlock_and_the_broken_guarantee() {
    let out = specmend(&["trace", "specs/paper_example1.toml"]);
    assert_eq!(out.status.code(), Some(1));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("deadlock at step"), "{stdout}");
    assert!(
        stdout.contains("S may lead to x9, breaking `sen' -> !r2'`"),
        "{stdout}"
    );
}

/// A continuous model's counterstrategy is too large to list: the trace is walked on demand
/// and still ends where the environment wins, naming what the robot cannot do there.
#[test]
fn trace_of_a_continuous_model_is_explored_on_demand() {
    let out = specmend(&["trace", "specs/door_double_integrator.toml"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(stdout.contains("explored on demand"), "{stdout}");
    assert!(stdout.contains("deadlock at step"), "{stdout}");
    let json = specmend(&["trace", "--json", "specs/door_double_integrator.toml"]);
    let trace: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(trace["explored"], true);
    assert_eq!(trace["ending"]["kind"], "deadlock");
    // Continuous cells are named by their centre, with the velocity.
    let first = trace["steps"][0]["cell"].as_str().unwrap();
    assert!(first.starts_with("(x ") && first.contains("vx "), "{first}");
}

#[test]
fn trace_of_a_realizable_task_says_so() {
    let out = specmend(&["trace", "specs/patrol_grid.toml"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("realizable"));
}

/// `trace --json` prints JSON whatever the verdict (it printed a sentence for a realizable
/// task), with the same keys as a trace, so a script reads one shape.
#[test]
fn trace_json_of_a_realizable_task_is_json() {
    let out = specmend(&["trace", "--json", "specs/patrol_grid.toml"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(v["verdict"], "realizable");
    assert_eq!(v["steps"], serde_json::json!([]));
    assert_eq!(v["ending"], serde_json::Value::Null);
    let out = specmend(&["trace", "--json", "specs/paper_example1.toml"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(v["verdict"], "unrealizable");
    assert_eq!(v["file"], "specs/paper_example1.toml");
}

/// Init sections that no position satisfies: `check` and `trace` say it in a sentence and
/// exit 1 (unrealizable), as `why` does; `trace` exited 2 with an internal-sounding error.
#[test]
fn init_that_no_position_satisfies_is_unrealizable_said_plainly() {
    let file = temp_copy("no-start", "paper_example1.toml");
    let text = std::fs::read_to_string(&file).unwrap();
    let contradiction = text.replace("[sys]\n", "[sys]\ninit = [\"r2\", \"x1\"]\n");
    assert_ne!(text, contradiction, "paper_example1.toml has no [sys]");
    std::fs::write(&file, contradiction).unwrap();
    let path = file.to_str().unwrap();
    for command in ["check", "trace"] {
        let out = specmend(&[command, path]);
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{command}: {stdout}{stderr}");
        assert!(stderr.is_empty(), "{command}: {stderr}");
        assert!(
            stdout.contains(&format!(
                "{path}: unrealizable: no position satisfies [env] init and [sys] init together"
            )),
            "{command}: {stdout}"
        );
        assert!(
            stdout.contains(&format!("`specmend why {path}` names the init lines")),
            "{command}: {stdout}"
        );
        let out = specmend(&[command, "--json", path]);
        assert_eq!(out.status.code(), Some(1), "{command} --json");
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
        assert_eq!(v["verdict"], "no_initial_position", "{command} --json");
    }
    let out = specmend(&["check", "--json", path]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["realizable"], false);
    assert_eq!(v["initial_positions"], 0);
}

#[test]
fn trace_json_of_a_livelock_has_a_cycle() {
    // The door task without `stay`, its deadlock revision accepted, is left with a livelock
    // (the spec's comment explains why).
    let file = temp_copy("livelock", "door_grid.toml");
    let text = std::fs::read_to_string(&file).unwrap();
    let without_stay = text.replace(r#""W", "stay"]"#, r#""W"]"#);
    assert_ne!(text, without_stay, "door_grid.toml no longer has `stay`");
    std::fs::write(&file, without_stay).unwrap();
    let revised = file.with_file_name("door_deadlock_free.toml");
    // One round: the paper's deadlock revisions (the next round would mine an assumption
    // that makes it realizable).
    let rev = specmend(&[
        "revise",
        "--yes",
        "--max-rounds",
        "1",
        file.to_str().unwrap(),
        "-o",
        revised.to_str().unwrap(),
    ]);
    let said = String::from_utf8_lossy(&rev.stdout);
    assert_eq!(rev.status.code(), Some(1), "{said}");
    assert!(said.contains("Deadlock revisions found."), "{said}");
    // The paper's liveness form would be vacuous (the robot can stay away from x14), and
    // the waiting form changes nothing (the robot cannot wait at x14): neither is offered.
    assert!(
        !said.contains("keeps waiting to enter B from x14"),
        "{said}"
    );
    let out = specmend(&["trace", "--json", revised.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["ending"]["kind"], "livelock");
    let start = v["ending"]["cycle_start"].as_u64().unwrap() as usize;
    let steps = v["steps"].as_array().unwrap();
    // The last step is the state the cycle returns to.
    assert_eq!(steps.last().unwrap()["state"], steps[start]["state"]);
}

/// The unicycle door with the single goal "visit the room": the environment may keep the door
/// closed forever. The robot can stop (v = 0), so no deadlock is the environment's doing: it
/// wins by a livelock, for which the paper's revisions have nothing on a continuous model.
/// `revise` mines a fairness assumption about the door that makes the task realizable (the
/// revised file is checked from scratch), and `trace` shows the robot waiting at the closed
/// door in the task as written.
#[test]
fn a_continuous_livelock_is_named_as_such() {
    let file = temp_copy("livelock-unicycle", "door_unicycle.toml");
    let text = std::fs::read_to_string(&file).unwrap();
    let livelock = text.replace(
        r#"liveness = ["door_closed | room", "door_closed | home", "!door_closed | home"]"#,
        r#"liveness = ["room"]"#,
    );
    assert_ne!(text, livelock, "door_unicycle.toml's goals changed");
    std::fs::write(&file, livelock).unwrap();
    let revised = file.with_file_name("fair.toml");
    let out = specmend(&[
        "revise",
        "--yes",
        file.to_str().unwrap(),
        "-o",
        revised.to_str().unwrap(),
    ]);
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{said}");
    assert!(said.contains("Assumptions mined"), "{said}");
    assert!(
        said.contains("[env] liveness") && said.contains("door_closed'"),
        "{said}"
    );
    let out = specmend(&["check", revised.to_str().unwrap()]);
    let checked = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{checked}");
    assert!(!checked.contains("VACUOUSLY"), "{checked}");
    let out = specmend(&["trace", file.to_str().unwrap()]);
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(
        said.contains("livelock: step") && said.contains("GF room"),
        "{said}"
    );
    assert!(said.contains("door_closed"), "{said}");
}

fn temp_copy(name: &str, spec: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("task.toml");
    std::fs::copy(
        format!("{}/specs/{spec}", env!("CARGO_MANIFEST_DIR")),
        &file,
    )
    .unwrap();
    file
}

#[test]
fn revise_yes_prints_the_papers_prompts_and_writes_a_realizable_spec() {
    let file = temp_copy("revise", "paper_example1.toml");
    let out_file = file.with_file_name("revised.toml");
    let out = specmend(&[
        "revise",
        "--yes",
        file.to_str().unwrap(),
        "-o",
        out_file.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(
        stdout
            .contains("Deadlock revisions found.\nWhen within 2.2 m of r2, never set sen to true."),
        "{stdout}"
    );
    assert!(stdout.contains("Livelock revisions found."), "{stdout}");
    assert!(
        stdout.contains("The specification is now realizable."),
        "{stdout}"
    );
    // The input is untouched; the output is an ordinary spec that `check` finds realizable.
    let original = std::fs::read_to_string(format!(
        "{}/specs/paper_example1.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    assert_eq!(std::fs::read_to_string(&file).unwrap(), original);
    let check = specmend(&["check", out_file.to_str().unwrap()]);
    assert_eq!(
        check.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&check.stdout)
    );
}

#[test]
fn revise_in_place_keeps_the_users_comments() {
    let file = temp_copy("inplace", "paper_example1.toml");
    let out = specmend(&["revise", "--yes", "--in-place", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0));
    let revised = std::fs::read_to_string(&file).unwrap();
    assert!(revised.contains("# Paper Example 1: 4x4 grid"), "{revised}");
    assert!(revised.contains("x5 & S -> !sen'"), "{revised}");
    assert_eq!(
        specmend(&["check", file.to_str().unwrap()]).status.code(),
        Some(0)
    );
}

#[test]
fn revise_without_a_terminal_or_yes_stops_with_a_message() {
    let out = specmend(&["revise", "specs/paper_example1.toml"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--yes"));
}

#[test]
fn revise_json_reports_every_round() {
    let out = specmend(&[
        "revise",
        "--yes",
        "--json",
        "--dry-run",
        "specs/paper_example1.toml",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rounds = v["rounds"].as_array().unwrap();
    assert!(
        rounds.len() >= 3,
        "deadlock round, livelock round, final check"
    );
    assert_eq!(rounds[0]["proposals"][0]["cause"], "deadlock");
    assert_eq!(rounds[0]["proposals"][0]["region"], "r2");
    assert!((rounds[0]["proposals"][0]["distance_m"].as_f64().unwrap() - 5f64.sqrt()).abs() < 1e-9);
    assert_eq!(v["realizable"], true);
}

#[test]
fn revise_takes_the_factory_grid_through_deadlock_and_livelock_to_realizable() {
    let out = specmend(&["revise", "--yes", "--dry-run", "specs/factory_grid.toml"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{stdout}");
    assert!(
        stdout.contains("When within 0.5 m of station_1, never set s1_occupied to true"),
        "{stdout}"
    );
    assert!(
        stdout.contains("When within 0.5 m of station_2, never set"),
        "{stdout}"
    );
    assert!(
        stdout.contains("when the robot waits to enter station_1 from x4, s1_occupied must be off"),
        "{stdout}"
    );
    assert!(
        stdout
            .contains("when the robot waits to enter station_2 from x36, s2_occupied must be off"),
        "{stdout}"
    );
    assert!(
        stdout.ends_with("The specification is now realizable.\n"),
        "{stdout}"
    );
}

#[test]
fn revise_finds_the_doors_deadlock_revision() {
    let out = specmend(&["revise", "--yes", "--dry-run", "specs/door_grid.toml"]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains(
            "Deadlock revisions found.\nWhen within 1.0 m of door, never set door_open to false."
        ),
        "{stdout}"
    );
    assert!(stdout.contains("x15 & E -> door_open'"), "{stdout}");
    assert!(
        stdout.contains("The specification is now realizable."),
        "{stdout}"
    );
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn a_blown_node_budget_is_a_clear_error_not_a_hang() {
    let out = specmend(&["check", "--node-budget", "50", "specs/patrol_grid.toml"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("node budget of 50 nodes") && stderr.contains("--node-budget"),
        "{stderr}"
    );
}

#[test]
fn a_binary_file_is_exit_2_naming_the_file() {
    let dir = std::env::temp_dir().join(format!("specmend-cli-{}-bin", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("binary.toml");
    std::fs::write(&file, [0u8, 0xff, 0xfe, 0x80]).unwrap();
    let out = specmend(&["check", file.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("binary.toml"));
}

#[test]
fn a_closed_stdout_is_not_a_panic() {
    use std::io::Read;
    let mut child = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--yes", "--dry-run", "specs/factory_grid.toml"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Read one byte, then close the pipe as `head -c 1` would.
    let mut stdout = child.stdout.take().unwrap();
    let mut one = [0u8; 1];
    stdout.read_exact(&mut one).unwrap();
    drop(stdout);
    let mut stderr = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut stderr)
        .unwrap();
    let status = child.wait().unwrap();
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(matches!(status.code(), Some(0 | 141)), "{status:?}");
}

/// Every count of positions a `--json` report holds, wherever it sits: `(key, value)`.
fn counts(v: &serde_json::Value, out: &mut Vec<(String, serde_json::Value)>) {
    const COUNT_KEYS: [&str; 8] = [
        "initial_positions",
        "winning_initial",
        "positions",
        "total",
        "losing",
        "losing_together",
        "deadlock_positions",
        "committed_positions",
    ];
    match v {
        serde_json::Value::Object(map) => {
            for (key, value) in map {
                if COUNT_KEYS.contains(&key.as_str()) && !value.is_object() {
                    out.push((key.clone(), value.clone()));
                }
                counts(value, out);
            }
        }
        serde_json::Value::Array(items) => items.iter().for_each(|i| counts(i, out)),
        _ => {}
    }
}

/// Counts are integers in every `--json` report (they were `32.0`), from `check`, `why`
/// and `revise` (whose continuous rounds count deadlock positions).
#[test]
fn json_counts_are_integers() {
    let runs: [&[&str]; 4] = [
        &["check", "--json", "specs/patrol_grid.toml"],
        &["check", "--json", "specs/paper_example1.toml"],
        &["why", "--json", "specs/paper_example1.toml"],
        &[
            "revise",
            "--yes",
            "--json",
            "--dry-run",
            "specs/door_double_integrator.toml",
        ],
    ];
    let mut seen = Vec::new();
    for args in runs {
        let out = specmend(args);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout)
            .unwrap_or_else(|e| panic!("{args:?}: {e}: {}", String::from_utf8_lossy(&out.stdout)));
        let mut found = Vec::new();
        counts(&v, &mut found);
        assert!(!found.is_empty(), "{args:?} reports no count: {v}");
        for (key, value) in found {
            assert!(
                value.is_u64(),
                "{args:?}: {key} = {value} is not an integer"
            );
            seen.push(key);
        }
    }
    for key in [
        "initial_positions",
        "positions",
        "total",
        "deadlock_positions",
    ] {
        assert!(seen.iter().any(|k| k == key), "no run reported {key}");
    }
}

/// `revise` on a task that is already realizable says so and writes nothing, not even with
/// `--in-place` or `-o` (it claimed "Revised specification written" for a copy equal to the
/// input).
#[test]
fn revise_of_a_realizable_task_writes_nothing() {
    let dir = std::env::temp_dir().join(format!("specmend-already-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("patrol.toml");
    let text = std::fs::read_to_string("specs/patrol_grid.toml").unwrap();
    std::fs::write(&file, &text).unwrap();
    let copy = dir.join("copy.toml");
    for extra in [&["--in-place"][..], &["-o", copy.to_str().unwrap()][..]] {
        let mut args = vec!["revise", "--yes"];
        args.extend_from_slice(extra);
        args.push(file.to_str().unwrap());
        let out = specmend(&args);
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert_eq!(out.status.code(), Some(0), "{stdout}");
        assert!(
            stdout.contains("already realizable: nothing to revise"),
            "{stdout}"
        );
        assert!(!stdout.contains("written to"), "{stdout}");
        assert!(stdout.contains("no file was written"), "{stdout}");
    }
    assert!(!copy.exists(), "-o wrote a copy equal to the input");
    assert_eq!(std::fs::read_to_string(&file).unwrap(), text);
    let json = specmend(&[
        "revise",
        "--yes",
        "--json",
        "--in-place",
        file.to_str().unwrap(),
    ]);
    let v: serde_json::Value = serde_json::from_slice(&json.stdout).unwrap();
    assert_eq!(v["written"], serde_json::Value::Null);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A full standard output (`>/dev/full`) is an error exit with the reason, never a panic,
/// for every subcommand that prints a report (a failed write of the report is reported like
/// any other error).
#[test]
fn a_full_stdout_is_an_error_not_a_panic() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        eprintln!("no /dev/full here: skipped");
        return;
    };
    for args in [
        vec!["check", "specs/paper_example1.toml"],
        vec!["check", "--json", "specs/paper_example1.toml"],
        vec!["trace", "specs/paper_example1.toml"],
        vec!["why", "specs/paper_example1.toml"],
        vec![
            "revise",
            "--yes",
            "--json",
            "--dry-run",
            "specs/paper_example1.toml",
        ],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_specmend"))
            .args(&args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(full.try_clone().unwrap())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("cannot write the report"), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// A slugs variable may be any token without whitespace (slugs reads `a=b` as a name); such
/// names never reach the BDD library, which refuses `=`, `<`, `|`, `(`, `!` and the like: the
/// file is checked, no panic (names are resolved before any BDD call).
#[test]
fn slugs_names_the_bdd_library_refuses_are_read() {
    let dir = std::env::temp_dir().join(format!("specmend-names-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (file, text, realizable) in [
        (
            "eq.slugsin",
            "[INPUT]\na=b\n\n[OUTPUT]\nc<d\n\n[SYS_LIVENESS]\nc<d\n",
            true,
        ),
        (
            "ops.slugsin",
            "[INPUT]\n(x|y)!\n\n[OUTPUT]\nz\n\n[SYS_TRANS]\n! ^ z' (x|y)!'\n",
            true,
        ),
        (
            "int.slugsin",
            "[INPUT]\na\n\n[OUTPUT]\ny:0...3\n\n[SYS_LIVENESS]\ny:0...3\n",
            true,
        ),
        (
            "paren.structuredslugs",
            "[INPUT]\na)\n\n[OUTPUT]\nb\n\n[SYS_LIVENESS]\nb\n",
            true,
        ),
    ] {
        let path = dir.join(file);
        std::fs::write(&path, text).unwrap();
        let out = specmend(&["check", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("panicked"), "{file}: {err}");
        assert_eq!(
            out.status.code(),
            Some(if realizable { 0 } else { 1 }),
            "{file}: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A fresh folder named by `what` holding a copy of the paper example: the folder, the
/// copy's path and its text.
fn example_in(what: &str) -> (std::path::PathBuf, std::path::PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("specmend-{what}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("task.toml");
    let original = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/specs/paper_example1.toml"
    ))
    .unwrap();
    std::fs::write(&spec, &original).unwrap();
    (dir, spec, original)
}

/// `revise -o` and `check --controller` never replace a file unasked (no run loses a file): an
/// existing OUT is refused and left as it was, `--force` replaces it, a symbolic link is never
/// written through, and `-o` naming the input is `--in-place` (the revised text replaces it).
#[test]
fn outputs_never_replace_a_file_unasked() {
    let (dir, spec, original) = example_in("outputs");
    let out = dir.join("out.toml");
    std::fs::write(&out, "the user's own file").unwrap();
    let s = |p: &std::path::Path| p.to_str().unwrap().to_string();
    let refused = specmend(&["revise", "--yes", &s(&spec), "-o", &s(&out)]);
    assert_eq!(refused.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&refused.stderr).contains("exists"));
    assert_eq!(
        std::fs::read_to_string(&out).unwrap(),
        "the user's own file"
    );
    let forced = specmend(&["revise", "--yes", &s(&spec), "-o", &s(&out), "--force"]);
    assert_eq!(
        forced.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&forced.stderr)
    );
    assert!(std::fs::read_to_string(&out).unwrap().contains("[env]"));
    // A link to the spec: not written through, even with --force.
    let link = dir.join("link.toml");
    std::os::unix::fs::symlink(&spec, &link).unwrap();
    let through = specmend(&["revise", "--yes", &s(&spec), "-o", &s(&link), "--force"]);
    assert_eq!(through.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&through.stderr).contains("symbolic link"));
    assert_eq!(std::fs::read_to_string(&spec).unwrap(), original);
    // -o naming the input: in place, the revisions written in.
    let itself = specmend(&["revise", "--yes", &s(&spec), "-o", &s(&spec)]);
    assert_eq!(
        itself.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&itself.stderr)
    );
    let revised = std::fs::read_to_string(&spec).unwrap();
    assert_ne!(revised, original);
    // check --controller: the same rule.
    let controller = dir.join("controller.json");
    std::fs::write(&controller, "keep").unwrap();
    let kept = specmend(&["check", &s(&spec), "--controller", &s(&controller)]);
    assert_eq!(kept.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&controller).unwrap(), "keep");
    let replaced = specmend(&[
        "check",
        &s(&spec),
        "--controller",
        &s(&controller),
        "--force",
    ]);
    assert_eq!(replaced.status.code(), Some(0));
    assert!(
        std::fs::read_to_string(&controller)
            .unwrap()
            .starts_with('{')
    );
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".specmend-"))
        .collect();
    assert!(leftovers.is_empty(), "temporary files left behind");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A write that cannot be made says why (a refused write is never silent): a read-only spec is not
/// revised in place, a folder that is not writable gets no output, and both are left as they were.
/// The permission bits are what counts, so this holds when the tests run as root too.
#[test]
fn read_only_files_and_folders_are_refused_with_the_reason() {
    use std::os::unix::fs::PermissionsExt;
    let (dir, spec, original) = example_in("readonly");
    let s = |p: &std::path::Path| p.to_str().unwrap().to_string();
    std::fs::set_permissions(&spec, std::fs::Permissions::from_mode(0o444)).unwrap();
    let in_place = specmend(&["revise", "--yes", "--in-place", &s(&spec)]);
    assert_eq!(in_place.status.code(), Some(2));
    let said = String::from_utf8_lossy(&in_place.stderr).into_owned();
    assert!(
        said.contains("task.toml") && said.contains("read-only"),
        "{said}"
    );
    assert_eq!(std::fs::read_to_string(&spec).unwrap(), original);
    std::fs::set_permissions(&spec, std::fs::Permissions::from_mode(0o644)).unwrap();
    let locked = dir.join("locked");
    std::fs::create_dir_all(&locked).unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o555)).unwrap();
    let out = locked.join("out.toml");
    let refused = specmend(&["revise", "--yes", &s(&spec), "-o", &s(&out)]);
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o755)).unwrap();
    assert_eq!(refused.status.code(), Some(2));
    let said = String::from_utf8_lossy(&refused.stderr).into_owned();
    assert!(
        said.contains("locked") && said.contains("not writable"),
        "{said}"
    );
    assert!(!out.exists());
    assert_eq!(std::fs::read_dir(&locked).unwrap().count(), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A file that is no task is refused quickly and plainly (bounded time and memory on any
/// input): `/dev/zero` is cut at
/// the size limit instead of eating memory, random bytes are "not UTF-8", as a spec and as a
/// theme.
#[test]
fn endless_or_binary_files_are_refused_plainly() {
    let dir = std::env::temp_dir().join(format!("specmend-binary-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let random = dir.join("random.toml");
    // Bytes that are not UTF-8 (0xff never is), 1 MB of them.
    let bytes: Vec<u8> = (0..1_000_000u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 24) as u8 | 0x80)
        .collect();
    std::fs::write(&random, &bytes).unwrap();
    let random = random.to_str().unwrap().to_string();
    for (args, says) in [
        (vec!["check", "/dev/zero"], "larger than 64 MiB"),
        (vec!["check", random.as_str()], "not UTF-8"),
    ] {
        let out = specmend(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
    let theme = specmend::tui::theme::Theme::named("/dev/zero").unwrap_err();
    assert!(theme.contains("larger than 64 MiB"), "{theme}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A flat `|` of 400 cells is no nesting (the nesting limit counts a flat run of one operator
/// as the logarithm of its length): the task checks, and the
/// goal it names is the whole row band, so the robot reaches it (realizable).
#[test]
fn a_goal_written_as_a_long_flat_or_is_read() {
    let dir = std::env::temp_dir().join(format!("specmend-flat-or-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let map: Vec<String> = (0..20).map(|_| format!("\"{}\"", ".".repeat(20))).collect();
    let band: Vec<String> = (1..=400).map(|k| format!("x{k}")).collect();
    let task = format!(
        "name = \"flat-or\"\n[workspace]\ncell = 1.0\nmap = [{}]\n[robot]\nmodel = \"grid\"\n\
         commands = [\"N\", \"S\", \"E\", \"W\", \"stay\"]\n[sys]\ninit = [\"x1\"]\n\
         liveness = [\"{}\", \"x400\"]\n",
        map.join(", "),
        band.join(" | ")
    );
    let path = dir.join("flat.toml");
    std::fs::write(&path, task).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["check", path.to_str().unwrap()])
        .output()
        .unwrap();
    let said =
        String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{said}");
    assert!(said.contains("realizable"), "{said}");
    let _ = std::fs::remove_dir_all(&dir);
}
