//! Visualisation and pilot in the loop (source document section 3.2, Figs. 4–6): a web server
//! that streams the closed loop's state to browsers (3-D view, PFD, HSI, EICAS, fault
//! monitoring display) and takes fault injections, pilot inputs and mode changes back, and a
//! FlightGear native-FDM output.
//!
//! The closed loop is synchronous and owns time; the server runs on its own thread with a tokio
//! runtime it owns, and the two meet in two places only:
//! - [`VizServer::publish`] hands it the latest [`Snapshot`] (never blocks: only the newest is
//!   kept; the server sends it to every client at [`STREAM_HZ`] and drops stale ones, and sends
//!   the FlightGear datagram at the same rate when configured);
//! - [`VizServer::drain_requests`] takes the [`Request`]s received since the last call.
//!
//! Security: bound to loopback by default. A bind address that is not loopback needs a token
//! ([`VizError::TokenRequired`]). With a token, every API and WebSocket request must carry it
//! (`Authorization: Bearer TOKEN` or `?token=TOKEN`). A request from a browser (one with an
//! `Origin`) must come from the page itself or from one of [`VizConfig::allowed_origins`];
//! without a token the `Host` must also be a loopback name, so a web page that rebinds its DNS
//! name to 127.0.0.1 is refused. Every refused or malformed request gets an error reply, is
//! logged on stderr, and changes nothing.
//!
//! HTTP routes: `GET /` and the front end's files (embedded from `host/web/dist`),
//! `GET /api/layout`, `GET /api/state`, `POST /api/request` (one JSON message of [`request`],
//! reply `{"ok": true}` or `{"ok": false, "error": ...}`), `GET /ws` (the WebSocket: a
//! `layout` message, then `state` messages; client messages as for `/api/request`, each
//! answered with a `reply`).

mod auth;
mod config;
pub mod fgfs;
mod outgoing;
pub mod request;
mod server;
mod shared;
pub mod snapshot;

use std::net::{SocketAddr, TcpListener};
use std::sync::Arc;
use std::thread::JoinHandle;

pub use config::{VizConfig, STREAM_HZ};
pub use request::{Request, RequestError};
pub use shared::REQUEST_QUEUE;
pub use snapshot::{FccView, Layout, Snapshot};

use shared::Shared;

/// Why the server did not start.
#[derive(Debug, thiserror::Error)]
pub enum VizError {
    /// A bind address off loopback without a (non-empty) token.
    #[error("binding {0} (not loopback) requires a token")]
    TokenRequired(SocketAddr),
    /// An allowed origin is not `http://` or `https://` followed by a host.
    #[error("allowed origin {0:?} is not scheme://host[:port]")]
    BadOrigin(String),
    /// The listening or FlightGear socket could not be opened.
    #[error("cannot open {what}: {source}")]
    Io {
        /// Which socket.
        what: &'static str,
        /// The system's error.
        source: std::io::Error,
    },
}

/// The running server. Dropping it stops the server and joins its thread.
pub struct VizServer {
    local_addr: SocketAddr,
    shared: Arc<Shared>,
    snapshots: tokio::sync::watch::Sender<Option<Arc<Snapshot>>>,
    shutdown: Option<tokio::sync::oneshot::Sender<()>>,
    thread: Option<JoinHandle<()>>,
}

impl VizServer {
    /// Checks the configuration, binds the socket and starts serving on a thread of its own.
    pub fn start(config: VizConfig) -> Result<VizServer, VizError> {
        let token = config.token.clone().filter(|t| !t.is_empty());
        if !config.bind.ip().is_loopback() && token.is_none() {
            return Err(VizError::TokenRequired(config.bind));
        }
        for origin in &config.allowed_origins {
            if auth::origin_authority(origin).is_none() {
                return Err(VizError::BadOrigin(origin.clone()));
            }
        }
        let listener = TcpListener::bind(config.bind).map_err(|source| VizError::Io {
            what: "the listening socket",
            source,
        })?;
        let io = |source| VizError::Io {
            what: "the listening socket",
            source,
        };
        listener.set_nonblocking(true).map_err(io)?;
        let local_addr = listener.local_addr().map_err(io)?;
        let fgfs = match config.fgfs {
            Some(target) => {
                let local: SocketAddr = if target.is_ipv4() {
                    SocketAddr::from(([0, 0, 0, 0], 0))
                } else {
                    SocketAddr::from(([0u16; 8], 0))
                };
                let socket = std::net::UdpSocket::bind(local).map_err(|source| VizError::Io {
                    what: "the FlightGear socket",
                    source,
                })?;
                socket
                    .set_nonblocking(true)
                    .map_err(|source| VizError::Io {
                        what: "the FlightGear socket",
                        source,
                    })?;
                Some((socket, target))
            }
            None => None,
        };
        let shared = Arc::new(Shared::new());
        let (snapshots, snapshot_rx) = tokio::sync::watch::channel(None);
        let (shutdown, shutdown_rx) = tokio::sync::oneshot::channel();
        let runtime = tokio::runtime::Builder::new_current_thread()
            .enable_all()
            .build()
            .map_err(|source| VizError::Io {
                what: "the server runtime",
                source,
            })?;
        let settings = auth::Settings::new(&config, token, local_addr);
        let thread_shared = shared.clone();
        let thread = std::thread::Builder::new()
            .name("viz-server".into())
            .spawn(move || {
                runtime.block_on(server::serve(
                    listener,
                    settings,
                    thread_shared,
                    snapshot_rx,
                    fgfs,
                    shutdown_rx,
                ));
            })
            .map_err(|source| VizError::Io {
                what: "the server thread",
                source,
            })?;
        Ok(VizServer {
            local_addr,
            shared,
            snapshots,
            shutdown: Some(shutdown),
            thread: Some(thread),
        })
    }

