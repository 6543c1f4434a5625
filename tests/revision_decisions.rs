//! The user's decisions in Algorithm 1, kept as a person expects them: a rejected proposal is
//! never proposed again and the round goes on to its next candidates; redundant formulas are
//! merged; the revised file's header states its new verdict; `revise` answers in a terminal
//! (through `script`, which gives it one), also with `--json`.

use specmend::check::{self, DEFAULT_NODE_BUDGET};
use specmend::game::SymbolicGame;
use specmend::game::formula::FormulaCompiler;
use specmend::revision::{Cause, Proposal, RevisionKind};
use specmend::session::{Limits, Session};
use std::path::PathBuf;
use std::process::Command;

fn spec(name: &str) -> (String, PathBuf) {
    let path = PathBuf::from(format!("{}/specs/{name}", env!("CARGO_MANIFEST_DIR")));
    (std::fs::read_to_string(&path).unwrap(), path)
}

fn session(name: &str) -> Session {
    let (source, path) = spec(name);
    Session::open(source, path, Limits::default(), &mut |_, _| {}).unwrap()
}

fn formulas(p: &Proposal) -> Vec<&str> {
    p.revisions.iter().map(|r| r.formula.as_str()).collect()
}

fn about(p: &Proposal, region: &str) -> bool {
    p.region.as_deref() == Some(region)
}

