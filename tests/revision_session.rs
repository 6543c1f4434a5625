//! The session owns the decisions and the text, for the command line and the UI alike: a proposal
//! is offered only when it changes the game it targets, and the round says truly why mined
//! assumptions follow; formulas the final task does not need are left out of the file; weakening is
//! a session decision that never ends in a still-unrealizable file; `revise FILE` writes
//! `FILE.revised.EXT` beside it, never over a file; and what `revise -o` writes is byte for byte
//! the session's text. Every written file is solved again from disk.

mod common;

use common::specmend_in as specmend;
use specmend::revision::effect::{self, Effect};
use specmend::revision::{Cause, Proposal, Revision, RevisionKind};
use specmend::session::{Heading, Limits, Session, words};
use std::path::{Path, PathBuf};
use std::process::Command;

/// A reported task: the robot cannot wait at x9 (its only move there is E, into the door
/// at x10), and the environment may close the door when it is there.
const DOOR_DEADLOCK: &str = r#"name = "door-deadlock"
[workspace]
cell = 1.0
map = ["HH.#KK", "HH.DKK", "HH.#KK", "H....K"]
regions = { home = "H", kitchen = "K", door = "D" }
[robot]
model = "grid"
commands = ["N", "S", "E", "W", "stay"]
[robot.moves]
x9 = ["E"]
x20 = ["W"]
x21 = ["W"]
x22 = ["W"]
x23 = ["W"]
[env]
inputs = ["door_closed"]
liveness = ["!door_closed"]
[sys]
init = ["home"]
safety = ["door_closed' -> !door'"]
liveness = ["home", "kitchen"]
"#;

/// What was offered for it, before this was fixed, after the deadlock revision was rejected.
const X9_WAITING: &str = "!((x9 & E) | (x9 & N) | (x9 & S)) | (x9 & N & !door_closed') | \
     (x9 & S & !door_closed') | (x9 & E & !door_closed')";

/// A waiter that must deliver and must not, and must serve and must not: the robot is to
/// blame twice over, and only dropping a guarantee of each pair fixes it.
const TWO_CONFLICTS: &str = "[INPUT]\norder\n\n[OUTPUT]\ndeliver\nserve\n\n[SYS_TRANS]\n! deliver'\n! serve'\n\n[SYS_LIVENESS]\ndeliver\nserve\n";

/// A fresh folder of this test's own.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-session-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn open(source: &str, name: &str) -> Session {
    Session::open(
        source.to_string(),
        PathBuf::from(name),
        Limits::default(),
        &mut |_, _| {},
    )
    .unwrap()
}

/// `specmend check --json` of a file on disk: (realizable, vacuous).
fn solved_from_disk(path: &Path) -> (bool, bool) {
    let out = specmend(&["check", "--json", path.to_str().unwrap()], Path::new("."));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "{}: {e}\n{}",
            path.display(),
            String::from_utf8_lossy(&out.stderr)
        )
    });
    (v["realizable"] == true, v["vacuous"] == true)
}

