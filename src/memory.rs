//! The memory cap (`--memory-cap GIB`, 4 GiB by default): the binary counts every allocation
//! (a counting global allocator, `cap::Cap<System>`, in `main.rs`) and installs its figure
//! here; the long loops (every budgeted BDD operation, the abstraction's tables) ask
//! [`over`] and stop with an error that names what they were building. The allocator itself
//! refuses only past a hard limit above the cap, the last resort (an abort) for a single
//! allocation larger than the checks' spacing. A library user that installs no meter has no
//! cap, and [`over`] costs one atomic load.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The default cap, GiB.
pub const DEFAULT_CAP_GIB: f64 = 4.0;

/// How the process's allocations are counted: bytes in use, and the allocator's hard limit.
#[derive(Clone, Copy, Debug)]
pub struct Meter {
    pub allocated: fn() -> usize,
    pub set_limit: fn(usize),
}

static METER: OnceLock<Meter> = OnceLock::new();
static CAP: AtomicUsize = AtomicUsize::new(usize::MAX);

/// Memory use past the cap: bytes in use when it was noticed, and the cap.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("memory use reached {} MiB, past the cap of {} MiB", .used >> 20, .cap >> 20)]
pub struct Exceeded {
    pub used: usize,
    pub cap: usize,
}

/// Installs the process's meter (once; later calls are ignored).
pub fn install(meter: Meter) {
    let _ = METER.set(meter);
}

/// Sets the cap to `gib` GiB (not finite or not positive: no cap), and the allocator's hard
/// limit to half as much again above it, at least 1 GiB more.
pub fn set_cap_gib(gib: f64) {
    let bytes = if gib.is_finite() && gib > 0.0 {
        (gib * f64::from(1u32 << 30)).min(usize::MAX as f64) as usize
    } else {
        usize::MAX
    };
    CAP.store(bytes, Ordering::Relaxed);
    if let Some(meter) = METER.get() {
        let hard = bytes.saturating_add((bytes / 2).max(1 << 30));
        (meter.set_limit)(hard);
    }
}

/// The bytes in use when they are past the cap.
pub fn over() -> Option<Exceeded> {
    let cap = CAP.load(Ordering::Relaxed);
    if cap == usize::MAX {
        return None;
    }
    let used = (METER.get()?.allocated)();
    (used > cap).then_some(Exceeded { used, cap })
}
