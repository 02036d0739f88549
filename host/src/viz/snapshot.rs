//! What the visualisation shows of one instant of the closed loop: the [`Snapshot`], and the
//! [`Layout`] that does not change during a run (input names, kinds and travel).
//!
//! Both are built from the plant's true state and the FCC as the aircraft side has it from the
//! bus ([`FccView`]: the commands its actuators apply, the fault monitoring table of the FCC's
//! status and monitor frames), the same in `ftc run` and in a HIL session, in display units
//! (degrees, knots, metres, N1 percent), so the browser does no unit conversion. Surfaces are in
//! degrees with the project's signs (trailing edge down, rudder trailing edge left, spoiler panel
//! up); throttles as a fraction of full thrust. The sent JSON is what [`Snapshot`]'s serde
//! derive writes, wrapped as `{"type": "state", ...}` (see `server`).

use fcc::control::autopilot::{
    LateralMode, LongitudinalMode, ModeSelection, PilotInputs, ThrustMode,
};
use fcc::control::reconfiguration::Stage;
use fcc::fdd::sensors::{FlightSensor, SensorState, SENSOR_COUNT};
use fcc::health::{FaultType, HealthState as Monitoring};
use fcc::inputs::{Input, InputKind, ACTUATORS, INPUT_COUNT};
use hil_bridge::wire::{ChannelIndication, NodeState};
use hil_bridge::{ChannelMonitor, MonitorTable};
use serde::Serialize;

use crate::plant::state::MODE_COUNT;
use crate::plant::PlantState;
use ftc_scenario::ActuatorFault;

const MPS_TO_KT: f64 = 3600.0 / 1852.0;

/// The aircraft's geodetic position.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Position {
    /// Latitude (deg).
    pub latitude_deg: f64,
    /// Longitude (deg).
    pub longitude_deg: f64,
    /// Geometric altitude (m).
    pub altitude_m: f64,
}

/// A fault identified by the FCC's monitoring.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct IdentifiedView {
    /// `stuck`, `runaway`, `loss_of_efficiency`, `oscillatory` or `engine_failure`.
    pub kind: &'static str,
    /// The identified value: position (deg) for stuck, rate (deg/s) for runaway, remaining
    /// effectiveness for loss of efficiency, amplitude (deg) for oscillatory; throttles in
    /// their own fraction (the N1 a stuck lever holds, an engine failure's remaining thrust).
    pub value: f32,
    /// Oscillation frequency (Hz), 0 otherwise.
    pub frequency_hz: f32,
    /// The identification's fit passed its confidence test.
    pub confident: bool,
}

/// One input's position, command and monitoring.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct InputView {
    /// True position (deg; throttles N1 fraction).
    pub position: f32,
    /// The FCC's command (deg; throttles fraction).
    pub command: f32,
    /// Aerodynamically effective position (after a loss of efficiency).
    pub effective: f32,
    /// The monitoring's state: `healthy`, `detected`, `isolated`, `identified`, `cleared`,
    /// or `unmonitored` for an input without a channel.
    pub fdd: &'static str,
    /// The evaluation signal θ.
    pub theta: f32,
    /// Its threshold J_th.
    pub threshold: f32,
    /// The identified fault, once known.
    pub identified: Option<IdentifiedView>,
    /// The reconfiguration stage (`nominal`, `excluded`, `compensated`, `awaiting_normal`,
    /// `readmitting`).
    pub stage: &'static str,
    /// At a position or rate limit.
    pub saturated: bool,
    /// The fault acting on the device in the simulation (its serde `kind`), when the caller
    /// says so with [`Snapshot::with_faults`]: the truth the FCC does not know.
    pub injected: Option<&'static str>,
}

/// The pilot's controls as the cockpit sends them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct PilotView {
    /// Sidestick roll, −1 (left) to 1 (right).
    pub stick_roll: f32,
    /// Sidestick pitch, −1 (push) to 1 (pull).
    pub stick_pitch: f32,
    /// Pedals, −1 to 1.
    pub pedals: f32,
    /// Throttle levers, left and right pair, 0 to 1.
    pub throttle_levers: [f32; 2],
    /// Speed brake lever, 0 to 1.
    pub speed_brake_lever: f32,
}