/// A folder of this test's own.
fn scratch(name: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("specmend-decisions-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs `specmend ARGS` in a terminal (`script` gives it one) with `answers` typed in; the
/// terminal's text, or `None` (off CI) when `script` is missing.
fn in_terminal(args: &str, answers: &str) -> Option<String> {
    if Command::new("script").arg("--version").output().is_err() {
        assert!(std::env::var_os("CI").is_none(), "script is missing on CI");
        eprintln!("script is not installed: skipping the terminal test");
        return None;
    }
    let command = format!("{} {args}", env!("CARGO_BIN_EXE_specmend"));
    let mut child = Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("script runs");
    use std::io::Write;
    child
        .stdin
        .take()
        .unwrap()
        .write_all(answers.as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    Some(String::from_utf8_lossy(&out.stdout).replace('\r', ""))
}

/// factory_grid: `n` to station_1, `y` to station_2. The next round does not bring
/// station_1's revision back; it goes on to the next candidates instead.
#[test]
fn a_rejected_proposal_is_not_proposed_again() {
    let mut s = session("factory_grid.toml");
    let first = s.round(&|_| {}).unwrap();
    assert!(!first.report.realizable);
    let one = first
        .proposals
        .iter()
        .find(|p| about(p, "station_1"))
        .unwrap();
    let two = first
        .proposals
        .iter()
        .find(|p| about(p, "station_2"))
        .unwrap();
    s.reject(one);
    s.accept(two);
    let second = s.round(&|_| {}).unwrap();
    assert_eq!(
        second.number,
        first.number + 1,
        "a new accepted set: a new round"
    );
    assert!(!second.report.realizable);
    // The rejected one is refused; the others of the round would not change the game while
    // station_1's deadlock remains (its livelock step), so they are not offered either, and
    // the round says both.
    assert!(second.refused >= 1, "{second:?}");
    if second.proposals.is_empty() {
        assert_eq!(
            second.why_none.as_deref(),
            Some(specmend::session::REJECTED_OR_UNHELPFUL)
        );
    }
    for p in &second.proposals {
        assert!(
            !formulas(p).iter().all(|f| formulas(one).contains(f)),
            "station_1's rejected revision came back: {p:?}"
        );
    }
}

/// Example 1: rejecting the round's only deadlock revision goes on to Algorithm 1's livelock
/// step in the same round, not to the same proposal again. Its livelock candidate (waiting at
/// x5 for `!sen`) would change nothing while the deadlock stays — the counterstrategy still
/// reaches its cut states, keeping the robot from the same goal — so it is not offered, and
/// no mined assumption helps: the round says so rather than offer a revision for nothing.
#[test]
fn rejecting_every_deadlock_revision_goes_on_to_the_livelock_step() {
    let mut s = session("paper_example1.toml");
    let first = s.round(&|_| {}).unwrap();
    assert_eq!(first.proposals.len(), 1);
    assert_eq!(first.proposals[0].cause, Cause::Deadlock);
    s.reject(&first.proposals[0]);
    let next = s.round(&|_| {}).unwrap();
    assert_eq!(
        next.number, first.number,
        "no revision accepted: the same round goes on"
    );
    assert!(next.proposals.iter().all(|p| p.cause != Cause::Deadlock));
    assert_eq!(next.refused, 1, "the deadlock revision is refused");
    assert!(next.unhelpful >= 1, "the livelock candidate was judged");
    assert!(next.proposals.is_empty(), "{:?}", next.proposals);
    assert_eq!(
        next.why_none.as_deref(),
        Some(specmend::session::REJECTED_OR_UNHELPFUL)
    );
    // With the deadlock revision accepted instead, the livelock revision does change the
    // game: it is offered, and it makes the task realizable.
    let mut s = session("paper_example1.toml");
    let first = s.round(&|_| {}).unwrap();
    s.accept(&first.proposals[0]);
    let second = s.round(&|_| {}).unwrap();
    assert_eq!(second.proposals.len(), 1, "{:?}", second.why_none);
    assert_eq!(second.proposals[0].cause, Cause::Livelock);
    s.accept(&second.proposals[0]);
    assert!(s.round(&|_| {}).unwrap().report.realizable);
}

/// No formula of a proposal is implied by another of its section (decided here with BDDs,
/// over every valuation of the game's current and next bits).
#[test]
fn no_formula_of_a_proposal_is_implied_by_another() {
    let (source, path) = spec("paper_example1.toml");
    let loaded = check::load(&source, &path).unwrap();
    let game = SymbolicGame::new(&loaded.game, DEFAULT_NODE_BUDGET).unwrap();
    let mut s = session("paper_example1.toml");
    let round = s.round(&|_| {}).unwrap();
    let (task, layout) = loaded.task.as_ref().unwrap();
    let mut fc = FormulaCompiler::new(&game.enc, game.ops.clone());
    let valid = game.valid.and(&game.enc.prime(&game.valid));
    for p in &round.proposals {
        let bdds: Vec<_> = p
            .revisions
            .iter()
            .map(|r| {
                let located = specmend::spec::formula_of(task, &r.formula).unwrap();
                let f = specmend::ir::lower::lower(task, layout, &located);
                (r.kind, fc.compile(&f).unwrap().and(&valid))
            })
            .collect();
        for (i, (ki, a)) in bdds.iter().enumerate() {
            for (j, (kj, b)) in bdds.iter().enumerate() {
                if i != j && ki == kj {
                    assert!(
                        !a.and_not(b).is_false(),
                        "`{}` implies `{}`",
                        p.revisions[i].formula,
                        p.revisions[j].formula
                    );
                }
            }
        }
        // One environment formula per committed cell (the paper's four), not one per command
        // into it: the start formula of a cell covers the others.
        let env = p
            .revisions
            .iter()
            .filter(|r| r.kind == RevisionKind::EnvSafety);
        assert_eq!(env.count(), 4, "{:?}", formulas(p));
    }
}

/// `revise --yes` on factory_grid writes a file whose `# specmend check:` header states the
/// verdict specmend gives on it now, not the stale `unrealizable`.
#[test]
fn the_revised_files_header_states_its_new_verdict() {
    let out = scratch("header").join("factory.revised.toml");
    let run = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--yes", "specs/factory_grid.toml", "-o"])
        .arg(&out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(0));
    let text = std::fs::read_to_string(&out).unwrap();
    let claims: Vec<&str> = text
        .lines()
        .filter_map(|l| l.strip_prefix("# specmend check: "))
        .collect();
    assert_eq!(claims.len(), 1, "{text}");
    let report = check::check_source(&text, &out).unwrap();
    assert!(report.realizable && !report.vacuous);
    assert!(claims[0].starts_with("realizable"), "{}", claims[0]);
    assert!(!claims[0].starts_with("realizable, vacuous"));
}

/// The double integrator's three rounds widen the same assumption; the written file keeps
/// the widest, which covers the others (and still makes the task realizable).
#[test]
fn a_later_round_that_covers_an_earlier_revision_replaces_it_in_the_file() {
    let out = scratch("integrator").join("door.revised.toml");
    let run = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--yes", "specs/door_double_integrator.toml", "-o"])
        .arg(&out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert_eq!(run.status.code(), Some(0), "{stdout}");
    let radius = |line: &str| -> Option<f64> {
        let at = line.find("near(door, ")? + "near(door, ".len();
        line[at..].split(')').next()?.parse().ok()
    };
    let proposed: Vec<f64> = stdout.lines().filter_map(radius).collect();
    assert!(proposed.len() >= 2, "{stdout}");
    let text = std::fs::read_to_string(&out).unwrap();
    let written: Vec<f64> = text
        .lines()
        .filter(|l| !l.trim_start().starts_with('#'))
        .filter_map(radius)
        .collect();
    let widest = proposed.iter().copied().fold(f64::MIN, f64::max);
    assert_eq!(written, [widest], "{text}");
    assert!(text.contains("It covers `near(door, "), "{text}");
    let report = check::check_source(&text, &out).unwrap();
    assert!(report.realizable && !report.vacuous);
}

/// `revise` answering `n` goes on to the round's next candidates instead of stopping, and
/// writes no "revised" file equal to its input. factory_grid: `n`, `y`: station_1 is asked
/// about once, and the written file has station_2's revision only.
#[test]
fn revise_answering_n_goes_on() {
    let dir = scratch("answers");
    let out = dir.join("ex1.toml");
    let Some(shown) = in_terminal(
        &format!("revise specs/paper_example1.toml -o {}", out.display()),
        "n\nn\nn\nn\nn\nn\n",
    ) else {
        return;
    };
    assert!(shown.contains("Deadlock revisions found."), "{shown}");
    assert!(
        shown.contains(specmend::session::words::NOTHING_ACCEPTED),
        "{shown}"
    );
    assert!(
        shown.contains(specmend::session::REJECTED_OR_UNHELPFUL),
        "{shown}"
    );
    assert!(!shown.contains("stays unrealizable"), "{shown}");
    assert!(!shown.contains("written to"), "{shown}");
    assert!(
        shown.contains("Nothing was revised, so no file was written."),
        "{shown}"
    );
    assert!(!out.exists());

    let out = dir.join("factory.toml");
    let shown = in_terminal(
        &format!("revise specs/factory_grid.toml -o {}", out.display()),
        "n\ny\nn\nn\nn\nn\nn\n",
    )
    .unwrap();
    assert_eq!(
        shown.matches("never set s1_occupied to true").count(),
        1,
        "{shown}"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("x35 & W -> !s2_occupied'"), "{text}");
    assert!(!text.contains("x13 & S -> !s1_occupied'"), "{text}");
}

/// `revise --help` says what `--json` does without `--yes`, and it does that: it asks in the
/// terminal and the JSON records each proposal's decision.
#[test]
fn revise_json_without_yes_asks_and_records_the_decisions() {
    let help = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--help"])
        .output()
        .unwrap();
    let help = String::from_utf8_lossy(&help.stdout).replace('\n', " ");
    let help = help.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        help.contains("Without --yes it still asks before each revision, on stderr"),
        "{help}"
    );
    let json = scratch("json").join("rounds.json");
    let decisions = |v: &serde_json::Value| -> Vec<bool> {
        v["rounds"]
            .as_array()
            .unwrap()
            .iter()
            .flat_map(|r| r["proposals"].as_array().cloned().unwrap_or_default())
            .map(|p| p["accepted"].as_bool().unwrap())
            .collect()
    };
    let Some(shown) = in_terminal(
        &format!(
            "revise --json --dry-run specs/factory_grid.toml > {}",
            json.display()
        ),
        "n\ny\nn\nn\nn\n",
    ) else {
        return;
    };
    assert!(shown.contains("Accept? (y/n)"), "{shown}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(decisions(&v)[..2], [false, true], "{v}");
    // Every proposal of a round rejected: the next result continues the same round.
    in_terminal(
        &format!(
            "revise --json --dry-run specs/paper_example1.toml > {}",
            json.display()
        ),
        "n\nn\nn\n",
    );
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(decisions(&v)[..1], [false], "{v}");
    assert_eq!(v["rounds"][1]["continues_round"], true, "{v}");
}

/// `revise` on a task whose init no position satisfies: exit 1 and a plain sentence saying
/// so, not "the robot is to blame" and no offer to weaken a guarantee.
#[test]
fn revise_without_a_start_says_so_and_exits_1() {
    let (source, _) = spec("patrol_grid.toml");
    let text = source.replace(
        "init = [\"dock_left\"]",
        "init = [\"dock_left & dock_right\"]",
    );
    assert_ne!(text, source);
    let file = scratch("nostart").join("task.toml");
    std::fs::write(&file, text).unwrap();
    let run = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--yes"])
        .arg(&file)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert_eq!(run.status.code(), Some(1), "{stdout}");
    assert!(
        stdout.starts_with("No position satisfies the init sections"),
        "{stdout}"
    );
    assert!(!stdout.contains("robot cannot win"), "{stdout}");
    assert!(!stdout.contains("--weaken"), "{stdout}");
}
