//! Campaigns end to end: a thousand short runs give the same metrics on one thread and on two,
//! as one shard and as three shards merged; an interrupted campaign resumes without losing a
//! finished run; every run replays from its own scenario file; a malformed campaign file is
//! refused with an error that names the problem (exit code 2).

use std::path::{Path, PathBuf};

use ftc_host::campaign::{self, draw::Campaign, Plan, Shard};
use ftc_host::sim::{run_scenario, RunOptions};
use ftc_scenario::error::InputError;
use ftc_scenario::{from_text, load};

fn campaign_text(runs: usize) -> String {
    format!(
        r#"
name = "identity"
seed = 2024
runs = {runs}
duration_s = 3.0
fault_free_fraction = 0.2

[flight]
altitude_m = [4000.0, 11000.0]
airspeed_mps = [200.0, 250.0]
weight_kg = [262000.0, 282000.0]
heading_deg = [0.0, 360.0]
temperature_offset_k = [-10.0, 10.0]
turbulence = ["none", "light", "moderate"]

[fault]
kinds = ["stuck_at", "runaway", "oscillatory", "loss_of_efficiency"]
onset_s = [0.3, 1.0]
[fault.size]
stuck_at = [0.001, 0.05]
runaway = [0.002, 0.05]
oscillatory = [0.001, 0.02]
loss_of_efficiency = [0.1, 0.9]
oscillation_hz = [0.5, 3.0]

[uncertainty]
mass_scale = [0.99, 1.01]
cg_shift_m = [-0.5, 0.5]
inertia_scale = [0.9, 1.1]
aero_scale = [0.9, 1.1]
actuator_tau_scale = [0.8, 1.25]
"#
    )
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ftc-campaign-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn parse(text: &str) -> Campaign {
    Campaign::parse(text, "test.toml", Path::new(".")).expect("campaign parses")
}

#[test]
fn a_thousand_runs_give_the_same_metrics_on_one_and_two_threads_and_on_three_shards() {
    let campaign = parse(&campaign_text(1000));
    let start = std::time::Instant::now();

    let whole = scratch("whole");
    let one = campaign::run(
        &campaign,
        &whole,
        &Plan {
            threads: 1,
            ..Plan::default()
        },
    )
    .unwrap();
    let one_thread_s = start.elapsed().as_secs_f64();
    let metrics = one.metrics.expect("a whole campaign has metrics");
    assert_eq!(metrics.runs, 1000);
    assert_eq!(metrics.failed_runs, 0, "every drawn run flies");

    let sharded = scratch("sharded");
    for index in 0..3 {
        let outcome = campaign::run(
            &campaign,
            &sharded,
            &Plan {
                threads: 2,
                shard: Shard { index, count: 3 },
                ..Plan::default()
            },
        )
        .unwrap();
        assert!(outcome.records.is_some() && outcome.metrics.is_none());
    }
    let merged_dir = sharded.join("merged");
    let merged = campaign::merge(std::slice::from_ref(&sharded), &merged_dir).unwrap();
    eprintln!(
        "1000 runs: {one_thread_s:.1} s on 1 thread; 3 shards on 2 threads {:.1} s",
        start.elapsed().as_secs_f64() - one_thread_s
    );
    assert_eq!(metrics, merged);
    let (a, _) = campaign::table::read(&whole.join("results.parquet")).unwrap();
    let (b, _) = campaign::table::read(&merged_dir.join("results.parquet")).unwrap();
    assert_eq!(a, b, "every run's record is the same");
    assert_eq!(
        std::fs::read(whole.join("metrics.json")).unwrap(),
        std::fs::read(merged_dir.join("metrics.json")).unwrap()
    );

    // The campaign assesses something: faults detected, few missed outside the latent kinds.
    eprintln!(
        "{}",
        std::fs::read_to_string(whole.join("report.md")).unwrap()
    );
    assert!(metrics.fault_runs > 700);
    assert!(metrics.detection_delay_s.count > 300);
    for file in ["report.md", "detection_delay.png", "fault_matrix.svg"] {
        assert!(whole.join(file).exists(), "{file}");
    }

    // Run 42 replays from its own scenario file, bit for bit.
    let replay = load(&campaign::run_file(&whole, 42)).unwrap();
    let outcome = run_scenario(
        &replay,
        &RunOptions {
            skip_reference: true,
            ..RunOptions::default()
        },
    )
    .unwrap();
    assert_eq!(outcome.summary.state_hash, a[42].state_hash);
    assert_eq!(
        outcome.summary.faults.first().and_then(|f| f.t_detect),
        a[42].t_detect
    );

    let _ = std::fs::remove_dir_all(&whole);
    let _ = std::fs::remove_dir_all(&sharded);
}

#[test]
fn an_interrupted_campaign_resumes_and_keeps_its_finished_runs() {
    let campaign = parse(&campaign_text(30));
    let dir = scratch("resume");
    let partial = campaign::run(
        &campaign,
        &dir,
        &Plan {
            threads: 2,
            max_runs: Some(12),
            ..Plan::default()
        },
    )
    .unwrap();
    assert_eq!((partial.kept, partial.flown), (0, 12));
    assert!(partial.records.is_none() && partial.metrics.is_none());
    let results = dir.join("results");
    let mut before: Vec<(PathBuf, Vec<u8>)> = std::fs::read_dir(&results)
        .unwrap()
        .map(|e| {
            let p = e.unwrap().path();
            let bytes = std::fs::read(&p).unwrap();
            (p, bytes)
        })
        .collect();
    before.sort();
    assert_eq!(before.len(), 12);

    let resumed = campaign::run(
        &campaign,
        &dir,
        &Plan {
            threads: 2,
            ..Plan::default()
        },
    )
    .unwrap();
    assert_eq!((resumed.kept, resumed.flown), (12, 18));
    for (path, bytes) in &before {
        assert_eq!(
            &std::fs::read(path).unwrap(),
            bytes,
            "{} kept",
            path.display()
        );
    }

    // The report links the worst runs' plots: flown again, with their twins, as they flew.
    let records = resumed.records.as_ref().unwrap();
    let worst = campaign::worst_runs(records);
    assert_eq!(worst.len(), campaign::WORST_PLOTTED);
    let deviation = |run: u64| records[run as usize].deviation[0];
    assert!(worst.windows(2).all(|w| deviation(w[0]) >= deviation(w[1])));
    assert!(records
        .iter()
        .filter(|r| !worst.contains(&r.run))
        .all(|r| r.deviation[0] <= deviation(worst[2])));
    let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(report.contains("## The worst runs' plots"), "{report}");
    for run in &worst {
        let flown = dir.join(format!("worst/run-{run}"));
        assert!(
            report.contains(&format!("(worst/run-{run}/flight.png)")),
            "{report}"
        );
        assert!(flown.join("flight.png").exists() && flown.join("flight.svg").exists());
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(flown.join("summary.json")).unwrap())
                .unwrap();
        assert_eq!(summary["state_hash"], records[*run as usize].state_hash);
    }

    let fresh_dir = scratch("fresh");
    let fresh = campaign::run(&campaign, &fresh_dir, &Plan::default()).unwrap();
    assert_eq!(resumed.metrics.unwrap(), fresh.metrics.unwrap());
    assert_eq!(resumed.records, fresh.records);

    // Another campaign in the same directory is refused, not mixed in.
    let other = parse(&campaign_text(31));
    let error = campaign::run(&other, &dir, &Plan::default()).unwrap_err();
    assert!(error.downcast_ref::<InputError>().is_some(), "{error:#}");
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&fresh_dir);
}