/// The selected modes; `None` is the manual mode of that axis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ModesView {
    /// Heading hold target (deg), or manual roll (rate command, bank hold).
    pub heading_hold_deg: Option<f32>,
    /// Altitude hold target (m), or manual pitch (rate command, attitude hold).
    pub altitude_hold_m: Option<f32>,
    /// Autothrottle airspeed (kt, calibrated), or manual thrust.
    pub airspeed_hold_kt: Option<f32>,
}

/// One frame of the visualisation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Snapshot {
    /// Simulated time (s).
    pub t_s: f64,
    /// The run is paused.
    pub paused: bool,
    /// Where the aircraft is.
    pub position: Position,
    /// Roll, pitch and true heading (deg, heading in [0, 360)).
    pub attitude_deg: [f32; 3],
    /// Body rates p, q, r (deg/s).
    pub body_rates_deg_s: [f32; 3],
    /// Angle of attack (deg).
    pub alpha_deg: f32,
    /// Sideslip (deg).
    pub beta_deg: f32,
    /// True airspeed (kt).
    pub true_airspeed_kt: f32,
    /// Calibrated airspeed (kt).
    pub calibrated_airspeed_kt: f32,
    /// Mach number.
    pub mach: f32,
    /// Vertical speed, positive up (m/s). The web page reads the key `vertical_speed_m_s`.
    #[serde(rename = "vertical_speed_m_s")]
    pub vertical_speed_mps: f32,
    /// Velocity over the earth, north, east, down (m/s); key `velocity_ned_m_s`.
    #[serde(rename = "velocity_ned_m_s")]
    pub velocity_ned_mps: [f32; 3],
    /// Elastic mode coordinates η (wing and tail tip displacement in m, tip twist in rad), in
    /// the plant's mode order: symmetric wing bending, antisymmetric wing bending, wing
    /// torsion, fuselage vertical bending.
    pub eta: [f32; MODE_COUNT],
    /// Every input, indexed like [`Input::ALL`].
    pub inputs: [InputView; INPUT_COUNT],
    /// Engine N1 (%).
    pub n1_pct: [f32; 4],
    /// Engine thrust (kN).
    pub thrust_kn: [f32; 4],
    /// The pilot's controls.
    pub pilot: PilotView,
    /// The selected modes.
    pub modes: ModesView,
    /// The most severe reconfiguration stage over all inputs.
    pub stage: &'static str,
    /// The FCC holds its commands (stale or no data, failed solve), as its heartbeat says.
    pub degraded: bool,
    /// The 16 flight sensors as the system-wide monitoring judges them.
    pub sensors: [SensorView; SENSOR_COUNT],
    /// The flight-sensor relations indicate a fault no single sensor explains.
    pub sensor_unexplained: bool,
}

/// One flight sensor's monitoring, for the fault monitoring display.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SensorView {
    /// The sensor's scenario name (`pitch_rate`, `alpha`, ...).
    pub name: &'static str,
    /// `healthy`, `suspected` or `isolated`.
    pub state: &'static str,
    /// The FCC flies its analytical estimate in its place.
    pub synthetic: bool,
    /// The identified fault: `bias`, `drift`, `stuck`, `noise_increase`, `loss_of_signal`.
    pub fault: Option<&'static str>,
    /// Its size in the sensor's SI unit (bias, drift rate per second, stuck reading, noise
    /// factor).
    pub value: f32,
}

/// The FCC as the aircraft side has it from the bus: what a snapshot shows of it.
#[derive(Clone, Copy, Debug)]
pub struct FccView<'a> {
    /// The commands the actuators apply (rad; throttles a fraction): the FCC's last received.
    pub commands: &'a [f64; INPUT_COUNT],
    /// The FCC's status and monitor frames.
    pub monitor: &'a MonitorTable,
}

