//! A write killed at every one of its steps leaves the user's file whole (no crash may lose the
//! user's work): the
//! process is aborted there (`SPECMEND_FAULT=save-kill-<step>`, as a SIGKILL or a power cut
//! would end it: no destructor runs, nothing more is written), and the file then holds either
//! the old text or the new one, byte for byte, never a cut one.

use specmend::save::Step;
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::Command;

fn folder(what: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("specmend-faults-{what}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn example() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/paper_example1.toml"))
        .unwrap()
}

/// `specmend ARGS` with the fault at `step` (or none); its exit status.
fn run(args: &[&str], step: Option<Step>) -> std::process::ExitStatus {
    let mut command = Command::new(env!("CARGO_BIN_EXE_specmend"));
    command.args(args).env_remove("SPECMEND_FAULT");
    if let Some(step) = step {
        command.env("SPECMEND_FAULT", step.fault_name());
    }
    command.output().expect("specmend runs").status
}

/// `revise --yes --in-place` killed at each step: before the rename the spec is the user's
/// text exactly; after it, exactly the revised text a whole run writes.
#[test]
fn an_in_place_revision_killed_at_any_step_leaves_the_spec_whole() {
    let dir = folder("in-place");
    let spec = dir.join("task.toml");
    let original = example();
    // The text a run without faults writes.
    std::fs::write(&spec, &original).unwrap();
    let path = spec.to_str().unwrap();
    assert!(run(&["revise", "--yes", "--in-place", path], None).success());
    let revised = std::fs::read_to_string(&spec).unwrap();
    assert_ne!(revised, original, "the example is revised");
    for step in Step::ALL {
        std::fs::write(&spec, &original).unwrap();
        let status = run(&["revise", "--yes", "--in-place", path], Some(step));
        assert_eq!(
            status.signal(),
            Some(6),
            "{step:?}: the process was killed at the step ({status:?})"
        );
        let now = std::fs::read_to_string(&spec).unwrap();
        let expected = if step == Step::Renamed {
            &revised
        } else {
            &original
        };
        assert!(
            now == *expected,
            "{step:?}: the spec is neither the old text nor the new one whole:\n{now}"
        );
    }
    // The killed runs' temporary files are removed by the next whole write.
    std::fs::write(&spec, &original).unwrap();
    assert!(run(&["revise", "--yes", "--in-place", path], None).success());
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name())
        .collect();
    assert_eq!(left, ["task.toml"], "temporary files are left behind");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `revise -o` and `check --controller` to a new file, killed at each step: the name is
/// either absent or holds the whole output, never part of it.
#[test]
fn a_new_output_killed_at_any_step_is_absent_or_whole() {
    let dir = folder("new-output");
    let spec = dir.join("task.toml");
    std::fs::write(&spec, example()).unwrap();
    let spec = spec.to_str().unwrap();
    // A realizable task, for the controller.
    let realizable = dir.join("revised.toml");
    let realizable = realizable.to_str().unwrap();
    assert!(run(&["revise", "--yes", spec, "-o", realizable], None).success());
    let out = dir.join("out");
    let out_path = out.to_str().unwrap();
    let commands: [&[&str]; 2] = [
        &["revise", "--yes", spec, "-o", out_path],
        &["check", realizable, "--controller", out_path],
    ];
    for args in commands {
        let _ = std::fs::remove_file(&out);
        let whole_run = run(args, None);
        assert!(whole_run.code().is_some(), "{args:?} ran to its end");
        let whole = std::fs::read_to_string(&out).expect("a whole run writes the output");
        for step in Step::ALL {
            let _ = std::fs::remove_file(&out);
            let status = run(args, Some(step));
            assert_eq!(status.signal(), Some(6), "{args:?} {step:?}: {status:?}");
            match std::fs::read_to_string(&out) {
                Ok(now) => assert!(
                    now == whole,
                    "{args:?} {step:?}: a cut output was left:\n{now}"
                ),
                Err(e) => assert_eq!(e.kind(), std::io::ErrorKind::NotFound, "{step:?}"),
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A real SIGKILL at times spread over a whole `revise --yes --in-place` run: whenever it
/// lands, the spec is the old text or the revised one, whole.
#[test]
fn a_sigkill_at_any_moment_of_an_in_place_revision_leaves_the_spec_whole() {
    let dir = folder("sigkill");
    let spec = dir.join("task.toml");
    let original = example();
    std::fs::write(&spec, &original).unwrap();
    let path = spec.to_str().unwrap();
    let started = std::time::Instant::now();
    assert!(run(&["revise", "--yes", "--in-place", path], None).success());
    let whole_run = started.elapsed();
    let revised = std::fs::read_to_string(&spec).unwrap();
    let trials = 24;
    let mut killed = 0;
    for k in 0..trials {
        std::fs::write(&spec, &original).unwrap();
        let mut child = Command::new(env!("CARGO_BIN_EXE_specmend"))
            .args(["revise", "--yes", "--in-place", path])
            .env_remove("SPECMEND_FAULT")
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(whole_run * k / trials);
        let _ = child.kill();
        let status = child.wait().unwrap();
        killed += usize::from(status.signal() == Some(9));
        let now = std::fs::read_to_string(&spec).unwrap();
        assert!(
            now == original || now == revised,
            "trial {k}: the spec was cut by the kill:\n{now}"
        );
    }
    assert!(killed > 0, "no trial killed the process before its end");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A disk that fills halfway through the text (ENOSPC, injected): `revise --in-place`
/// exits 2 saying so, and the spec is whole with no temporary file left (before this was
/// fixed, the spec was cut to its first 4096 bytes).
#[test]
fn a_full_disk_leaves_the_spec_whole_and_says_so() {
    let dir = folder("full");
    let spec = dir.join("task.toml");
    let original = example();
    std::fs::write(&spec, &original).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_specmend"))
        .args(["revise", "--yes", "--in-place", spec.to_str().unwrap()])
        .env("SPECMEND_FAULT", specmend::save::DISK_FULL_FAULT)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let said = String::from_utf8_lossy(&out.stderr);
    assert!(
        said.contains("task.toml") && said.contains("No space left on device"),
        "{said}"
    );
    assert_eq!(std::fs::read_to_string(&spec).unwrap(), original);
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        1,
        "no temporary file is left"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
