//! The 24 actuators of eq. (7)–(8) with their fault models, and the engines' spool dynamics.
//!
//! Owns, for each input: the applied input ũ (eq. 8: position limits, then the rate limit over
//! one command period), the first-order state x_act (eq. 7, τ from `fcc::inputs::ACTUATORS`),
//! the true surface position (after faults, what the position sensor sees) and the aerodynamic
//! effective position (after loss of efficiency, what the aerodynamics see).
//!
//! Guarantees:
//! - The command is sampled once per command period Ts and held (zero-order hold), as the FCC
//!   holds it; x_act is then advanced by the exact solution of eq. (7) over each plant step,
//!   x ← x + (1 − e^(−h/τ))·(ũ − x), so for a healthy surface actuator the plant reproduces the
//!   FCC's discrete model ŷ_{k+1} = a·ŷ_k + (1 − a)·ũ_k, a = e^(−Ts/τ), to rounding.
//! - The throttle channel's state is the engine's N1 fraction (0 idle, 1 maximum). Its spool
//!   time constant depends on power, τ(n) = τ_idle + (τ_max − τ_idle)·n, equal to the
//!   ACTUATORS table's 1.5 s at mid power (so the FCC's fixed-τ throttle model is exact only
//!   there).
//! - The rudder's travel narrows with calibrated airspeed (the 747's ratio changer,
//!   `fcc::inputs::rudder_travel_limit`), updated once per command period.
//! - A fault acts from t_on to t_off; afterwards the actuator follows its command again from
//!   where the fault left it.
//! - A surface actuator ordered into its damping (bypass) mode ([`ActuatorBank::set_damped`],
//!   the FCC's passivation of an oscillating actuator) is no longer driven: its servo valve is
//!   isolated and the surface floats at its hinge-moment zero behind the damping orifices, as a
//!   disconnected one does, whatever the command. Faults of the servo loop (an oscillation, a
//!   runaway) stop acting; a mechanical jam still holds the surface.

use super::aircraft::AircraftData;
use fcc::inputs::{Input, ACTUATORS, INPUT_COUNT, SURFACE_COUNT};
use ftc_scenario::faults::{is_active, ActuatorFault, ActuatorFaultKind, OscillationMode};

/// Time constant with which a disconnected surface settles at its float angle (s): an
/// undamped surface would flutter, but the actuator's damping orifices keep it a lag. [E]
pub const FLOAT_TAU_S: f64 = 0.3;

/// Per-input runtime of a fault: what it captured at activation.
#[derive(Clone, Copy, Debug, PartialEq)]
struct FaultRuntime {
    active: bool,
    captured: f64,
}

/// The actuators of all 24 inputs.
#[derive(Clone, Debug, PartialEq)]
pub struct ActuatorBank {
    /// ũ of each input, valid once `latched` (the first command has been sampled).
    applied: [f64; INPUT_COUNT],
    latched: bool,
    state: [f64; INPUT_COUNT],
    position: [f64; INPUT_COUNT],
    effective: [f64; INPUT_COUNT],
    flamed_out: [bool; 4],
    damped: [bool; INPUT_COUNT],
    efficiency: [f64; INPUT_COUNT],
    surface_gain: [f64; INPUT_COUNT],
    /// Position limits (min, max) and rate limit per second of each input, from
    /// `fcc::inputs::ACTUATORS`.
    limits: [(f64, f64); INPUT_COUNT],
    rate_max: [f64; INPUT_COUNT],
    faults: Vec<ActuatorFault>,
    runtime: Vec<FaultRuntime>,
    spool_tau_idle_s: f64,
    spool_tau_max_s: f64,
    spool_down_tau_s: f64,
    windmill_fraction: f64,
    float_per_alpha: [f64; SURFACE_COUNT],
}

fn limits(input: Input) -> (f64, f64) {
    let spec = input.actuator();
    (f64::from(spec.min), f64::from(spec.max))
}

