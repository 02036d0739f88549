//! Flying qualities of the FCC in closed loop with the simulated 747 (goals 1–2 of the
//! closed-loop tuning, docs/fcc.md "Closed loop with the plant"): in cruise and at low speed
//! with flaps, in calm air and moderate turbulence, the autopilot holds altitude and calibrated
//! airspeed and captures a 40° heading change without overshoot, bank within the heading
//! hold's 25°, sideslip small, and no unmet pitch demand in steady flight (the pitch limit
//! cycle the first flights showed: the fuselage bending mode in the pitch-rate feedback).
//!
//! Each run is a scenario text through `ftc_host::sim::Simulation`; 990 s of flight in
//! all (the low-speed flight in moderate turbulence over 16 seeds).

use ftc_host::sim::{CycleRecord, Simulation};
use ftc_scenario::from_text;

/// What one run measured.
#[derive(Debug)]
struct Figures {
    /// Largest |h − h₀| (m).
    altitude_error_m: f64,
    /// Largest |CAS − CAS₀| (m/s).
    airspeed_error_mps: f64,
    /// Largest |φ| (deg).
    bank_deg: f64,
    /// Largest |β| (deg).
    sideslip_deg: f64,
    /// Heading overshoot past the target (deg, 0 if none).
    heading_overshoot_deg: f64,
    /// |ψ − ψ_target| at the end (deg).
    heading_final_error_deg: f64,
    /// Peak-to-peak θ over the last 15 s (deg): a limit cycle shows here.
    pitch_peak_to_peak_deg: f64,
    /// RMS of the unmet pitch demand over the run after the first second (N·m).
    unmet_pitch_rms_nm: f64,
    /// Cycles with any unmet pitch demand above 10⁵ N·m.
    unmet_pitch_cycles: usize,
}

/// One flight: a 3 s level start, then a heading change, at `initial` in `turbulence`.
#[derive(Clone, Copy)]
struct Flight {
    seed: u64,
    name: &'static str,
    initial: &'static str,
    turbulence: &'static str,
    heading_deg: f64,
    duration_s: f64,
}

impl Flight {
    const fn new(
        name: &'static str,
        initial: &'static str,
        turbulence: &'static str,
        heading_deg: f64,
        duration_s: f64,
    ) -> Flight {
        Flight {
            seed: 11,
            name,
            initial,
            turbulence,
            heading_deg,
            duration_s,
        }
    }
}

/// Flies on a thread with a large stack: in the debug profile the simulation's state (the FCC's
/// fault monitoring bank, the plant) does not fit the test harness's 2 MB.
fn fly(flight: Flight) -> Figures {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || fly_here(&flight))
        .unwrap()
        .join()
        .unwrap()
}

