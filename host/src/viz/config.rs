//! The visualisation server's configuration: where it listens, who may use it, where the
//! FlightGear datagrams go, and how often clients get a frame.
//!
//! Owns only the values; [`super::VizServer::start`] checks them and [`super::auth`] enforces
//! them on every request.

use std::net::SocketAddr;

/// Frames sent to each client per second (at most; fewer if the loop publishes fewer).
pub const STREAM_HZ: u32 = 60;

/// Where and how the server listens.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VizConfig {
    /// Address to listen on (default 127.0.0.1:8080; port 0 picks a free one).
    pub bind: SocketAddr,
    /// The shared secret clients must present; required off loopback.
    pub token: Option<String>,
    /// Origins besides the page's own allowed to use the API from a browser, as
    /// `scheme://host:port` (for a supervisor's page served elsewhere).
    pub allowed_origins: Vec<String>,
    /// Where to send FlightGear native-FDM datagrams, if anywhere.
    pub fgfs: Option<SocketAddr>,
}

impl Default for VizConfig {
    fn default() -> Self {
        VizConfig {
            bind: SocketAddr::from(([127, 0, 0, 1], 8080)),
            token: None,
            allowed_origins: Vec::new(),
            fgfs: None,
        }
    }
}
