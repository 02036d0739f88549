//! The International Standard Atmosphere (ISO 2533 / ICAO, identical to 32 km) with a
//! temperature offset.
//!
//! Owns temperature, pressure, density and speed of sound as functions of geopotential altitude
//! for the three lowest layers (0–11 km lapse −6.5 K/km, 11–20 km isothermal, 20–32 km lapse
//! +1 K/km). Guarantees: the standard's tabulated values at the layer bases (checked in the
//! tests); altitudes above 32 km are held at 32 km and reported by [`Atmosphere::in_range`].
//! A temperature offset ΔT shifts the temperature at every altitude while the pressure keeps its
//! standard profile (the usual "ISA + ΔT" day): density follows from p = ρ·R·T.
//! Geometric altitude h becomes geopotential H = R_e·h/(R_e + h) in [`geopotential_m`].

/// Sea-level standard gravity (m/s²), also the gravity of the plant (see `dynamics`).
pub const G0_MPS2: f64 = 9.80665;
/// Specific gas constant of dry air (J/(kg·K)).
pub const R_AIR: f64 = 287.052_87;
/// Ratio of specific heats of air.
pub const GAMMA_AIR: f64 = 1.4;
/// Sea-level standard temperature (K), pressure (Pa) and density (kg/m³).
pub const T0_K: f64 = 288.15;
/// Sea-level standard pressure (Pa).
pub const P0_PA: f64 = 101_325.0;
/// Sea-level standard density (kg/m³).
pub const RHO0_KGPM3: f64 = 1.225;
/// Earth radius used for geopotential altitude and by the spherical-earth navigation (m).
pub const EARTH_RADIUS_M: f64 = 6_371_000.0;
/// Highest geopotential altitude the model covers (m).
pub const TOP_M: f64 = 32_000.0;

const T11_K: f64 = 216.65;
const P11_PA: f64 = 22_632.040_095;
const P20_PA: f64 = 5_474.877_424;
const LAPSE_0_K_PER_M: f64 = -0.0065;
const LAPSE_20_K_PER_M: f64 = 0.001;

/// The state of the air at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Air {
    /// Static temperature (K).
    pub temperature_k: f64,
    /// Static pressure (Pa).
    pub pressure_pa: f64,
    /// Density (kg/m³).
    pub density_kgpm3: f64,
    /// Speed of sound (m/s).
    pub speed_of_sound_mps: f64,
}

/// An ISA day with a temperature offset.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Atmosphere {
    /// Offset ΔT added to the standard temperature everywhere (K).
    pub temperature_offset_k: f64,
}

/// Geopotential altitude (m) of the geometric altitude `geometric_m`.
pub fn geopotential_m(geometric_m: f64) -> f64 {
    EARTH_RADIUS_M * geometric_m / (EARTH_RADIUS_M + geometric_m)
}

impl Atmosphere {
    /// The standard day.
    pub const STANDARD: Atmosphere = Atmosphere {
        temperature_offset_k: 0.0,
    };

    /// True where the model holds: geopotential altitude from −1 km to 32 km.
    pub fn in_range(geopotential_m: f64) -> bool {
        (-1000.0..=TOP_M).contains(&geopotential_m)
    }

    /// Standard temperature and pressure at geopotential altitude `h_m` (clamped to the model).
    fn standard(h_m: f64) -> (f64, f64) {
        let h = h_m.clamp(-1000.0, TOP_M);
        let g_over_r = G0_MPS2 / R_AIR;
        if h <= 11_000.0 {
            let t = T0_K + LAPSE_0_K_PER_M * h;
            (t, P0_PA * libm::pow(t / T0_K, -g_over_r / LAPSE_0_K_PER_M))
        } else if h <= 20_000.0 {
            (
                T11_K,
                P11_PA * libm::exp(-g_over_r * (h - 11_000.0) / T11_K),
            )
        } else {
            let t = T11_K + LAPSE_20_K_PER_M * (h - 20_000.0);
            (
                t,
                P20_PA * libm::pow(t / T11_K, -g_over_r / LAPSE_20_K_PER_M),
            )
        }
    }

    /// The air at geopotential altitude `h_m`.
    pub fn air(&self, h_m: f64) -> Air {
        let (t_std, p) = Self::standard(h_m);
        let t = t_std + self.temperature_offset_k;
        Air {
            temperature_k: t,
            pressure_pa: p,
            density_kgpm3: p / (R_AIR * t),
            speed_of_sound_mps: libm::sqrt(GAMMA_AIR * R_AIR * t),
        }
    }

