//! The visualisation server over real sockets: the frame rate a WebSocket client sees, requests
//! over HTTP and WebSocket, the security checks (token, Origin, malformed JSON change nothing)
//! and the FlightGear datagrams on UDP.

use std::io::ErrorKind;
use std::net::{SocketAddr, TcpStream, UdpSocket};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use fcc::control::autopilot::{ModeSelection, PilotInputs};
use fcc::inputs::Input;
use ftc_host::plant::{Plant, PlantConfig, TrimConditions};
use ftc_host::viz::fgfs::NetFdm;
use ftc_host::viz::{FccView, Request, Snapshot, VizConfig, VizServer};
use ftc_scenario::ActuatorFaultKind;

fn snapshot(t_s: f64) -> Snapshot {
    let config = PlantConfig::trimmed(&TrimConditions::new(3000.0, 200.0), 1).unwrap();
    let plant = Plant::new(config).unwrap();
    let fcc = FccView {
        commands: &[0.0; fcc::inputs::INPUT_COUNT],
        monitor: &hil_bridge::MonitorTable::default(),
    };
    Snapshot::new(
        t_s,
        &plant.state(),
        &fcc,
        &PilotInputs::default(),
        &ModeSelection::default(),
        false,
    )
}

fn loopback(token: Option<&str>) -> VizServer {
    VizServer::start(VizConfig {
        bind: "127.0.0.1:0".parse().unwrap(),
        token: token.map(String::from),
        ..VizConfig::default()
    })
    .unwrap()
}

/// POSTs `body` to `/api/request`; the status and the reply.
fn post(addr: SocketAddr, body: &str, extra: &[(&str, &str)]) -> (u16, serde_json::Value) {
    let agent: ureq::Agent = ureq::Agent::config_builder()
        .http_status_as_error(false)
        .timeout_global(Some(Duration::from_secs(5)))
        .build()
        .into();
    let mut req = agent
        .post(format!("http://{addr}/api/request"))
        .content_type("application/json");
    for (k, v) in extra {
        req = req.header(*k, *v);
    }
    let mut resp = req.send(body).unwrap();
    let status = resp.status().as_u16();
    let text = resp.body_mut().read_to_string().unwrap();
    (status, serde_json::from_str(&text).unwrap())
}

type Ws = tungstenite::WebSocket<TcpStream>;

fn ws_connect(addr: SocketAddr, query: &str, origin: Option<&str>) -> Result<Ws, String> {
    let stream = TcpStream::connect(addr).unwrap();
    stream
        .set_read_timeout(Some(Duration::from_millis(200)))
        .unwrap();
    let mut request = tungstenite::client::IntoClientRequest::into_client_request(format!(
        "ws://{addr}/ws{query}"
    ))
    .unwrap();
    if let Some(origin) = origin {
        request
            .headers_mut()
            .insert("Origin", origin.parse().unwrap());
    }
    tungstenite::client(request, stream)
        .map(|(ws, _)| ws)
        .map_err(|e| e.to_string())
}

fn read_json(ws: &mut Ws, deadline: Instant) -> Option<serde_json::Value> {
    while Instant::now() < deadline {
        match ws.read() {
            Ok(tungstenite::Message::Text(t)) => return serde_json::from_str(t.as_str()).ok(),
            Ok(_) => {}
            Err(tungstenite::Error::Io(e))
                if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => {}
            Err(e) => panic!("{e}"),
        }
    }
    None
}