    /// The address the server listens on (with the port chosen when the bind port was 0).
    pub fn local_addr(&self) -> SocketAddr {
        self.local_addr
    }

    /// Hands the server the latest frame. Never blocks; a frame not yet sent is replaced.
    pub fn publish(&self, snapshot: &Snapshot) {
        self.snapshots
            .send_replace(Some(Arc::new(snapshot.clone())));
    }

    /// Whether `pause` and `resume` are taken (the default) or refused with
    /// [`RequestError::NotPausable`] (a HIL session, whose FCC keeps its own time).
    pub fn set_pausable(&self, pausable: bool) {
        self.shared.set_pausable(pausable);
    }

    /// The requests received since the last call, oldest first. Never blocks for long (a
    /// mutex the server holds only to push one request).
    pub fn drain_requests(&self) -> Vec<Request> {
        self.shared.drain()
    }
}

impl Drop for VizServer {
    fn drop(&mut self) {
        if let Some(shutdown) = self.shutdown.take() {
            let _ = shutdown.send(());
        }
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::plant::{Plant, PlantConfig, TrimConditions};
    use fcc::control::autopilot::{ModeSelection, PilotInputs};
    use fcc::inputs::{Input, INPUT_COUNT};

    /// A frame of a trimmed aircraft with hand-set surface positions for the encoder tests:
    /// elevators −11.5°, left ailerons +7.5° (outer) and +10° (inner), right ones −12.5° and
    /// −10°, rudder +15°, spoiler left 1 at 45°, the other spoilers at 0.
    pub(crate) fn sample_snapshot() -> Snapshot {
        let config = PlantConfig::trimmed(&TrimConditions::new(3000.0, 200.0), 1).unwrap();
        let plant = Plant::new(config).unwrap();
        let fcc = FccView {
            commands: &[0.0; INPUT_COUNT],
            monitor: &hil_bridge::MonitorTable::default(),
        };
        let mut s = Snapshot::new(
            1.5,
            &plant.state(),
            &fcc,
            &PilotInputs::default(),
            &ModeSelection::default(),
            false,
        );
        for v in s.inputs.iter_mut() {
            v.position = 0.0;
        }
        let mut set = |i: Input, deg: f32| s.inputs[i.index()].position = deg;
        set(Input::ElevatorLeft, -11.5);
        set(Input::ElevatorRight, -11.5);
        set(Input::AileronOuterLeft, 7.5);
        set(Input::AileronInnerLeft, 10.0);
        set(Input::AileronOuterRight, -12.5);
        set(Input::AileronInnerRight, -10.0);
        set(Input::Rudder, 15.0);
        set(Input::SpoilerLeft1, 45.0);
        s
    }

    #[test]
    fn a_non_loopback_bind_without_a_token_is_refused() {
        for token in [None, Some(String::new())] {
            let config = VizConfig {
                bind: "0.0.0.0:0".parse().unwrap(),
                token,
                ..VizConfig::default()
            };
            assert!(matches!(
                VizServer::start(config),
                Err(VizError::TokenRequired(_))
            ));
        }
        let bad_origin = VizConfig {
            bind: "127.0.0.1:0".parse().unwrap(),
            allowed_origins: vec!["evil".into()],
            ..VizConfig::default()
        };
        assert!(matches!(
            VizServer::start(bad_origin),
            Err(VizError::BadOrigin(_))
        ));
    }

    #[test]
    fn the_snapshot_serialises_in_display_units() {
        let s = sample_snapshot();
        let v: serde_json::Value = serde_json::to_value(&s).unwrap();
        assert_eq!(v["inputs"].as_array().unwrap().len(), 24);
        assert_eq!(v["inputs"][16]["position"], -11.5);
        assert_eq!(v["inputs"][0]["stage"], "nominal");
        assert!(v["calibrated_airspeed_kt"].as_f64().unwrap() > 300.0);
        let layout = serde_json::to_value(Layout::standard()).unwrap();
        assert_eq!(layout["inputs"][2]["name"], "aileron_inner_left");
        assert_eq!(layout["inputs"][2]["min"], -20.0);
    }
}
