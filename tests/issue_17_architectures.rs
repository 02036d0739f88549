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

#[test]
fn a_campaign_flies_every_draw_with_each_architecture_and_compares_them() {
    use ftc_host::campaign::{compare, draw::Campaign, Plan};
    let text = r#"
name = "arch-compare"
seed = 17
runs = 24
duration_s = 3.0
fault_free_fraction = 0.25

[flight]
altitude_m = [4000.0, 11000.0]
airspeed_mps = [200.0, 250.0]
weight_kg = [262000.0, 282000.0]
heading_deg = [0.0, 360.0]
turbulence = ["none", "light"]

[fault]
kinds = ["stuck_at", "runaway", "loss_of_efficiency"]
onset_s = [0.3, 1.0]
[fault.size]
stuck_at = [0.01, 0.05]
runaway = [0.01, 0.05]
loss_of_efficiency = [0.1, 0.5]

[[compare]]
allocation = "redistributed"

[[compare]]
allocation = "wls"
inner_loop = "indi"
"#;
    let campaign = Campaign::parse(text, "compare.toml", std::path::Path::new(".")).unwrap();
    let dir = std::env::temp_dir().join(format!("ftc-arch-compare-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let flown = compare::fly(&campaign, &dir, &Plan::default()).unwrap();
    assert_eq!(flown.len(), 2);
    for f in &flown {
        let metrics = f.outcome.metrics.as_ref().unwrap();
        assert_eq!((metrics.runs, metrics.failed_runs), (24, 0));
    }
    // The same draws: run k's scenario differs between the two only by its [fcc] table.
    for k in [0, 7, 23] {
        let file = |label: &str| {
            let text = std::fs::read_to_string(dir.join(label).join(format!("runs/{k:05}.toml")));
            let text = text.unwrap();
            let mut scenario = ftc_scenario::Scenario::parse(&text, label).unwrap();
            scenario.fcc = ftc_scenario::FccArchitecture::default();
            scenario.origin.clear();
            scenario
        };
        assert_eq!(file("redistributed+ndi"), file("wls+indi"), "run {k}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("comparison.json")).unwrap())
            .unwrap();
    assert_eq!(json["architectures"].as_array().map(Vec::len), Some(2));
    assert_eq!(json["paired"][0]["runs"], 24);
    assert_eq!(json["paired"][0]["label"], "wls+indi");
    let md = std::fs::read_to_string(dir.join("comparison.md")).unwrap();
    assert!(md.contains("| | redistributed+ndi | wls+indi |"), "{md}");
    assert!(md.contains("## wls+indi against redistributed+ndi (24 runs flown by both)"));
    eprintln!("{md}");
    let _ = std::fs::remove_dir_all(&dir);
}
