//! FlightGear's native FDM protocol, version 24: one UDP datagram of exactly 408 bytes a
//! frame, every field big-endian, so a FlightGear started with
//! `fgfs --fdm=null --native-fdm=socket,in,60,,5500,udp` shows the simulated aircraft.
//!
//! [`NetFdm`] is the meaning of the fields this project fills; [`NetFdm::emit`] writes the
//! datagram and [`NetFdm::parse`] reads one back (for tests and tools). Byte offsets are in
//! [`field`]; they follow the protocol's structure on x86-64 (a `u32` version and a `u32`
//! padding before three `f64`, then 4-byte fields only).
//!
//! Surface signs are FlightGear's normalised control conventions, which differ from the
//! project's: elevator and stabilizer positive trailing edge up (nose up, as
//! `/controls/flight/elevator`), ailerons positive trailing edge down on either side, rudder
//! positive trailing edge right (nose right, as `/controls/flight/rudder`), spoilers and speed
//! brake 0 to 1. Each surface is normalised by its travel on the side it deflects to.
//! The aircraft has no ground model here: `agl` is the altitude above mean sea level.

use fcc::inputs::{Input, ACTUATORS};

use super::snapshot::Snapshot;

/// The protocol version FlightGear checks.
pub const VERSION: u32 = 24;
/// The datagram's length; FlightGear drops any other.
pub const LEN: usize = 408;

const FT_PER_M: f32 = 1.0 / 0.3048;

/// Byte ranges of the fields, as the protocol lays them out.
pub mod field {
    use core::ops::Range;
    /// `u32 version`.
    pub const VERSION: Range<usize> = 0..4;
    /// `f64 longitude` (rad).
    pub const LONGITUDE: Range<usize> = 8..16;
    /// `f64 latitude` (rad).
    pub const LATITUDE: Range<usize> = 16..24;
    /// `f64 altitude` (m above sea level).
    pub const ALTITUDE: Range<usize> = 24..32;
    /// `f32 agl` (m).
    pub const AGL: usize = 32;
    /// `f32 phi, theta, psi, alpha, beta` (rad), one after the other.
    pub const PHI: usize = 36;
    /// `f32 phidot, thetadot, psidot` (rad/s).
    pub const PHIDOT: usize = 56;
    /// `f32 vcas` (kt).
    pub const VCAS: usize = 68;
    /// `f32 climb_rate` (ft/s).
    pub const CLIMB_RATE: usize = 72;
    /// `f32 v_north, v_east, v_down` (ft/s).
    pub const V_NORTH: usize = 76;
    /// `f32 v_body_u, v, w` (ft/s).
    pub const V_BODY_U: usize = 88;
    /// `u32 num_engines`.
    pub const NUM_ENGINES: usize = 120;
    /// `u32 eng_state[4]` (2 = running).
    pub const ENG_STATE: usize = 124;
    /// `f32 rpm[4]`.
    pub const RPM: usize = 140;
    /// `u32 num_tanks`.
    pub const NUM_TANKS: usize = 284;
    /// `u32 num_wheels`.
    pub const NUM_WHEELS: usize = 304;
    /// `u32 cur_time` (Unix seconds).
    pub const CUR_TIME: usize = 356;
    /// `i32 warp` (s).
    pub const WARP: usize = 360;
    /// `f32 visibility` (m).
    pub const VISIBILITY: usize = 364;
    /// `f32 elevator`, then `elevator_trim_tab, left_flap, right_flap`.
    pub const ELEVATOR: usize = 368;
    /// `f32 elevator_trim_tab`.
    pub const ELEVATOR_TRIM_TAB: usize = 372;
    /// `f32 left_aileron`.
    pub const LEFT_AILERON: usize = 384;
    /// `f32 right_aileron`.
    pub const RIGHT_AILERON: usize = 388;
    /// `f32 rudder`.
    pub const RUDDER: usize = 392;
    /// `f32 speedbrake`.
    pub const SPEEDBRAKE: usize = 400;
    /// `f32 spoilers`, the last field.
    pub const SPOILERS: usize = 404;
}

