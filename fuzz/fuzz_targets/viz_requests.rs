//! The visualisation server's request parser (`ftc_host::viz::request::parse`), which reads
//! what any browser or script on the network sends, fed arbitrary bytes as text, with and
//! without a frame to engage the autopilot on. It may refuse anything; it may not panic, and
//! what it accepts must be within the ranges the closed loop relies on.
#![no_main]

use std::sync::OnceLock;

use fcc::control::autopilot::{LateralMode, LongitudinalMode, ThrustMode};
use ftc_host::plant::{Plant, PlantConfig, TrimConditions};
use ftc_host::viz::request::{parse, CHECK_RATE_HZ};
use ftc_host::viz::{FccView, Request, Snapshot};
use libfuzzer_sys::fuzz_target;

fn latest() -> &'static Snapshot {
    static LATEST: OnceLock<Snapshot> = OnceLock::new();
    LATEST.get_or_init(|| {
        let config = PlantConfig::trimmed(&TrimConditions::new(3000.0, 200.0), 1)
            .expect("a standard trim");
        let plant = Plant::new(config).expect("a trimmed plant");
        let fcc = FccView {
            commands: &[0.0; fcc::inputs::INPUT_COUNT],
            monitor: &hil_bridge::MonitorTable::default(),
        };
        Snapshot::new(
            1.0,
            &plant.state(),
            &fcc,
            &Default::default(),
            &Default::default(),
            false,
        )
    })
}

fn check(request: &Request) {
    match request {
        Request::Pilot(p) => {
            for v in [p.stick_roll, p.stick_pitch, p.pedals] {
                assert!(v.is_finite() && (-1.0..=1.0).contains(&v), "{p:?}");
            }
            for v in [p.throttle_levers[0], p.throttle_levers[1], p.speed_brake_lever] {
                assert!(v.is_finite() && (0.0..=1.0).contains(&v), "{p:?}");
            }
        }
        Request::Modes(m) => {
            if let LateralMode::HeadingHold { heading_rad } = m.lateral {
                assert!(heading_rad.is_finite(), "{m:?}");
            }
            if let LongitudinalMode::AltitudeHold { altitude_m } = m.longitudinal {
                assert!(altitude_m.is_finite(), "{m:?}");
            }
            if let ThrustMode::AirspeedHold { airspeed_mps } = m.thrust {
                assert!(airspeed_mps.is_finite(), "{m:?}");
            }
        }
        Request::InjectFault(f) => assert!(f.check(0, CHECK_RATE_HZ).is_ok(), "{f:?}"),
        Request::ClearFault(_) | Request::Pause | Request::Resume => {}
    }
}

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    for latest in [None, Some(latest())] {
        if let Ok(parsed) = parse(&text, latest) {
            check(&parsed.request);
        }
    }
});
