//! The axum side of the visualisation server: routes, the WebSocket clients and the frame
//! broadcaster. Every route's requests pass [`super::auth`] first (the [`Authorised`]
//! extractor of each handler). Everything here runs on the server's own current-thread tokio
//! runtime.

use std::net::SocketAddr;
use std::sync::Arc;
use std::time::Duration;

use axum::body::Body;
use axum::extract::ws::{Message, Utf8Bytes, WebSocket, WebSocketUpgrade};
use axum::extract::{FromRef, State};
use axum::http::{header, HeaderValue, StatusCode, Uri};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::Router;
use rust_embed::RustEmbed;
use tokio::sync::{oneshot, watch};

use super::auth::{Authorised, Gate, Settings};
use super::config::STREAM_HZ;
use super::fgfs::NetFdm;
use super::outgoing::{json_response, reply_json, Outgoing};
use super::request::{self, RequestError, MAX_MESSAGE_BYTES};
use super::shared::Shared;
use super::snapshot::{Layout, Snapshot};

/// The front end, built into `host/web/dist` by `host/web/build.sh` and committed.
#[derive(RustEmbed)]
#[folder = "web/dist/"]
struct Assets;

#[derive(Clone)]
struct App {
    settings: Arc<Settings>,
    shared: Arc<Shared>,
    latest: watch::Receiver<Option<Arc<Snapshot>>>,
    frames: watch::Receiver<Option<Utf8Bytes>>,
    layout: Utf8Bytes,
}

/// What [`Authorised`] checks requests against.
impl FromRef<App> for Arc<Settings> {
    fn from_ref(app: &App) -> Self {
        app.settings.clone()
    }
}

impl App {
    /// Parses one client message and queues its request; the reply's JSON and its outcome.
    fn handle(&self, text: &str, peer: SocketAddr) -> (String, bool) {
        let latest = self.latest.borrow().clone();
        let outcome = match request::parse(text, latest.as_deref()) {
            Ok(parsed) => match self.shared.accept(parsed.request) {
                Ok(()) => Ok(parsed.id),
                Err(e) => Err((parsed.id, e)),
            },
            Err(e) => Err((None, e)),
        };
        match outcome {
            Ok(id) => (reply_json(id, Ok(())), true),
            Err((id, e)) => {
                eprintln!("viz: request from {peer} refused: {e}");
                (reply_json(id, Err(&e)), false)
            }
        }
    }
}

/// The routes' gates: what each needs and what the log calls it.
enum PostRequest {}
enum GetLayout {}
enum GetState {}
enum WebSocketRoute {}
enum FrontEnd {}

impl Gate for PostRequest {
    const WHAT: &'static str = "POST /api/request";
    const API: bool = true;
}

impl Gate for GetLayout {
    const WHAT: &'static str = "GET /api/layout";
    const API: bool = true;
}

impl Gate for GetState {
    const WHAT: &'static str = "GET /api/state";
    const API: bool = true;
}

impl Gate for WebSocketRoute {
    const WHAT: &'static str = "WebSocket";
    const API: bool = true;
}

impl Gate for FrontEnd {
    const WHAT: &'static str = "GET";
    const API: bool = false;
}

async fn post_request(
    State(app): State<App>,
    authorised: Authorised<PostRequest>,
    body: Body,
) -> Response {
    let peer = authorised.peer;
    let bytes = match axum::body::to_bytes(body, MAX_MESSAGE_BYTES).await {
        Ok(b) => b,
        Err(_) => {
            eprintln!("viz: request from {peer} refused: too long or unreadable");
            return json_response(
                StatusCode::PAYLOAD_TOO_LARGE,
                reply_json(None, Err(&RequestError::TooLong)),
            );
        }
    };
    let text = String::from_utf8_lossy(&bytes);
    let (reply, ok) = app.handle(&text, peer);
    let status = if ok {
        StatusCode::OK
    } else {
        StatusCode::BAD_REQUEST
    };
    json_response(status, reply)
}

async fn get_layout(State(app): State<App>, _: Authorised<GetLayout>) -> Response {
    json_response(StatusCode::OK, app.layout.as_str().to_string())
}

async fn get_state(State(app): State<App>, _: Authorised<GetState>) -> Response {
    let frame = app.frames.borrow().clone();
    match frame {
        Some(f) => json_response(StatusCode::OK, f.as_str().to_string()),
        None => json_response(
            StatusCode::SERVICE_UNAVAILABLE,
            reply_json(None, Err(&RequestError::NoState)),
        ),
    }
}

/// The upgrade is read before the authorisation, as it always was: a malformed upgrade gets
/// axum's own reply whoever sends it.
async fn get_ws(
    State(app): State<App>,
    ws: WebSocketUpgrade,
    authorised: Authorised<WebSocketRoute>,
) -> Response {
    let peer = authorised.peer;
    ws.max_message_size(WS_TRANSPORT_LIMIT_BYTES)
        .max_frame_size(WS_TRANSPORT_LIMIT_BYTES)
        .on_upgrade(move |socket| client(socket, app, peer))
}

/// The largest WebSocket message the connection reads. Above [`MAX_MESSAGE_BYTES`] a request
/// is refused with a reply (`request too long`); only past this bound, which caps a client's
/// buffer, is the connection closed, and then with a log line.
const WS_TRANSPORT_LIMIT_BYTES: usize = 64 * MAX_MESSAGE_BYTES;

