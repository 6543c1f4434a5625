//! Strategies read off the solved game: the robot's controller (and, with a later issue, the
//! environment's counterstrategy).

pub mod controller;
pub mod counter;
pub mod cuts;
pub mod guide;
pub mod json;
pub mod relevance;
pub mod trace;
pub mod valuations;
