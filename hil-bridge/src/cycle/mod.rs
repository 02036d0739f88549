//! One cycle's frames: the encoders each side calls once a cycle, and the assemblers that
//! collect the frames a cycle brought back into values.
//!
//! Every frame of a cycle carries the same message code, the cycle number mod 256, so a
//! receiver's [`SequenceTracker`]s see each message advance by one a cycle.
//!
//! - The FCC sends [`encode_commands`], [`encode_status`], [`encode_monitor`] and its
//!   heartbeat, and collects actuator positions, sensors and the cockpit with a
//!   [`MeasurementAssembler`] into [`fcc::FccInputs`]; a measurement whose frame did not
//!   arrive this cycle is `NAN`, as the core expects; a cockpit frame holds until it goes
//!   stale, then its pilot inputs read `NAN` and its modes [`NO_SELECTION`] (the core keeps
//!   the modes it has).
//! - The aircraft side sends [`encode_measurements`], [`encode_cockpit`] and the ACE, ADIRU
//!   and cockpit heartbeats, collects commands with a [`CommandAssembler`] (a command whose
//!   frame is missing holds its last value, as an actuator's electronics would, until the
//!   frame goes stale, then reads `NAN`), and the FCC's status, monitor frames and heartbeat
//!   with a [`MonitorAssembler`] into a [`MonitorTable`] for the cockpit's displays.
//!
//! Each assembler tells which messages were missing this cycle and which are stale, counts
//! every frame it rejected and why, and never fails on any frame.
//!
//! One module a message group, each holding its encoder beside its decoder over one statement
//! of its layout (which value sits in which frame and slot): `actuators` (commands and
//! positions, and the [`CommandAssembler`]), `sensors`, `cockpit`, `monitor` (status, monitor
//! frames and heartbeats, and the [`MonitorAssembler`]); `measurements` holds the FCC's
//! [`MeasurementAssembler`] over the first three, `scaled` the SHORT3 scaling they share and
//! `slots` the sequence and reject bookkeeping of every assembler.
//!
//! [`SequenceTracker`]: crate::sequence::SequenceTracker

mod actuators;
mod cockpit;
mod measurements;
mod monitor;
mod scaled;
mod sensors;
mod slots;

pub use actuators::{
    encode_commands, encode_orders, encode_positions, inputs_of, CommandAssembler, CommandCycle,
};
pub use cockpit::{encode_cockpit, NO_PILOT, NO_SELECTION};
pub use measurements::{
    encode_measurements, MeasurementAssembler, MeasurementCycle, FCC_INPUT_FRAMES,
    MEASUREMENT_FRAMES,
};
pub use monitor::{
    encode_heartbeat, encode_monitor, encode_status, monitored_input, ChannelMonitor,
    MonitorAssembler, MonitorCycle, MonitorTable, StatusReport,
};
pub use sensors::encode_sensors;
pub use slots::{AcceptError, CycleWindow, MessageMask, RejectCounters};

/// Values the tests of several groups share.
#[cfg(test)]
mod fixtures {
    use fcc::control::autopilot::{
        LateralMode, LongitudinalMode, ModeSelection, PilotInputs, ThrustMode,
    };
    use fcc::inputs::{PerInput, ACTUATORS};
    use fcc::io::Measurements;

    pub fn sample_measurements() -> Measurements {
        let mut positions = PerInput::splat(0.0f32);
        for (p, spec) in positions.iter_mut().zip(ACTUATORS.iter()) {
            *p = spec.min + 0.3 * (spec.max - spec.min);
        }
        Measurements {
            body_rates_rad_s: [0.05, -0.02, 0.001],
            specific_force_mps2: [1.2, -0.3, -9.81],
            attitude_rad: [0.1, 0.04, 6.2],
            true_airspeed_mps: 240.0,
            calibrated_airspeed_mps: 150.0,
            mach: 0.8,
            altitude_m: 10_668.0,
            vertical_speed_mps: -2.5,
            alpha_rad: 0.042,
            beta_rad: -0.001,
            actuator_positions: positions,
        }
    }

    pub fn sample_cockpit() -> (PilotInputs, ModeSelection) {
        (
            PilotInputs {
                stick_roll: 1.0,
                stick_pitch: -0.5,
                pedals: 0.25,
                throttle_levers: [0.6, 0.61],
                speed_brake_lever: 0.0,
            },
            ModeSelection {
                lateral: LateralMode::HeadingHold { heading_rad: 0.7 },
                longitudinal: LongitudinalMode::RateCommandAttitudeHold,
                thrust: ThrustMode::AirspeedHold {
                    airspeed_mps: 150.0,
                },
            },
        )
    }
}