impl ActuatorBank {
    /// Actuators at rest at `positions` (a trimmed state), plant step `step_s`.
    pub fn new(
        aircraft: &AircraftData,
        positions: &[f64; INPUT_COUNT],
        faults: Vec<ActuatorFault>,
        step_s: f64,
    ) -> Self {
        let mut surface_gain = [0.0; INPUT_COUNT];
        for (gain, spec) in surface_gain.iter_mut().zip(ACTUATORS.iter()) {
            *gain = 1.0 - libm::exp(-step_s / f64::from(spec.tau_s));
        }
        let e = &aircraft.engines;
        let windmill_fraction =
            (e.n1_windmill_pct - e.n1_idle_pct) / (e.n1_max_pct - e.n1_idle_pct);
        let mut float_per_alpha = [0.0; SURFACE_COUNT];
        for (f, s) in float_per_alpha.iter_mut().zip(aircraft.surface.iter()) {
            *f = s.float_per_alpha;
        }
        let runtime = vec![
            FaultRuntime {
                active: false,
                captured: 0.0
            };
            faults.len()
        ];
        Self {
            applied: *positions,
            latched: false,
            state: *positions,
            position: *positions,
            effective: *positions,
            flamed_out: [false; 4],
            damped: [false; INPUT_COUNT],
            efficiency: [1.0; INPUT_COUNT],
            surface_gain,
            limits: core::array::from_fn(|i| limits(Input::ALL[i])),
            rate_max: ACTUATORS.map(|spec| f64::from(spec.rate_max)).into_array(),
            faults,
            runtime,
            spool_tau_idle_s: e.spool_tau_idle_s,
            spool_tau_max_s: e.spool_tau_max_s,
            spool_down_tau_s: e.spool_down_tau_s,
            windmill_fraction,
            float_per_alpha,
        }
    }

    /// Scales the surfaces' time constants τ by `scale` (a plant that differs from the FCC's
    /// nominal actuator models); a scale that is not positive and finite leaves τ nominal.
    pub fn scale_surface_tau(&mut self, scale: &[f64; SURFACE_COUNT], step_s: f64) {
        for ((gain, spec), &k) in self
            .surface_gain
            .iter_mut()
            .zip(ACTUATORS.iter())
            .zip(scale)
        {
            if k.is_finite() && k > 0.0 {
                *gain = 1.0 - libm::exp(-step_s / (k * f64::from(spec.tau_s)));
            }
        }
    }

    /// Set the rudder's travel for calibrated airspeed `cas_mps` (the ratio changer,
    /// `fcc::inputs::rudder_travel_limit`): it bounds the next commands and, as a stop, a
    /// runaway; a rudder beyond a travel that has just narrowed is brought back by its next
    /// command.
    pub fn set_rudder_travel(&mut self, cas_mps: f64) {
        let (min, max) = Input::Rudder.travel_limits(cas_mps as f32);
        if let Some(slot) = self.limits.get_mut(Input::Rudder.index()) {
            *slot = (f64::from(min), f64::from(max));
        }
    }

    /// Orders the surface actuators of `damped` into their damping mode and the others out of
    /// it (throttles have none and ignore the order).
    pub fn set_damped(&mut self, damped: &[bool; INPUT_COUNT]) {
        for (slot, (&order, input)) in self.damped.iter_mut().zip(damped.iter().zip(Input::ALL)) {
            *slot = order && input.is_surface();
        }
    }

    /// Which actuators are in their damping mode.
    pub fn damped(&self) -> &[bool; INPUT_COUNT] {
        &self.damped
    }

    /// The position limits (min, max) of every input now.
    pub fn limits(&self) -> &[(f64, f64); INPUT_COUNT] {
        &self.limits
    }

    /// Sample the FCC's commands (eq. 8): clamp to the position limits, then limit the change
    /// from the previous ũ to u̇_max·Ts. A command that is not a number holds the previous ũ
    /// (or the middle of the range before any), as the FCC's own model does.
    pub fn latch_commands(&mut self, commands: &[f64; INPUT_COUNT], period_s: f64) {
        for (i, (&u, slot)) in commands.iter().zip(self.applied.iter_mut()).enumerate() {
            let (min, max) = self.limits[i];
            let step = self.rate_max[i] * period_s;
            let limited = if u.is_nan() {
                if self.latched {
                    *slot
                } else {
                    0.5 * (min + max)
                }
            } else {
                u.clamp(min, max)
            };
            *slot = if self.latched {
                limited.clamp(*slot - step, *slot + step)
            } else {
                limited
            };
        }
        self.latched = true;
    }

    /// The applied inputs ũ (the trimmed positions before any command).
    pub fn applied(&self) -> [f64; INPUT_COUNT] {
        if self.latched {
            self.applied
        } else {
            self.state
        }
    }

