//! The host side of the project: the simulated aircraft and the user's tools around the FCC
//! core (offline FDD replay, trim, the closed loop, the HIL host, visualisation, campaigns).
//!
//! The FCC core itself is the `fcc` crate; nothing here reaches into it except through its
//! public step functions and, in the closed loop, through the bus's frames.

pub mod campaign;
pub mod cli;
pub mod hil;
pub mod plant;
pub mod replay;
pub mod sim;
pub mod viz;
