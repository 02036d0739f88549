//! The monitor on a synthetic flight whose readings satisfy every relation by construction: a
//! coordinated S-turn with a pitch oscillation at 10 km, Mach 0.78, with each sensor's
//! standard noise; faults are added to the readings as the plant's sensor faults add them.

use super::relations::{cas_of_mach, Relation};
use super::*;
use crate::control::effectiveness::isa;
use crate::fdd::test_noise::Noise;

const TS_S: f32 = 0.01;
const G: f32 = 9.806_65;

/// The true state of the synthetic flight at step k, as readings without noise.
struct Flight {
    psi: f32,
    h: f32,
    k: u64,
}

impl Flight {
    fn new() -> Flight {
        Flight {
            psi: 1.0,
            h: 10_000.0,
            k: 0,
        }
    }

    fn step(&mut self) -> [f32; SENSOR_COUNT] {
        let t = self.k as f32 * TS_S;
        self.k += 1;
        let v = 230.0_f32;
        let alpha = 0.04_f32;
        let (phi, dphi) = (0.3 * libm::sinf(0.2 * t), 0.06 * libm::cosf(0.2 * t));
        let (theta, dtheta) = (
            0.05 + 0.02 * libm::sinf(0.3 * t),
            0.006 * libm::cosf(0.3 * t),
        );
        let dpsi = G * libm::tanf(phi) / v;
        self.psi = (self.psi + TS_S * dpsi).rem_euclid(core::f32::consts::TAU);
        let (s, c) = (libm::sinf(phi), libm::cosf(phi));
        let (st, ct) = (libm::sinf(theta), libm::cosf(theta));
        let p = dphi - dpsi * st;
        let q = dtheta * c + dpsi * ct * s;
        let r = -dtheta * s + dpsi * ct * c;
        let (u, w) = (v * libm::cosf(alpha), v * libm::sinf(alpha));
        let fy = -G * ct * s + r * u - p * w;
        let sin_gamma = libm::cosf(alpha) * st - c * libm::sinf(alpha) * ct;
        let vs = v * sin_gamma;
        self.h += TS_S * vs;
        let (pressure, temperature) = isa(self.h);
        let mach = v / libm::sqrtf(1.4 * 287.053 * temperature);
        let cas = cas_of_mach(mach, pressure);
        [
            p, q, r, 0.5, fy, -9.6, phi, theta, self.psi, v, cas, mach, self.h, vs, alpha, 0.0,
        ]
    }
}

/// A sensor fault added to the readings from `t_on_s`.
#[derive(Clone, Copy)]
enum Fault {
    Bias(f32),
    Drift(f32),
    Stuck,
    Noise(f32),
    Loss,
}

struct Run {
    monitor: FlightSensorMonitor,
    flight: Flight,
    noise: Noise,
    frozen: Option<f32>,
}

fn nominal_sigma(i: usize) -> f32 {
    SensorMonitorConfig::standard().signals[i].noise_sigma
}

impl Run {
    fn new() -> Run {
        Run {
            monitor: FlightSensorMonitor::new(&SensorMonitorConfig::standard(), TS_S).unwrap(),
            flight: Flight::new(),
            noise: Noise(0x5eed),
            frozen: None,
        }
    }

    /// Flies to `t_s`, with `fault` on `sensor` from `t_on_s`; the last readings flown.
    fn fly(&mut self, t_s: f32, fault: Option<(FlightSensor, Fault, f32)>) -> SensorReadings {
        let mut out = *self.monitor.readings();
        while (self.flight.k as f32) * TS_S < t_s {
            let t = self.flight.k as f32 * TS_S;
            let truth = self.flight.step();
            let mut raw = truth;
            for (i, v) in raw.iter_mut().enumerate() {
                *v += self.noise.next(nominal_sigma(i));
            }
            if let Some((sensor, kind, t_on)) = fault {
                if t >= t_on {
                    let v = &mut raw[sensor.index()];
                    match kind {
                        Fault::Bias(b) => *v += b,
                        Fault::Drift(rate) => *v += rate * (t - t_on),
                        Fault::Stuck => *v = *self.frozen.get_or_insert(*v),
                        Fault::Noise(f) => {
                            *v += self.noise.next((f - 1.0) * nominal_sigma(sensor.index()))
                        }
                        Fault::Loss => *v = f32::NAN,
                    }
                }
            }
            let m = measurements(&raw);
            let now = Instant::of_step(self.flight.k, 10_000);
            out = *self.monitor.update(now, &m);
            // With every sensor usable or replaced, what is flown stays near the truth.
            for (i, (flown, true_value)) in out.values.iter().zip(truth).enumerate() {
                if i == FlightSensor::Heading.index() {
                    continue;
                }
                let sensor = FlightSensor::ALL[i];
                let tolerance = match sensor {
                    FlightSensor::Altitude => 60.0,
                    FlightSensor::TrueAirspeed | FlightSensor::CalibratedAirspeed => 6.0,
                    FlightSensor::VerticalSpeed => 3.0,
                    _ => 0.2,
                };
                let faulty = fault.is_some_and(|(s, _, _)| s == sensor);
                if !faulty && sensor.index() < 3 {
                    assert!(
                        (flown - true_value).abs() < 0.02,
                        "t {t}: {} flown {flown}, true {true_value}",
                        sensor.name()
                    );
                }
                assert!(
                    (flown - true_value).abs() < tolerance || faulty,
                    "t {t}: {} flown {flown}, true {true_value}",
                    sensor.name()
                );
            }
        }
        out
    }

