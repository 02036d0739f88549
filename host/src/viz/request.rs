//! The JSON messages that a browser, a supervisor's panel or `ftc fault` send to the server,
//! and the [`Request`]s the closed loop drains from it.
//!
//! One message is one JSON object with a `type`; an optional `id` (any JSON value) is echoed
//! in the reply so a client can match replies to requests:
//!
//! ```json
//! {"type": "inject_fault", "input": "aileron_inner_left", "fault": {"kind": "stuck_at", "position": 0.17}}
//! {"type": "clear_fault", "input": "aileron_inner_left"}
//! {"type": "pilot", "stick_roll": 0.5, "stick_pitch": 0, "pedals": 0, "throttle_levers": [0.6, 0.6], "speed_brake_lever": 0}
//! {"type": "modes", "heading_deg": 90, "altitude_m": null, "airspeed_kt": 280}
//! {"type": "autopilot", "engage": true}
//! {"type": "pause"}   {"type": "resume"}
//! ```
//!
//! The fault object is the scenario file's (`ftc_scenario::ActuatorFaultKind`, SI units:
//! rad, rad/s, Hz) and is checked as the plant checks a scheduled fault; pilot inputs must be
//! finite and within their travel. Anything else is a [`RequestError`] and produces no request.

use fcc::control::autopilot::{
    LateralMode, LongitudinalMode, ModeSelection, PilotInputs, ThrustMode,
};
use fcc::inputs::Input;
use serde::Deserialize;

use ftc_scenario::faults::input_by_name;
use ftc_scenario::{ActuatorFault, ActuatorFaultKind};

use super::snapshot::Snapshot;

/// The rate a fault's oscillation frequency is checked against: the FCC's standard 100 Hz, as
/// an oscillation at or above its Nyquist frequency could not be monitored at all.
pub const CHECK_RATE_HZ: f64 = 100.0;

/// Largest message accepted (bytes): the longest valid one is a few hundred.
pub const MAX_MESSAGE_BYTES: usize = 16 * 1024;

const KT_TO_MPS: f32 = 1852.0 / 3600.0;

/// What a client asks the closed loop to do.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Request {
    /// Make this fault act from now on (its `t_on_s` is 0 and means "now"; `t_off_s` None).
    InjectFault(ActuatorFault),
    /// End every fault acting on this input.
    ClearFault(Input),
    /// The pilot's controls, replacing the previous ones.
    Pilot(PilotInputs),
    /// The modes to select.
    Modes(ModeSelection),
    /// Stop simulated time.
    Pause,
    /// Let simulated time run again.
    Resume,
}

/// Why a message was refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum RequestError {
    /// Not JSON, or not one of the messages (the parser's words).
    #[error("malformed request: {0}")]
    Malformed(String),
    /// Well formed, but a value is out of range.
    #[error("invalid request: {0}")]
    Invalid(String),
    /// Longer than [`MAX_MESSAGE_BYTES`].
    #[error("request too long")]
    TooLong,
    /// The server's request queue is full (the closed loop is not draining it).
    #[error("request queue full")]
    QueueFull,
    /// `autopilot` engage before the first frame: there is no state to hold yet.
    #[error("no state yet to engage the autopilot on")]
    NoState,
    /// `pause` or `resume` where simulated time is not the server's to stop: in a HIL session
    /// the FCC on the other end of the bus keeps its own time.
    #[error("this session cannot pause: the FCC on the bus keeps its own time")]
    NotPausable,
}

#[derive(Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
enum Message {
    InjectFault {
        #[serde(with = "input_by_name")]
        input: Input,
        fault: ActuatorFaultKind,
        #[serde(default)]
        id: Option<serde_json::Value>,
    },
    ClearFault {
        #[serde(with = "input_by_name")]
        input: Input,
        #[serde(default)]
        id: Option<serde_json::Value>,
    },
    Pilot {
        stick_roll: f32,
        stick_pitch: f32,
        pedals: f32,
        throttle_levers: [f32; 2],
        speed_brake_lever: f32,
        #[serde(default)]
        id: Option<serde_json::Value>,
    },
    Modes {
        heading_deg: Option<f32>,
        altitude_m: Option<f32>,
        airspeed_kt: Option<f32>,
        #[serde(default)]
        id: Option<serde_json::Value>,
    },
    Autopilot {
        engage: bool,
        #[serde(default)]
        id: Option<serde_json::Value>,
    },
    Pause {
        #[serde(default)]
        id: Option<serde_json::Value>,
    },
    Resume {
        #[serde(default)]
        id: Option<serde_json::Value>,
    },
}

