//! JSBSim's B747 for a speed comparison: `host/benches/jsbsim_speed.py` (needs `pip install
//! jsbsim`), shared by the speed examples.

use std::process::Command;

/// JSBSim's B747 at 120 Hz on a quiet machine of the kind the project's figures come from:
/// 600 s of flight in 0.36 s, about 1,700× real time. Scaling a run by JSBSim's time in the
/// same minutes carries a figure measured on a busy or slow hour over to that machine.
pub const REFERENCE_REAL_TIME: f64 = 600.0 / 0.36;

/// Runs JSBSim for `seconds` of simulated flight; prints its output and returns its wall time
/// (s).
pub fn wall_s(seconds: f64) -> anyhow::Result<f64> {
    let output = Command::new("python3")
        .arg(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/benches/jsbsim_speed.py"
        ))
        .arg(format!("{seconds}"))
        .output()?;
    let text = String::from_utf8_lossy(&output.stdout);
    print!("{text}");
    if !output.status.success() {
        eprint!("{}", String::from_utf8_lossy(&output.stderr));
        anyhow::bail!("jsbsim_speed.py failed (is `pip install jsbsim` done?)");
    }
    text.lines()
        .find_map(|l| l.strip_prefix("jsbsim_wall_s="))
        .and_then(|v| v.trim().parse().ok())
        .ok_or_else(|| anyhow::anyhow!("jsbsim_speed.py printed no jsbsim_wall_s"))
}