    fn status(&self, sensor: FlightSensor) -> SensorStatus {
        self.monitor.statuses()[sensor.index()]
    }

    fn isolated_sensors(&self) -> usize {
        self.monitor
            .statuses()
            .iter()
            .filter(|s| s.state == SensorState::Isolated)
            .count()
    }
}

fn measurements(raw: &[f32; SENSOR_COUNT]) -> Measurements {
    let mut m = Measurements::MISSING;
    m.body_rates_rad_s = [raw[0], raw[1], raw[2]];
    m.specific_force_mps2 = [raw[3], raw[4], raw[5]];
    m.attitude_rad = [raw[6], raw[7], raw[8]];
    m.true_airspeed_mps = raw[9];
    m.calibrated_airspeed_mps = raw[10];
    m.mach = raw[11];
    m.altitude_m = raw[12];
    m.vertical_speed_mps = raw[13];
    m.alpha_rad = raw[14];
    m.beta_rad = raw[15];
    m
}

#[test]
fn a_healthy_flight_satisfies_every_relation_and_isolates_nothing() {
    let mut run = Run::new();
    let mut worst = [0.0_f32; super::relations::RELATION_COUNT];
    while run.flight.k < 12_000 {
        let t = (run.flight.k + 100) as f32 * TS_S;
        let readings = run.fly(t, None);
        assert_eq!(readings.synthetic, 0);
        assert_eq!(run.isolated_sensors(), 0, "t {t}");
        for (k, relation) in Relation::ALL.iter().enumerate() {
            let r = run.monitor.relations.residual(*relation).abs();
            let j = run.monitor.relations.threshold(*relation);
            worst[k] = worst[k].max(r / j);
        }
    }
    // Every relation was evaluated and stayed below half its threshold.
    assert_eq!(
        run.monitor.relations.evaluated(),
        (1 << super::relations::RELATION_COUNT) - 1
    );
    for (relation, w) in Relation::ALL.iter().zip(worst) {
        assert!(w < 0.5, "{}: {w} of its threshold", relation.name());
    }
}

/// Flies a fault from 20 s to `until_s` and returns the status of its sensor.
fn fly_fault(sensor: FlightSensor, fault: Fault, until_s: f32) -> (Run, SensorStatus) {
    let mut run = Run::new();
    run.fly(until_s, Some((sensor, fault, 20.0)));
    let status = run.status(sensor);
    (run, status)
}

fn seconds_after_onset(t: Option<Instant>) -> f32 {
    t.map_or(f32::INFINITY, |t| t.as_secs_f64() as f32 - 20.0)
}

#[test]
fn a_gyro_bias_of_0_005_rad_s_is_isolated_within_5_s_sized_and_corrected() {
    for (sensor, bias) in [
        (FlightSensor::PitchRate, 0.005),
        (FlightSensor::RollRate, -0.005),
        (FlightSensor::YawRate, 0.005),
    ] {
        let (run, status) = fly_fault(sensor, Fault::Bias(bias), 40.0);
        assert_eq!(status.state, SensorState::Isolated, "{}", sensor.name());
        let dt = seconds_after_onset(status.t_isolated);
        assert!(dt < 5.0, "{}: isolated {dt} s after onset", sensor.name());
        let id = status.identified.unwrap();
        assert_eq!(id.fault_type, SensorFaultType::Bias, "{}", sensor.name());
        assert!(
            (id.value - bias).abs() < 0.2 * bias.abs(),
            "{}: {id:?}",
            sensor.name()
        );
        assert!(status.synthetic);
        // Only the faulty sensor is isolated.
        assert_eq!(run.isolated_sensors(), 1, "{}", sensor.name());
    }
}