/// A parsed message: the request and the client's `id`.
#[derive(Clone, Debug, PartialEq)]
pub struct Parsed {
    /// The request.
    pub request: Request,
    /// The client's `id`, echoed in the reply.
    pub id: Option<serde_json::Value>,
}

fn in_range(v: f32, lo: f32, hi: f32) -> bool {
    v.is_finite() && (lo..=hi).contains(&v)
}

fn invalid(what: &str) -> RequestError {
    RequestError::Invalid(what.to_string())
}

/// Parses and checks one message. `latest` is the last published frame, which an autopilot
/// engagement holds (heading, altitude, airspeed).
pub fn parse(text: &str, latest: Option<&Snapshot>) -> Result<Parsed, RequestError> {
    if text.len() > MAX_MESSAGE_BYTES {
        return Err(RequestError::TooLong);
    }
    let message: Message =
        serde_json::from_str(text).map_err(|e| RequestError::Malformed(e.to_string()))?;
    let (request, id) = match message {
        Message::InjectFault { input, fault, id } => {
            let fault = ActuatorFault {
                input,
                kind: fault,
                t_on_s: 0.0,
                t_off_s: None,
            };
            fault.check(0, CHECK_RATE_HZ).map_err(|e| {
                RequestError::Invalid(format!("{input}: {e}", input = input.name()))
            })?;
            (Request::InjectFault(fault), id)
        }
        Message::ClearFault { input, id } => (Request::ClearFault(input), id),
        Message::Pilot {
            stick_roll,
            stick_pitch,
            pedals,
            throttle_levers,
            speed_brake_lever,
            id,
        } => {
            let sticks = [stick_roll, stick_pitch, pedals]
                .iter()
                .all(|&v| in_range(v, -1.0, 1.0));
            let levers = throttle_levers
                .iter()
                .chain(core::iter::once(&speed_brake_lever))
                .all(|&v| in_range(v, 0.0, 1.0));
            if !(sticks && levers) {
                return Err(invalid(
                    "pilot inputs: stick and pedals in [-1, 1], levers in [0, 1]",
                ));
            }
            let pilot = PilotInputs {
                stick_roll,
                stick_pitch,
                pedals,
                throttle_levers,
                speed_brake_lever,
            };
            (Request::Pilot(pilot), id)
        }
        Message::Modes {
            heading_deg,
            altitude_m,
            airspeed_kt,
            id,
        } => {
            if heading_deg.is_some_and(|h| !in_range(h, -360.0, 720.0))
                || altitude_m.is_some_and(|a| !in_range(a, -500.0, 15_000.0))
                || airspeed_kt.is_some_and(|v| !in_range(v, 100.0, 500.0))
            {
                return Err(invalid(
                    "modes: heading in [-360, 720] deg, altitude in [-500, 15000] m, airspeed in [100, 500] kt",
                ));
            }
            (
                Request::Modes(modes(
                    heading_deg.map(f32::to_radians),
                    altitude_m,
                    airspeed_kt.map(|v| v * KT_TO_MPS),
                )),
                id,
            )
        }
        Message::Autopilot { engage, id } => {
            let selection = if engage {
                let s = latest.ok_or(RequestError::NoState)?;
                modes(
                    Some(s.heading_rad()),
                    Some(s.position.altitude_m as f32),
                    Some(s.calibrated_airspeed_kt * KT_TO_MPS),
                )
            } else {
                ModeSelection::default()
            };
            (Request::Modes(selection), id)
        }
        Message::Pause { id } => (Request::Pause, id),
        Message::Resume { id } => (Request::Resume, id),
    };
    Ok(Parsed { request, id })
}