/// The monitoring state to show: the input's last evaluation (up to 24 cycles old), unless
/// the fault states, sent every cycle, already put the channel in another class.
fn monitoring_name(row: &ChannelMonitor, now: ChannelIndication) -> &'static str {
    let evaluated = row.evaluation.map(|e| e.state);
    match (now, evaluated) {
        (ChannelIndication::Unmonitored, _) | (_, Some(None)) => "unmonitored",
        (ChannelIndication::Suspected, _) => Monitoring::Detected.name(),
        (ChannelIndication::Failed, Some(Some(state))) if state.excluded() => state.name(),
        (ChannelIndication::Failed, _) => Monitoring::Isolated.name(),
        (
            ChannelIndication::Healthy,
            Some(Some(state @ (Monitoring::Healthy | Monitoring::Cleared))),
        ) => state.name(),
        (ChannelIndication::Healthy, _) => Monitoring::Healthy.name(),
    }
}

fn display_value(input: Input, rad_or_fraction: f64) -> f32 {
    if input.kind() == InputKind::Throttle {
        rad_or_fraction as f32
    } else {
        rad_or_fraction.to_degrees() as f32
    }
}

impl Snapshot {
    /// The frame at simulated time `t_s` from the plant's true state, the FCC as the bus
    /// brought it, and the cockpit's controls and modes.
    pub fn new(
        t_s: f64,
        plant: &PlantState,
        fcc: &FccView<'_>,
        pilot: &PilotInputs,
        modes: &ModeSelection,
        paused: bool,
    ) -> Snapshot {
        let table = fcc.monitor;
        let inputs = core::array::from_fn(|i| {
            let input = Input::ALL[i];
            let row = table.channels[input];
            let evaluation = row.evaluation;
            let identified = row.identification.and_then(|id| {
                let kind = id.fault_type?;
                Some(IdentifiedView {
                    kind: kind.name(),
                    value: match kind {
                        FaultType::LossOfEfficiency => id.value(),
                        _ => display_value(input, f64::from(id.value())),
                    },
                    frequency_hz: id.frequency_hz(),
                    confident: id.confident,
                })
            });
            let finite_or_zero = |v: f32| if v.is_finite() { v } else { 0.0 };
            InputView {
                position: display_value(input, plant.actuator_positions[i]),
                command: display_value(input, fcc.commands[i]),
                effective: display_value(input, plant.actuator_effective[i]),
                fdd: monitoring_name(&row, table.channel_states[i]),
                theta: evaluation.map_or(0.0, |e| finite_or_zero(e.theta())),
                threshold: evaluation.map_or(0.0, |e| finite_or_zero(e.threshold())),
                identified,
                stage: evaluation.map_or(Stage::Nominal, |e| e.stage).name(),
                saturated: evaluation.is_some_and(|e| e.saturated),
                injected: None,
            }
        });
        let [roll, pitch, yaw] = plant.euler_rad;
        let deg3 = |v: [f64; 3]| v.map(|x| x.to_degrees() as f32);
        Snapshot {
            t_s,
            paused,
            position: Position {
                latitude_deg: plant.latitude_rad.to_degrees(),
                longitude_deg: plant.longitude_rad.to_degrees(),
                altitude_m: plant.altitude_m,
            },
            attitude_deg: [
                roll.to_degrees() as f32,
                pitch.to_degrees() as f32,
                yaw.to_degrees().rem_euclid(360.0) as f32,
            ],
            body_rates_deg_s: deg3(plant.body_rates_rad_s),
            alpha_deg: plant.alpha_rad.to_degrees() as f32,
            beta_deg: plant.beta_rad.to_degrees() as f32,
            true_airspeed_kt: (plant.true_airspeed_mps * MPS_TO_KT) as f32,
            calibrated_airspeed_kt: (plant.calibrated_airspeed_mps * MPS_TO_KT) as f32,
            mach: plant.mach as f32,
            vertical_speed_mps: -plant.velocity_ned_mps[2] as f32,
            velocity_ned_mps: plant.velocity_ned_mps.map(|v| v as f32),
            eta: plant.eta.map(|v| v as f32),
            inputs,
            n1_pct: plant.n1_pct.map(|v| v as f32),
            thrust_kn: plant.thrust_n.map(|v| (v * 1e-3) as f32),
            pilot: PilotView {
                stick_roll: pilot.stick_roll,
                stick_pitch: pilot.stick_pitch,
                pedals: pilot.pedals,
                throttle_levers: pilot.throttle_levers,
                speed_brake_lever: pilot.speed_brake_lever,
            },
            modes: ModesView {
                heading_hold_deg: match modes.lateral {
                    LateralMode::HeadingHold { heading_rad } => Some(heading_rad.to_degrees()),
                    LateralMode::RateCommandBankHold => None,
                },
                altitude_hold_m: match modes.longitudinal {
                    LongitudinalMode::AltitudeHold { altitude_m } => Some(altitude_m),
                    LongitudinalMode::RateCommandAttitudeHold => None,
                },
                airspeed_hold_kt: match modes.thrust {
                    ThrustMode::AirspeedHold { airspeed_mps } => {
                        Some((f64::from(airspeed_mps) * MPS_TO_KT) as f32)
                    }
                    ThrustMode::Manual => None,
                },
            },
            stage: table.stage.name(),
            degraded: matches!(
                table.fcc_state,
                Some(NodeState::Degraded | NodeState::Failed)
            ),
            sensors: core::array::from_fn(|k| {
                let report = table.sensors[k].report;
                SensorView {
                    name: FlightSensor::ALL[k].name(),
                    state: report.map_or(SensorState::Healthy, |r| r.state).name(),
                    synthetic: report.is_some_and(|r| r.synthetic),
                    fault: report.and_then(|r| r.fault_type).map(|f| f.name()),
                    value: report.map_or(0.0, |r| r.value),
                }
            }),
            sensor_unexplained: table.sensor_unexplained,
        }
    }