    /// Advance every actuator over one plant step of `step_s` ending at time `t_end_s`, with
    /// the aircraft at angle of attack `alpha_rad` and sideslip `beta_rad` (for floating
    /// surfaces).
    pub fn advance(&mut self, step_s: f64, t_end_s: f64, alpha_rad: f64, beta_rad: f64) {
        self.efficiency = [1.0; INPUT_COUNT];
        // Per input, the schedule index of the fault that decides its motion.
        let mut governing: [Option<usize>; INPUT_COUNT] = [None; INPUT_COUNT];
        for (k, (fault, rt)) in self.faults.iter().zip(self.runtime.iter_mut()).enumerate() {
            let i = fault.input.index();
            let active = is_active(t_end_s, fault.t_on_s, fault.t_off_s);
            if active && !rt.active {
                rt.captured = match fault.kind {
                    ActuatorFaultKind::ThrottleStuck => if self.latched {
                        self.applied.get(i)
                    } else {
                        self.state.get(i)
                    }
                    .copied()
                    .unwrap_or(0.0),
                    _ => self.position.get(i).copied().unwrap_or(0.0),
                };
            }
            rt.active = active;
            if active {
                if let ActuatorFaultKind::LossOfEfficiency { factor } = fault.kind {
                    if let Some(l) = self.efficiency.get_mut(i) {
                        *l *= factor;
                    }
                } else if let Some(slot) = governing.get_mut(i) {
                    // The first scheduled active fault on an input decides its motion.
                    if slot.is_none() {
                        *slot = Some(k);
                    }
                }
            }
        }
        let applied = if self.latched {
            &self.applied
        } else {
            &self.state
        };
        let mut state = [0.0; INPUT_COUNT];
        for i in 0..SURFACE_COUNT {
            // The healthy surface: x ← x + (1 − e^(−h/τ))·(ũ − x).
            let x = self.state[i];
            state[i] = x + self.surface_gain[i] * (applied[i] - x);
        }
        for i in SURFACE_COUNT..INPUT_COUNT {
            let x = self.state[i];
            state[i] = x + self.spool_gain(x, step_s) * (applied[i] - x);
        }
        let mut position = state;
        self.flamed_out = [false; 4];
        for (i, k) in governing.iter().enumerate() {
            let jammed = k.and_then(|k| self.faults.get(k)).is_some_and(|f| {
                matches!(
                    f.kind,
                    ActuatorFaultKind::StuckCurrent | ActuatorFaultKind::StuckAt { .. }
                )
            });
            if self.damped.get(i).copied().unwrap_or(false) && !jammed {
                let from = self.position[i];
                let x = self.floating(i, from, step_s, alpha_rad, beta_rad);
                state[i] = x;
                position[i] = x;
                continue;
            }
            let Some(k) = *k else {
                continue;
            };
            let (x, p, flamed) = self.faulty(i, k, state[i], step_s, t_end_s, alpha_rad, beta_rad);
            state[i] = x;
            position[i] = p;
            if let Some(f) = i
                .checked_sub(SURFACE_COUNT)
                .and_then(|e| self.flamed_out.get_mut(e))
            {
                *f = flamed;
            }
        }
        self.state = state;
        self.position = position;
        for ((e, p), l) in self
            .effective
            .iter_mut()
            .zip(self.position.iter())
            .zip(self.efficiency.iter())
        {
            *e = p * l;
        }
    }

    /// The healthy engine's spool gain over `step_s` at N1 fraction `x`: τ(n) = τ_idle +
    /// (τ_max − τ_idle)·n.
    fn spool_gain(&self, x: f64, step_s: f64) -> f64 {
        let n = x.clamp(0.0, 1.0);
        let tau = self.spool_tau_idle_s + (self.spool_tau_max_s - self.spool_tau_idle_s) * n;
        1.0 - libm::exp(-step_s / tau)
    }