#[test]
fn a_websocket_client_gets_the_layout_then_at_least_30_frames_a_second() {
    let server = loopback(None);
    let addr = server.local_addr();
    let running = Arc::new(AtomicBool::new(true));
    let server = Arc::new(server);
    let publisher = {
        let (server, running) = (server.clone(), running.clone());
        std::thread::spawn(move || {
            let base = snapshot(0.0);
            let mut k = 0u32;
            while running.load(Ordering::Relaxed) {
                let mut s = base.clone();
                s.t_s = f64::from(k) * 0.01;
                server.publish(&s);
                k += 1;
                std::thread::sleep(Duration::from_millis(10));
            }
        })
    };
    let mut ws = ws_connect(addr, "", Some(&format!("http://{addr}"))).unwrap();
    let first = read_json(&mut ws, Instant::now() + Duration::from_secs(2)).unwrap();
    assert_eq!(first["type"], "layout");
    assert_eq!(first["inputs"].as_array().unwrap().len(), 24);
    // Settle, then count over two seconds.
    read_json(&mut ws, Instant::now() + Duration::from_secs(1)).unwrap();
    let start = Instant::now();
    let (mut frames, mut bytes, mut last_t) = (0u32, 0usize, -1.0);
    while start.elapsed() < Duration::from_secs(2) {
        if let Ok(tungstenite::Message::Text(t)) = ws.read() {
            let v: serde_json::Value = serde_json::from_str(t.as_str()).unwrap();
            assert_eq!(v["type"], "state");
            let t_s = v["t_s"].as_f64().unwrap();
            assert!(t_s > last_t, "frames in order, none repeated");
            last_t = t_s;
            frames += 1;
            bytes = t.len();
        }
    }
    let rate = f64::from(frames) / start.elapsed().as_secs_f64();
    println!("frames {rate:.1} Hz, {bytes} bytes each");
    assert!(rate >= 30.0, "{rate} Hz");
    running.store(false, Ordering::Relaxed);
    publisher.join().unwrap();
}

#[test]
fn requests_over_http_and_websocket_reach_the_loop_in_order() {
    let server = loopback(None);
    let addr = server.local_addr();
    let (status, reply) = post(
        addr,
        r#"{"type":"inject_fault","input":"aileron_inner_left","fault":{"kind":"stuck_at","position":0.17},"id":1}"#,
        &[],
    );
    assert_eq!(
        (status, &reply["ok"], &reply["id"]),
        (200, &true.into(), &1.into())
    );
    let mut ws = ws_connect(addr, "", None).unwrap();
    ws.send(tungstenite::Message::text(
        r#"{"type":"pilot","stick_roll":0.5,"stick_pitch":0,"pedals":0,"throttle_levers":[0.6,0.6],"speed_brake_lever":0,"id":"p"}"#,
    ))
    .unwrap();
    let deadline = Instant::now() + Duration::from_secs(2);
    let reply = loop {
        let v = read_json(&mut ws, deadline).unwrap();
        if v["type"] == "reply" {
            break v;
        }
    };
    assert_eq!((&reply["ok"], &reply["id"]), (&true.into(), &"p".into()));
    let drained = server.drain_requests();
    assert_eq!(drained.len(), 2);
    assert!(matches!(
        drained[0],
        Request::InjectFault(f) if f.input == Input::AileronInnerLeft
            && f.kind == ActuatorFaultKind::StuckAt { position: 0.17 }
    ));
    assert!(matches!(drained[1], Request::Pilot(p) if p.stick_roll == 0.5));
    assert!(server.drain_requests().is_empty());
}

#[test]
fn malformed_json_gets_an_error_and_changes_nothing() {
    let server = loopback(None);
    let addr = server.local_addr();
    for body in [
        "{",
        "null",
        r#"{"type":"inject_fault","input":"nose_gear","fault":{"kind":"disconnected"}}"#,
        r#"{"type":"pilot","stick_roll":"left"}"#,
        r#"{"type":"pilot","stick_roll":9,"stick_pitch":0,"pedals":0,"throttle_levers":[0,0],"speed_brake_lever":0}"#,
    ] {
        let (status, reply) = post(addr, body, &[]);
        assert_eq!(status, 400, "{body}");
        assert_eq!(reply["ok"], false);
        assert!(reply["error"].as_str().unwrap().len() > 5, "{reply}");
    }
    let mut ws = ws_connect(addr, "", None).unwrap();
    ws.send(tungstenite::Message::text("{not json")).unwrap();
    let deadline = Instant::now() + Duration::from_secs(2);
    let reply = loop {
        let v = read_json(&mut ws, deadline).unwrap();
        if v["type"] == "reply" {
            break v;
        }
    };
    assert_eq!(reply["ok"], false);
    assert!(server.drain_requests().is_empty(), "no state changed");
}