#[test]
fn a_malformed_campaign_is_refused_naming_the_problem() {
    let cases = [
        (
            campaign_text(10).replace("runs = 10", "runs = 0"),
            "runs = 0",
        ),
        (
            campaign_text(10).replace("fault_free_fraction", "fault_free_fractoin"),
            "fault_free_fractoin",
        ),
        (
            campaign_text(10).replace("onset_s = [0.3, 1.0]", "onset_s = [0.3, 5.0]"),
            "fault.onset_s",
        ),
        (
            campaign_text(10).replace("kinds = [", "inputs = [\"aileron_middle\"]\nkinds = ["),
            "aileron_middle",
        ),
        (
            campaign_text(10).replace("stuck_at = [0.001, 0.05]\n", ""),
            "fault.size.stuck_at",
        ),
        (
            campaign_text(10).replace("mass_scale = [0.99, 1.01]", "mass_scale = [0.5, 1.5]"),
            "mass_scale",
        ),
    ];
    for (text, named) in cases {
        let error = Campaign::parse(&text, "bad.toml", Path::new(".")).unwrap_err();
        let message = error.to_string();
        assert!(
            message.contains("bad.toml") && message.contains(named),
            "{message}"
        );
    }
    // Through the command line, the error is an InputError: `ftc` exits with code 2 for it.
    let dir = scratch("malformed");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("bad.toml");
    std::fs::write(&file, campaign_text(10).replace("runs = 10", "runs = -1")).unwrap();
    let args = ftc_host::cli::campaign::CampaignArgs {
        command: None,
        run: ftc_host::cli::campaign::CampaignRunArgs {
            campaign: Some(file),
            out: Some(dir.join("out")),
            threads: 1,
            shard: None,
            max_runs: None,
            quiet: true,
        },
    };
    let error = ftc_host::cli::campaign::run(args).unwrap_err();
    assert!(error.downcast_ref::<InputError>().is_some(), "{error:#}");
    assert!(format!("{error:#}").contains("runs"), "{error:#}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_campaign_file_raises_the_ten_hour_run_limit_with_max_duration_s() {
    let long = campaign_text(10).replace("duration_s = 3.0", "duration_s = 40000.0");
    let error = Campaign::parse(&long, "long.toml", Path::new("."))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("long.toml") && error.contains("set max_duration_s"),
        "{error}"
    );
    let raised = long.replace(
        "duration_s = 40000.0",
        "duration_s = 40000.0\nmax_duration_s = 50000.0",
    );
    let campaign = Campaign::parse(&raised, "long.toml", Path::new(".")).expect("raised");
    // Every drawn run's scenario carries the raised limit, so it passes its own check.
    let mut case = campaign.case(0);
    let scenario = campaign.scenario(&mut case, None).expect("scenario");
    assert_eq!(scenario.max_duration_s, Some(50_000.0));
    assert_eq!(scenario.duration_s, 40_000.0);
    let below = raised.replace("max_duration_s = 50000.0", "max_duration_s = 30000.0");
    assert!(Campaign::parse(&below, "long.toml", Path::new(".")).is_err());
    let nan = raised.replace("max_duration_s = 50000.0", "max_duration_s = nan");
    let error = Campaign::parse(&nan, "long.toml", Path::new("."))
        .unwrap_err()
        .to_string();
    assert!(
        error.contains("max_duration_s = NaN must be positive"),
        "{error}"
    );
}