/// Why bytes are not a native FDM datagram.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ParseError {
    /// Not 408 bytes long.
    #[error("native FDM datagram of {0} bytes, not 408")]
    Length(usize),
    /// Another protocol version.
    #[error("native FDM version {0}, not 24")]
    Version(u32),
}

/// The fields of one datagram that this project fills (everything else is zero).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct NetFdm {
    /// Longitude, latitude (rad), altitude (m).
    pub longitude_rad: f64,
    /// Latitude (rad).
    pub latitude_rad: f64,
    /// Altitude above sea level (m).
    pub altitude_m: f64,
    /// Height above ground (m).
    pub agl_m: f32,
    /// φ, θ, ψ, α, β (rad).
    pub attitude_rad: [f32; 5],
    /// Euler angle rates φ̇, θ̇, ψ̇ (rad/s); body rates are close enough for a visualiser.
    pub rates_rad_s: [f32; 3],
    /// Calibrated airspeed (kt).
    pub vcas_kt: f32,
    /// Climb rate (ft/s).
    pub climb_rate_ft_s: f32,
    /// North, east, down (ft/s).
    pub v_ned_ft_s: [f32; 3],
    /// Number of engines (4), all running.
    pub engines: u32,
    /// Engine speed, here N1 (%).
    pub rpm: [f32; 4],
    /// Unix time (s).
    pub cur_time: u32,
    /// Visibility (m).
    pub visibility_m: f32,
    /// Elevator, FlightGear signs (see the module doc).
    pub elevator: f32,
    /// Stabilizer as the elevator trim.
    pub elevator_trim_tab: f32,
    /// Left aileron.
    pub left_aileron: f32,
    /// Right aileron.
    pub right_aileron: f32,
    /// Rudder.
    pub rudder: f32,
    /// Speed brake lever, 0 to 1.
    pub speedbrake: f32,
    /// Mean spoiler panel deflection, 0 to 1.
    pub spoilers: f32,
}

/// A surface position (deg, project signs) as a fraction of its travel to that side.
fn normalised(input: Input, deg: f32) -> f32 {
    let spec = &ACTUATORS[input];
    let limit = if deg >= 0.0 { spec.max } else { -spec.min }.to_degrees();
    if limit > 0.0 {
        (deg / limit).clamp(-1.0, 1.0)
    } else {
        0.0
    }
}

fn mean(values: impl Iterator<Item = f32>) -> f32 {
    let (sum, n) = values.fold((0.0, 0u32), |(s, n), v| (s + v, n + 1));
    if n == 0 {
        0.0
    } else {
        sum / n as f32
    }
}

impl NetFdm {
    /// The datagram for a frame, at Unix time `unix_time_s`.
    pub fn from_snapshot(s: &Snapshot, unix_time_s: u32) -> NetFdm {
        let pos = |i: Input| s.inputs[i.index()].position;
        let norm = |i: Input| normalised(i, pos(i));
        let rad = |d: f32| d.to_radians();
        let spoilers = Input::ALL
            .iter()
            .filter(|i| i.kind() == fcc::inputs::InputKind::Spoiler)
            .map(|&i| norm(i));
        NetFdm {
            longitude_rad: s.position.longitude_deg.to_radians(),
            latitude_rad: s.position.latitude_deg.to_radians(),
            altitude_m: s.position.altitude_m,
            agl_m: s.position.altitude_m as f32,
            attitude_rad: [
                rad(s.attitude_deg[0]),
                rad(s.attitude_deg[1]),
                rad(s.attitude_deg[2]),
                rad(s.alpha_deg),
                rad(s.beta_deg),
            ],
            rates_rad_s: s.body_rates_deg_s.map(rad),
            vcas_kt: s.calibrated_airspeed_kt,
            climb_rate_ft_s: s.vertical_speed_mps * FT_PER_M,
            v_ned_ft_s: s.velocity_ned_mps.map(|v| v * FT_PER_M),
            engines: 4,
            rpm: s.n1_pct,
            cur_time: unix_time_s,
            visibility_m: 20_000.0,
            elevator: -0.5 * (norm(Input::ElevatorLeft) + norm(Input::ElevatorRight)),
            elevator_trim_tab: -norm(Input::Stabilizer),
            left_aileron: 0.5 * (norm(Input::AileronOuterLeft) + norm(Input::AileronInnerLeft)),
            right_aileron: 0.5 * (norm(Input::AileronOuterRight) + norm(Input::AileronInnerRight)),
            rudder: -norm(Input::Rudder),
            speedbrake: s.pilot.speed_brake_lever,
            spoilers: mean(spoilers),
        }
    }