    /// Pressure altitude (m) of the static pressure `pressure_pa`: the inverse of the standard
    /// pressure profile (what a baro altimeter set to 1013.25 hPa shows).
    pub fn pressure_altitude_m(pressure_pa: f64) -> f64 {
        let g_over_r = G0_MPS2 / R_AIR;
        if pressure_pa >= P11_PA {
            T0_K / LAPSE_0_K_PER_M
                * (libm::pow(pressure_pa / P0_PA, -LAPSE_0_K_PER_M / g_over_r) - 1.0)
        } else if pressure_pa >= P20_PA {
            11_000.0 - T11_K / g_over_r * libm::log(pressure_pa / P11_PA)
        } else {
            20_000.0
                + T11_K / LAPSE_20_K_PER_M
                    * (libm::pow(pressure_pa / P20_PA, -LAPSE_20_K_PER_M / g_over_r) - 1.0)
        }
    }
}

/// Calibrated airspeed (m/s) from Mach number and static pressure (subsonic isentropic pitot
/// relation: impact pressure q_c = p·((1 + 0.2·M²)^3.5 − 1), then the sea-level inverse).
pub fn calibrated_airspeed_mps(mach: f64, pressure_pa: f64) -> f64 {
    let qc = pressure_pa * (libm::pow(1.0 + 0.2 * mach * mach, 3.5) - 1.0);
    let a0 = libm::sqrt(GAMMA_AIR * R_AIR * T0_K);
    a0 * libm::sqrt(5.0 * (libm::pow(qc / P0_PA + 1.0, 2.0 / 7.0) - 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(actual: f64, expected: f64, rel: f64) -> bool {
        ((actual - expected) / expected).abs() < rel
    }

    #[test]
    fn isa_matches_the_standard_tables_at_0_11_and_20_km() {
        // ICAO Doc 7488 / ISO 2533 tabulated values at geopotential altitude.
        let cases = [
            (0.0, 288.15, 101_325.0, 1.225),
            (11_000.0, 216.65, 22_632.0, 0.363_92),
            (20_000.0, 216.65, 5_474.9, 0.088_03),
        ];
        for (h, t, p, rho) in cases {
            let air = Atmosphere::STANDARD.air(h);
            assert!(
                close(air.temperature_k, t, 1e-6),
                "T at {h}: {}",
                air.temperature_k
            );
            assert!(
                close(air.pressure_pa, p, 2e-5),
                "p at {h}: {}",
                air.pressure_pa
            );
            assert!(
                close(air.density_kgpm3, rho, 2e-4),
                "rho at {h}: {}",
                air.density_kgpm3
            );
        }
        // Speed of sound at sea level 340.294 m/s (same tables).
        assert!(close(
            Atmosphere::STANDARD.air(0.0).speed_of_sound_mps,
            340.294,
            1e-5
        ));
    }

    #[test]
    fn temperature_offset_keeps_pressure_and_lowers_density() {
        let hot = Atmosphere {
            temperature_offset_k: 15.0,
        }
        .air(5_000.0);
        let std = Atmosphere::STANDARD.air(5_000.0);
        assert_eq!(hot.pressure_pa, std.pressure_pa);
        assert!(close(
            hot.density_kgpm3,
            std.density_kgpm3 * std.temperature_k / hot.temperature_k,
            1e-12
        ));
    }

    #[test]
    fn pressure_altitude_inverts_the_profile_and_cas_equals_tas_at_sea_level() {
        for h in [0.0, 3_000.0, 11_000.0, 15_000.0, 20_000.0, 25_000.0] {
            let p = Atmosphere::STANDARD.air(h).pressure_pa;
            assert!((Atmosphere::pressure_altitude_m(p) - h).abs() < 1e-6, "{h}");
        }
        // At sea level CAS = TAS by definition: M 0.3 → 0.3·340.294 m/s.
        let cas = calibrated_airspeed_mps(0.3, P0_PA);
        assert!((cas - 0.3 * 340.294).abs() < 0.01, "{cas}");
        // Geopotential of 11,019 m geometric is 11,000 m (R_e = 6371 km).
        assert!((geopotential_m(11_019.05) - 11_000.0).abs() < 0.1);
    }
}