#[test]
fn uncertainty_changes_the_plant_only_and_nominal_factors_change_nothing() {
    let base = "name = \"u\"\nseed = 3\nduration_s = 2.0\n[initial]\naltitude_m = 9000.0\nairspeed_mps = 230.0\n";
    let hash = |text: &str| {
        let loaded = from_text(text, "u").unwrap();
        run_scenario(&loaded, &RunOptions::default())
            .unwrap()
            .summary
            .state_hash
    };
    let nominal = hash(base);
    let ones = "mass_scale = 1.0\ncg_shift_m = 0.0\ninertia_scale = [1.0, 1.0, 1.0]\n\
                actuator_tau_scale = 1.0\naero_scale = { cm_alpha = 1.0, cl_p = 1.0 }\n";
    assert_eq!(hash(&format!("{base}[uncertainty]\n{ones}")), nominal);
    for table in [
        "mass_scale = 1.01",
        "cg_shift_m = 0.5",
        "inertia_scale = [1.1, 1.0, 1.0]",
        "actuator_tau_scale = 1.3",
        "aero_scale = { cm_alpha = 0.9 }",
    ] {
        assert_ne!(
            hash(&format!("{base}[uncertainty]\n{table}\n")),
            nominal,
            "{table}"
        );
    }
    let error = from_text(&format!("{base}[uncertainty]\nmass_scale = -1.0\n"), "u").unwrap_err();
    assert!(error.to_string().contains("mass_scale"), "{error}");
}

