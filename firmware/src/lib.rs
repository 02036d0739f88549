//! The flight control computer (FCC) core.
//!
//! Everything that runs on the flight computer lives here: the fault monitoring chain of the
//! source document's section 2 (residual generation, residual evaluation, decision, isolation,
//! identification), and the fault tolerant controller of its section 3.1.2.
//!
//! The crate is `no_std`, allocation-free and `unsafe`-free. It reads no clock and does no I/O:
//! time, measurements and configuration come in as arguments, so the same code runs on a
//! Cortex-M target, in a Linux HIL runtime and in the host simulator, with the same results.
//! Nothing on the control path can panic: fallible steps return a value the caller handles.
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
// Tests may unwrap and index: a failing test is the point.
#![cfg_attr(
    test,
    allow(
        clippy::unwrap_used,
        clippy::expect_used,
        clippy::indexing_slicing,
        clippy::panic,
        clippy::arithmetic_side_effects
    )
)]

#[cfg(any(test, feature = "std"))]
extern crate std;

pub mod computer;
pub mod control;
pub mod fdd;
pub mod health;
pub mod inputs;
pub mod io;
pub mod replay;
pub mod time;

pub use computer::{FccConfig, FccConfigError, FlightControlComputer, MAX_RATE_HZ, MIN_RATE_HZ};
pub use io::{FccInputs, FccOutputs, FccStatus, Measurements};
