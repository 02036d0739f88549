//! Hardware-in-the-loop sessions: the FCC core and the simulated aircraft in two processes
//! (`fcc-hil` and `ftc hil`) that meet only through bus frames over SocketCAN or UDP.
//!
//! - [`clock`]: `CLOCK_MONOTONIC` and absolute-deadline sleeping.
//! - [`port`]: the transports and the receive thread that fills a fixed-capacity
//!   `hil_bridge::transport::RxQueue` under `critical-section`.
//! - [`timing`]: deadline monitor, latency, bus load, frame counters, budgets.
//! - [`fcc_side`]: the FCC core as a Linux target runtime (`fcc-hil`).
//! - [`host_side`]: the aircraft (plant, actuator and sensor nodes: `AircraftNode`) on the bus
//!   (`ftc hil`).
//!
//! Two modes ([`Mode`]):
//! - **lockstep**: simulated time advances a cycle only when the partner's frames of that
//!   cycle have arrived. The FCC's time is k·T, the same frames reach the same nodes in the
//!   same order as in `Simulation::step`, so a session is bit-identical to the in-process run;
//! - **real time**: both loops are paced by the wall clock at absolute deadlines and run on
//!   whatever has arrived. Each process first runs [`WARMUP_CYCLES`] untimed cycles of both
//!   nodes on throwaway copies ([`warm_up`]), so that the session's first cycles do not pay
//!   for code run for the first time (in the emulated vcan guest, translating it: the first
//!   FCC step took 10–21 ms there and the aircraft's first cycle 22–34 ms, docs/hil.md). The
//!   session's own nodes start from the scenario's initial state as in lockstep, and the
//!   warm-up is in no timing figure (the report gives its `warmup_cycles`).

pub mod clock;
pub mod fcc_side;
pub mod host_side;
pub mod port;
pub mod timing;

use ftc_scenario::error::InputError;
use ftc_scenario::LoadedScenario;
use hil_bridge::MessageMask;
use serde::{Deserialize, Serialize};

/// Untimed warm-up cycles a real-time session runs before its first release (0.5 s of
/// simulated flight at 100 Hz): the cold first cycles of a traced guest run all fell in its
/// first ten, and the aircraft took 3–5 cycles to catch up after them.
pub const WARMUP_CYCLES: u64 = 50;

/// What [`warm_up`] ran.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WarmUp {
    /// Cycles run.
    pub cycles: u64,
    /// Cycles in which the aircraft received all eight command frames of the cycle: the frames
    /// went through both nodes' encoders and assemblers.
    pub complete: u64,
}

/// Runs `cycles` cycles of the session's code on throwaway copies of both nodes: the
/// aircraft's transmit (plant sensors, frame encoding), the FCC's assembler and step, the
/// aircraft's assembler, actuators and plant step, the bus-load meters and the assessment.
/// Frames pass in memory, never through the port, because any frame on the bus would reach
/// the partner's assemblers and counters; the port's receive path is already exercised by the
/// announcements each side waits for. Nothing of the session's own nodes is touched, so the
/// session computes what it would without it.
pub fn warm_up(loaded: &LoadedScenario, cycles: u64) -> Result<WarmUp, InputError> {
    let mut aircraft = host_side::HostSide::new(loaded)?;
    let mut fcc = fcc_side::FccSide::new(loaded)?;
    let mut complete = 0;
    for k in 0..cycles {
        for frame in aircraft.transmit() {
            let _ = fcc.accept(&frame);
        }
        let mut have = MessageMask::EMPTY;
        for frame in fcc.step(k) {
            if let Some(message) = aircraft.receive(&frame) {
                have = have.with(message);
            }
        }
        if have.covers(host_side::ALL_COMMANDS) {
            complete += 1;
        }
        aircraft.advance();
    }
    Ok(WarmUp { cycles, complete })
}

/// Exit code of a session that exceeded its timing budget (its report is written first).
pub const EXIT_BUDGET_EXCEEDED: u8 = 3;

/// How the two processes keep time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Simulated time advances when every participant has reported the cycle.
    Lockstep,
    /// Paced by the wall clock.
    Realtime,
}

/// Which bus, from the command line: `--can IFACE` or `--udp LOCAL PEER`.
#[derive(Clone, Debug, PartialEq, Eq, clap::Args)]
#[group(required = true, multiple = false)]
pub struct BusArgs {
    /// SocketCAN interface (for example vcan0).
    #[arg(long, value_name = "IFACE")]
    pub can: Option<String>,
    /// UDP: this side's address and the peer's (for example 127.0.0.1:47001 127.0.0.1:47002).
    #[arg(long, num_args = 2, value_names = ["LOCAL", "PEER"])]
    pub udp: Option<Vec<String>>,
}

impl BusArgs {
    /// A name for reports (`can:vcan0`, `udp:LOCAL->PEER`).
    pub fn describe(&self) -> String {
        match (&self.can, &self.udp) {
            (Some(iface), _) => format!("can:{iface}"),
            (None, Some(addresses)) => format!("udp:{}", addresses.join("->")),
            (None, None) => "none".into(),
        }
    }
}

/// Runs `session` on the bus the arguments name, generic over the port type.
pub fn with_bus<R>(bus: &BusArgs, session: impl SessionOnBus<Output = R>) -> anyhow::Result<R> {
    match (&bus.can, &bus.udp) {
        (Some(iface), _) => {
            let port = hil_bridge::transport::socketcan::SocketCanTransport::open(iface)
                .map_err(|e| anyhow::anyhow!("cannot open SocketCAN interface {iface}: {e}"))?;
            session.run(port)
        }
        (None, Some(addresses)) => {
            let (Some(local), Some(peer)) = (addresses.first(), addresses.get(1)) else {
                return Err(InputError::new("--udp needs LOCAL and PEER addresses").into());
            };
            let port = port::UdpPort::bind(local.as_str(), peer.as_str())
                .map_err(|e| anyhow::anyhow!("cannot bind UDP {local} -> {peer}: {e}"))?;
            session.run(port)
        }
        (None, None) => Err(InputError::new("give --can IFACE or --udp LOCAL PEER").into()),
    }
}

/// A session that can run on any [`port::BusPort`].
pub trait SessionOnBus {
    /// What the session returns.
    type Output;
    /// Runs on `port`.
    fn run<P: port::BusPort>(self, port: P) -> anyhow::Result<Self::Output>;
}

/// Reads a budget file's `[timing]` table.
pub fn load_budget(path: &std::path::Path) -> Result<timing::Budget, InputError> {
    let origin = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new(format!("{origin}: cannot read: {e}")))?;
    let file: timing::BudgetFile =
        toml::from_str(&text).map_err(|e| InputError::new(format!("{origin}: {e}")))?;
    Ok(file.timing)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_warm_up_runs_both_nodes_through_their_frames_every_cycle() {
        let loaded = ftc_scenario::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../scenarios/fig7-stuck-aileron.toml"
        )))
        .expect("scenario");
        let warm = warm_up(&loaded, 5).expect("warm-up");
        assert_eq!(
            warm,
            WarmUp {
                cycles: 5,
                complete: 5
            }
        );
    }
}
