//! The independent referee: an explicit-state GR(1) solver for grid tasks, its own formulas,
//! a generator of random small tasks, and hand-made tasks with hand-derived verdicts.
//! It shares no code with `specmend`.

// The replay tests' explicit game over every position.
#[allow(dead_code)]
pub mod explicit;
pub mod formula;
// Used by the replay tests only; other test binaries include the module without it.
#[allow(dead_code)]
pub mod from_toml;
pub mod generator;
pub mod known;
// The replay tests' shared helpers.
#[allow(dead_code)]
pub mod replay;
pub mod solver;
