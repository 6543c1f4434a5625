//! The game IR and its lowering: [`logic`] is the game as plain data (finite-domain
//! variables, who picks them, the GR(1) formulas and the robot's moves) that every front end
//! produces and only `game/` turns into BDDs; [`lower`] turns a resolved TOML task into it
//! (slugs files are read into it by `slugs/`).

pub mod logic;
pub mod lower;
