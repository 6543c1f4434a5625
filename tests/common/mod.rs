//! What the tests that run the built binary share: one way to run it.
// Each test crate uses its own part of this module.
#![allow(dead_code)]

use std::path::Path;
use std::process::{Command, Output};

/// A command for the built `specmend` binary, without the fault injection a test of this
/// process may have set (`SPECMEND_FAULT` is for the tests that ask for a fault).
pub fn command() -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_specmend"));
    command.env_remove("SPECMEND_FAULT");
    command
}

/// Runs the binary with `args` in the project's folder, so the paths of `specs/` resolve.
pub fn specmend(args: &[&str]) -> Output {
    specmend_in(args, Path::new(env!("CARGO_MANIFEST_DIR")))
}

/// Runs the binary with `args` in `dir`.
pub fn specmend_in(args: &[&str], dir: &Path) -> Output {
    command()
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run specmend")
}
