//! The flight control computer's process of a hardware-in-the-loop session (`fcc-hil`): the
//! FCC core on a CAN or UDP bus as a Linux target runtime, the other end of `ftc hil`.
//!
//! It links what a flight computer runs and nothing of the simulator: the core (`fcc`), its
//! bus node and the session runtime (`hil_bridge::FccNode`, `hil_bridge::runtime`), and the
//! scenario it is given (`ftc_scenario`: rate, FDD bank, duration, the faults its report
//! assesses). No plant, web server, Parquet or plotting crate is in its dependency tree
//! (`cargo tree -p fcc-hil -e normal`), so its warm-up flies a recorded flight instead of a
//! throwaway plant.
//!
//! - [`side`]: the FCC's side of a session ([`FccSide`], [`FccSession`], [`run`]), its report
//!   ([`FccReport`]) and its warm-up ([`warm_up`]);
//! - [`anchor`]: the start of its real-time schedule, kept on the aircraft's;
//! - [`cli`]: the command line and files of a session, shared with `ftc hil`.
//!
//! Dependencies run one way: [`anchor`] and [`cli`] below [`side`], all three below the
//! binary.

pub mod anchor;
pub mod cli;
pub mod side;

pub use side::{run, warm_up, FccReport, FccSession, FccSessionConfig, FccSide};
