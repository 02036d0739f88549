//! The host side of the project: the simulated aircraft and the user's tools around the FCC
//! core (offline FDD replay, trim, the closed loop, the HIL host, visualisation, campaigns).
//!
//! The FCC core itself is the `fcc` crate; nothing here reaches into it except through its
//! public step functions and, in the closed loop, through the bus's frames. The files a user
//! writes (scenarios, FDD banks), the fault vocabulary and the FCC's side of the assessment are
//! `ftc_scenario`'s, which the flight computer's process shares.
//!
//! The modules stand in layers, each using only those below it:
//! 1. [`plant`], the simulated aircraft; [`viz`], the web page and FlightGear output;
//!    [`replay`], the offline FDD replay;
//! 2. [`aircraft`], the plant on its side of the bus as a scenario flies it, with its cockpit;
//!    [`assessment`], what a run reports (`summary.json`); `live`, the web page during a run;
//! 3. the closed loops: [`sim`] in one process, [`hil`] across two;
//! 4. [`campaign`], many in-process runs;
//! 5. [`cli`], the commands.

pub mod aircraft;
pub mod assessment;
pub mod campaign;
pub mod cli;
pub mod hil;
mod live;
pub mod plant;
mod plots;
pub mod replay;
pub mod sim;
pub mod viz;