#[test]
fn tune_writes_a_deterministic_fdd_file_that_runs_load() {
    let text = campaign_text(80).replace(
        "kinds = [",
        "inputs = [\"aileron_inner_left\", \"rudder\"]\nkinds = [",
    );
    let campaign = parse(&text);
    let search = campaign::tune::Search {
        population: 8,
        generations: 3,
        seed: 5,
    };
    let out = scratch("tune");
    let outcome = campaign::tune::tune(&campaign, &out, None, 2, &search).unwrap();
    assert_eq!(outcome.fronts.len(), 2);
    for f in &outcome.fronts {
        let chosen = f.front[f.chosen].1;
        // The base's own parameters are in the first population: the choice is never worse
        // than the base in false alarms.
        assert!(chosen.false_alarms_per_h <= f.base_objectives.false_alarms_per_h);
    }
    let tuned = std::fs::read_to_string(out.join("fdd-tuned.toml")).unwrap();
    let again = scratch("tune-again");
    campaign::tune::tune(&campaign, &again, None, 1, &search).unwrap();
    assert_eq!(
        tuned,
        std::fs::read_to_string(again.join("fdd-tuned.toml")).unwrap()
    );

    // The FDD file loads as ftc run and the HIL load it, and the image as the firmware does.
    let loaded = ftc_scenario::fdd_file::load(&out.join("fdd-tuned.toml")).unwrap();
    assert_eq!(loaded, outcome.config);
    let image = std::fs::read(out.join("fdd-tuned.img")).unwrap();
    assert_eq!(
        fcc::fdd::FddConfig::read_image(&image).unwrap(),
        outcome.config
    );
    let scenario = out.join("tuned-run.toml");
    std::fs::write(
        &scenario,
        "name = \"tuned\"\nseed = 1\nduration_s = 1.0\nfdd = \"fdd-tuned.toml\"\n[initial]\naltitude_m = 9000.0\nairspeed_mps = 230.0\n",
    )
    .unwrap();
    let run = load(&scenario).unwrap();
    assert_eq!(run.fdd, outcome.config);
    run_scenario(&run, &RunOptions::default()).unwrap();
    assert!(out.join("pareto.png").exists() && out.join("pareto.svg").exists());
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&again);
}

#[test]
fn clearance_finds_a_worst_case_it_can_replay() {
    let text = format!(
        "{}\n[[clearance.case]]\ninput = \"elevator_left\"\nkind = \"stuck_at\"\nsize = 0.004\nonset_s = 0.5\n",
        campaign_text(10)
    );
    let campaign = parse(&text);
    let out = scratch("clear");
    let results = campaign::clear::clear(&campaign, &out, 6, 2).unwrap();
    assert_eq!(results.len(), 1);
    let worst = &results[0].worst_delay;
    assert!(worst.found_at >= 1 && worst.found_at <= 6);
    // The worst case's scenario file flies to the same delay.
    let replay = load(&out.join(&worst.scenario)).unwrap();
    let summary = run_scenario(&replay, &RunOptions::default())
        .unwrap()
        .summary;
    assert_eq!(summary.faults[0].t_detect.map(|t| t - 0.5), worst.delay_s);
    let again = scratch("clear-again");
    assert_eq!(
        campaign::clear::clear(&campaign, &again, 6, 1).unwrap(),
        results,
        "deterministic on any thread count"
    );
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&again);
}
