//! The independent referee: an explicit-state GR(1) solver for grid tasks, its own formulas,
//! a generator of random small tasks, and hand-made tasks with hand-derived verdicts.
//! It shares no code with `specmend`.

pub mod formula;
pub mod generator;
pub mod known;
pub mod solver;
