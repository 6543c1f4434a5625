//! The real binary in a real terminal (tmux): open the paper example, accept both revisions
//! with the keyboard, see it become realizable, quit, and check the terminal was restored
//! (the shell's output is back, the UI's frame is gone). `.ci/run` installs tmux if missing.

use std::process::Command;
use std::time::{Duration, Instant};

fn tmux(args: &[&str]) -> String {
    let out = Command::new("tmux").args(args).output().expect("tmux runs");
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn the_binary_runs_in_a_real_terminal_and_restores_it() {
    if Command::new("tmux").arg("-V").output().is_err() {
        assert!(
            std::env::var_os("CI").is_none(),
            "tmux is missing on CI (.ci/run installs it)"
        );
        eprintln!("tmux is not installed: skipping the terminal test");
        return;
    }
    let session = format!("specmend-test-{}", std::process::id());
    let socket = format!("specmend-{}", std::process::id());
    let bin = env!("CARGO_BIN_EXE_specmend");
    let spec = format!("{}/specs/paper_example1.toml", env!("CARGO_MANIFEST_DIR"));
    let command = format!("{bin} {spec}; echo EXITED:$?; sleep 30");
    let t = |args: &[&str]| {
        let mut full = vec!["-L", socket.as_str()];
        full.extend_from_slice(args);
        tmux(&full)
    };
    t(&[
        "new-session",
        "-d",
        "-s",
        &session,
        "-x",
        "110",
        "-y",
        "32",
        &command,
    ]);
    let shot = |needle: &str| {
        let start = Instant::now();
        loop {
            let s = t(&["capture-pane", "-t", &session, "-p"]);
            if s.contains(needle) {
                return s;
            }
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "`{needle}` never appeared; the screen is:\n{s}"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    };
    let first = shot("UNREALIZABLE");
    assert!(
        first.contains("When within 2.2 m of r2, never set sen to true."),
        "{first}"
    );
    t(&["send-keys", "-t", &session, " "]);
    shot("[ ] livelock:");
    t(&["send-keys", "-t", &session, "j"]);
    t(&["send-keys", "-t", &session, " "]);
    shot("round 3 of Algorithm 1");
    // The status bar (the last line) turns to the new verdict once the worker is done.
    let start = Instant::now();
    loop {
        let s = t(&["capture-pane", "-t", &session, "-p"]);
        let status = s
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .unwrap_or_default();
        if status.starts_with(" REALIZABLE ") && !status.contains("re-synthesizing") {
            assert!(s.contains("[x] livelock:"), "{s}");
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "never realizable:\n{s}"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    t(&["send-keys", "-t", &session, "?"]);
    shot("keys (any key closes)");
    t(&["send-keys", "-t", &session, "q"]);
    let after = shot("EXITED:");
    assert!(after.contains("EXITED:0"), "{after}");
    assert!(
        !after.contains("workspace") && !after.contains("revisions"),
        "the UI's frame is still on screen after quitting:\n{after}"
    );
    t(&["kill-session", "-t", &session]);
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

#[test]
fn sigterm_restores_the_terminal() {
    if Command::new("tmux").arg("-V").output().is_err() {
        assert!(std::env::var_os("CI").is_none(), "tmux is missing on CI");
        return;
    }
    let session = format!("specmend-term-{}", std::process::id());
    let socket = format!("specmend-term-{}", std::process::id());
    let bin = env!("CARGO_BIN_EXE_specmend");
    // A copy with a name of its own, so the process can be found.
    let dir = std::env::temp_dir().join(format!("specmend-term-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("task.toml");
    std::fs::copy(
        format!("{}/specs/paper_example1.toml", env!("CARGO_MANIFEST_DIR")),
        &spec,
    )
    .unwrap();
    let spec = spec.display().to_string();
    let command = format!("{bin} {spec}; echo EXITED:$?; sleep 30");
    let t = |args: &[&str]| {
        let mut full = vec!["-L", socket.as_str()];
        full.extend_from_slice(args);
        tmux(&full)
    };
    t(&[
        "new-session",
        "-d",
        "-s",
        &session,
        "-x",
        "110",
        "-y",
        "32",
        &command,
    ]);
    let start = Instant::now();
    while !t(&["capture-pane", "-t", &session, "-p"]).contains("UNREALIZABLE") {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the UI never drew"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    let pid = process_running(bin, &spec).expect("the UI's process");
    Command::new("kill")
        .args(["-TERM", &pid])
        .status()
        .expect("kill runs");
    let start = Instant::now();
    loop {
        let s = t(&["capture-pane", "-t", &session, "-p"]);
        if s.contains("EXITED:") {
            assert!(s.contains("EXITED:143"), "{s}");
            assert!(!s.contains("workspace"), "the UI is still on screen:\n{s}");
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "not terminated:\n{s}"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
    t(&["kill-session", "-t", &session]);
    let _ = std::fs::remove_dir_all(&dir);
}