#[test]
fn a_websocket_message_over_16_kib_gets_a_reply_not_a_silent_close() {
    let server = loopback(None);
    let mut ws = ws_connect(server.local_addr(), "", None).unwrap();
    let long = format!(
        r#"{{"type":"pause","pad":"{}"}}"#,
        "x".repeat(ftc_host::viz::request::MAX_MESSAGE_BYTES)
    );
    ws.send(tungstenite::Message::text(long)).unwrap();
    let deadline = Instant::now() + Duration::from_secs(2);
    let reply = loop {
        let v = read_json(&mut ws, deadline).expect("a reply before the deadline");
        if v["type"] == "reply" {
            break v;
        }
    };
    assert_eq!(reply["ok"], false);
    assert!(
        reply["error"].as_str().unwrap().contains("too long"),
        "{reply}"
    );
    // The connection is still open: a good request after it is answered.
    ws.send(tungstenite::Message::text("{not json")).unwrap();
    let again = loop {
        let v = read_json(&mut ws, deadline).expect("still connected");
        if v["type"] == "reply" {
            break v;
        }
    };
    assert_eq!(again["ok"], false);
    assert!(server.drain_requests().is_empty(), "no state changed");
}

#[test]
fn a_wrong_origin_or_token_is_rejected() {
    let open = loopback(None);
    let addr = open.local_addr();
    let (status, _) = post(
        addr,
        r#"{"type":"pause"}"#,
        &[("Origin", "http://evil.example")],
    );
    assert_eq!(status, 403);
    let err = ws_connect(addr, "", Some("http://evil.example")).unwrap_err();
    assert!(err.contains("403"), "{err}");
    assert!(open.drain_requests().is_empty());

    let guarded = loopback(Some("correct-horse"));
    let addr = guarded.local_addr();
    assert_eq!(post(addr, r#"{"type":"pause"}"#, &[]).0, 401);
    let wrong = [("Authorization", "Bearer battery-staple")];
    assert_eq!(post(addr, r#"{"type":"pause"}"#, &wrong).0, 401);
    let err = ws_connect(addr, "?token=nope", None).unwrap_err();
    assert!(err.contains("401"), "{err}");
    assert!(guarded.drain_requests().is_empty());

    let right = [("Authorization", "Bearer correct-horse")];
    assert_eq!(post(addr, r#"{"type":"pause"}"#, &right).0, 200);
    assert!(ws_connect(addr, "?token=correct-horse", None).is_ok());
    assert_eq!(guarded.drain_requests(), vec![Request::Pause]);
}

#[test]
fn the_page_is_served_from_the_binary() {
    let server = loopback(None);
    let agent: ureq::Agent = ureq::Agent::config_builder()
        .http_status_as_error(false)
        .build()
        .into();
    let mut resp = agent
        .get(format!("http://{}/", server.local_addr()))
        .call()
        .unwrap();
    assert_eq!(resp.status().as_u16(), 200);
    let html = resp.body_mut().read_to_string().unwrap();
    assert!(
        html.contains("<html") || html.contains("<!doctype html"),
        "{html}"
    );
}

#[test]
fn flightgear_datagrams_carry_the_published_state() {
    let fg = UdpSocket::bind("127.0.0.1:0").unwrap();
    fg.set_read_timeout(Some(Duration::from_secs(2))).unwrap();
    let server = VizServer::start(VizConfig {
        bind: "127.0.0.1:0".parse().unwrap(),
        fgfs: Some(fg.local_addr().unwrap()),
        ..VizConfig::default()
    })
    .unwrap();
    let s = snapshot(3.0);
    server.publish(&s);
    let mut buf = [0u8; 2048];
    let n = fg.recv(&mut buf).unwrap();
    assert_eq!(n, 408);
    let fdm = NetFdm::parse(&buf[..n]).unwrap();
    assert!((fdm.altitude_m - s.position.altitude_m).abs() < 1e-9);
    assert!((fdm.latitude_rad - s.position.latitude_deg.to_radians()).abs() < 1e-12);
    assert!((fdm.attitude_rad[1] - s.attitude_deg[1].to_radians()).abs() < 1e-6);
    assert_eq!(fdm.vcas_kt, s.calibrated_airspeed_kt);
}
