//! The aircraft's side of a hardware-in-the-loop session (`ftc hil`): the simulated aircraft in
//! its own process, meeting the FCC's (`fcc-hil`, the `fcc-hil` package) only through bus
//! frames over SocketCAN or UDP.
//!
//! Below it, and below the FCC's side, stand the mechanism both run (`hil_bridge::runtime`:
//! the clock, the link with its receive thread, the timing checks and the one session loop,
//! which each side drives through `runtime::session::SessionSide`) and the command line both
//! binaries share (`fcc_hil::cli`); the aircraft side reads the FCC's report
//! (`fcc_hil::FccReport`) to complete its summary. Nothing below depends on this module.
//!
//! - [`host_side`]: the aircraft (plant, actuator and sensor nodes: `AircraftNode`, and the
//!   cockpit) on the bus, its session and its summary.
//!
//! Two modes (`hil_bridge::runtime::Mode`):
//! - **lockstep**: simulated time advances a cycle only when the partner's frames of that
//!   cycle have arrived. The FCC's time is k·T, the same frames reach the same nodes in the
//!   same order as in `Simulation::step`, so a session is bit-identical to the in-process run;
//! - **real time**: both loops are paced by the wall clock at absolute deadlines and run on
//!   whatever has arrived. Each process first runs `WARMUP_CYCLES` untimed cycles of its own
//!   code on throwaway nodes (`host_side::warm_up` here, `fcc_hil::warm_up` there), so that
//!   the session's first cycles do not pay for code run for the first time (in the emulated
//!   vcan guest, translating it: the first FCC step took 10–21 ms there and the aircraft's
//!   first cycle 22–34 ms, docs/hil.md). The session's own nodes start from the scenario's
//!   initial state as in lockstep, and the warm-up is in no timing figure (the report gives
//!   its `warmup_cycles`).

pub mod host_side;
