//! The command line and the files of a HIL session, shared by both binaries (`fcc-hil` here,
//! `ftc hil` in the host): the bus, mode and budget arguments mapped onto
//! `hil_bridge::runtime` (which knows no argument parser), opening the bus the arguments name
//! (with the link's session key from a file or the environment, never the command line),
//! reading a budget file, writing a report whole, the exit code of a budget exceeded.

use std::net::ToSocketAddrs;
use std::path::{Path, PathBuf};

use ftc_scenario::error::InputError;
use hil_bridge::runtime::link::BusPort;
use hil_bridge::runtime::recorded::{LogTarget, UDP_INTERFACE};
use hil_bridge::runtime::report::{Budget, BudgetFile};
use hil_bridge::runtime::Mode;
use hil_bridge::transport::socketcan::SocketCanTransport;
use hil_bridge::transport::udp::UdpTransport;
use hil_bridge::wire::sealed::{LinkKey, Sender};

/// The environment variable that holds the link's session key (hex) when no
/// `--link-key-file` is given.
pub const LINK_KEY_ENV: &str = "FTC_LINK_KEY";

/// Exit code of a session that exceeded its timing budget (its report is written first).
pub const EXIT_BUDGET_EXCEEDED: u8 = 3;

/// `--mode`: how the two processes keep time (`hil_bridge::runtime::Mode`, which does not
/// depend on the command-line parser).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ModeArg {
    /// Simulated time advances when every participant has reported the cycle.
    Lockstep,
    /// Paced by the wall clock.
    Realtime,
}

impl From<ModeArg> for Mode {
    fn from(mode: ModeArg) -> Mode {
        match mode {
            ModeArg::Lockstep => Mode::Lockstep,
            ModeArg::Realtime => Mode::Realtime,
        }
    }
}

/// The `--budget-*` flags: `hil_bridge::runtime::report::Budget`'s limits, one flag each.
#[derive(Clone, Copy, Debug, Default, PartialEq, clap::Args)]
pub struct BudgetArgs {
    /// Largest allowed 99th-percentile sensor-to-command latency (µs).
    #[arg(long = "budget-latency-p99-us")]
    pub max_latency_p99_us: Option<f64>,
    /// Largest allowed sensor-to-command latency (µs).
    #[arg(long = "budget-latency-max-us")]
    pub max_latency_us: Option<f64>,
    /// Largest allowed 99th-percentile jitter (µs).
    #[arg(long = "budget-jitter-p99-us")]
    pub max_jitter_p99_us: Option<f64>,
    /// Largest allowed number of missed deadlines.
    #[arg(long = "budget-missed-deadlines")]
    pub max_missed_deadlines: Option<u64>,
    /// Largest allowed number of lost frames.
    #[arg(long = "budget-lost-frames")]
    pub max_lost_frames: Option<u64>,
    /// Largest allowed number of stale events.
    #[arg(long = "budget-stale")]
    pub max_stale: Option<u64>,
    /// Largest allowed bus load fraction, measured (0.5 = 50 %).
    #[arg(long = "budget-bus-load")]
    pub max_bus_load: Option<f64>,
}

impl From<&BudgetArgs> for Budget {
    fn from(flags: &BudgetArgs) -> Budget {
        Budget {
            max_latency_p99_us: flags.max_latency_p99_us,
            max_latency_us: flags.max_latency_us,
            max_jitter_p99_us: flags.max_jitter_p99_us,
            max_missed_deadlines: flags.max_missed_deadlines,
            max_lost_frames: flags.max_lost_frames,
            max_stale: flags.max_stale,
            max_bus_load: flags.max_bus_load,
        }
    }
}

/// Which bus, from the command line: `--can IFACE` or `--udp LOCAL PEER`.
#[derive(Clone, Debug, PartialEq, Eq, clap::Args)]
pub struct BusArgs {
    /// SocketCAN interface (for example vcan0).
    #[arg(
        long,
        value_name = "IFACE",
        conflicts_with = "udp",
        required_unless_present = "udp"
    )]
    pub can: Option<String>,
    /// UDP: this side's address and the peer's (for example 127.0.0.1:47001 127.0.0.1:47002).
    #[arg(long, num_args = 2, value_names = ["LOCAL", "PEER"], required_unless_present = "can")]
    pub udp: Option<Vec<String>>,
    /// A file holding the session key both ends share, 16 to 64 bytes in hex (else the
    /// FTC_LINK_KEY environment variable; with neither the link is unauthenticated). UDP seals
    /// every datagram under it; CAN closes every cycle with an authenticator frame.
    #[arg(long, value_name = "PATH")]
    pub link_key_file: Option<PathBuf>,
}

/// The session key in `text`: 32 to 128 hex digits, surrounding white space ignored.
fn parse_link_key(text: &str, origin: &str) -> Result<LinkKey, InputError> {
    let bytes = hex::decode(text.trim())
        .map_err(|e| InputError::new(format!("{origin}: the link key is not hex: {e}")))?;
    LinkKey::new(&bytes).map_err(|e| InputError::new(format!("{origin}: {e}")))
}

