//! Issues 15 and 16: an engine flame-out was identified as a "throttle runaway" in deg/s. Each
//! engine flamed out in closed loop at three flight conditions is now isolated within 2 s,
//! identified as `engine_failure` with the thrust it keeps, excluded, and the asymmetry flown
//! out; a stuck lever is `stuck` at the N1 it holds. Every run goes through `ftc run`'s path.

use fcc::inputs::Input;
use ftc_host::sim::{run_scenario, RunOptions, Simulation};
use ftc_scenario::{from_text, LoadedScenario};

/// Cruise, low altitude and speed with flaps, high altitude.
use ftc_tests::FLIGHT_CONDITIONS as CONDITIONS;

const T_ON_S: f64 = 5.0;

fn scenario(name: &str, initial: &str, mission: &str, fault: &str) -> LoadedScenario {
    let text = format!(
        "name = \"{name}\"\nseed = 3\nduration_s = 20.0\n[initial]\n{initial}\n\
         [environment]\nturbulence = \"light\"\n{mission}\
         [[actuator_fault]]\n{fault}\nt_on_s = {T_ON_S}\n"
    );
    from_text(&text, name).unwrap()
}

/// One engine flamed out at 5 s in a straight flight: what must hold, or why not.
fn flame_out(condition: &str, initial: &str, engine: Input) -> Result<String, String> {
    let fault = format!("input = \"{}\"\nkind = \"flame_out\"", engine.name());
    let loaded = scenario(&format!("flame-out-{condition}"), initial, "", &fault);
    let s = run_scenario(&loaded, &RunOptions::default())
        .unwrap()
        .summary;
    let f = &s.faults[0];
    let case = format!("{} at {condition}", engine.name());
    let isolated = f.t_isolate.ok_or(format!("{case}: not isolated"))? - f.t_on;
    let detected = f.t_detect.ok_or(format!("{case}: not detected"))? - f.t_on;
    let identified = f
        .identified
        .as_ref()
        .ok_or(format!("{case}: not identified"))?;
    let d = s.max_deviation;
    let problems = [
        (isolated > 2.0, format!("isolated after {isolated:.2} s")),
        (
            identified.fault_type != "engine_failure",
            format!("identified as {}", identified.fault_type),
        ),
        // A windmilling engine keeps no thrust (its drag is a few per cent of what it gave).
        (
            !(0.0..=0.05).contains(&identified.value),
            format!("thrust fraction {:.3}", identified.value),
        ),
        (!s.false_alarms.is_empty(), format!("{:?}", s.false_alarms)),
        (s.loss_of_control, "loss of control".into()),
        (
            d.bank_deg > 3.0,
            format!("bank off by {:.2} deg", d.bank_deg),
        ),
        (
            d.heading_deg > 3.0,
            format!("heading off by {:.2} deg", d.heading_deg),
        ),
    ];
    let failed: Vec<_> = problems.into_iter().filter(|(bad, _)| *bad).collect();
    if !failed.is_empty() {
        let why: Vec<_> = failed.into_iter().map(|(_, why)| why).collect();
        return Err(format!("{case}: {}", why.join(", ")));
    }
    Ok(format!(
        "{case}: detected {detected:.2} s, isolated {isolated:.2} s, identified {:.2} s after \
         onset, thrust fraction {:.3}; bank {:.2} deg, heading {:.2} deg off",
        f.t_identify.unwrap_or(f64::NAN) - f.t_on,
        identified.value,
        d.bank_deg,
        d.heading_deg
    ))
}

#[test]
fn every_engine_flamed_out_at_three_conditions_is_isolated_identified_and_flown_out() {
    let engines = [
        Input::Throttle1,
        Input::Throttle2,
        Input::Throttle3,
        Input::Throttle4,
    ];
    let cases: Vec<_> = CONDITIONS
        .iter()
        .flat_map(|&c| engines.map(|e| (c, e)))
        .collect();
    let results: Vec<Result<String, String>> = std::thread::scope(|scope| {
        let handles: Vec<_> = cases
            .chunks(cases.len().div_ceil(2))
            .map(|chunk| {
                scope.spawn(move || {
                    chunk
                        .iter()
                        .map(|&((name, initial), engine)| flame_out(name, initial, engine))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert_eq!(results.len(), 12);
    for line in results.iter().flatten() {
        println!("{line}");
    }
    let failures: Vec<_> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    assert!(failures.is_empty(), "{failures:#?}");
}

/// A lever stuck at 5 s in cruise: the autothrottle asks for more at 6 s (a speed change), the
/// engine holds its N1, and the FCC says so in the lever's fraction.
#[test]
fn a_stuck_lever_is_stuck_at_the_n1_it_holds_never_a_runaway() {
    let (_, initial) = CONDITIONS[0];
    let mission = "[[mission]]\nt_s = 6.0\nairspeed_mps = 250.0\n";
    let fault = "input = \"throttle_2\"\nkind = \"throttle_stuck\"";
    let loaded = scenario("stuck-lever", initial, mission, fault);
    let mut sim = Simulation::new(&loaded).unwrap();
    let mut held = f64::NAN;
    while !sim.finished() {
        let record = *sim.step();
        if record.t_s >= T_ON_S + 1.0 {
            held = record.plant.actuator_positions[Input::Throttle2.index()];
            break;
        }
    }
    let s = run_scenario(&loaded, &RunOptions::default())
        .unwrap()
        .summary;
    let f = &s.faults[0];
    let isolated = f.t_isolate.expect("isolated") - f.t_on;
    let identified = f.identified.as_ref().expect("identified");
    println!(
        "stuck lever: isolated {isolated:.2} s after onset, stuck at N1 {:.3} (plant {held:.3})",
        identified.value
    );
    assert_eq!(identified.fault_type, "stuck");
    assert!((identified.value - held).abs() < 0.01, "held {held}");
    assert!(s.false_alarms.is_empty() && !s.loss_of_control);
}