    /// The same frame with the faults acting in the simulation marked on their inputs (the
    /// caller passes the active ones), so the display can show the truth beside the FCC's view.
    #[must_use]
    pub fn with_faults(mut self, active: &[ActuatorFault]) -> Snapshot {
        for f in active {
            if let Some(view) = self.inputs.get_mut(f.input.index()) {
                view.injected = Some(f.kind.name());
            }
        }
        self
    }

    /// True heading (rad), for engaging heading hold on the present heading.
    pub(crate) fn heading_rad(&self) -> f32 {
        self.attitude_deg[2].to_radians()
    }
}

/// One input's static description.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct InputLayout {
    /// The project-wide name (`aileron_inner_left`).
    pub name: &'static str,
    /// `aileron`, `spoiler`, `elevator`, `stabilizer`, `rudder` or `throttle`.
    pub kind: &'static str,
    /// Lower travel limit (deg; throttles fraction).
    pub min: f32,
    /// Upper travel limit (deg; throttles fraction).
    pub max: f32,
}

/// What does not change during a run: sent once to each client before the first frame.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Layout {
    /// The inputs, indexed like [`Input::ALL`].
    pub inputs: Vec<InputLayout>,
    /// Reconfiguration stages, least to most severe.
    pub stages: [&'static str; 5],
}

impl Layout {
    /// The project's 24 inputs.
    pub fn standard() -> Layout {
        let inputs = Input::ALL
            .iter()
            .zip(ACTUATORS.iter())
            .map(|(&input, spec)| InputLayout {
                name: input.name(),
                kind: match input.kind() {
                    InputKind::Aileron => "aileron",
                    InputKind::Spoiler => "spoiler",
                    InputKind::Elevator => "elevator",
                    InputKind::Stabilizer => "stabilizer",
                    InputKind::Rudder => "rudder",
                    InputKind::Throttle => "throttle",
                },
                min: display_value(input, f64::from(spec.min)),
                max: display_value(input, f64::from(spec.max)),
            })
            .collect();
        Layout {
            inputs,
            stages: [
                Stage::Nominal.name(),
                Stage::Readmitting.name(),
                Stage::AwaitingNormal.name(),
                Stage::Compensated.name(),
                Stage::Excluded.name(),
            ],
        }
    }
}