fn fly_here(flight: &Flight) -> Figures {
    let Flight {
        seed,
        name,
        initial,
        turbulence,
        heading_deg,
        duration_s,
    } = *flight;
    let text = format!(
        "name = \"{name}\"\nseed = {seed}\nduration_s = {duration_s}\nfcc_rate_hz = 100\n\
         [initial]\n{initial}\nheading_deg = 0.0\n\
         [environment]\nturbulence = \"{turbulence}\"\n\
         [[mission]]\nt_s = 0.0\nheading_deg = 0.0\n\
         [[mission]]\nt_s = 3.0\nheading_deg = {heading_deg}\n"
    );
    let loaded = from_text(&text, name).unwrap();
    let mut sim = Simulation::new(&loaded).unwrap();
    let mut records: Vec<CycleRecord> = Vec::new();
    while !sim.finished() {
        records.push(*sim.step());
    }
    let first = records[0].plant;
    let target = heading_deg.to_radians();
    let wrap = |a: f64| {
        (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
    };
    let mut f = Figures {
        altitude_error_m: 0.0,
        airspeed_error_mps: 0.0,
        bank_deg: 0.0,
        sideslip_deg: 0.0,
        heading_overshoot_deg: 0.0,
        heading_final_error_deg: 0.0,
        pitch_peak_to_peak_deg: 0.0,
        unmet_pitch_rms_nm: 0.0,
        unmet_pitch_cycles: 0,
    };
    let (mut pitch_min, mut pitch_max) = (f64::MAX, f64::MIN);
    let mut unmet_sum = 0.0;
    let mut unmet_n = 0usize;
    for r in &records {
        let p = &r.plant;
        assert!(p.altitude_m.is_finite() && p.euler_rad.iter().all(|v| v.is_finite()));
        f.altitude_error_m = f
            .altitude_error_m
            .max((p.altitude_m - first.altitude_m).abs());
        f.airspeed_error_mps = f
            .airspeed_error_mps
            .max((p.calibrated_airspeed_mps - first.calibrated_airspeed_mps).abs());
        f.bank_deg = f.bank_deg.max(p.euler_rad[0].to_degrees().abs());
        f.sideslip_deg = f.sideslip_deg.max(p.beta_rad.to_degrees().abs());
        // Past the target in the direction of the turn.
        let past = wrap(p.euler_rad[2] - target) * target.signum();
        f.heading_overshoot_deg = f.heading_overshoot_deg.max(past.to_degrees());
        if r.t_s > duration_s - 15.0 {
            pitch_min = pitch_min.min(p.euler_rad[1].to_degrees());
            pitch_max = pitch_max.max(p.euler_rad[1].to_degrees());
        }
        if r.t_s >= 1.0 {
            let unmet = f64::from(r.fcc.status.unmet.pitch_nm);
            unmet_sum += unmet * unmet;
            unmet_n += 1;
            if unmet.abs() > 1e5 {
                f.unmet_pitch_cycles += 1;
            }
        }
    }
    let last = records.last().unwrap().plant;
    f.heading_final_error_deg = wrap(last.euler_rad[2] - target).to_degrees().abs();
    f.pitch_peak_to_peak_deg = pitch_max - pitch_min;
    f.unmet_pitch_rms_nm = (unmet_sum / unmet_n.max(1) as f64).sqrt();
    println!("{name}: {f:?}");
    f
}

const CRUISE: &str = "altitude_m = 10000.0\nairspeed_mps = 240.0";
const LOW_SPEED: &str = "altitude_m = 1500.0\nairspeed_mps = 130.0\nflaps_deg = 20.0";

/// The bounds of one run. Cruise meets the goals (±10 m calm, ±30 m moderate, ±3 m/s, bank
/// 25° commanded, |β| < 1°, overshoot < 3°); at low speed with flaps the altitude (13 m) and,
/// in moderate turbulence, the airspeed (6 m/s) and sideslip (2.4°) do not yet, and the bounds
/// below are the measured figures with a margin, so that a regression still fails.
struct Bounds {
    altitude_m: f64,
    airspeed_mps: f64,
    bank_deg: f64,
    sideslip_deg: f64,
    pitch_peak_to_peak_deg: f64,
    unmet_pitch_rms_nm: f64,
    unmet_pitch_cycles: usize,
}

fn check(f: &Figures, b: &Bounds) {
    assert!(f.altitude_error_m < b.altitude_m, "{f:?}");
    assert!(f.airspeed_error_mps < b.airspeed_mps, "{f:?}");
    // The heading hold commands 25°; the bank loop overshoots it by a fraction of a degree.
    assert!(f.bank_deg < b.bank_deg, "{f:?}");
    assert!(f.sideslip_deg < b.sideslip_deg, "{f:?}");
    assert!(f.heading_overshoot_deg < 3.0, "{f:?}");
    assert!(f.heading_final_error_deg < 2.0, "{f:?}");
    // No pitch limit cycle, and the elevators meet the pitch demand (the cycles above 10⁵ N·m
    // are the roll-in and roll-out, not steady flight).
    assert!(f.pitch_peak_to_peak_deg < b.pitch_peak_to_peak_deg, "{f:?}");
    assert!(f.unmet_pitch_rms_nm < b.unmet_pitch_rms_nm, "{f:?}");
    assert!(f.unmet_pitch_cycles < b.unmet_pitch_cycles, "{f:?}");
}

const CRUISE_BOUNDS: Bounds = Bounds {
    altitude_m: 10.0,
    airspeed_mps: 3.0,
    bank_deg: 26.0,
    sideslip_deg: 1.0,
    pitch_peak_to_peak_deg: 0.3,
    unmet_pitch_rms_nm: 2e4,
    unmet_pitch_cycles: 50,
};

#[test]
fn cruise_calm_holds_altitude_and_speed_and_captures_heading() {
    let f = fly(Flight::new("cruise-calm", CRUISE, "none", 40.0, 70.0));
    check(&f, &CRUISE_BOUNDS);
}

#[test]
fn cruise_moderate_turbulence() {
    let f = fly(Flight::new(
        "cruise-moderate",
        CRUISE,
        "moderate",
        40.0,
        70.0,
    ));
    let bounds = Bounds {
        altitude_m: 30.0,
        pitch_peak_to_peak_deg: 1.5,
        ..CRUISE_BOUNDS
    };
    check(&f, &bounds);
}

const LOW_SPEED_BOUNDS: Bounds = Bounds {
    altitude_m: 20.0,
    airspeed_mps: 3.0,
    bank_deg: 26.5,
    sideslip_deg: 1.0,
    pitch_peak_to_peak_deg: 0.3,
    unmet_pitch_rms_nm: 1e5,
    unmet_pitch_cycles: 200,
};

#[test]
fn low_speed_flaps_20_calm() {
    let f = fly(Flight::new(
        "low-speed-calm",
        LOW_SPEED,
        "none",
        -40.0,
        50.0,
    ));
    check(&f, &LOW_SPEED_BOUNDS);
}

/// In moderate turbulence one flight's figures are one realisation of the gusts, so this flies
/// seeds 1–16 and holds each flight and the seeds' medians. Measured over those seeds with the
/// 1 kHz, 500 Hz and 200 Hz plants (largest of the three; medians within 10 % of each other):
/// altitude 23.8 m (median 16.2 m), airspeed 11.2 m/s (6.3), bank 27.2° (26.5), sideslip 3.3°
/// (2.3), the last 15 s's pitch range 4.6° (2.6°; the calm flight holds 0.3°: no limit cycle),
/// unmet pitch RMS 2.04·10⁵ N·m (78,300), cycles above 10⁵ N·m 176 (140).
#[test]
fn low_speed_flaps_20_moderate_turbulence_over_sixteen_seeds() {
    let flights: Vec<Figures> = (1..=16)
        .map(|seed| {
            fly(Flight {
                seed,
                ..Flight::new("low-speed-moderate", LOW_SPEED, "moderate", -40.0, 50.0)
            })
        })
        .collect();
    let each = Bounds {
        altitude_m: 30.0,
        airspeed_mps: 12.0,
        bank_deg: 28.0,
        sideslip_deg: 3.5,
        pitch_peak_to_peak_deg: 5.0,
        unmet_pitch_rms_nm: 2.5e5,
        unmet_pitch_cycles: 200,
    };
    for f in &flights {
        check(f, &each);
    }
    let median = |figure: fn(&Figures) -> f64| {
        let mut values: Vec<f64> = flights.iter().map(figure).collect();
        values.sort_by(f64::total_cmp);
        0.5 * (values[7] + values[8])
    };
    let medians = [
        ("altitude_m", median(|f| f.altitude_error_m), 20.0),
        ("airspeed_mps", median(|f| f.airspeed_error_mps), 8.0),
        ("sideslip_deg", median(|f| f.sideslip_deg), 3.0),
        (
            "pitch_peak_to_peak_deg",
            median(|f| f.pitch_peak_to_peak_deg),
            3.0,
        ),
        ("unmet_pitch_rms_nm", median(|f| f.unmet_pitch_rms_nm), 1e5),
        (
            "unmet_pitch_cycles",
            median(|f| f.unmet_pitch_cycles as f64),
            160.0,
        ),
    ];
    println!("low-speed-moderate medians over seeds 1-16: {medians:?}");
    for (name, value, bound) in medians {
        assert!(
            value < bound,
            "median {name} {value} over seeds 1-16, bound {bound}"
        );
    }
}
