//! The closed loop: scenarios, the two bus nodes, the run, and what a run writes.
//!
//! - [`scenario`]: the scenario file (initial condition, mission, environment, faults).
//! - [`nodes`]: the aircraft node and the FCC node, which meet only through bus frames.
//! - [`run`]: the in-process loop over the in-memory bus, one FCC cycle at a time.

pub mod nodes;
pub mod run;
pub mod scenario;
