//! What a run reports (`summary.json`): the fault events the FDD and the reconfiguration
//! produced for each scheduled fault and the false alarms (the FCC's side,
//! [`ftc_scenario::FaultAssessment`]), the largest deviations the faults caused, loss of
//! control, and a hash of the final state.
//!
//! - **Largest deviations**: the run is flown twice, with and without its faults (same seed,
//!   same mission, same turbulence); the deviation is the largest difference between the two
//!   trajectories. A run without faults has zero deviation by construction.
//! - **Loss of control**: the faulty trajectory leaves the envelope (bank beyond 60°, pitch
//!   outside −20°..+30°, angle of attack above 14°, calibrated airspeed below 60 m/s, Mach above
//!   0.97) or a state is not finite.
//! - **State hash**: 64-bit FNV-1a over the raw bits of every plant state and the last
//!   commands, in hex; the same scenario and seed give the same hash.

use fcc::FccOutputs;
use ftc_scenario::{ActuatorFault, FalseAlarm, FaultAssessment, FaultSummary, Scenario};
use serde::{Deserialize, Serialize};

use crate::plant::PlantState;

/// Largest deviations of the faulty flight from the fault-free one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MaxDeviation {
    /// Bank (deg).
    pub bank_deg: f64,
    /// Pitch (deg).
    pub pitch_deg: f64,
    /// Heading (deg).
    pub heading_deg: f64,
    /// Altitude (m).
    pub altitude_m: f64,
    /// Calibrated airspeed (m/s).
    pub airspeed_mps: f64,
}

/// `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Seed.
    pub seed: u64,
    /// Simulated duration (s).
    pub duration_s: f64,
    /// FCC rate (Hz).
    pub fcc_rate_hz: u32,
    /// The FCC architecture flown (the scenario's `[fcc]`).
    #[serde(default)]
    pub fcc: ftc_scenario::FccArchitecture,
    /// Every scheduled actuator fault.
    pub faults: Vec<FaultSummary>,
    /// Confirmed faults without a cause.
    pub false_alarms: Vec<FalseAlarm>,
    /// Largest deviations caused by the faults.
    pub max_deviation: MaxDeviation,
    /// The faulty flight left the envelope.
    pub loss_of_control: bool,
    /// Hash of the final state (hex).
    pub state_hash: String,
    /// The run was stopped by a signal (SIGINT, SIGTERM) before its end: which, after how many
    /// cycles, at what simulated time; everything above covers those cycles. Absent for a run
    /// flown to its end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interrupted: Option<hil_bridge::runtime::interrupt::Interruption>,
}

fn angle_difference_deg(a_rad: f64, b_rad: f64) -> f64 {
    let d = (a_rad - b_rad).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d).to_degrees()
}

/// The assessment of a run, fed one cycle at a time.
#[derive(Clone, Debug)]
pub struct Assessment {
    faults: FaultAssessment,
    deviation: MaxDeviation,
    loss_of_control: bool,
}

impl Assessment {
    /// The assessment of `scenario`'s run.
    pub fn new(scenario: &Scenario) -> Self {
        Self {
            faults: FaultAssessment::new(scenario),
            deviation: MaxDeviation::default(),
            loss_of_control: false,
        }
    }

    /// A fault injected while the run goes (from the fault control panel): it is reported like
    /// a scheduled one, and the reference flight does not have it.
    pub fn add_fault(&mut self, fault: &ActuatorFault) {
        self.faults.add_fault(fault);
    }

    /// One cycle of the faulty run at `t_s`: the FCC's outputs and the aircraft, and the
    /// aircraft of the same cycle of the fault-free reference (None when the scenario has no
    /// faults).
    pub fn observe(
        &mut self,
        t_s: f64,
        fcc: &FccOutputs,
        plant: &PlantState,
        reference: Option<&PlantState>,
    ) {
        self.faults.observe_fcc(t_s, fcc);
        self.observe_flight(plant, reference);
    }

    /// The aircraft's side of one cycle: loss of control, and the deviations from the reference.
    fn observe_flight(&mut self, p: &PlantState, reference: Option<&PlantState>) {
        let finite = p
            .euler_rad
            .iter()
            .chain(&p.body_rates_rad_s)
            .all(|v| v.is_finite())
            && p.altitude_m.is_finite()
            && p.calibrated_airspeed_mps.is_finite();
        let bank = p.euler_rad[0].to_degrees();
        let pitch = p.euler_rad[1].to_degrees();
        if !finite
            || bank.abs() > 60.0
            || !(-20.0..=30.0).contains(&pitch)
            || p.alpha_rad.to_degrees() > 14.0
            || p.calibrated_airspeed_mps < 60.0
            || p.mach > 0.97
        {
            self.loss_of_control = true;
        }
        if let Some(r) = reference {
            let d = &mut self.deviation;
            d.bank_deg = d
                .bank_deg
                .max(angle_difference_deg(p.euler_rad[0], r.euler_rad[0]));
            d.pitch_deg = d
                .pitch_deg
                .max(angle_difference_deg(p.euler_rad[1], r.euler_rad[1]));
            d.heading_deg = d
                .heading_deg
                .max(angle_difference_deg(p.euler_rad[2], r.euler_rad[2]));
            d.altitude_m = d.altitude_m.max((p.altitude_m - r.altitude_m).abs());
            d.airspeed_mps = d
                .airspeed_mps
                .max((p.calibrated_airspeed_mps - r.calibrated_airspeed_mps).abs());
            if !finite {
                d.bank_deg = f64::INFINITY;
            }
        }
    }

    /// The summary, with the hash of the final state.
    pub fn finish(self, state_hash: u64) -> Summary {
        let scenario = self.faults.scenario();
        let (name, seed, duration_s, fcc_rate_hz, fcc) = (
            scenario.name.clone(),
            scenario.seed,
            scenario.duration_s,
            scenario.fcc_rate_hz,
            scenario.fcc,
        );
        let findings = self.faults.finish();
        Summary {
            scenario: name,
            seed,
            duration_s,
            fcc_rate_hz,
            fcc,
            faults: findings.faults,
            false_alarms: findings.false_alarms,
            max_deviation: self.deviation,
            loss_of_control: self.loss_of_control,
            state_hash: format!("{state_hash:016x}"),
            interrupted: None,
        }
    }
}

/// 64-bit FNV-1a over a sequence of words, byte by byte (little-endian).
pub fn fnv1a(words: impl IntoIterator<Item = u64>) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    for word in words {
        for byte in word.to_le_bytes() {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    hash
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_of_known_input() {
        // FNV-1a of the empty input is the offset basis; of one zero byte it is
        // (basis ^ 0) * prime mod 2^64 = 0xaf63bd4c8601b7df.
        assert_eq!(fnv1a([]), 0xcbf2_9ce4_8422_2325);
        let mut h = 0xcbf2_9ce4_8422_2325u64;
        for _ in 0..8 {
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        assert_eq!(fnv1a([0u64]), h);
        assert_ne!(fnv1a([1u64]), fnv1a([1u64 << 8]));
    }

    #[test]
    fn heading_difference_wraps() {
        assert!((angle_difference_deg(359f64.to_radians(), 1f64.to_radians()) - 2.0).abs() < 1e-9);
        assert!((angle_difference_deg(0.0, std::f64::consts::PI) - 180.0).abs() < 1e-9);
    }
}
