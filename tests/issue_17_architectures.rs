//! Issue 17: the FCC architecture is configuration. The Fig. 7 story (inner left aileron stuck
//! in a turn, then freed), shortened, is flown through `ftc run`'s path with each
//! architecture a scenario's `[fcc]` table names; each must detect, isolate and identify the
//! stuck aileron, re-admit it when it is free, raise no false alarm and keep the deviations
//! from the fault-free twin inside the bounds of the default architecture's own flight.

use ftc_host::sim::{run_scenario, RunOptions};
use ftc_scenario::from_text;

/// The Fig. 7 scenario to 40 s: the fault (`kind`) at 12.5 s, freed at 25 s.
fn fig7(table: &str, kind: &str) -> String {
    format!(
        "name = \"fig7-arch\"\nseed = 7\nduration_s = 40.0\nfcc_rate_hz = 100\n{table}\n\
         [initial]\naltitude_m = 10000.0\nairspeed_mps = 240.0\nheading_deg = 0.0\n\
         [environment]\nturbulence = \"light\"\n\
         [[mission]]\nt_s = 0.0\nheading_deg = 0.0\n\
         [[mission]]\nt_s = 10.0\nheading_deg = 40.0\n\
         [[actuator_fault]]\ninput = \"aileron_inner_left\"\n{kind}\n\
         t_on_s = 12.5\nt_off_s = 25.0\n"
    )
}

const STUCK_CURRENT: &str = "kind = \"stuck_current\"";

fn fly(table: &str, kind: &str) -> ftc_host::assessment::Summary {
    let loaded = from_text(&fig7(table, kind), "fig7-arch").unwrap();
    run_scenario(&loaded, &RunOptions::default())
        .unwrap()
        .summary
}

#[test]
fn each_architecture_flies_the_stuck_aileron() {
    for table in [
        "",
        "[fcc]\nallocation = \"wls\"\n",
        "[fcc]\nautothrottle = false\n",
        "[fcc]\ninner_loop = \"indi\"\n",
        "[fcc]\nallocation = \"wls\"\ninner_loop = \"indi\"\n",
    ] {
        let s = fly(table, STUCK_CURRENT);
        let label = s.fcc.label();
        let f = &s.faults[0];
        assert!(
            f.t_isolate.is_some_and(|t| t - f.t_on < 0.5),
            "{label}: {f:?}"
        );
        assert!(
            f.identified
                .as_ref()
                .is_some_and(|i| i.fault_type == "stuck"),
            "{label}"
        );
        assert!(f.t_reintegrated.is_some(), "{label}: not re-admitted");
        assert!(s.false_alarms.is_empty(), "{label}: {:?}", s.false_alarms);
        assert!(!s.loss_of_control, "{label}");
        let d = s.max_deviation;
        // The default architecture's deviations on the full Fig. 7 run are 2.1° of bank,
        // 0.9° of heading, 2.1 m: each architecture within 1.5 times that.
        assert!(
            d.bank_deg < 3.2 && d.heading_deg < 1.4 && d.altitude_m < 3.2,
            "{label}: {d:?}"
        );
    }
}

#[test]
fn the_direct_law_flies_the_bare_aircraft_which_the_stuck_aileron_rolls_away() {
    let stuck = "kind = \"stuck_at\"\nposition = 0.07";
    let normal = fly("", stuck);
    let direct = fly("[fcc]\ninner_loop = \"direct\"\n", stuck);
    assert_eq!(direct.fcc.label(), "direct");
    // The monitoring runs as ever: the 4° stuck aileron is found and identified.
    let f = &direct.faults[0];
    assert!(f.t_isolate.is_some_and(|t| t - f.t_on < 0.5), "{f:?}");
    assert!(f
        .identified
        .as_ref()
        .is_some_and(|i| i.fault_type == "stuck" && (i.value - 0.07).abs() < 0.005));
    // Nothing compensates it: the aircraft rolls and turns away while the normal law holds it.
    assert!(
        normal.max_deviation.bank_deg < 3.2,
        "{:?}",
        normal.max_deviation
    );
    assert!(
        direct.max_deviation.bank_deg > 10.0,
        "{:?}",
        direct.max_deviation
    );
}