#[test]
fn a_gyro_drift_is_identified_as_a_drift_with_its_rate() {
    let (_, status) = fly_fault(FlightSensor::PitchRate, Fault::Drift(0.002), 40.0);
    assert_eq!(status.state, SensorState::Isolated);
    let id = status.identified.unwrap();
    assert_eq!(id.fault_type, SensorFaultType::Drift, "{id:?}");
    assert!((id.value - 0.002).abs() < 0.0006, "{id:?}");
}

#[test]
fn air_data_biases_isolate_their_sensor_or_say_they_cannot() {
    let cases = [
        (FlightSensor::Alpha, 0.1_f32),
        (FlightSensor::Mach, 0.02),
        (FlightSensor::VerticalSpeed, 2.0),
        (FlightSensor::TrueAirspeed, 8.0),
    ];
    for (sensor, bias) in cases {
        let (run, status) = fly_fault(sensor, Fault::Bias(bias), 35.0);
        assert_eq!(status.state, SensorState::Isolated, "{}", sensor.name());
        assert_eq!(run.isolated_sensors(), 1, "{}", sensor.name());
        let id = status.identified.unwrap();
        assert_eq!(
            id.fault_type,
            SensorFaultType::Bias,
            "{}: {id:?}",
            sensor.name()
        );
        assert!(
            (id.value - bias).abs() < 0.25 * bias.abs(),
            "{}: {id:?}",
            sensor.name()
        );
    }
    // A CAS bias shows in the pitot relation alone, as an altitude bias would: suspected and
    // unexplained, nothing isolated.
    let (run, status) = fly_fault(FlightSensor::CalibratedAirspeed, Fault::Bias(6.0), 30.0);
    assert_eq!(status.state, SensorState::Suspected);
    assert!(run.monitor.isolation.unexplained());
    assert_eq!(run.isolated_sensors(), 0);
}

#[test]
fn lost_stuck_and_noisy_sensors_are_found_by_their_own_checks_and_replaced() {
    for sensor in FlightSensor::ALL {
        let (run, status) = fly_fault(sensor, Fault::Loss, 20.2);
        assert_eq!(status.state, SensorState::Isolated, "{}", sensor.name());
        assert!(seconds_after_onset(status.t_isolated) <= super::isolation::LOSS_S + 0.02);
        let id = status.identified.unwrap();
        assert_eq!(id.fault_type, SensorFaultType::LossOfSignal);
        // Every sensor the FCC flies has an estimate; the accelerometers it does not fly.
        let flown = !matches!(
            sensor,
            FlightSensor::SpecificForceX
                | FlightSensor::SpecificForceY
                | FlightSensor::SpecificForceZ
        );
        assert_eq!(status.synthetic, flown, "{}", sensor.name());
        assert_eq!(
            run.monitor.readings().held_cycles[sensor.index()] == 0,
            flown
        );
    }
    let (_, status) = fly_fault(FlightSensor::Pitch, Fault::Stuck, 22.0);
    let id = status.identified.unwrap();
    assert_eq!(id.fault_type, SensorFaultType::Stuck);
    assert!(seconds_after_onset(status.t_isolated) < 0.6);
    let (_, status) = fly_fault(FlightSensor::Alpha, Fault::Noise(8.0), 24.0);
    let id = status.identified.unwrap();
    assert_eq!(id.fault_type, SensorFaultType::NoiseIncrease);
    assert!((id.value - 8.0).abs() < 3.0, "{id:?}");
}

#[test]
fn a_lost_signal_that_comes_back_is_readmitted() {
    let mut run = Run::new();
    run.fly(20.0, None);
    run.fly(20.5, Some((FlightSensor::PitchRate, Fault::Loss, 20.0)));
    assert_eq!(
        run.status(FlightSensor::PitchRate).state,
        SensorState::Isolated
    );
    run.fly(23.0, None);
    assert_eq!(
        run.status(FlightSensor::PitchRate).state,
        SensorState::Healthy
    );
    assert_eq!(run.monitor.readings().synthetic, 0);
}

#[test]
fn garbage_never_panics_and_never_makes_a_value_that_is_not_finite() {
    let mut monitor = FlightSensorMonitor::new(&SensorMonitorConfig::standard(), TS_S).unwrap();
    let mut seed = 0x1234_5678_u32;
    let mut flight = Flight::new();
    for k in 0..5_000_u64 {
        let mut raw = flight.step();
        for v in raw.iter_mut() {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            if seed % 7 == 0 {
                *v = f32::from_bits(seed);
            }
        }
        let readings = monitor.update(Instant::of_step(k, 10_000), &measurements(&raw));
        for (v, ever) in readings.values.iter().zip(readings.ever_valid) {
            assert!(!ever || v.is_finite());
        }
    }
}