    /// Writes the 408-byte datagram.
    pub fn emit(&self) -> [u8; LEN] {
        let mut b = [0u8; LEN];
        let mut f32_at = |at: usize, v: f32| b[at..at + 4].copy_from_slice(&v.to_be_bytes());
        f32_at(field::AGL, self.agl_m);
        for (k, v) in self.attitude_rad.iter().enumerate() {
            f32_at(field::PHI + 4 * k, *v);
        }
        for (k, v) in self.rates_rad_s.iter().enumerate() {
            f32_at(field::PHIDOT + 4 * k, *v);
        }
        f32_at(field::VCAS, self.vcas_kt);
        f32_at(field::CLIMB_RATE, self.climb_rate_ft_s);
        for (k, v) in self.v_ned_ft_s.iter().enumerate() {
            f32_at(field::V_NORTH + 4 * k, *v);
        }
        for (k, v) in self.rpm.iter().enumerate() {
            f32_at(field::RPM + 4 * k, *v);
        }
        f32_at(field::VISIBILITY, self.visibility_m);
        f32_at(field::ELEVATOR, self.elevator);
        f32_at(field::ELEVATOR_TRIM_TAB, self.elevator_trim_tab);
        f32_at(field::LEFT_AILERON, self.left_aileron);
        f32_at(field::RIGHT_AILERON, self.right_aileron);
        f32_at(field::RUDDER, self.rudder);
        f32_at(field::SPEEDBRAKE, self.speedbrake);
        f32_at(field::SPOILERS, self.spoilers);
        let mut u32_at = |at: usize, v: u32| b[at..at + 4].copy_from_slice(&v.to_be_bytes());
        u32_at(field::VERSION.start, VERSION);
        u32_at(field::NUM_ENGINES, self.engines);
        for k in 0..(self.engines.min(4) as usize) {
            u32_at(field::ENG_STATE + 4 * k, 2);
        }
        u32_at(field::CUR_TIME, self.cur_time);
        b[field::LONGITUDE].copy_from_slice(&self.longitude_rad.to_be_bytes());
        b[field::LATITUDE].copy_from_slice(&self.latitude_rad.to_be_bytes());
        b[field::ALTITUDE].copy_from_slice(&self.altitude_m.to_be_bytes());
        b
    }

