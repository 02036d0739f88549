//! Shared helpers of the end-to-end tests.

use std::path::PathBuf;

/// The path of the workspace's binary `name` (`ftc`, `fcc-hil`), built in this test's profile
/// into this test's target directory.
///
/// The two HIL binaries live in two packages, so no test has both as `CARGO_BIN_EXE_*`; a
/// test of a session between them finds them beside its own executable
/// (`target/<profile>/deps/..`). `cargo test --workspace` builds both before any test runs
/// (each package has integration tests, for which cargo builds its binaries); a test run
/// alone needs `cargo build --bins` of the same profile first, and says so.
pub fn binary(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test's own path");
    let profile_dir = exe
        .parent()
        .and_then(|deps| deps.parent())
        .expect("a test runs from target/<profile>/deps");
    let path = profile_dir.join(name);
    assert!(
        path.is_file(),
        "{} is not built: run `cargo test --workspace` (or `cargo build --bins` in this \
         profile) first",
        path.display()
    );
    path
}

/// Three flight conditions as a scenario's `[initial]` lines: cruise, low altitude and speed
/// with flaps (an approach), high altitude.
pub const FLIGHT_CONDITIONS: [(&str, &str); 3] = [
    ("cruise", "altitude_m = 10000.0\nairspeed_mps = 240.0"),
    (
        "approach",
        "altitude_m = 1500.0\nairspeed_mps = 130.0\nflaps_deg = 20.0",
    ),
    ("high", "altitude_m = 12000.0\nairspeed_mps = 250.0"),
];

/// Runs `command` to its end, its standard output and error captured; killed, and the test
/// failed, if it runs past `limit`.
pub fn output_within(
    command: &mut std::process::Command,
    limit: std::time::Duration,
) -> std::process::Output {
    use std::process::Stdio;
    let mut child = command
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{command:?}: {e}"));
    // The pipes are read on their own threads so that a chatty child never blocks on them.
    let mut stdout = child.stdout.take().expect("piped");
    let mut stderr = child.stderr.take().expect("piped");
    let out = std::thread::spawn(move || {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut stdout, &mut bytes).map(|_| bytes)
    });
    let err = std::thread::spawn(move || {
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut stderr, &mut bytes).map(|_| bytes)
    });
    let until = std::time::Instant::now() + limit;
    let status = loop {
        if let Some(status) = child.try_wait().expect("the child's status") {
            break status;
        }
        if std::time::Instant::now() > until {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{command:?} ran past {limit:?}");
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    std::process::Output {
        status,
        stdout: out.join().expect("stdout reader").unwrap_or_default(),
        stderr: err.join().expect("stderr reader").unwrap_or_default(),
    }
}

/// Whether python3 imports `module`. When it does not, a test that needs it fails on CI
/// (`CI=true`, where `.ci/run` installs it) and is skipped, saying so, elsewhere: the return
/// is false then.
pub fn python_module_or_skip(module: &str, test: &str) -> bool {
    let found = std::process::Command::new("python3")
        .args(["-c", &format!("import {module}")])
        .output()
        .is_ok_and(|o| o.status.success());
    if !found {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "{test}: python3 cannot import {module} on CI (`pip install {module}`)"
        );
        eprintln!("SKIPPED {test}: python3 cannot import {module} (pip install {module})");
    }
    found
}

/// The Fig. 7 flight cut to 16 s (the inner left aileron sticks at 12.5 s and is identified
/// before the end), with the pitch-rate gyro biased from 3 s so the sensor monitoring has a
/// fault to report: the flight of issue 22's bus-log and MCAP tests (1,600 cycles at 100 Hz).
pub fn fig7_16s_with_gyro_bias() -> String {
    include_str!("../scenarios/fig7-stuck-aileron.toml").replace("duration_s = 70.0", "duration_s = 16.0")
        + "\n[[sensor_fault]]\nsensor = \"pitch_rate\"\nkind = \"bias\"\nbias = 0.01\nt_on_s = 3.0\n"
}

/// Both ends of a HIL session in this process, the FCC's and the aircraft's, each on its own
/// thread with a main thread's stack (as in its own process), on `fcc_port` and `host_port`.
pub fn both_ends<F, H>(
    loaded: &ftc_scenario::scenario::LoadedScenario,
    fcc_port: F,
    fcc_config: &fcc_hil::FccSessionConfig,
    host_port: H,
    host_config: &ftc_host::hil::host_side::HostSessionConfig,
) -> (ftc_host::hil::host_side::HilSummary, fcc_hil::FccReport)
where
    F: hil_bridge::runtime::link::BusPort,
    H: hil_bridge::runtime::link::BusPort,
{
    let stack = 16 << 20;
    std::thread::scope(|scope| {
        let fcc = std::thread::Builder::new()
            .stack_size(stack)
            .spawn_scoped(scope, || {
                fcc_hil::run(fcc_port, loaded, fcc_config, "udp".into(), None).unwrap()
            })
            .unwrap();
        let host = std::thread::Builder::new()
            .stack_size(stack)
            .spawn_scoped(scope, || {
                ftc_host::hil::host_side::run(host_port, loaded, host_config, "udp".into(), None)
                    .unwrap()
            })
            .unwrap();
        (host.join().unwrap(), fcc.join().unwrap())
    })
}
