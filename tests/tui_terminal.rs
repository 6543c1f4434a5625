//! The real binary in a real terminal (tmux): open the paper example, accept both revisions
//! with the keyboard, see it become realizable, quit, and check the terminal was restored
//! (the shell's output is back, the UI's frame is gone); and the same after SIGTERM.
//! `.ci/run` installs tmux if missing.

#[allow(dead_code)]
mod external;

use std::process::Command;
use std::time::{Duration, Instant};

/// One tmux session on a socket of its own (tests run in parallel).
struct Terminal {
    socket: String,
    session: String,
}

impl Terminal {
    /// A 110×32 session running `command`, or `None` (off CI) when tmux is not installed.
    fn start(name: &str, command: &str) -> Option<Terminal> {
        if Command::new("tmux").arg("-V").output().is_err() {
            assert!(
                std::env::var_os("CI").is_none(),
                "tmux is missing on CI (.ci/run installs it)"
            );
            eprintln!("tmux is not installed: skipping the terminal test");
            return None;
        }
        let t = Terminal {
            socket: format!("specmend-{name}-{}", std::process::id()),
            session: format!("specmend-{name}-{}", std::process::id()),
        };
        let session = t.session.clone();
        t.tmux(&[
            "new-session",
            "-d",
            "-s",
            &session,
            "-x",
            "110",
            "-y",
            "32",
            command,
        ]);
        Some(t)
    }

    fn tmux(&self, args: &[&str]) -> String {
        let out = Command::new("tmux")
            .args(["-L", &self.socket])
            .args(args)
            .output()
            .expect("tmux runs");
        String::from_utf8_lossy(&out.stdout).into_owned()
    }

    fn keys(&self, keys: &str) {
        self.tmux(&["send-keys", "-t", &self.session, keys]);
    }

    /// A left click at zero-based cell `(x, y)`, as the terminal reports it (SGR encoding).
    fn click(&self, x: u16, y: u16) {
        let press = format!("\x1b[<0;{};{}M", x + 1, y + 1);
        let release = format!("\x1b[<0;{};{}m", x + 1, y + 1);
        for bytes in [press, release] {
            self.tmux(&["send-keys", "-t", &self.session, "-l", &bytes]);
        }
    }

    /// Whether the program in the pane has mouse reporting on.
    fn mouse_on(&self) -> bool {
        self.tmux(&[
            "display-message",
            "-p",
            "-t",
            &self.session,
            "#{mouse_any_flag}",
        ])
        .trim()
            == "1"
    }

    fn screen(&self) -> String {
        self.tmux(&["capture-pane", "-t", &self.session, "-p"])
    }

