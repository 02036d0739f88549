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
//!
//! # Units in names
//!
//! A value with a unit names it as the last part of its name, in every crate of the project
//! (this one, `hil-bridge` and the host): SI, angles in radians, and the suffix is the unit,
//! never the quantity. Constants spell it in capitals (`TRAVEL_CAS_MARGIN_MPS`).
//!
//! | suffix | unit | for example |
//! |---|---|---|
//! | `_rad`, `_rad_s`, `_rad_s2` | rad, rad/s, rad/s² | `attitude_rad`, `body_rates_rad_s`, `integral_limit_rad_s2` |
//! | `_deg`, `_deg_s` | degree, degree/s: tables, files and displays only | `surface(min_deg, max_deg, rate_deg_s, tau_s)` |
//! | `_m`, `_m2` | metre, square metre | `altitude_m`, `WING_AREA_M2` |
//! | `_mps`, `_mps2` | m/s, m/s² | `true_airspeed_mps`, `specific_force_mps2` |
//! | `_s`, `_us` | second, microsecond | `ts_s`, `normal_delay_us` |
//! | `_hz` | hertz | `rate_hz`, `frequency_hz` |
//! | `_n`, `_nm` | newton, newton-metre | `thrust_n`, `roll_nm` |
//! | `_pa` | pascal | `dynamic_pressure_pa` |
//! | `_k` | kelvin | `temperature_k` |
//!
//! A dimensionless value (Mach, a throttle or N1 fraction, a coefficient, a factor) has no
//! suffix; a `_k` on an equation's symbol (`r_k`, `u_k`) is the sample index of the source
//! document, not kelvin. The host adds the display and file units only it uses by the same
//! rule (`_kt`, `_ft`, `_ft_s`, `_kg`, `_ms`). Names that files, logs and the web UI read
//! (TOML keys, JSON fields, CSV columns) are part of their formats and keep their spelling.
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

pub use computer::{
    FccConfig, FccConfigError, FlightControlComputer, InnerLoop, MAX_RATE_HZ, MIN_RATE_HZ,
};
pub use io::{FccInputs, FccOutputs, FccStatus, Measurements};
