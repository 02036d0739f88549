//! The enumerated codes the FCC's status and monitor frames carry, each with its encoder
//! beside its decoder: the per-channel fault indication (two bits), the monitoring state and
//! the fault type (three bits each), the reconfiguration stage (three bits, and a byte in
//! `FCC_STATUS`), a flight sensor's state (two bits) and identified fault type (three bits).
//!
//! Every decoder answers `None` for a code with no meaning, so a parser can reject the frame;
//! every encoder writes only codes its decoder accepts.

use fcc::control::reconfiguration::Stage;
use fcc::fdd::sensors::{SensorFaultType, SensorState};
use fcc::health::{FaultType, HealthState as MonitoringState};

/// What `FCC_FAULT_STATES` indicates for one input's channel, in two bits: the summary of the
/// FDD's [`MonitoringState`] that the bus carries every cycle (the full state goes round robin
/// in `FDD_EVALUATION`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[repr(u8)]
pub enum ChannelIndication {
    /// No fault indicated.
    #[default]
    Healthy = 0,
    /// A fault is detected but not yet confirmed.
    Suspected = 1,
    /// The fault is confirmed and the input is out of the control distribution.
    Failed = 2,
    /// The channel is not monitored (its feedback is missing or stale).
    Unmonitored = 3,
}

impl ChannelIndication {
    /// The two bits on the bus.
    pub(crate) const fn bits(self) -> u64 {
        self as u64
    }

    /// The indication of the low two bits of `bits` (every pair of bits has one).
    pub(crate) const fn from_bits(bits: u64) -> ChannelIndication {
        match bits & 0b11 {
            0 => ChannelIndication::Healthy,
            1 => ChannelIndication::Suspected,
            2 => ChannelIndication::Failed,
            _ => ChannelIndication::Unmonitored,
        }
    }
}

/// The monitoring code of an input without a channel.
const UNMONITORED_CODE: u8 = 7;

/// The three-bit code of a monitoring state (`FDD_EVALUATION`): 0 healthy, 1 detected, 2
/// isolated, 3 identified, 4 cleared, 7 no channel.
pub(crate) const fn monitoring_code(state: Option<MonitoringState>) -> u8 {
    match state {
        Some(MonitoringState::Healthy) => 0,
        Some(MonitoringState::Detected) => 1,
        Some(MonitoringState::Isolated) => 2,
        Some(MonitoringState::Identified) => 3,
        Some(MonitoringState::Cleared) => 4,
        None => UNMONITORED_CODE,
    }
}

/// The monitoring state of code `code`, `None` for an undefined code.
pub(crate) const fn monitoring_of(code: u8) -> Option<Option<MonitoringState>> {
    Some(match code {
        0 => Some(MonitoringState::Healthy),
        1 => Some(MonitoringState::Detected),
        2 => Some(MonitoringState::Isolated),
        3 => Some(MonitoringState::Identified),
        4 => Some(MonitoringState::Cleared),
        UNMONITORED_CODE => None,
        _ => return None,
    })
}

/// The code of a reconfiguration stage on the bus (`FCC_STATUS` and `FDD_EVALUATION`): 0
/// nominal, 1 readmitting, 2 awaiting t_norm, 3 compensated, 4 excluded.
pub const fn stage_code(stage: Stage) -> u8 {
    match stage {
        Stage::Nominal => 0,
        Stage::Readmitting => 1,
        Stage::AwaitingNormal => 2,
        Stage::Compensated => 3,
        Stage::Excluded => 4,
    }
}

/// The stage with bus code `code`, if it is one.
pub const fn stage_of(code: u8) -> Option<Stage> {
    match code {
        0 => Some(Stage::Nominal),
        1 => Some(Stage::Readmitting),
        2 => Some(Stage::AwaitingNormal),
        3 => Some(Stage::Compensated),
        4 => Some(Stage::Excluded),
        _ => None,
    }
}

/// The three-bit code of an identified fault type (`FDD_IDENTIFICATION`): 0 none, 1 stuck, 2
/// runaway, 3 loss of efficiency, 4 oscillatory, 5 engine failure, 6 runaway then stuck, 7
/// disconnected.
pub(crate) const fn fault_type_code(fault: Option<FaultType>) -> u8 {
    match fault {
        None => 0,
        Some(FaultType::Stuck) => 1,
        Some(FaultType::Runaway) => 2,
        Some(FaultType::LossOfEfficiency) => 3,
        Some(FaultType::Oscillatory) => 4,
        Some(FaultType::EngineFailure) => 5,
        Some(FaultType::RunawayThenStuck) => 6,
        Some(FaultType::Disconnected) => 7,
    }
}

/// The fault type of code `code`, `None` for an undefined code.
pub(crate) const fn fault_type_of(code: u8) -> Option<Option<FaultType>> {
    Some(match code {
        0 => None,
        1 => Some(FaultType::Stuck),
        2 => Some(FaultType::Runaway),
        3 => Some(FaultType::LossOfEfficiency),
        4 => Some(FaultType::Oscillatory),
        5 => Some(FaultType::EngineFailure),
        6 => Some(FaultType::RunawayThenStuck),
        7 => Some(FaultType::Disconnected),
        _ => return None,
    })
}

/// The two-bit code of a flight sensor's state (`FCC_SENSOR_STATES`): 0 healthy, 1 suspected,
/// 2 isolated; 3 has no meaning.
pub(crate) const fn sensor_state_code(state: SensorState) -> u64 {
    match state {
        SensorState::Healthy => 0,
        SensorState::Suspected => 1,
        SensorState::Isolated => 2,
    }
}

/// The state of a two-bit sensor state code ([`sensor_state_code`] reversed).
pub(crate) const fn sensor_state_of(code: u64) -> Option<SensorState> {
    match code & 0b11 {
        0 => Some(SensorState::Healthy),
        1 => Some(SensorState::Suspected),
        2 => Some(SensorState::Isolated),
        _ => None,
    }
}

/// The three-bit code of an identified sensor fault type (0: none; 1..5 as
/// [`SensorFaultType::code`]).
pub(crate) const fn sensor_fault_code(fault: Option<SensorFaultType>) -> u8 {
    match fault {
        Some(f) => f.code(),
        None => 0,
    }
}

/// The fault type of a three-bit code: `Some(None)` for 0, `None` for a code with no meaning.
pub(crate) fn sensor_fault_of(code: u8) -> Option<Option<SensorFaultType>> {
    match code & 0b111 {
        0 => Some(None),
        c => SensorFaultType::of_code(c).map(Some),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_code_decodes_to_what_was_encoded_and_no_other_code_decodes() {
        for bits in 0..4u64 {
            assert_eq!(ChannelIndication::from_bits(bits).bits(), bits);
        }
        let mut monitoring = 0;
        let mut stages = 0;
        let mut faults = 0;
        for code in 0..=u8::MAX {
            if let Some(state) = monitoring_of(code) {
                assert_eq!(monitoring_code(state), code);
                monitoring += 1;
            }
            if let Some(stage) = stage_of(code) {
                assert_eq!(stage_code(stage), code);
                stages += 1;
            }
            if let Some(fault) = fault_type_of(code) {
                assert_eq!(fault_type_code(fault), code);
                faults += 1;
            }
        }
        // Five states and "no channel"; five stages; five types and "none".
        assert_eq!((monitoring, stages, faults), (6, 5, 8));
    }
}
