//! The aircraft as it truly is under a scenario's parametric uncertainty
//! (`ftc_scenario::Uncertainty`): the data file's numbers with the scenario's factors applied.
//!
//! The inertia's Ixz scales by √(sx·sz), so the product of inertia keeps its relation to Ixx
//! and Izz. A shift Δx of the centre of gravity moves the moment reference: the moments of the
//! aerodynamic forces are transferred to the shifted point (Cm −= Δx/c̄·CL terms,
//! Cn −= Δx/b·CY terms), and the surfaces', engines' and sensor's arms move by Δx; the
//! inertia's parallel-axis change (m·Δx², under 0.1 % for a metre) is neglected.

use ftc_scenario::Uncertainty;

use super::aircraft::AircraftData;

impl AircraftData {
    /// The aircraft as it truly is: this (nominal) data with `uncertainty`'s factors applied.
    pub fn with_uncertainty(&self, uncertainty: &Uncertainty) -> AircraftData {
        let mut data = self.clone();
        let [sx, sy, sz] = uncertainty.inertia_scale;
        for m in &mut data.mass {
            m.ixx_kgm2 *= sx;
            m.iyy_kgm2 *= sy;
            m.izz_kgm2 *= sz;
            m.ixz_kgm2 *= (sx * sz).sqrt();
        }
        let dx = uncertainty.cg_shift_m;
        let (kc, kb) = (
            dx / data.geometry.mean_chord_m,
            dx / data.geometry.wing_span_m,
        );
        let a = &uncertainty.aero_scale;
        for point in data.aero.iter_mut().flat_map(|c| c.point.iter_mut()) {
            point.cm_alpha *= a.cm_alpha;
            point.cm_q *= a.cm_q;
            point.cl_beta *= a.cl_beta;
            point.cl_p *= a.cl_p;
            point.cn_beta *= a.cn_beta;
            point.cn_r *= a.cn_r;
            let e = a.control_effectiveness;
            for d in [
                &mut point.cl_delta_a,
                &mut point.cn_delta_a,
                &mut point.cl_delta_e,
                &mut point.cm_delta_e,
                &mut point.cl_ih,
                &mut point.cm_ih,
                &mut point.cy_delta_r,
                &mut point.cll_delta_r,
                &mut point.cn_delta_r,
                &mut point.spoiler_scale,
            ] {
                *d *= e;
            }
            // M about a point Δx ahead of the reference: M − Δx·L (and N − Δx·Y).
            point.cm0 -= kc * point.cl0;
            point.cm_alpha -= kc * point.cl_alpha;
            point.cm_q -= kc * point.cl_q;
            point.cm_delta_e -= kc * point.cl_delta_e;
            point.cm_ih -= kc * point.cl_ih;
            point.cn_beta -= kb * point.cy_beta;
            point.cn_p -= kb * point.cy_p;
            point.cn_r -= kb * point.cy_r;
            point.cn_delta_r -= kb * point.cy_delta_r;
        }
        for surface in &mut data.surface {
            surface.x_arm_m += dx;
        }
        for engine in &mut data.engines.position {
            engine.x_m -= dx;
        }
        data.sensor_station.x_m -= dx;
        data
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_uncertainty_is_the_nominal_aircraft_and_a_shift_moves_the_arms() {
        let nominal = AircraftData::b747().expect("aircraft data");
        assert_eq!(nominal.with_uncertainty(&Uncertainty::default()), nominal);
        let shifted = nominal.with_uncertainty(&Uncertainty {
            cg_shift_m: 0.5,
            ..Uncertainty::default()
        });
        assert_eq!(shifted.sensor_station.x_m, nominal.sensor_station.x_m - 0.5);
        assert_eq!(shifted.surface[0].x_arm_m, nominal.surface[0].x_arm_m + 0.5);
    }
}
