//! A resolved [`crate::spec::Task`] → [`crate::logic::Game`]: variables, the grid abstraction
//! and the formulas with names replaced by variable predicates.