    /// The screen once `ready` holds for it (the UI synthesizes in the background).
    fn wait(&self, what: &str, ready: impl Fn(&str) -> bool) -> String {
        let start = Instant::now();
        loop {
            let s = self.screen();
            if ready(&s) {
                return s;
            }
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "{what} never happened; the screen is:\n{s}"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    fn wait_for(&self, needle: &str) -> String {
        self.wait(&format!("`{needle}`"), |s| s.contains(needle))
    }
}

impl Drop for Terminal {
    fn drop(&mut self) {
        let session = self.session.clone();
        self.tmux(&["kill-session", "-t", &session]);
    }
}

/// Whether process `pid` has ended (gone, or a zombie its parent has not reaped yet).
fn ended(pid: &str) -> bool {
    match std::fs::read_to_string(format!("/proc/{pid}/stat")) {
        Err(_) => true,
        // `pid (comm) S …`: the state follows the parenthesised name.
        Ok(stat) => stat
            .rsplit_once(") ")
            .is_some_and(|(_, rest)| rest.starts_with('Z') || rest.starts_with('X')),
    }
}

/// The status bar: the last non-empty line.
fn status(screen: &str) -> &str {
    screen
        .lines()
        .rev()
        .find(|l| !l.trim().is_empty())
        .unwrap_or_default()
}

#[test]
fn the_binary_runs_in_a_real_terminal_and_restores_it() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let spec = format!("{}/specs/paper_example1.toml", env!("CARGO_MANIFEST_DIR"));
    let Some(t) = Terminal::start("test", &format!("{bin} {spec}; echo EXITED:$?; sleep 30"))
    else {
        return;
    };
    let first = t.wait_for("UNREALIZABLE");
    assert!(
        first.contains("When within 2.2 m of r2, never set sen to true."),
        "{first}"
    );
    // A click on the map's top-left cell (below the title, inside the border, after a
    // space) selects it; esc leaves the selection.
    assert!(t.mouse_on(), "the UI asks for mouse reports");
    t.click(2, 2);
    let selected = t.wait_for("cell (arrows move, esc leaves)");
    assert!(selected.contains("cell x1 (row 0, column 0)"), "{selected}");
    t.keys("Escape");
    t.wait("the selection to close", |s| !s.contains("esc leaves"));
    t.keys(" ");
    t.wait_for("[ ] livelock:");
    t.keys("j");
    t.keys(" ");
    t.wait_for("round 3 of Algorithm 1");
    // The status bar turns to the new verdict once the worker is done.
    let done = t.wait("the new verdict", |s| {
        status(s).starts_with(" REALIZABLE ") && !status(s).contains("re-synthesizing")
    });
    assert!(done.contains("[x] livelock:"), "{done}");
    t.keys("?");
    t.wait_for("keys (any key closes)");
    // `q` closes the help; in the main view it asks, since two accepted revisions are not
    // written; `d` discards them and quits.
    t.keys("q");
    t.wait("the help to close", |s| {
        !s.contains("keys (any key closes)")
    });
    t.keys("q");
    let asked = t.wait_for("2 accepted revisions are not written.");
    assert!(asked.contains("discard them and quit"), "{asked}");
    t.keys("d");
    let after = t.wait_for("EXITED:");
    assert!(after.contains("EXITED:0"), "{after}");
    assert!(!t.mouse_on(), "mouse reporting is off after quitting");
    assert!(
        !after.contains("workspace") && !after.contains("revisions"),
        "the UI's frame is still on screen after quitting:\n{after}"
    );
}

/// The paper example copied to a folder of its own (named by `what`), so the process running
/// on it can be found ([`process_running`]): the folder and the copy's path.
fn example_of_its_own(what: &str) -> (std::path::PathBuf, String) {
    let dir = std::env::temp_dir().join(format!("specmend-{what}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("task.toml");
    std::fs::copy(
        format!("{}/specs/paper_example1.toml", env!("CARGO_MANIFEST_DIR")),
        &spec,
    )
    .unwrap();
    (dir, spec.display().to_string())
}

/// The process running `bin` on exactly `arg` (read from /proc).
fn process_running(bin: &str, arg: &str) -> Option<String> {
    for entry in std::fs::read_dir("/proc").ok()?.flatten() {
        let Ok(cmdline) = std::fs::read(entry.path().join("cmdline")) else {
            continue;
        };
        let args: Vec<&[u8]> = cmdline.split(|&b| b == 0).collect();
        if args.len() >= 2 && args[0] == bin.as_bytes() && args[1] == arg.as_bytes() {
            return Some(entry.file_name().to_string_lossy().into_owned());
        }
    }
    None
}

/// Whether the terminal shows its cursor.
fn cursor_shown(t: &Terminal) -> bool {
    t.tmux(&["display-message", "-p", "-t", &t.session, "#{cursor_flag}"])
        .trim()
        == "1"
}

/// SIGTERM, SIGHUP and SIGINT each end the UI with the terminal restored: the shell's
/// screen back, mouse reporting off, the cursor shown (it once stayed hidden).
#[test]
fn sigterm_sighup_and_sigint_restore_the_terminal() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    for (signal, code) in [("TERM", 143), ("HUP", 129), ("INT", 130)] {
        let (dir, spec) = example_of_its_own(&format!("sig{signal}"));
        let name = format!("sig{signal}");
        let Some(t) = Terminal::start(&name, &format!("{bin} {spec}; echo EXITED:$?; sleep 30"))
        else {
            return;
        };
        t.wait_for("UNREALIZABLE");
        assert!(!cursor_shown(&t), "the UI hides the cursor");
        let pid = process_running(bin, &spec).expect("the UI's process");
        Command::new("kill")
            .args([&format!("-{signal}"), &pid])
            .status()
            .expect("kill runs");
        let s = t.wait_for("EXITED:");
        assert!(s.contains(&format!("EXITED:{code}")), "SIG{signal}: {s}");
        assert!(
            !s.contains("workspace"),
            "SIG{signal}: the UI is still on screen:\n{s}"
        );
        assert!(!t.mouse_on(), "SIG{signal}: mouse reporting is off");
        assert!(cursor_shown(&t), "SIG{signal}: the cursor is shown");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// A panic on the UI thread (a bug, injected here) restores the terminal before its report
/// is printed: the report is readable on the shell's screen, the cursor shown, mouse
/// reporting off.
#[test]
fn a_panic_in_the_ui_restores_the_terminal() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let spec = format!("{}/specs/paper_example1.toml", env!("CARGO_MANIFEST_DIR"));
    let command = format!("SPECMEND_FAULT=ui-panic {bin} {spec}; echo EXITED:$?; sleep 30");
    let Some(t) = Terminal::start("uipanic", &command) else {
        return;
    };
    let s = t.wait_for("EXITED:");
    assert!(s.contains("EXITED:101"), "{s}");
    assert!(
        s.contains("injected fault"),
        "the panic's report is shown:\n{s}"
    );
    assert!(!s.contains("workspace"), "the UI is still on screen:\n{s}");
    assert!(!t.mouse_on());
    assert!(cursor_shown(&t));
}

/// The why view in the real binary: a door grid whose robot may never enter the door (the
/// only way to room B) opens on the why view by itself, quoting the core's lines with their
/// line numbers; `j` selects the goal `B`, `e` runs `$EDITOR +LINE FILE` (a script that
/// records its arguments) and the UI comes back; `q` quits.
#[test]
fn the_why_view_quotes_the_lines_at_fault_and_edits_at_one() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let dir = std::env::temp_dir().join(format!("specmend-why-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let source = std::fs::read_to_string(format!(
        "{}/specs/door_grid.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let door = r#"safety = ["!door_open' -> !door'"]"#;
    assert!(source.contains(door));
    let source = source.replace(door, r#"safety = ["!door'"]"#);
    let line = |needle: &str| source.lines().position(|l| l.contains(needle)).unwrap() + 1;
    let (door_line, goal_line) = (
        line(r#"safety = ["!door'"]"#),
        line(r#"liveness = ["A", "B"]"#),
    );
    let spec = dir.join("task.toml");
    std::fs::write(&spec, &source).unwrap();
    let args = dir.join("editor-args");
    let editor = dir.join("editor.sh");
    std::fs::write(
        &editor,
        format!("#!/bin/sh\nprintf '%s\\n' \"$@\" > {}\n", args.display()),
    )
    .unwrap();
    Command::new("chmod")
        .args(["+x", &editor.display().to_string()])
        .status()
        .expect("chmod runs");
    // An editor command with words of its own, as `code --wait` or `vi -n` is.
    let command = format!(
        "env -u VISUAL EDITOR='{} --wait' {bin} {}; echo EXITED:$?; sleep 30",
        editor.display(),
        spec.display()
    );
    let Some(t) = Terminal::start("why", &command) else {
        return;
    };
    t.wait_for("┌ why: unrealizable; the robot is to blame ");
    // Each row's start, which fits on one screen row: the place, the formula, the role and
    // what deleting the line does to the core (the file's label may wrap onto the next).
    let door_row =
        format!("line {door_line}  sys.safety #1  !door'  (conflict · core → realizable");
    let goal_row = format!("line {goal_line}  sys.liveness #2  B  (conflict · core → realizable");
    let shown = t.wait_for(&goal_row);
    assert!(shown.contains(&door_row), "{shown}");
    t.keys("j");
    t.keys("e");
    t.wait_for("back from");
    let recorded = std::fs::read_to_string(&args).expect("the editor ran");
    assert_eq!(
        recorded,
        format!("--wait\n+{goal_line}\n{}\n", spec.display()),
        "the editor opens the file at the selected line"
    );
    // `q` leaves the why view; in the main view it quits (nothing accepted to lose).
    t.keys("q");
    t.wait("the why view to close", |s| !s.contains("┌ why: "));
    t.keys("q");
    let after = t.wait_for("EXITED:");
    assert!(after.contains("EXITED:0"), "{after}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The theme follows the terminal's light background (`COLORFGBG`), `t` is remembered in the
/// config directory for the next run, and a bad `--theme` is an error before the terminal is
/// taken over.
#[test]
fn the_theme_follows_the_terminal_and_the_last_choice() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let dir = std::env::temp_dir().join(format!("specmend-theme-e2e-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let spec = format!("{}/specs/paper_example1.toml", env!("CARGO_MANIFEST_DIR"));
    let config = dir.join("config");
    let run = |name: &str, env: &str| {
        let command = format!(
            "env XDG_CONFIG_HOME={} {env} {bin} {spec}; echo EXITED:$?; sleep 30",
            config.display()
        );
        Terminal::start(name, &command)
    };
    let Some(t) = run("light", "COLORFGBG='0;15'") else {
        return;
    };
    let first = t.wait_for("UNREALIZABLE");
    // The status bar wraps: compare with the words run together.
    let words = first.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        words.contains("light theme: the terminal's background is light"),
        "{first}"
    );
    // `t` goes from light to the next theme, which is remembered.
    t.keys("t");
    t.wait_for("theme: high-contrast");
    t.keys("q");
    t.wait_for("EXITED:0");
    drop(t);
    let remembered = std::fs::read_to_string(config.join("specmend/theme")).unwrap();
    assert_eq!(remembered.trim(), "high-contrast");
    // The next run starts on it, whatever the terminal says.
    let Some(t) = run("again", "COLORFGBG='0;15'") else {
        return;
    };
    let again = t.wait_for("UNREALIZABLE");
    assert!(!again.contains("light theme"), "{again}");
    t.keys("t");
    t.wait_for("theme: dark");
    t.keys("q");
    t.wait_for("EXITED:0");
    drop(t);
    // A bad --theme: exit 2 and the reason, before the UI takes the terminal.
    let command = format!("{bin} --theme no-such-theme {spec}; echo EXITED:$?; sleep 30");
    let Some(t) = Terminal::start("badtheme", &command) else {
        return;
    };
    let after = t.wait_for("EXITED:");
    assert!(after.contains("EXITED:2"), "{after}");
    assert!(after.contains("theme `no-such-theme`"), "{after}");
    assert!(!after.contains("workspace"), "{after}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// SIGTSTP gives the terminal back (the shell's screen, mouse reporting off, the cursor
/// shown) before the process stops; SIGCONT takes it again and redraws the whole UI.
/// SIGTERM afterwards leaves the cursor visible, as after any other ending.
#[test]
fn suspend_and_resume_give_the_terminal_back_and_take_it_again() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let (dir, spec) = example_of_its_own("tstp");
    let Some(t) = Terminal::start(
        "tstp",
        &format!("echo SHELL-BEFORE; {bin} {spec}; echo EXITED:$?; sleep 30"),
    ) else {
        return;
    };
    t.wait_for("UNREALIZABLE");
    let pid = process_running(bin, &spec).expect("the UI's process");
    let signal = |name: &str| {
        Command::new("kill")
            .args([name, &pid])
            .status()
            .expect("kill runs");
    };
    signal("-TSTP");
    let stopped = t.wait("the shell's screen", |s| s.contains("SHELL-BEFORE"));
    assert!(!stopped.contains("workspace"), "{stopped}");
    assert!(!t.mouse_on(), "mouse reporting is off while stopped");
    assert!(cursor_shown(&t), "the cursor is shown while stopped");
    let state = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap();
    let state = state
        .rsplit(')')
        .next()
        .unwrap()
        .split_whitespace()
        .next()
        .unwrap()
        .to_string();
    assert_eq!(state, "T", "the process is stopped");
    signal("-CONT");
    let back = t.wait("the UI to come back", |s| s.contains("workspace"));
    assert!(back.contains("UNREALIZABLE"), "{back}");
    assert!(t.mouse_on(), "mouse reporting is on again");
    signal("-TERM");
    let after = t.wait_for("EXITED:");
    assert!(after.contains("EXITED:143"), "{after}");
    assert!(cursor_shown(&t), "the cursor is visible after SIGTERM");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A panic in the worker (a bug, injected here) is shown in the UI as an internal error; the
/// terminal stays the UI's (not half restored under a running UI), and `q` then quits
/// cleanly (a bug in the worker never takes the terminal down with it).
#[test]
fn a_panic_in_the_worker_is_shown_in_the_ui() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let spec = format!("{}/specs/paper_example1.toml", env!("CARGO_MANIFEST_DIR"));
    let command = format!("SPECMEND_FAULT=worker-panic {bin} {spec}; echo EXITED:$?; sleep 30");
    let Some(t) = Terminal::start("panic", &command) else {
        return;
    };
    let shown = t.wait_for("internal error");
    let words = shown.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(words.contains("a bug in specmend"), "{shown}");
    assert!(
        shown.contains("workspace"),
        "the UI is still drawn:\n{shown}"
    );
    assert!(
        !shown.contains("panicked at"),
        "no panic report over the UI:\n{shown}"
    );
    assert!(t.mouse_on(), "the UI still has the terminal");
    t.keys("r");
    t.wait_for("internal error");
    t.keys("q");
    let after = t.wait_for("EXITED:");
    assert!(after.contains("EXITED:0"), "{after}");
    assert!(!t.mouse_on());
}

/// The screen's text with its whitespace folded (the status bar wraps long messages).
fn words(screen: &str) -> String {
    screen.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The watched file survives anything (the UI outlives whatever happens to its file), with the real
/// binary, the real watcher and a real terminal: deleted, its folder removed and re-created,
/// replaced by a directory, by a dangling symbolic link, by 50 MB of bytes that are not UTF-8, by a
/// 50 MB task, made unreadable, saved 100 times in one second. After each the UI answers a key (the
/// help opens and closes), says what happened, keeps the last good verdict on screen, and recovers
/// when a good file returns.
#[test]
fn the_watched_file_survives_anything() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let (dir, spec) = example_of_its_own("survive");
    let file = std::path::PathBuf::from(&spec);
    let original = std::fs::read_to_string(&file).unwrap();
    let relaxed = original.replace("safety = [\"sen' -> !r2'\"]", "safety = []");
    assert_ne!(
        relaxed, original,
        "the example's guarantee is where this test expects it"
    );
    let Some(t) = Terminal::start(
        "survive",
        &format!("{bin} {spec}; echo EXITED:$?; sleep 30"),
    ) else {
        return;
    };
    t.wait_for("UNREALIZABLE");
    let verdict = |realizable: bool| {
        move |s: &str| {
            // The status bar wraps over up to three rows; the verdict starts its first.
            let word = if realizable {
                " REALIZABLE "
            } else {
                " UNREALIZABLE "
            };
            let bar: Vec<&str> = s
                .lines()
                .rev()
                .filter(|l| !l.trim().is_empty())
                .take(3)
                .collect();
            bar.iter().any(|l| l.starts_with(word)) && !s.contains("synthesizing")
        }
    };
    // Saved the way editors do: a new file renamed over the old one.
    let save = |text: &str| {
        std::fs::create_dir_all(&dir).unwrap();
        let temporary = dir.join("task.toml.tmp");
        std::fs::write(&temporary, text).unwrap();
        std::fs::rename(&temporary, &file).unwrap();
    };
    let answers_a_key = |t: &Terminal| {
        t.keys("?");
        t.wait_for("keys (any key closes)");
        t.keys("q");
        t.wait("the help to close", |s| {
            !s.contains("keys (any key closes)")
        });
    };
    let clear = |file: &std::path::Path| {
        if file.is_dir() {
            std::fs::remove_dir(file).unwrap();
        } else if file.symlink_metadata().is_ok() {
            std::fs::remove_file(file).unwrap();
        }
    };
    save(&relaxed);
    t.wait("the relaxed task's verdict", verdict(true));
    // What happens to the file, how, and what the UI then says.
    type Disruption<'a> = (&'a str, Box<dyn Fn() + 'a>, &'a str);
    let disruptions: Vec<Disruption> = vec![
        ("deleted", Box::new(|| clear(&file)), "the file is gone"),
        (
            // The OS drops the watch on a removed folder; the re-created one is new.
            "in a folder removed and re-created",
            Box::new(|| std::fs::remove_dir_all(&dir).unwrap()),
            "the file is gone",
        ),
        (
            "a directory",
            Box::new(|| std::fs::create_dir(&file).unwrap()),
            "the file is now a directory",
        ),
        (
            "a dangling link",
            Box::new(|| std::os::unix::fs::symlink(dir.join("nothing.toml"), &file).unwrap()),
            "the file is gone",
        ),
        (
            "50 MB that are not UTF-8",
            Box::new(|| {
                let bytes: Vec<u8> = (0..50_000_000u32)
                    .map(|i| (i.wrapping_mul(2_654_435_761) >> 24) as u8 | 0x80)
                    .collect();
                std::fs::write(&file, bytes).unwrap();
            }),
            "not UTF-8",
        ),
    ];
    for (what, disrupt, said) in &disruptions {
        clear(&file);
        disrupt();
        let shown = t.wait(&format!("the UI to say the file is {what}"), |s| {
            words(s).contains(said)
        });
        assert!(
            verdict(true)(&shown),
            "{what}: the last good verdict stays:\n{shown}"
        );
        answers_a_key(&t);
        clear(&file);
        // A good file returns: read again, the message gone.
        save(if *what == "deleted" {
            &original
        } else {
            &relaxed
        });
        let back = t.wait(&format!("recovery after {what}"), |s| {
            !words(s).contains(said) && verdict(*what != "deleted")(s)
        });
        assert!(!words(&back).contains("cannot be read"), "{back}");
        if *what == "deleted" {
            save(&relaxed);
            t.wait("the relaxed verdict again", verdict(true));
        }
    }
    // A 50 MB task (the example and 50 MB of comments): the UI answers keys while it is
    // read and solved, and then shows its verdict.
    let mut big = original.clone();
    let comment = format!("# {}\n", "x".repeat(998));
    big.reserve(50_000_000);
    while big.len() < 50_000_000 {
        big.push_str(&comment);
    }
    save(&big);
    answers_a_key(&t);
    t.wait("the 50 MB task's verdict", verdict(false));
    // Unreadable: only when not root (root reads any file).
    let root = Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0");
    if !root {
        use std::os::unix::fs::PermissionsExt;
        save(&relaxed);
        t.wait("the relaxed verdict", verdict(true));
        std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o000)).unwrap();
        std::fs::write(dir.join("touch"), "").unwrap();
        save_metadata_event(&file);
        t.wait("the UI to say the file cannot be read", |s| {
            words(s).contains("cannot be read")
        });
        std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o644)).unwrap();
    }
    // 100 saves in one second settle on the last.
    for k in 0..100 {
        save(if k % 2 == 0 { &original } else { &relaxed });
        std::thread::sleep(Duration::from_millis(10));
    }
    save(&original);
    let settled = t.wait("the last save's verdict", verdict(false));
    let settled = words(&settled);
    assert!(
        !settled.contains("the file is") && !settled.contains("cannot be read"),
        "{settled}"
    );
    answers_a_key(&t);
    t.keys("q");
    let after = t.wait_for("EXITED:");
    assert!(after.contains("EXITED:0"), "{after}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A change of the file's permissions is an event for the watcher (inotify's attribute
/// change); touching it makes sure one is sent.
fn save_metadata_event(file: &std::path::Path) {
    let _ = Command::new("touch").arg("-c").arg(file).status();
}

/// A terminal resized to 1×1 and back does not end the UI (it once did): it draws what fits
/// and the whole frame again at the old size.
#[test]
fn a_one_by_one_terminal_and_back() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let spec = format!("{}/specs/paper_example1.toml", env!("CARGO_MANIFEST_DIR"));
    let Some(t) = Terminal::start("tiny", &format!("{bin} {spec}; echo EXITED:$?; sleep 30"))
    else {
        return;
    };
    t.wait_for("UNREALIZABLE");
    for (x, y) in [
        ("1", "1"),
        ("2", "1"),
        ("1", "3"),
        ("7", "2"),
        ("110", "32"),
    ] {
        t.tmux(&["resize-window", "-t", &t.session, "-x", x, "-y", y]);
        std::thread::sleep(Duration::from_millis(300));
        assert!(
            !t.screen().contains("EXITED:"),
            "the UI ended at {x}×{y}:\n{}",
            t.screen()
        );
    }
    let back = t.wait("the whole frame again", |s| s.contains("workspace"));
    assert!(back.contains("UNREALIZABLE"), "{back}");
    t.keys("q");
    let after = t.wait_for("EXITED:");
    assert!(after.contains("EXITED:0"), "{after}");
}

/// Closing the terminal (tmux kills the session: the pane's terminal hangs up, as an ssh
/// drop does) ends the UI, whether it is idle or synthesizing, instead of leaving it spinning
/// on a dead terminal: SIGHUP restores what it can without panicking on the failed writes,
/// and the input thread treats a terminal that fails as closed.
#[test]
fn the_ui_ends_when_its_terminal_closes() {
    let bin = env!("CARGO_BIN_EXE_specmend");
    let dir = std::env::temp_dir().join(format!("specmend-hangup-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, spec, on_screen) in [
        ("idle", "paper_example1.toml", "UNREALIZABLE"),
        ("busy", "door_unicycle.toml", "workspace"),
    ] {
        let pid_file = dir.join(format!("{name}.pid"));
        let spec = format!("{}/specs/{spec}", env!("CARGO_MANIFEST_DIR"));
        let command = format!("echo $$ > {}; exec {bin} {spec}", pid_file.display());
        let Some(t) = Terminal::start(&format!("hangup-{name}"), &command) else {
            return;
        };
        t.wait_for(on_screen);
        let pid = std::fs::read_to_string(&pid_file)
            .unwrap()
            .trim()
            .to_string();
        assert!(!ended(&pid), "{name}: the UI runs");
        drop(t);
        let start = Instant::now();
        while !ended(&pid) && start.elapsed() < Duration::from_secs(20) {
            std::thread::sleep(Duration::from_millis(50));
        }
        let still = !ended(&pid);
        if still {
            let _ = Command::new("kill").args(["-9", &pid]).status();
        }
        assert!(!still, "{name}: the UI outlived its terminal");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A Spectra user opens a benchmark file of the Spectra corpus (SYNTECH15's
/// `HumanoidLTL_531`, unrealizable) and reads, in the terminal alone, what the environment
/// does to win (the execution pane: its input by the enumeration's value name, the goal it
/// keeps the robot from, the deadlock) and, in the why view, which guarantees conflict (the
/// file's own lines, with their numbers) and who is to blame.
#[test]
fn a_spectra_benchmark_is_read_in_the_terminal() {
    let file = external::path("spectra")
        .join("SYNTECH15/unrealizable/HumanoidLTL_531_Humanoid_unrealizable.spectra");
    if !file.is_file() {
        eprintln!("skipped: no Spectra corpus at {}", file.display());
        return;
    }
    let bin = env!("CARGO_BIN_EXE_specmend");
    let command = format!("{bin} {}; echo EXITED:$?; sleep 30", file.display());
    let Some(t) = Terminal::start("spectra", &command) else {
        return;
    };
    let main = t.wait_for("the environment keeps the robot from GF (moveMode=FWD)");
    let text = words(&main);
    assert!(text.contains("inputs Obstacle=CLEAR"), "{main}");
    assert!(text.contains("moveMode=FWD"), "{main}");
    assert!(text.contains("deadlock here"), "{main}");
    assert!(
        text.contains("Assume that once Obstacle is CLEAR it stays so"),
        "{main}"
    );
    t.keys("y");
    let why = t.wait_for("┌ why: unrealizable; the environment is to blame");
    // Twelve lines, each once: the past-time variable of line 54 (`Y(moveMode = …)`) is the
    // reader's, not a line of its own.
    assert!(words(&why).contains("core (12 lines)"), "{why}");
    // The core's first lines are the file's own guarantees, by line number.
    assert!(
        words(&why).contains("line 14 SYS_TRANS #1 G((state = Q0 & moveMode = FWD &"),
        "{why}"
    );
    t.keys("q");
    t.wait("the why view to close", |s| !s.contains("┌ why: "));
    t.keys("q");
    let after = t.wait_for("EXITED:");
    assert!(after.contains("EXITED:0"), "{after}");
}
