//! The binary: the counting allocator behind the memory cap (`specmend::memory`), then the CLI.

use cap::Cap;
use std::alloc::System;

#[global_allocator]
static ALLOCATOR: Cap<System> = Cap::new(System, usize::MAX);

fn main() {
    specmend::memory::install(specmend::memory::Meter {
        allocated: || ALLOCATOR.allocated(),
        set_limit: |bytes| {
            let _ = ALLOCATOR.set_limit(bytes);
        },
    });
    std::process::exit(specmend::cli::run());
}
