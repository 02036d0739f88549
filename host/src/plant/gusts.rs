//! The discrete gusts of a run: when the aircraft enters each, and what they add to the air
//! over a plant step (the gust's shape is [`GustProfile`]).
//!
//! Owns the airspeed each gust was entered with. A gust is then a shape in time, the same at
//! every plant rate: a distance of the changing airspeed times the time since entry would move
//! with the step it was read in.
//!
//! Guarantees: a gust not yet entered adds nothing; once entered, its value at time t is the
//! shape at (t − t_start)·V_entry, whatever the step; [`DiscreteGusts::over_step`] gives the
//! values at a step's start, end and midpoint that the integrator's wind is built from.

use ftc_scenario::DiscreteGust;

/// The discrete gusts over one plant step (body axes, m/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GustsOverStep {
    /// At the step's start.
    pub start_mps: [f64; 3],
    /// At the step's end.
    pub end_mps: [f64; 3],
    /// At its midpoint, less the mean of start and end; `None` while no gust has been entered
    /// (then there is none to take its exact value there).
    pub midpoint_departure_mps: Option<[f64; 3]>,
}

/// The discrete gusts of a run and the airspeed each was entered with.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscreteGusts {
    gusts: Vec<DiscreteGust>,
    /// Per gust, the true airspeed it was entered with (m/s); `None` before.
    entry_speed_mps: Vec<Option<f64>>,
}

impl DiscreteGusts {
    /// The gusts `gusts`, none entered yet.
    pub fn new(gusts: &[DiscreteGust]) -> Self {
        Self {
            gusts: gusts.to_vec(),
            entry_speed_mps: vec![None; gusts.len()],
        }
    }

    /// Per gust, the true airspeed it was entered with (m/s); `None` before.
    pub fn entry_speeds_mps(&self) -> &[Option<f64>] {
        &self.entry_speed_mps
    }

    /// The gusts at time `t_s` (body axes, m/s), each at the distance flown into it at the
    /// airspeed it was entered with.
    #[inline]
    pub fn at(&self, t_s: f64) -> [f64; 3] {
        let mut gust = [0.0; 3];
        for (g, speed) in self.gusts.iter().zip(&self.entry_speed_mps) {
            let Some(speed) = speed else {
                continue;
            };
            let v = g.velocity_mps(speed * (t_s - g.t_start_s));
            for k in 0..3 {
                gust[k] += v[k];
            }
        }
        gust
    }

    /// Enters, at the true airspeed `airspeed_mps`, each gust that the step from `t_start_s`
    /// to `t_end_s` (midpoint `t_mid_s`) reaches, and gives the gusts over it.
    #[inline]
    pub fn over_step(
        &mut self,
        t_start_s: f64,
        t_mid_s: f64,
        t_end_s: f64,
        airspeed_mps: f64,
    ) -> GustsOverStep {
        self.enter(t_end_s, airspeed_mps);
        let start_mps = self.at(t_start_s);
        let end_mps = self.at(t_end_s);
        let midpoint_departure_mps = self.entry_speed_mps.iter().any(Option::is_some).then(|| {
            let mid = self.at(t_mid_s);
            core::array::from_fn(|k| mid[k] - 0.5 * (start_mps[k] + end_mps[k]))
        });
        GustsOverStep {
            start_mps,
            end_mps,
            midpoint_departure_mps,
        }
    }

    /// Latches `airspeed_mps` for each gust the step ending at `t_end_s` enters.
    #[inline]
    fn enter(&mut self, t_end_s: f64, airspeed_mps: f64) {
        for (g, speed) in self.gusts.iter().zip(self.entry_speed_mps.iter_mut()) {
            if speed.is_none() && t_end_s > g.t_start_s {
                *speed = Some(airspeed_mps);
            }
        }
    }

    /// The raw bits of the entry airspeeds latched so far, for hashing.
    pub fn push_bits(&self, out: &mut Vec<u64>) {
        out.extend(self.entry_speed_mps.iter().flatten().map(|v| v.to_bits()));
    }
}

/// The air velocity of a discrete gust along the flight path.
pub trait GustProfile {
    /// The gust's air velocity along the body axes after flying `distance_m` into it.
    fn velocity_mps(&self, distance_m: f64) -> [f64; 3];
}

impl GustProfile for DiscreteGust {
    /// v(x) = (V_m/2)·(1 − cos(π·x/d)) for 0 ≤ x ≤ 2d, zero outside (and for d ≤ 0).
    fn velocity_mps(&self, distance_m: f64) -> [f64; 3] {
        if !(0.0..=2.0 * self.half_length_m).contains(&distance_m) || self.half_length_m <= 0.0 {
            return [0.0; 3];
        }
        let shape =
            0.5 * (1.0 - libm::cos(core::f64::consts::PI * distance_m / self.half_length_m));
        self.amplitude_mps.map(|a| a * shape)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gust_counts_from_the_step_that_reaches_it_and_bends_the_step_to_its_midpoint() {
        // v(x) = (V_m/2)·(1 − cos(π·x/d)) with x = V·(t − t_start), V latched at entry: for a
        // step from t_start to t_start + d/V the gust goes 0 → V_m, through V_m/2 at the
        // midpoint, which is the mean of its ends: the departure there is zero.
        let gust = DiscreteGust {
            t_start_s: 1.0,
            half_length_m: 50.0,
            amplitude_mps: [0.0, 2.0, -4.0],
        };
        let mut gusts = DiscreteGusts::new(&[gust]);
        let before = gusts.over_step(0.5, 0.75, 1.0, 100.0);
        assert_eq!(
            before.end_mps, [0.0; 3],
            "not entered: the step ends at t_start"
        );
        assert_eq!(before.midpoint_departure_mps, None);
        assert_eq!(gusts.entry_speeds_mps(), [None]);

        let step = gusts.over_step(1.0, 1.25, 1.5, 100.0);
        assert_eq!(gusts.entry_speeds_mps(), [Some(100.0)]);
        assert_eq!(step.start_mps, [0.0; 3]);
        for (e, a) in step.end_mps.iter().zip(gust.amplitude_mps) {
            assert!((e - a).abs() < 1e-12, "{:?}", step.end_mps);
        }
        let departure = step.midpoint_departure_mps.expect("entered");
        assert!(departure.iter().all(|d| d.abs() < 1e-12), "{departure:?}");

        // A later, slower step does not move the latched airspeed.
        let _ = gusts.over_step(1.5, 1.75, 2.0, 50.0);
        assert_eq!(gusts.entry_speeds_mps(), [Some(100.0)]);
        let mut bits = Vec::new();
        gusts.push_bits(&mut bits);
        assert_eq!(bits, vec![100.0f64.to_bits()]);
    }
}