fn modes(
    heading_rad: Option<f32>,
    altitude_m: Option<f32>,
    airspeed_m_s: Option<f32>,
) -> ModeSelection {
    ModeSelection {
        lateral: heading_rad.map_or(LateralMode::RateCommandBankHold, |heading_rad| {
            LateralMode::HeadingHold { heading_rad }
        }),
        longitudinal: altitude_m.map_or(LongitudinalMode::RateCommandAttitudeHold, |altitude_m| {
            LongitudinalMode::AltitudeHold { altitude_m }
        }),
        thrust: airspeed_m_s.map_or(ThrustMode::Manual, |airspeed_m_s| {
            ThrustMode::AirspeedHold { airspeed_m_s }
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stuck_fault_reads_with_the_scenario_files_kind() {
        let p = parse(
            r#"{"type":"inject_fault","input":"aileron_inner_left","fault":{"kind":"stuck_at","position":0.17},"id":7}"#,
            None,
        )
        .unwrap();
        assert_eq!(p.id, Some(serde_json::json!(7)));
        let Request::InjectFault(f) = p.request else {
            panic!("{p:?}")
        };
        assert_eq!(f.input, Input::AileronInnerLeft);
        assert_eq!(f.kind, ActuatorFaultKind::StuckAt { position: 0.17 });
        assert_eq!((f.t_on_s, f.t_off_s), (0.0, None));
    }

    #[test]
    fn malformed_and_out_of_range_messages_are_errors() {
        for text in [
            "",
            "{",
            "[]",
            r#"{"type":"explode"}"#,
            r#"{"type":"clear_fault","input":"wing"}"#,
            r#"{"type":"pause","extra":1}"#,
            r#"{"type":"inject_fault","input":"rudder","fault":{"kind":"stuck_at"}}"#,
        ] {
            assert!(
                matches!(parse(text, None), Err(RequestError::Malformed(_))),
                "{text}"
            );
        }
        for text in [
            r#"{"type":"inject_fault","input":"rudder","fault":{"kind":"flame_out"}}"#,
            r#"{"type":"inject_fault","input":"rudder","fault":{"kind":"loss_of_efficiency","factor":1.5}}"#,
            r#"{"type":"inject_fault","input":"rudder","fault":{"kind":"oscillatory","mode":"liquid","amplitude":0.01,"frequency_hz":50}}"#,
            r#"{"type":"pilot","stick_roll":1.5,"stick_pitch":0,"pedals":0,"throttle_levers":[0.5,0.5],"speed_brake_lever":0}"#,
            r#"{"type":"pilot","stick_roll":0,"stick_pitch":0,"pedals":0,"throttle_levers":[-0.1,0.5],"speed_brake_lever":0}"#,
            r#"{"type":"modes","heading_deg":90,"altitude_m":99999,"airspeed_kt":null}"#,
        ] {
            assert!(
                matches!(parse(text, None), Err(RequestError::Invalid(_))),
                "{text}"
            );
        }
        let long = format!(
            r#"{{"type":"pause","id":"{}"}}"#,
            "x".repeat(MAX_MESSAGE_BYTES)
        );
        assert_eq!(parse(&long, None), Err(RequestError::TooLong));
        assert_eq!(
            parse(r#"{"type":"autopilot","engage":true}"#, None),
            Err(RequestError::NoState)
        );
    }

    #[test]
    fn modes_convert_to_the_fccs_units() {
        let p = parse(
            r#"{"type":"modes","heading_deg":90,"altitude_m":3000,"airspeed_kt":300}"#,
            None,
        )
        .unwrap();
        let Request::Modes(m) = p.request else {
            panic!("{p:?}")
        };
        let LateralMode::HeadingHold { heading_rad } = m.lateral else {
            panic!("{m:?}")
        };
        assert!((heading_rad - core::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert_eq!(
            m.longitudinal,
            LongitudinalMode::AltitudeHold { altitude_m: 3000.0 }
        );
        let ThrustMode::AirspeedHold { airspeed_m_s } = m.thrust else {
            panic!("{m:?}")
        };
        assert!((airspeed_m_s - 154.333).abs() < 1e-2, "{airspeed_m_s}");
        let off = parse(r#"{"type":"autopilot","engage":false}"#, None).unwrap();
        assert_eq!(off.request, Request::Modes(ModeSelection::default()));
    }

    /// What an accepted request may hold: the ranges the closed loop relies on.
    fn holds_its_ranges(request: &Request) -> bool {
        match request {
            Request::Pilot(p) => {
                [p.stick_roll, p.stick_pitch, p.pedals]
                    .iter()
                    .all(|&v| in_range(v, -1.0, 1.0))
                    && [
                        p.throttle_levers[0],
                        p.throttle_levers[1],
                        p.speed_brake_lever,
                    ]
                    .iter()
                    .all(|&v| in_range(v, 0.0, 1.0))
            }
            Request::Modes(m) => {
                let heading = match m.lateral {
                    LateralMode::HeadingHold { heading_rad } => heading_rad.is_finite(),
                    LateralMode::RateCommandBankHold => true,
                };
                let altitude = match m.longitudinal {
                    LongitudinalMode::AltitudeHold { altitude_m } => altitude_m.is_finite(),
                    LongitudinalMode::RateCommandAttitudeHold => true,
                };
                let airspeed = match m.thrust {
                    ThrustMode::AirspeedHold { airspeed_m_s } => airspeed_m_s.is_finite(),
                    ThrustMode::Manual => true,
                };
                heading && altitude && airspeed
            }
            Request::InjectFault(f) => f.check(0, CHECK_RATE_HZ).is_ok(),
            Request::ClearFault(_) | Request::Pause | Request::Resume => true,
        }
    }

    /// The stable counterpart of the cargo-fuzz target `fuzz/fuzz_targets/viz_requests.rs`:
    /// every kind of message, mutated byte by byte and with numbers spliced into its fields,
    /// with and without a frame to engage the autopilot on. Nothing may panic, and whatever is
    /// accepted holds its ranges. `FTC_RANDOM_REQUESTS=N` changes the count.
    #[test]
    fn mutated_messages_are_refused_or_within_range() {
        let count: u64 = std::env::var("FTC_RANDOM_REQUESTS")
            .ok()
            .and_then(|n| n.parse().ok())
            .unwrap_or(100_000);
        let seeds = [
            r#"{"type":"inject_fault","input":"aileron_inner_left","fault":{"kind":"stuck_at","position":0.17},"id":7}"#,
            r#"{"type":"inject_fault","input":"rudder","fault":{"kind":"runaway","rate":0.05}}"#,
            r#"{"type":"inject_fault","input":"elevator_left","fault":{"kind":"oscillatory","mode":"liquid","amplitude":0.01,"frequency_hz":2}}"#,
            r#"{"type":"inject_fault","input":"throttle_1","fault":{"kind":"flame_out"}}"#,
            r#"{"type":"inject_fault","input":"spoiler_left_3","fault":{"kind":"loss_of_efficiency","factor":0.5}}"#,
            r#"{"type":"clear_fault","input":"aileron_inner_left"}"#,
            r#"{"type":"pilot","stick_roll":0.5,"stick_pitch":0,"pedals":0,"throttle_levers":[0.6,0.6],"speed_brake_lever":0}"#,
            r#"{"type":"modes","heading_deg":90,"altitude_m":3000,"airspeed_kt":280}"#,
            r#"{"type":"autopilot","engage":true,"id":"a"}"#,
            r#"{"type":"pause"}"#,
            r#"{"type":"resume","id":[1,{"x":null}]}"#,
        ];
        let splices = [
            "1e39",
            "-1e39",
            "NaN",
            "1.0000001",
            "-0",
            "0.9999999",
            "1e-45",
            "720",
            "-361",
            "15000.01",
            "99",
            "\"x\"",
            "null",
            "[]",
            "{}",
            "true",
            "\\u0000",
            "9".repeat(400).leak(),
        ];
        let latest = crate::viz::tests::sample_snapshot();
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut accepted = 0u64;
        for _ in 0..count {
            let seed = seeds[(next() % seeds.len() as u64) as usize];
            let mut bytes = seed.as_bytes().to_vec();
            for _ in 0..=(next() % 3) {
                let at = (next() % (bytes.len() as u64 + 1)) as usize;
                match next() % 4 {
                    0 if at < bytes.len() => bytes[at] = next() as u8,
                    1 if at < bytes.len() => {
                        bytes.remove(at);
                    }
                    2 => bytes.insert(at, b"{}[]:,\"0123456789.-eE "[(next() % 22) as usize]),
                    _ => {
                        // A number or value in place of the next number.
                        if let Some(start) = bytes[at..]
                            .iter()
                            .position(u8::is_ascii_digit)
                            .map(|p| p + at)
                        {
                            let end = bytes[start..]
                                .iter()
                                .position(|b| !(b.is_ascii_digit() || *b == b'.'))
                                .map_or(bytes.len(), |p| p + start);
                            let splice = splices[(next() % splices.len() as u64) as usize];
                            bytes.splice(start..end, splice.bytes());
                        }
                    }
                }
            }
            let text = String::from_utf8_lossy(&bytes);
            for latest in [None, Some(&latest)] {
                if let Ok(parsed) = parse(&text, latest) {
                    assert!(holds_its_ranges(&parsed.request), "{text}: {parsed:?}");
                    accepted += 1;
                }
            }
        }
        // The mutations leave many messages valid, so the checks above had work to do.
        assert!(accepted > count / 10, "{accepted} of {count}");
    }
}