    /// The state x_act, the position and whether the engine is flamed out at the end of the
    /// step for input `i` under fault `k` (schedule index), from the state and position at
    /// the step's start; `healthy` is the state the input would reach without the fault.
    #[allow(clippy::too_many_arguments)]
    fn faulty(
        &self,
        i: usize,
        k: usize,
        healthy: f64,
        step_s: f64,
        t_end_s: f64,
        alpha_rad: f64,
        beta_rad: f64,
    ) -> (f64, f64, bool) {
        let (Some(fault), Some(rt), Some(&x0), Some(&pos_prev), Some(&(min, max))) = (
            self.faults.get(k),
            self.runtime.get(k),
            self.state.get(i),
            self.position.get(i),
            self.limits.get(i),
        ) else {
            return (healthy, healthy, false);
        };
        let captured = rt.captured;
        match fault.kind {
            ActuatorFaultKind::LossOfEfficiency { .. } => (healthy, healthy, false),
            ActuatorFaultKind::StuckCurrent => (captured, captured, false),
            ActuatorFaultKind::StuckAt { position } => {
                let x = position.clamp(min, max);
                (x, x, false)
            }
            ActuatorFaultKind::Runaway { rate } => {
                let x = (pos_prev + rate * step_s).clamp(min, max);
                (x, x, false)
            }
            ActuatorFaultKind::Oscillatory {
                mode,
                amplitude,
                frequency_hz,
            } => {
                let phase = 2.0 * core::f64::consts::PI * frequency_hz * (t_end_s - fault.t_on_s);
                let oscillation = amplitude * libm::sin(phase);
                let position = match mode {
                    OscillationMode::Liquid => (healthy + oscillation).clamp(min, max),
                    OscillationMode::Solid => oscillation.clamp(min, max),
                };
                (healthy, position, false)
            }
            ActuatorFaultKind::Disconnected => {
                let x = self.floating(i, x0, step_s, alpha_rad, beta_rad);
                (x, x, false)
            }
            ActuatorFaultKind::FlameOut => {
                let x = x0
                    + (1.0 - libm::exp(-step_s / self.spool_down_tau_s))
                        * (self.windmill_fraction - x0);
                (x, x, true)
            }
            ActuatorFaultKind::ThrottleStuck => {
                let x = x0 + self.spool_gain(x0, step_s) * (captured - x0);
                (x, x, false)
            }
        }
    }

    /// Surface `i`'s position at the end of a step of `step_s` when nothing drives it: from
    /// `x0` at the step's start towards its float angle (hinge-moment zero at the aircraft's
    /// α, β for the rudder) with the damping lag [`FLOAT_TAU_S`].
    fn floating(&self, i: usize, x0: f64, step_s: f64, alpha_rad: f64, beta_rad: f64) -> f64 {
        let (Some(&input), Some(&(min, max))) = (Input::ALL.get(i), self.limits.get(i)) else {
            return x0;
        };
        let angle = if input == Input::Rudder {
            beta_rad
        } else {
            alpha_rad
        };
        let target = self.float_per_alpha.get(i).copied().unwrap_or(0.0) * angle;
        x0 + (1.0 - libm::exp(-step_s / FLOAT_TAU_S)) * (target.clamp(min, max) - x0)
    }

    /// Add `fault` at the end of the schedule. The fault must have been checked.
    pub fn schedule_fault(&mut self, fault: ActuatorFault) {
        self.faults.push(fault);
        self.runtime.push(FaultRuntime {
            active: false,
            captured: 0.0,
        });
    }

    /// End at `now_s` every fault on `input` that acts at `now_s`; faults scheduled to start
    /// later are kept.
    pub fn end_faults(&mut self, input: Input, now_s: f64) {
        for fault in &mut self.faults {
            if fault.input == input && is_active(now_s, fault.t_on_s, fault.t_off_s) {
                fault.t_off_s = Some(now_s);
            }
        }
    }

    /// Drop the faults that ended at or before `now_s`: [`advance`](Self::advance) is only
    /// ever called for times after `now_s`, so they can never act again, and a long run with
    /// many injections keeps a short schedule.
    pub fn drop_ended_faults(&mut self, now_s: f64) {
        let (faults, runtime) = self
            .faults
            .iter()
            .zip(self.runtime.iter())
            .filter(|(f, _)| f.t_off_s.is_none_or(|off| off > now_s))
            .map(|(f, r)| (*f, *r))
            .unzip();
        self.faults = faults;
        self.runtime = runtime;
    }

    /// The fault schedule, in order (the first active fault on an input decides its motion).
    pub fn faults(&self) -> &[ActuatorFault] {
        &self.faults
    }

    /// True positions u_ac (rad; throttles as N1 fraction), what the position sensors see.
    pub fn positions(&self) -> &[f64; INPUT_COUNT] {
        &self.position
    }

    /// Aerodynamically effective positions (true position times any loss of efficiency); for
    /// throttles the N1 fraction times the thrust efficiency.
    pub fn effective(&self) -> &[f64; INPUT_COUNT] {
        &self.effective
    }