/// The link's session key: from `--link-key-file`, else from [`LINK_KEY_ENV`], else none.
pub fn link_key(bus: &BusArgs) -> Result<Option<LinkKey>, InputError> {
    if let Some(path) = &bus.link_key_file {
        let origin = format!("--link-key-file {}", path.display());
        let text = std::fs::read_to_string(path)
            .map_err(|e| InputError::new(format!("{origin}: cannot read: {e}")))?;
        return parse_link_key(&text, &origin).map(Some);
    }
    match std::env::var(LINK_KEY_ENV) {
        Ok(text) => parse_link_key(&text, LINK_KEY_ENV).map(Some),
        Err(std::env::VarError::NotPresent) => Ok(None),
        Err(std::env::VarError::NotUnicode(_)) => Err(InputError::new(format!(
            "{LINK_KEY_ENV}: the link key is not hex"
        ))),
    }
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

    /// The frame log's target for `path`: lines name the `--can` interface, or
    /// [`UDP_INTERFACE`] over UDP.
    pub fn log_target(&self, path: &Path) -> LogTarget {
        LogTarget {
            path: path.to_path_buf(),
            interface: self.can.as_deref().unwrap_or(UDP_INTERFACE).to_string(),
        }
    }
}

/// Runs `session` on the bus the arguments name, generic over the port type; over UDP with a
/// session key this side seals its datagrams as `sender`.
pub fn with_bus<R>(
    bus: &BusArgs,
    sender: Sender,
    session: impl SessionOnBus<Output = R>,
) -> anyhow::Result<R> {
    match (&bus.can, &bus.udp) {
        (Some(iface), _) => {
            let key = link_key(bus)?;
            let port = SocketCanTransport::open(iface)
                .map_err(|e| anyhow::anyhow!("cannot open SocketCAN interface {iface}: {e}"))?;
            match key {
                // CAN frames carry no MAC: the session authenticates each cycle instead.
                Some(key) => session.run(port.with_cycle_key(key)),
                None => session.run(port),
            }
        }
        (None, Some(addresses)) => {
            let (Some(local), Some(peer)) = (addresses.first(), addresses.get(1)) else {
                return Err(InputError::new("--udp needs LOCAL and PEER addresses").into());
            };
            for (which, address) in [("LOCAL", local), ("PEER", peer)] {
                if address.to_socket_addrs().is_err() {
                    return Err(InputError::new(format!(
                        "--udp {which} {address:?} is not an address (HOST:PORT)"
                    ))
                    .into());
                }
            }
            let key = link_key(bus)?;
            let port = UdpTransport::bind(local.as_str(), peer.as_str())
                .map_err(|e| anyhow::anyhow!("cannot bind UDP {local} -> {peer}: {e}"))?;
            match key {
                Some(key) => session.run(port.with_key(key, sender)),
                None => {
                    eprintln!(
                        "warning: UDP link {local} -> {peer} is unauthenticated (no --link-key-file \
                         or {LINK_KEY_ENV}): anyone who can send with the peer's address can \
                         replay or forge its frames"
                    );
                    session.run(port)
                }
            }
        }
        (None, None) => Err(InputError::new("give --can IFACE or --udp LOCAL PEER").into()),
    }
}

/// A session that can run on any `BusPort`.
pub trait SessionOnBus {
    /// What the session returns.
    type Output;
    /// Runs on `port`.
    fn run<P: BusPort>(self, port: P) -> anyhow::Result<Self::Output>;
}

/// Reads a budget file's `[timing]` table.
pub fn load_budget(path: &Path) -> Result<Budget, InputError> {
    let origin = path.display();
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new(format!("{origin}: cannot read: {e}")))?;
    let file: BudgetFile =
        toml::from_str(&text).map_err(|e| InputError::new(format!("{origin}: {e}")))?;
    Ok(file.timing)
}

/// The budget from a file and flags (a flag overrides the file's limit).
pub fn budget_of(file: Option<&PathBuf>, flags: &BudgetArgs) -> Result<Budget, InputError> {
    let base = match file {
        Some(path) => load_budget(path)?,
        None => Budget::default(),
    };
    Ok(base.overridden_by(&Budget::from(flags)))
}

/// Writes `text` to `path` whole or not at all (a temporary file renamed over it), so that a
/// partner waiting for the file never reads half of it.
pub fn write_atomically(path: &Path, text: &str) -> std::io::Result<()> {
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".partial");
    std::fs::write(&temporary, text)?;
    std::fs::rename(&temporary, path)
}

/// Seconds as nanoseconds (negative: 0).
pub fn ns(seconds: f64) -> u64 {
    (seconds.max(0.0) * 1e9) as u64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_key_is_16_to_64_bytes_of_hex_and_an_error_names_its_origin() {
        let key = parse_link_key("  00112233445566778899aabbccddeeff\n", "k").unwrap();
        assert_eq!(
            key,
            LinkKey::new(&hex::decode("00112233445566778899aabbccddeeff").unwrap()).unwrap()
        );
        let short = parse_link_key("0011", "--link-key-file k.hex").unwrap_err();
        assert!(
            short.to_string().contains("--link-key-file k.hex"),
            "{short}"
        );
        assert!(short.to_string().contains("2 bytes"), "{short}");
        let not_hex =
            parse_link_key("zz112233445566778899aabbccddeeff", "FTC_LINK_KEY").unwrap_err();
        assert!(not_hex
            .to_string()
            .starts_with("FTC_LINK_KEY: the link key is not hex"));
    }
}