/// Runs `specmend ARGS` in a terminal (`script` gives it one) with `answers` typed in; the
/// terminal's text, or `None` (off CI) when `script` is missing.
fn in_terminal(args: &str, answers: &str, dir: &Path) -> Option<String> {
    if Command::new("script").arg("--version").output().is_err() {
        assert!(std::env::var_os("CI").is_none(), "script is missing on CI");
        eprintln!("script is not installed: skipping the terminal test");
        return None;
    }
    let command = format!("{} {args}", env!("CARGO_BIN_EXE_specmend"));
    let mut child = Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .current_dir(dir)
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

/// The x9 example. Accepting the waiting assumption once offered changes nothing: the
/// winning region stays, and the counterstrategy still ends in the same deadlock at x9. So,
/// once the deadlock revision is rejected, no livelock revision is offered; the next
/// proposal is a mined assumption, under a heading that says why, and accepting it makes the
/// task realizable (confirmed from disk), without the useless formula in the file.
#[test]
fn the_waiting_revision_at_x9_is_not_offered_since_it_changes_nothing() {
    // What that proposal does, judged by a solve.
    let mut s = open(DOOR_DEADLOCK, "door_dead.toml");
    let first = s.round(&|_| {}).unwrap();
    assert!(!first.report.realizable);
    let solved = s.solve().unwrap();
    let waiting = Revision::new(RevisionKind::EnvLiveness, X9_WAITING, "");
    let x9_deadlocks: Vec<effect::Targeted> = {
        let execution = s.execution().unwrap().unwrap();
        let cs = execution.explorer.as_ref().unwrap().strategy();
        let states: Vec<usize> = (0..cs.states.len())
            .filter(|&q| cs.states[q].deadlock)
            .collect();
        assert!(!states.is_empty(), "the task ends in a deadlock");
        effect::Targeted::deadlocks(cs, &states)
    };
    let judged = effect::effect(
        &solved.loaded,
        &solved.game,
        &solved.solution,
        &[waiting],
        &x9_deadlocks,
        1_000_000,
    )
    .unwrap();
    assert_eq!(judged, Effect::Nothing, "the issue's waiting revision");

    // The session's rounds.
    let mut s = open(DOOR_DEADLOCK, "door_dead.toml");
    let first = s.round(&|_| {}).unwrap();
    assert_eq!(first.proposals.len(), 1);
    assert_eq!(first.proposals[0].cause, Cause::Deadlock);
    assert_eq!(first.heading, Some(Heading::Deadlock));
    s.reject(&first.proposals[0]);
    let next = s.round(&|_| {}).unwrap();
    assert_eq!(next.number, first.number, "the same round goes on");
    assert!(next.unhelpful >= 1, "the livelock candidate was judged");
    for p in &next.proposals {
        assert_ne!(p.cause, Cause::Livelock, "{p:?}");
        assert!(p.revisions.iter().all(|r| r.formula != X9_WAITING), "{p:?}");
    }
    assert_eq!(next.proposals.len(), 1, "{:?}", next.why_none);
    assert_eq!(next.proposals[0].cause, Cause::Mined);
    let heading = next.heading.unwrap();
    assert_eq!(heading, Heading::MinedAfterRejectionsWhereNoneHelps);
    assert!(!heading.sentence().contains("found none"));
    s.accept(&next.proposals[0]);
    let last = s.round(&|_| {}).unwrap();
    assert!(last.report.realizable && !last.report.vacuous);
    let text = s.revised_text().unwrap();
    assert!(!text.contains("keeps waiting"), "{text}");
    let file = scratch("x9").join("out.toml");
    std::fs::write(&file, &text).unwrap();
    assert_eq!(solved_from_disk(&file), (true, false));
}

/// The same, as a user of `specmend revise` reads it: `n` to the deadlock proposal, then
/// `y`. No "keeps waiting" prompt, no "found none", and the file is written.
#[test]
fn revise_says_what_happened_after_a_rejection() {
    let dir = scratch("x9-terminal");
    std::fs::write(dir.join("door_dead.toml"), DOOR_DEADLOCK).unwrap();
    let Some(said) = in_terminal("revise door_dead.toml -o out.toml", "n\ny\n", &dir) else {
        return;
    };
    assert!(said.contains("Deadlock revisions found."), "{said}");
    assert!(!said.contains("keeps waiting"), "{said}");
    assert!(!said.contains("found none"), "{said}");
    assert!(
        said.contains(Heading::MinedAfterRejectionsWhereNoneHelps.sentence()),
        "{said}"
    );
    assert!(
        said.contains("The specification is now realizable."),
        "{said}"
    );
    assert_eq!(solved_from_disk(&dir.join("out.toml")), (true, false));
}

/// `revise FILE` without `-o` writes `FILE.revised.EXT` beside it and says so; a second run
/// takes the next free name and leaves the first copy as it was. What it writes is what
/// `-o` writes, and what the session's text is.
#[test]
fn revise_without_an_output_writes_beside_the_file_and_never_over_one() {
    let dir = scratch("beside");
    let spec = dir.join("example.toml");
    let source = include_str!("../specs/paper_example1.toml");
    std::fs::write(&spec, source).unwrap();
    let out = specmend(&["revise", "--yes", "example.toml"], &dir);
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{said}");
    let first = dir.join("example.revised.toml");
    assert!(
        said.contains(&words::written_to(Path::new("example.revised.toml"))),
        "{said}"
    );
    let written = std::fs::read_to_string(&first).unwrap();
    assert_eq!(solved_from_disk(&first), (true, false));
    let again = specmend(&["revise", "--yes", "example.toml"], &dir);
    assert!(
        String::from_utf8_lossy(&again.stdout).contains("example.revised-2.toml"),
        "{}",
        String::from_utf8_lossy(&again.stdout)
    );
    assert_eq!(std::fs::read_to_string(&first).unwrap(), written);
    assert_eq!(
        std::fs::read_to_string(dir.join("example.revised-2.toml")).unwrap(),
        written
    );
    let named = specmend(
        &["revise", "--yes", "example.toml", "-o", "named.toml"],
        &dir,
    );
    assert_eq!(named.status.code(), Some(0));
    assert_eq!(
        std::fs::read_to_string(dir.join("named.toml")).unwrap(),
        written
    );
    // The session's own text for the same decisions (accept everything).
    let mut s = open(source, "example.toml");
    loop {
        let round = s.round(&|_| {}).unwrap();
        if round.report.realizable || round.proposals.is_empty() {
            break;
        }
        for p in &round.proposals {
            s.accept(p);
        }
    }
    assert_eq!(s.revised_text().unwrap(), written);
    // A slugs file keeps its extension, so the copy is read as slugs again.
    let waiter = dir.join("waiter.txt");
    std::fs::write(
        &waiter,
        "[INPUT]\norder\n\n[OUTPUT]\ndeliver\n\n[SYS_TRANS]\n| ! order' ! deliver'\n\n[SYS_LIVENESS]\ndeliver\n",
    )
    .unwrap();
    let out = specmend(&["revise", "--yes", "waiter.txt"], &dir);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        solved_from_disk(&dir.join("waiter.revised.txt")),
        (true, false)
    );
    // Nothing to revise: nothing written.
    let patrol = dir.join("patrol.toml");
    std::fs::write(&patrol, include_str!("../specs/patrol_grid.toml")).unwrap();
    let out = specmend(&["revise", "--yes", "patrol.toml"], &dir);
    assert_eq!(out.status.code(), Some(0));
    assert!(!dir.join("patrol.revised.toml").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Weakening is a decision of the session: the next round plays the game without the line
/// (restricted, not read again: the session's source stays the file as read), and the text
/// leaves it out, in the file's own syntax, every other line kept.
#[test]
fn weakening_is_a_session_decision_and_its_text_drops_the_line() {
    let mut s = open(TWO_CONFLICTS, "two.slugsin");
    let mut dropped = Vec::new();
    let mut realizable = false;
    for _ in 0..4 {
        let round = s.round(&|_| {}).unwrap();
        if round.report.realizable {
            realizable = !round.report.vacuous;
            break;
        }
        assert!(round.proposals.is_empty(), "the robot is to blame");
        let d = round.diagnosis.expect("a diagnosis");
        let w = s.weakening(&d).unwrap().expect("a line to drop");
        assert!(!dropped.contains(&w.line), "{w:?} dropped twice");
        dropped.push(w.line);
        s.weaken(&w);
    }
    assert!(realizable, "weakening twice fixes it");
    assert_eq!(dropped.len(), 2);
    assert_eq!(s.weakened().len(), 2);
    assert_eq!(s.source(), TWO_CONFLICTS);
    let text = s.revised_text().unwrap();
    let lines: Vec<&str> = text.split('\n').collect();
    let original: Vec<&str> = TWO_CONFLICTS.split('\n').collect();
    assert_eq!(lines.len(), original.len(), "{text}");
    for (k, (now, then)) in lines.iter().zip(&original).enumerate() {
        if dropped.contains(&(k + 1)) {
            assert!(now.starts_with("# ") && now.ends_with(then), "{now}");
        } else {
            assert_eq!(now, then);
        }
    }
    let file = scratch("weakened").join("two.slugsin");
    std::fs::write(&file, &text).unwrap();
    assert_eq!(solved_from_disk(&file), (true, false));
}

/// `--weaken` writes nothing while the task is still unrealizable: with one round only, one
/// guarantee is dropped and the other conflict remains, so no file is written (it says
/// so); with rounds enough it drops both and writes a realizable file.
#[test]
fn weaken_never_writes_a_still_unrealizable_file() {
    let dir = scratch("weaken");
    std::fs::write(dir.join("two.slugsin"), TWO_CONFLICTS).unwrap();
    let out = specmend(
        &[
            "revise",
            "--yes",
            "--weaken",
            "--max-rounds",
            "1",
            "two.slugsin",
            "-o",
            "out.slugsin",
        ],
        &dir,
    );
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(said.contains(words::WEAKENED_STILL_UNREALIZABLE), "{said}");
    assert!(!dir.join("out.slugsin").exists());
    let out = specmend(
        &[
            "revise",
            "--yes",
            "--weaken",
            "two.slugsin",
            "-o",
            "out.slugsin",
        ],
        &dir,
    );
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{said}");
    assert_eq!(said.matches("Weakening (").count(), 2, "{said}");
    assert_eq!(solved_from_disk(&dir.join("out.slugsin")), (true, false));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A formula accepted but not needed by the final task is left out of the file, and the
/// session says which: here the environment's own assumption `!door_closed` again, accepted
/// beside the deadlock revision that fixes the task.
#[test]
fn formulas_the_final_task_does_not_need_are_left_out() {
    let mut s = open(DOOR_DEADLOCK, "door_dead.toml");
    let first = s.round(&|_| {}).unwrap();
    let again = Revision::new(
        RevisionKind::EnvLiveness,
        "!door_closed'",
        "The door opens again and again.",
    );
    let extra = Proposal {
        revisions: vec![again.clone()],
        cause: Cause::Mined,
        explanation: "The door opens again and again.".into(),
        ..first.proposals[0].clone()
    };
    s.accept(&extra);
    s.accept(&first.proposals[0]);
    let last = s.round(&|_| {}).unwrap();
    assert!(last.report.realizable && !last.report.vacuous);
    let out = s.written_out().unwrap();
    // The extra proposal goes first (it is the oldest); of the deadlock revision, the
    // assumptions about arrivals at x9 the robot's strategy does not need may go too.
    assert_eq!(out.left_out.first(), Some(&again), "{:?}", out.left_out);
    for r in &out.left_out {
        assert_ne!(r.kind, RevisionKind::SysSafety, "{r:?}");
        assert!(
            !out.text.contains(&format!("\"{}\"", r.formula)),
            "{}",
            out.text
        );
    }
    assert!(out.text.contains("-> !door_closed'"), "{}", out.text);
    assert!(
        out.left_out_sentence().unwrap().contains("`!door_closed'`"),
        "{:?}",
        out.left_out_sentence()
    );
    let file = scratch("pruned").join("out.toml");
    std::fs::write(&file, &out.text).unwrap();
    assert_eq!(solved_from_disk(&file), (true, false));
    // Without the deadlock revision the extra formula is all there is: kept, and the task
    // stays unrealizable.
    let mut t = open(DOOR_DEADLOCK, "door_dead.toml");
    t.accept(&extra);
    let round = t.round(&|_| {}).unwrap();
    assert!(!round.report.realizable);
    assert!(t.written_out().unwrap().left_out.is_empty());
}

/// On every spec of `specs/`, what `revise --yes -o` writes is byte for byte the session's
/// text after the same decisions (every proposal accepted, round after round, up to the same
/// round limit), and a file it calls realizable is so when solved from disk.
#[test]
fn revise_writes_the_sessions_text_on_every_spec() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = scratch("every-spec");
    let mut specs: Vec<PathBuf> = std::fs::read_dir(root.join("specs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    specs.sort();
    assert!(specs.len() >= 5);
    let mut revised = 0;
    for spec in &specs {
        let out = dir.join(spec.file_name().unwrap());
        let run = specmend(
            &[
                "revise",
                "--yes",
                spec.to_str().unwrap(),
                "-o",
                out.to_str().unwrap(),
            ],
            root,
        );
        let said = String::from_utf8_lossy(&run.stdout);
        let source = std::fs::read_to_string(spec).unwrap();
        let mut s = open(&source, spec.to_str().unwrap());
        let mut accepted_more = false;
        loop {
            if accepted_more && s.rounds() >= 10 {
                break;
            }
            let round = s.round(&|_| {}).unwrap();
            if round.report.realizable || round.proposals.is_empty() {
                break;
            }
            for p in &round.proposals {
                s.accept(p);
            }
            accepted_more = true;
        }
        s.solve().unwrap();
        let text = s.revised_text().unwrap();
        if text == source {
            assert!(!out.exists(), "{}: {said}", spec.display());
            continue;
        }
        revised += 1;
        let written = std::fs::read_to_string(&out)
            .unwrap_or_else(|e| panic!("{}: {e}\n{said}", spec.display()));
        assert_eq!(written, text, "{}", spec.display());
        if said.contains(words::outcome(true, false, false)) {
            assert_eq!(solved_from_disk(&out), (true, false), "{}", spec.display());
        }
    }
    assert!(revised >= 3, "only {revised} specs revised");
    let _ = std::fs::remove_dir_all(&dir);
}