    /// Loss-of-efficiency factor of each input (1 = healthy).
    pub fn efficiency(&self) -> &[f64; INPUT_COUNT] {
        &self.efficiency
    }

    /// Which engines are flamed out.
    pub fn flamed_out(&self) -> [bool; 4] {
        self.flamed_out
    }

    /// Raw states for hashing: ũ (NaN before the first command), x_act, position, effective.
    pub fn push_bits(&self, out: &mut Vec<u64>) {
        out.extend(
            self.applied
                .iter()
                .map(|&a| if self.latched { a } else { f64::NAN }.to_bits()),
        );
        out.extend(self.state.iter().map(|x| x.to_bits()));
        out.extend(self.position.iter().map(|x| x.to_bits()));
        out.extend(self.effective.iter().map(|x| x.to_bits()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: f64 = 0.001;
    const TS: f64 = 0.01;

    fn bank(faults: Vec<ActuatorFault>) -> ActuatorBank {
        let data = AircraftData::b747().expect("data");
        let mut rest = [0.0; INPUT_COUNT];
        rest[Input::Throttle1.index()..].fill(0.5);
        ActuatorBank::new(&data, &rest, faults, H)
    }

    /// Run `periods` FCC periods of 10 plant steps with the command of `command(k)`.
    fn run(
        bank: &mut ActuatorBank,
        t0: f64,
        periods: usize,
        command: impl Fn(usize) -> [f64; 24],
    ) -> f64 {
        let mut t = t0;
        for k in 0..periods {
            bank.latch_commands(&command(k), TS);
            for _ in 0..10 {
                t += H;
                bank.advance(H, t, 0.05, 0.0);
            }
        }
        t
    }

    #[test]
    fn healthy_actuator_reproduces_the_fccs_zero_order_hold_model() {
        // Source document eq. (7) discretised by ZOH: ŷ_{k+1} = a·ŷ_k + (1 − a)·ũ_k.
        let mut b = bank(vec![]);
        let i = Input::ElevatorLeft.index();
        let tau = f64::from(Input::ElevatorLeft.actuator().tau_s);
        let a = libm::exp(-TS / tau);
        let command = |k: usize| {
            let mut u = [0.0; 24];
            u[i] = 0.2 * libm::sin(0.3 * k as f64) - 0.05;
            u[20..].fill(0.5);
            u
        };
        let (mut y_hat, mut u_prev): (f64, Option<f64>) = (0.0, None);
        let mut t = 0.0;
        let step_max = f64::from(Input::ElevatorLeft.actuator().rate_max) * TS;
        let (min, max) = limits(Input::ElevatorLeft);
        for k in 0..300 {
            let u = command(k)[i].clamp(min, max);
            let u_tilde = u_prev.map_or(u, |p| u.clamp(p - step_max, p + step_max));
            u_prev = Some(u_tilde);
            t = run(&mut b, t, 1, |_| command(k));
            y_hat = a * y_hat + (1.0 - a) * u_tilde;
            assert!((b.positions()[i] - y_hat).abs() < 1e-9, "step {k}");
        }
    }

    #[test]
    fn rate_limit_and_position_limit_apply_to_the_command() {
        let mut b = bank(vec![]);
        let i = Input::Rudder.index();
        let mut u = [0.0; 24];
        u[20..].fill(0.5);
        b.latch_commands(&u, TS);
        u[i] = 1.0; // beyond the 30° stop
        b.latch_commands(&u, TS);
        // One period: 50°/s · 0.01 s = 0.5° of ũ.
        assert!((b.applied()[i] - 0.5_f64.to_radians()).abs() < 1e-6);
        for _ in 0..200 {
            b.latch_commands(&u, TS);
        }
        assert!((b.applied()[i] - 30.0_f64.to_radians()).abs() < 1e-6);
    }

    #[test]
    fn stuck_holds_runaway_stops_at_the_limit_and_both_end_at_t_off() {
        let i = Input::AileronInnerRight.index();
        let faults = vec![
            ActuatorFault {
                input: Input::AileronInnerRight,
                kind: ActuatorFaultKind::StuckCurrent,
                t_on_s: 0.5,
                t_off_s: Some(1.5),
            },
            ActuatorFault {
                input: Input::Rudder,
                kind: ActuatorFaultKind::Runaway { rate: 0.1 },
                t_on_s: 0.0,
                t_off_s: Some(8.0),
            },
        ];
        let mut b = bank(faults);
        let command = |k: usize| {
            let mut u = [0.0; 24];
            u[i] = 0.01 * k as f64; // a ramp the stuck surface ignores
            u[20..].fill(0.5);
            u
        };
        let t = run(&mut b, 0.0, 50, command);
        let held = b.positions()[i];
        let t = run(&mut b, t, 50, |k| command(k + 50));
        assert_eq!(b.positions()[i], held, "stuck surface moved");
        // Runaway: 0.1 rad/s for 1 s from 0.
        let r = Input::Rudder.index();
        assert!(
            (b.positions()[r] - 0.1).abs() < 1e-9,
            "{}",
            b.positions()[r]
        );
        let t = run(&mut b, t, 500, |k| command(k + 100));
        assert!(
            (b.positions()[r] - 30.0_f64.to_radians()).abs() < 1e-6,
            "stopped at the stop"
        );
        // After t_off both follow their commands again (here: ramp held, rudder 0).
        let _ = run(&mut b, t, 300, |_| command(200));
        assert!((b.positions()[i] - command(200)[i].min(20.0_f64.to_radians())).abs() < 1e-3);
        assert!(b.positions()[r].abs() < 1e-3);
    }

    #[test]
    fn the_ratio_changer_narrows_the_rudders_travel_for_commands_and_a_runaway() {
        let deg = f64::to_radians;
        // CAS 147 m/s: 30° × (77.17/147)² = 8.27°.
        let cas = 147.0;
        let travel = deg(30.0) * (77.17_f64 / cas).powi(2);
        let r = Input::Rudder.index();
        let mut commanded = bank(vec![]);
        commanded.set_rudder_travel(cas);
        let (min, max) = commanded.limits()[r];
        assert!(
            (max - travel).abs() < 1e-6 && (min + travel).abs() < 1e-6,
            "{max}"
        );
        let mut u = [0.0; 24];
        u[20..].fill(0.5);
        u[r] = deg(20.0);
        let _ = run(&mut commanded, 0.0, 300, |_| u);
        assert!((commanded.positions()[r] - max).abs() < 1e-6);
        // A runaway stops at the narrowed stop, not at 30°.
        let mut faulty = bank(vec![ActuatorFault {
            input: Input::Rudder,
            kind: ActuatorFaultKind::Runaway { rate: -0.1 },
            t_on_s: 0.0,
            t_off_s: None,
        }]);
        faulty.set_rudder_travel(cas);
        u[r] = 0.0;
        let _ = run(&mut faulty, 0.0, 300, |_| u);
        assert!((faulty.positions()[r] - min).abs() < 1e-6);
        // Slowing down gives the travel back; the other inputs keep the actuators' limits.
        faulty.set_rudder_travel(60.0);
        assert_eq!(faulty.limits()[r], limits(Input::Rudder));
        let spoiler = Input::SpoilerRight3;
        assert_eq!(faulty.limits()[spoiler.index()], limits(spoiler));
    }

    #[test]
    fn loss_of_efficiency_scales_the_effect_but_not_the_position() {
        let i = Input::ElevatorRight.index();
        let mut healthy = bank(vec![]);
        let mut faulty = bank(vec![ActuatorFault {
            input: Input::ElevatorRight,
            kind: ActuatorFaultKind::LossOfEfficiency { factor: 0.4 },
            t_on_s: 0.0,
            t_off_s: None,
        }]);
        let mut u = [0.0; 24];
        u[i] = 0.1;
        u[20..].fill(0.5);
        run(&mut healthy, 0.0, 100, |_| u);
        run(&mut faulty, 0.0, 100, |_| u);
        assert_eq!(healthy.positions()[i], faulty.positions()[i]);
        assert!((faulty.effective()[i] - 0.4 * faulty.positions()[i]).abs() < 1e-15);
    }

    #[test]
    fn oscillatory_failures_add_or_replace_at_their_amplitude_and_frequency() {
        let i = Input::AileronOuterLeft.index();
        for mode in [OscillationMode::Liquid, OscillationMode::Solid] {
            let mut b = bank(vec![ActuatorFault {
                input: Input::AileronOuterLeft,
                kind: ActuatorFaultKind::Oscillatory {
                    mode,
                    amplitude: 0.02,
                    frequency_hz: 2.0,
                },
                t_on_s: 0.0,
                t_off_s: None,
            }]);
            let mut u = [0.0; 24];
            u[i] = 0.1;
            u[20..].fill(0.5);
            // 2.125 s: a quarter period after a whole number of periods: sin = 1.
            run(&mut b, 0.0, 212, |_| u);
            let mut t = 2.12;
            for _ in 0..5 {
                t += H;
                b.advance(H, t, 0.05, 0.0);
            }
            let expected = match mode {
                OscillationMode::Liquid => 0.1 + 0.02,
                OscillationMode::Solid => 0.02,
            };
            assert!(
                (b.positions()[i] - expected).abs() < 1e-6,
                "{mode:?}: {}",
                b.positions()[i]
            );
        }
    }

    #[test]
    fn a_damped_actuator_floats_its_oscillation_gone_but_a_jam_still_holds() {
        let i = Input::AileronOuterLeft.index();
        let j = Input::ElevatorRight.index();
        let oscillation = ActuatorFaultKind::Oscillatory {
            mode: OscillationMode::Liquid,
            amplitude: 0.02,
            frequency_hz: 2.0,
        };
        let mut b = bank(vec![
            ActuatorFault {
                input: Input::AileronOuterLeft,
                kind: oscillation,
                t_on_s: 0.0,
                t_off_s: None,
            },
            ActuatorFault {
                input: Input::ElevatorRight,
                kind: ActuatorFaultKind::StuckAt { position: 0.05 },
                t_on_s: 0.0,
                t_off_s: None,
            },
        ]);
        let mut u = [0.0; 24];
        u[i] = 0.1;
        u[20..].fill(0.5);
        let t = run(&mut b, 0.0, 100, |_| u);
        let mut damped = [false; 24];
        damped[i] = true;
        damped[j] = true;
        damped[Input::Throttle1.index()] = true;
        b.set_damped(&damped);
        assert!(
            !b.damped()[Input::Throttle1.index()],
            "an engine has no damping mode"
        );
        // 3 s = 10 float lags: at the data file's float angle per rad of α = 0.05, whatever
        // the command and the oscillation, which no longer moves it.
        let float = b.float_per_alpha[i] * 0.05;
        assert!(float.abs() > 1e-3);
        let t = run(&mut b, t, 300, |_| u);
        let mut worst = 0.0f64;
        let mut t = t;
        for _ in 0..100 {
            t = run(&mut b, t, 1, |_| u);
            worst = worst.max((b.positions()[i] - float).abs());
        }
        assert!(worst < 1e-5, "{worst}");
        assert_eq!(b.positions()[j], 0.05, "the jam holds");
        // Out of the damping mode the servo drives it again, oscillation and all.
        b.set_damped(&[false; 24]);
        let _ = run(&mut b, t, 300, |_| u);
        assert!((b.positions()[i] - 0.1).abs() < 0.02 + 1e-6);
    }

    #[test]
    fn disconnected_surface_floats_with_alpha_and_flamed_out_engine_spools_down() {
        let i = Input::ElevatorLeft.index();
        let e = Input::Throttle4.index();
        let mut b = bank(vec![
            ActuatorFault {
                input: Input::ElevatorLeft,
                kind: ActuatorFaultKind::Disconnected,
                t_on_s: 0.0,
                t_off_s: None,
            },
            ActuatorFault {
                input: Input::Throttle4,
                kind: ActuatorFaultKind::FlameOut,
                t_on_s: 0.0,
                t_off_s: None,
            },
        ]);
        let mut u = [0.0; 24];
        u[i] = 0.1;
        u[20..].fill(0.5);
        run(&mut b, 0.0, 300, |_| u); // 3 s = 10 float lags, 1 spool-down τ
                                      // Float: −0.6 per rad of α = 0.05 → −0.03 rad (data file), to e^−10.
        assert!(
            (b.positions()[i] + 0.03).abs() < 1e-5,
            "{}",
            b.positions()[i]
        );
        // N1: windmill fraction (8 − 25)/(105 − 25) = −0.2125; after one τ: e^−1 of the way left.
        let expected = -0.2125 + (0.5 + 0.2125) * libm::exp(-1.0);
        assert!(
            (b.positions()[e] - expected).abs() < 1e-6,
            "{}",
            b.positions()[e]
        );
        assert_eq!(b.flamed_out(), [false, false, false, true]);
    }
}