    /// Reads a datagram back.
    pub fn parse(bytes: &[u8]) -> Result<NetFdm, ParseError> {
        let b: &[u8; LEN] = bytes
            .try_into()
            .map_err(|_| ParseError::Length(bytes.len()))?;
        let word = |at: usize| [b[at], b[at + 1], b[at + 2], b[at + 3]];
        let u = |at: usize| u32::from_be_bytes(word(at));
        let f = |at: usize| f32::from_be_bytes(word(at));
        let d = |r: core::ops::Range<usize>| {
            let mut w = [0u8; 8];
            w.copy_from_slice(&b[r]);
            f64::from_be_bytes(w)
        };
        let version = u(field::VERSION.start);
        if version != VERSION {
            return Err(ParseError::Version(version));
        }
        Ok(NetFdm {
            longitude_rad: d(field::LONGITUDE),
            latitude_rad: d(field::LATITUDE),
            altitude_m: d(field::ALTITUDE),
            agl_m: f(field::AGL),
            attitude_rad: core::array::from_fn(|k| f(field::PHI + 4 * k)),
            rates_rad_s: core::array::from_fn(|k| f(field::PHIDOT + 4 * k)),
            vcas_kt: f(field::VCAS),
            climb_rate_ft_s: f(field::CLIMB_RATE),
            v_ned_ft_s: core::array::from_fn(|k| f(field::V_NORTH + 4 * k)),
            engines: u(field::NUM_ENGINES),
            rpm: core::array::from_fn(|k| f(field::RPM + 4 * k)),
            cur_time: u(field::CUR_TIME),
            visibility_m: f(field::VISIBILITY),
            elevator: f(field::ELEVATOR),
            elevator_trim_tab: f(field::ELEVATOR_TRIM_TAB),
            left_aileron: f(field::LEFT_AILERON),
            right_aileron: f(field::RIGHT_AILERON),
            rudder: f(field::RUDDER),
            speedbrake: f(field::SPEEDBRAKE),
            spoilers: f(field::SPOILERS),
        })
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::viz::tests::sample_snapshot;

    #[test]
    fn the_datagram_is_408_big_endian_bytes_of_version_24() {
        let s = sample_snapshot();
        let b = NetFdm::from_snapshot(&s, 1_700_000_000).emit();
        assert_eq!(b.len(), 408);
        assert_eq!(&b[0..4], &[0, 0, 0, 24], "version 24, big-endian");
        assert_eq!(&b[4..8], &[0; 4], "padding");
        assert_eq!(&b[120..124], &[0, 0, 0, 4], "four engines");
        assert_eq!(&b[124..128], &[0, 0, 0, 2], "engine 1 running");
        assert_eq!(
            u32::from_be_bytes([b[356], b[357], b[358], b[359]]),
            1_700_000_000
        );
    }

    #[test]
    fn hand_checked_offsets_decode_to_the_simulated_state() {
        let s = sample_snapshot();
        let b = NetFdm::from_snapshot(&s, 0).emit();
        let f = |at: usize| f32::from_be_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]]);
        let d = |at: usize| {
            let mut w = [0u8; 8];
            w.copy_from_slice(&b[at..at + 8]);
            f64::from_be_bytes(w)
        };
        // Position: longitude at 8, latitude at 16, altitude at 24 (f64).
        assert!((d(8) - s.position.longitude_deg.to_radians()).abs() < 1e-12);
        assert!((d(16) - s.position.latitude_deg.to_radians()).abs() < 1e-12);
        assert_eq!(d(24), s.position.altitude_m);
        // Attitude: phi 36, theta 40, psi 44 (rad).
        assert!((f(36) - s.attitude_deg[0].to_radians()).abs() < 1e-6);
        assert!((f(40) - s.attitude_deg[1].to_radians()).abs() < 1e-6);
        assert!((f(44) - s.attitude_deg[2].to_radians()).abs() < 1e-6);
        // vcas at 68 (kt).
        assert_eq!(f(68), s.calibrated_airspeed_kt);
        // Surfaces. The sample has both elevators at -11.5° (half their 23° up travel), so
        // FlightGear's elevator (positive trailing edge up) is +0.5 at byte 368.
        assert!((f(368) - 0.5).abs() < 1e-6, "{}", f(368));
        // Left ailerons: outer +7.5° (half of 15° down), inner +10° (half of 20°): 0.5 at 384.
        assert!((f(384) - 0.5).abs() < 1e-6, "{}", f(384));
        // Right ailerons: outer −12.5° (half of 25° up), inner −10°: −0.5 at 388.
        assert!((f(388) + 0.5).abs() < 1e-6, "{}", f(388));
        // Rudder +15° trailing edge left = −0.5 (FlightGear: trailing edge right positive).
        assert!((f(392) + 0.5).abs() < 1e-6, "{}", f(392));
        // Spoilers: left 1 at 45°, the other eleven at 0: mean 1/12 at byte 404, the last.
        assert!((f(404) - 1.0 / 12.0).abs() < 1e-6, "{}", f(404));
    }

    #[test]
    fn parse_round_trips_and_rejects_other_lengths_and_versions() {
        let s = sample_snapshot();
        let fdm = NetFdm::from_snapshot(&s, 42);
        let b = fdm.emit();
        assert_eq!(NetFdm::parse(&b), Ok(fdm));
        assert_eq!(NetFdm::parse(&b[..407]), Err(ParseError::Length(407)));
        let mut other = b;
        other[3] = 23;
        assert_eq!(NetFdm::parse(&other), Err(ParseError::Version(23)));
    }
}
