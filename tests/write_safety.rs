//! A write keeps what the file was (its kind, its links, its owner and mode): a device or FIFO is
//! refused even with `--force` and stays what it was, a hard-linked file is refused rather than
//! split from its other names, a replaced file keeps its owner and mode (and its temporary copy is
//! never more readable than it), and a name of up to 255 bytes can be written. Driven through the
//! real binary, as the user meets it.

mod common;

use common::specmend;
use specmend::save::Step;
use std::os::unix::fs::{FileTypeExt, MetadataExt};
use std::os::unix::process::ExitStatusExt;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh folder holding `task.toml`, a copy of the paper's example; the folder and the copy.
fn example_in(what: &str) -> (PathBuf, PathBuf) {
    let dir = std::env::temp_dir().join(format!("specmend-writes-{what}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("task.toml");
    std::fs::write(&spec, example()).unwrap();
    (dir, spec)
}

fn example() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("specs/paper_example1.toml"))
        .unwrap()
}

fn s(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Whether this process may give files to other users (the tests run as root here; elsewhere
/// the parts that need it say they are skipped).
fn is_root(dir: &Path) -> bool {
    let probe = dir.join("probe");
    std::fs::write(&probe, "").unwrap();
    let root = std::fs::metadata(&probe).unwrap().uid() == 0;
    std::fs::remove_file(&probe).unwrap();
    if !root {
        eprintln!("not root: the parts of this test that change owners are skipped");
    }
    root
}

fn chown(path: &Path, owner: u32) {
    std::os::unix::fs::chown(path, Some(owner), Some(owner)).unwrap();
}

fn chmod(path: &Path, mode: u32) {
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(mode)).unwrap();
}

/// `revise --in-place` of a file of 1234:1234 mode 0640 leaves it 1234:1234 0640, so its owner
/// can still read it (it became root:root 0640).
#[test]
fn an_in_place_revision_keeps_the_owner_and_the_mode() {
    let (dir, spec) = example_in("owner");
    if !is_root(&dir) {
        return;
    }
    chown(&spec, 1234);
    chmod(&spec, 0o640);
    let out = specmend(&["revise", "--yes", "--in-place", s(&spec)]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_ne!(
        std::fs::read_to_string(&spec).unwrap(),
        example(),
        "revised"
    );
    let meta = std::fs::metadata(&spec).unwrap();
    assert_eq!((meta.uid(), meta.gid()), (1234, 1234), "the owner is kept");
    assert_eq!(meta.mode() & 0o7777, 0o640, "the mode is kept");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--in-place` on a file with another hard link, and `-o THAT_LINK --force`, are refused
/// saying why: replacing the name would leave the other name holding the old text (it did).
/// Both names keep the one file and its text.
#[test]
fn a_hard_linked_file_is_refused_and_both_names_keep_one_text() {
    let (dir, spec) = example_in("hard-link");
    let other = dir.join("shared.toml");
    std::fs::hard_link(&spec, &other).unwrap();
    let revised = dir.join("revised.toml");
    let runs: [&[&str]; 2] = [
        &["revise", "--yes", "--in-place", s(&spec)],
        &["revise", "--yes", s(&revised), "-o", s(&other), "--force"],
    ];
    std::fs::write(&revised, example()).unwrap();
    for args in runs {
        let out = specmend(args);
        let said = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {said}");
        let named = if args.contains(&"--in-place") {
            s(&spec)
        } else {
            s(&other)
        };
        assert!(
            said.contains(named) && said.contains("hard link"),
            "{args:?}: the path and the reason: {said}"
        );
        for name in [&spec, &other] {
            assert_eq!(
                std::fs::read_to_string(name).unwrap(),
                example(),
                "{args:?}"
            );
        }
        let (a, b) = (
            std::fs::metadata(&spec).unwrap(),
            std::fs::metadata(&other).unwrap(),
        );
        assert_eq!(
            (a.ino(), a.nlink()),
            (b.ino(), 2),
            "{args:?}: still one file"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `check --controller FIFO --force` and `revise -o FIFO --force` are refused naming the path
/// and what it is, and the FIFO is still a FIFO (it became a regular file of mode 0666); the
/// same for a character device made for the test (as `/dev/null` is one).
#[test]
fn a_fifo_or_a_device_is_refused_even_with_force_and_stays_what_it_was() {
    let (dir, spec) = example_in("special");
    let realizable = dir.join("revised.toml");
    let made = specmend(&["revise", "--yes", s(&spec), "-o", s(&realizable)]);
    assert_eq!(made.status.code(), Some(0));
    let fifo = dir.join("pipe");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let mut targets = vec![(fifo, "FIFO")];
    if is_root(&dir) {
        let device = dir.join("null");
        let made = Command::new("mknod")
            .arg(&device)
            .args(["c", "1", "3"])
            .status();
        // Root in a container may still lack the right to make devices (CAP_MKNOD).
        if made.is_ok_and(|status| status.success()) {
            targets.push((device, "character device"));
        } else {
            eprintln!("mknod refused: the character device part of this test is skipped");
        }
    }
    for (target, kind) in &targets {
        let runs: [&[&str]; 2] = [
            &[
                "check",
                s(&realizable),
                "--controller",
                s(target),
                "--force",
            ],
            &["revise", "--yes", s(&spec), "-o", s(target), "--force"],
        ];
        for args in runs {
            let out = specmend(args);
            let said = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{args:?}: {said}");
            assert!(
                said.contains(s(target)) && said.contains(kind),
                "{args:?}: the path and what it is: {said}"
            );
            let still = std::fs::symlink_metadata(target).unwrap().file_type();
            let same_kind = if *kind == "FIFO" {
                still.is_fifo()
            } else {
                still.is_char_device()
            };
            assert!(same_kind, "{args:?}: {target:?} is now {still:?}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A file name of 250 bytes is revised in place and written by `-o` (the temporary name
/// once took the name plus a suffix, past the 255 bytes a name may have), and its revised
/// copy gets a name cut to fit.
#[test]
fn a_file_name_of_250_bytes_is_written() {
    let (dir, spec) = example_in("long-name");
    let long = dir.join(format!("{}.toml", "t".repeat(245)));
    assert_eq!(long.file_name().unwrap().len(), 250);
    std::fs::rename(&spec, &long).unwrap();
    // With no -o, a revised copy beside it, its name cut to fit.
    let out = specmend(&["revise", "--yes", s(&long)]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let copies: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().ends_with(".revised.toml"))
        .collect();
    assert_eq!(copies.len(), 1, "one revised copy");
    let copied = std::fs::read_to_string(copies[0].path()).unwrap();
    std::fs::remove_file(copies[0].path()).unwrap();
    let out = specmend(&["revise", "--yes", "--in-place", s(&long)]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let revised = std::fs::read_to_string(&long).unwrap();
    assert_ne!(revised, example());
    assert_eq!(
        copied, revised,
        "the copy and the in-place text are one revision"
    );
    std::fs::write(&spec, example()).unwrap();
    let copy = dir.join(format!("{}.toml", "c".repeat(245)));
    let out = specmend(&["revise", "--yes", s(&spec), "-o", s(&copy)]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        std::fs::read_to_string(&copy).unwrap(),
        revised,
        "the same revision"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// A private spec (0600, of 1234:1234 where the tests may give it away) revised in place is
/// killed at each step before the rename: the temporary file then in the folder is never
/// readable by others, nor anyone's but the spec's owner (it was 0644 and root's until the
/// end).
#[test]
fn the_temporary_copy_of_a_private_file_is_never_more_open_than_it() {
    let (dir, spec) = example_in("private");
    let root = is_root(&dir);
    if root {
        chown(&spec, 1234);
    }
    chmod(&spec, 0o600);
    let before_rename = Step::ALL.iter().filter(|step| {
        !matches!(step, Step::Checked | Step::Renamed) // no temporary yet, or none left
    });
    for &step in before_rename {
        let status = Command::new(env!("CARGO_BIN_EXE_specmend"))
            .args(["revise", "--yes", "--in-place", s(&spec)])
            .env("SPECMEND_FAULT", step.fault_name())
            .output()
            .unwrap()
            .status;
        assert_eq!(status.signal(), Some(6), "{step:?}: killed there");
        let temporaries: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .flatten()
            .filter(|e| e.file_name() != "task.toml")
            .collect();
        assert_eq!(temporaries.len(), 1, "{step:?}: one temporary file");
        let meta = temporaries[0].metadata().unwrap();
        assert_eq!(meta.mode() & 0o077, 0, "{step:?}: mode {:o}", meta.mode());
        if root {
            assert_eq!((meta.uid(), meta.gid()), (1234, 1234), "{step:?}: owner");
        }
        std::fs::remove_file(temporaries[0].path()).unwrap();
        assert_eq!(std::fs::read_to_string(&spec).unwrap(), example());
    }
    let _ = std::fs::remove_dir_all(&dir);
}