async fn client(mut socket: WebSocket, app: App, peer: SocketAddr) {
    if socket
        .send(Message::Text(app.layout.clone()))
        .await
        .is_err()
    {
        return;
    }
    let mut frames = app.frames.clone();
    frames.mark_changed();
    loop {
        tokio::select! {
            changed = frames.changed() => {
                if changed.is_err() {
                    break;
                }
                let frame = frames.borrow_and_update().clone();
                if let Some(frame) = frame {
                    if socket.send(Message::Text(frame)).await.is_err() {
                        break;
                    }
                }
            }
            incoming = socket.recv() => {
                let reply = match incoming {
                    Some(Ok(Message::Text(text))) => app.handle(text.as_str(), peer).0,
                    Some(Ok(Message::Binary(_))) => {
                        let e = RequestError::Malformed("binary message".into());
                        eprintln!("viz: request from {peer} refused: {e}");
                        reply_json(None, Err(&e))
                    }
                    Some(Ok(Message::Ping(_) | Message::Pong(_))) => continue,
                    Some(Err(e)) => {
                        eprintln!("viz: WebSocket from {peer} closed: {e}");
                        break;
                    }
                    Some(Ok(Message::Close(_))) | None => break,
                };
                if socket.send(Message::Text(reply.into())).await.is_err() {
                    break;
                }
            }
        }
    }
}

async fn get_asset(_: Authorised<FrontEnd>, uri: Uri) -> Response {
    let path = uri.path().trim_start_matches('/');
    let path = if path.is_empty() { "index.html" } else { path };
    let Some(file) = Assets::get(path) else {
        return (StatusCode::NOT_FOUND, "not found").into_response();
    };
    let mime = match path.rsplit('.').next().unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "json" => "application/json",
        "png" => "image/png",
        "svg" => "image/svg+xml",
        _ => "application/octet-stream",
    };
    (
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(mime)),
            (header::CACHE_CONTROL, HeaderValue::from_static("no-cache")),
            (
                header::X_CONTENT_TYPE_OPTIONS,
                HeaderValue::from_static("nosniff"),
            ),
        ],
        file.data.into_owned(),
    )
        .into_response()
}

fn unix_time_s() -> u32 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() as u32)
}

/// Serialises the newest frame at most [`STREAM_HZ`] times a second for every client, and
/// sends the FlightGear datagram with it.
async fn broadcast(
    mut snapshots: watch::Receiver<Option<Arc<Snapshot>>>,
    frames: watch::Sender<Option<Utf8Bytes>>,
    fgfs: Option<(std::net::UdpSocket, SocketAddr)>,
) {
    let mut tick = tokio::time::interval(Duration::from_secs_f64(1.0 / f64::from(STREAM_HZ)));
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let mut fgfs_failed = false;
    loop {
        tick.tick().await;
        match snapshots.has_changed() {
            Ok(true) => {}
            Ok(false) => continue,
            Err(_) => break,
        }
        let Some(snapshot) = snapshots.borrow_and_update().clone() else {
            continue;
        };
        match serde_json::to_string(&Outgoing::State(&snapshot)) {
            Ok(text) => {
                frames.send_replace(Some(text.into()));
            }
            Err(e) => eprintln!("viz: cannot serialise a frame: {e}"),
        }
        if let Some((socket, target)) = &fgfs {
            let datagram = NetFdm::from_snapshot(&snapshot, unix_time_s()).emit();
            match socket.send_to(&datagram, target) {
                Ok(_) => fgfs_failed = false,
                // Logged once per outage, not 60 times a second.
                Err(e) if !fgfs_failed => {
                    eprintln!("viz: FlightGear datagram to {target} not sent: {e}");
                    fgfs_failed = true;
                }
                Err(_) => {}
            }
        }
    }
}

/// Serves until `shutdown` fires (or its sender is dropped).
pub(crate) async fn serve(
    listener: std::net::TcpListener,
    settings: Settings,
    shared: Arc<Shared>,
    snapshots: watch::Receiver<Option<Arc<Snapshot>>>,
    fgfs: Option<(std::net::UdpSocket, SocketAddr)>,
    shutdown: oneshot::Receiver<()>,
) {
    let listener = match tokio::net::TcpListener::from_std(listener) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("viz: cannot listen: {e}");
            return;
        }
    };
    let layout = serde_json::to_string(&Outgoing::Layout(&Layout::standard()))
        .unwrap_or_else(|_| r#"{"type":"layout"}"#.into());
    let (frames_tx, frames) = watch::channel(None);
    let app = App {
        settings: Arc::new(settings),
        shared,
        latest: snapshots.clone(),
        frames,
        layout: layout.into(),
    };
    let router = Router::new()
        .route("/api/request", post(post_request))
        .route("/api/layout", get(get_layout))
        .route("/api/state", get(get_state))
        .route("/ws", get(get_ws))
        .fallback(get(get_asset))
        .with_state(app);
    tokio::spawn(broadcast(snapshots, frames_tx, fgfs));
    let server = axum::serve(
        listener,
        router.into_make_service_with_connect_info::<SocketAddr>(),
    );
    tokio::select! {
        result = server => {
            if let Err(e) = result {
                eprintln!("viz: server stopped: {e}");
            }
        }
        _ = shutdown => {}
    }
}
