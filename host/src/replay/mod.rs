//! Offline replay of recorded actuator data through the FDD system (`ftc fdd replay`), from a
//! CSV recording (here) or a bus log ([`bus_log`]), both through one [`ReplaySink`].
//!
//! Input CSV: a header row, then one row per FCC sample. Columns: `t` (s), then for each
//! monitored channel `<name>.u` (the command) and `<name>.u_ac` (the measured position), in any
//! order; other columns are ignored. Rows must follow the configuration's sample time Ts.
//!
//! Output CSV: `t`, then per channel `<name>.r`, `<name>.theta`, `<name>.i` (0 or 1),
//! `<name>.fault` (1 while the fault is confirmed: isolated or identified) and `<name>.state`.
//! Rows are written as they are computed, so a malformed row ends the replay with an error
//! while every row before it is already in the output.

use std::io::{Read, Write};

use fcc::fdd::{ChannelSample, ChannelStatus, FddConfig, FddSystem};
use fcc::health::HealthState;
use fcc::time::Instant;

use ftc_scenario::error::InputError;

pub mod bus_log;
pub use bus_log::replay_candump;

/// What a replay found, per channel.
#[derive(Clone, Debug, PartialEq)]
pub struct ReplayOutcome {
    /// Samples replayed.
    pub samples: usize,
    /// The time of the first row.
    pub t_start: f64,
    /// Each channel's status after the last sample.
    pub channels: Vec<ChannelStatus>,
    /// For each channel, whether it was ever excluded (isolated or identified).
    pub ever_excluded: Vec<bool>,
}

/// Why a replay stopped.
#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    /// The input is malformed.
    #[error(transparent)]
    Input(#[from] InputError),
    /// The output could not be written.
    #[error("cannot write the output: {0}")]
    Output(#[source] std::io::Error),
}

/// The FDD chain fed one sample at a time, writing each output row as it is computed: what
/// both recordings (CSV, bus log) are replayed through.
pub(crate) struct ReplaySink<W: Write> {
    fdd: FddSystem,
    writer: csv::Writer<W>,
    period_us: u64,
    ever_excluded: Vec<bool>,
    count: usize,
    t_start: Option<f64>,
}

impl<W: Write> ReplaySink<W> {
    /// The FDD system of `config`, its output's header written to `output`.
    pub(crate) fn new(config: &FddConfig, output: W, origin: &str) -> Result<Self, ReplayError> {
        let fdd = FddSystem::new(config).map_err(|e| InputError::new(format!("{origin}: {e}")))?;
        let mut writer = csv::Writer::from_writer(output);
        let mut out_header = vec!["t".to_string()];
        for c in &config.channels {
            for field in ["r", "theta", "i", "fault", "state"] {
                out_header.push(format!("{}.{field}", c.input.name()));
            }
        }
        writer
            .write_record(&out_header)
            .map_err(|e| ReplayError::Output(e.into()))?;
        Ok(ReplaySink {
            fdd,
            writer,
            period_us: (f64::from(config.ts_s) * 1e6).round() as u64,
            ever_excluded: vec![false; config.channels.len()],
            count: 0,
            t_start: None,
        })
    }

    /// Samples replayed so far.
    pub(crate) fn count(&self) -> usize {
        self.count
    }

    /// One FCC cycle at recording time `t` (s): each configured channel's sample, in
    /// configuration order.
    pub(crate) fn push(&mut self, t: f64, samples: &[ChannelSample]) -> Result<(), ReplayError> {
        self.t_start.get_or_insert(t);
        let now = Instant::of_step(self.count as u64, self.period_us);
        let status = self.fdd.step(now, samples);
        let mut row = vec![format!("{t}")];
        for (s, excluded) in status.iter().zip(self.ever_excluded.iter_mut()) {
            *excluded |= s.state.excluded();
            row.push(format!("{:e}", s.residual));
            row.push(format!("{:e}", s.theta));
            row.push(u8::from(s.decision).to_string());
            row.push(u8::from(s.state.excluded()).to_string());
            row.push(s.state.name().to_string());
        }
        self.writer
            .write_record(&row)
            .map_err(|e| ReplayError::Output(e.into()))?;
        self.count += 1;
        Ok(())
    }

    /// Flushes the output; what the replay found.
    pub(crate) fn finish(mut self) -> Result<ReplayOutcome, ReplayError> {
        self.writer.flush().map_err(ReplayError::Output)?;
        Ok(ReplayOutcome {
            samples: self.count,
            t_start: self.t_start.unwrap_or(0.0),
            channels: self.fdd.status().to_vec(),
            ever_excluded: self.ever_excluded,
        })
    }
}

/// Replays `input` through the FDD system of `config`, writing the output CSV to `output`.
pub fn replay(
    config: &FddConfig,
    input: impl Read,
    output: impl Write,
    origin: &str,
) -> Result<ReplayOutcome, ReplayError> {
    let at = |line: u64, what: String| InputError::new(format!("{origin}: line {line}: {what}"));
    let mut sink = ReplaySink::new(config, output, origin)?;
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(input);
    let header = reader
        .headers()
        .map_err(|e| at(1, format!("cannot read the header: {e}")))?
        .clone();
    let column = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| at(1, format!("missing column `{name}`")))
    };
    let t_column = column("t")?;
    let mut channel_columns = Vec::new();
    for c in &config.channels {
        let name = c.input.name();
        channel_columns.push((
            column(&format!("{name}.u"))?,
            column(&format!("{name}.u_ac"))?,
        ));
    }

    let ts = f64::from(config.ts_s);
    let mut samples = vec![ChannelSample::default(); config.channels.len()];
    let mut t0: Option<f64> = None;
    let mut record = csv::StringRecord::new();
    loop {
        let line = reader.position().line();
        let more = reader
            .read_record(&mut record)
            .map_err(|e| at(line, format!("malformed row: {e}")))?;
        if !more {
            break;
        }
        let number = |index: usize, name: &str| -> Result<f64, InputError> {
            let text = record
                .get(index)
                .ok_or_else(|| at(line, format!("no value in column `{name}`")))?;
            text.parse::<f64>()
                .map_err(|_| at(line, format!("`{text}` in column `{name}` is not a number")))
        };
        let t = number(t_column, "t")?;
        let start = *t0.get_or_insert(t);
        let expected = start + sink.count() as f64 * ts;
        if !t.is_finite() || (t - expected).abs() > 0.5 * ts {
            return Err(at(
                line,
                format!("t = {t} does not follow the sample time {ts} s (expected {expected:.6})"),
            )
            .into());
        }
        for ((u_col, y_col), (sample, c)) in channel_columns
            .iter()
            .zip(samples.iter_mut().zip(&config.channels))
        {
            let name = c.input.name();
            // NaN is how a recording marks a missing value; the FDD handles it.
            sample.command = number(*u_col, &format!("{name}.u"))? as f32;
            sample.measured = number(*y_col, &format!("{name}.u_ac"))? as f32;
        }
        sink.push(t, &samples)?;
    }
    sink.finish()
}

/// The per-channel report a replay prints: events and identification results, with times on
/// the recording's clock (its first row at `t_start`).
pub fn report(outcome: &ReplayOutcome, t_start: f64) -> String {
    let time = |t: Option<Instant>| {
        t.map(|t| format!("{:.3}", t_start + t.as_secs_f64()))
            .unwrap_or_else(|| "-".into())
    };
    let mut text = format!(
        "{:<22} {:<10} {:>9} {:>9} {:>9} {:>9}  identified\n",
        "channel", "state", "t_detect", "t_isolate", "t_ident", "t_clear"
    );
    for (s, excluded) in outcome.channels.iter().zip(&outcome.ever_excluded) {
        if s.state == HealthState::Healthy && !excluded && s.t_detected.is_none() {
            continue;
        }
        let identified = match s.identified {
            None => "-".to_string(),
            Some(f) => {
                let throttle = s.input.kind() == fcc::inputs::InputKind::Throttle;
                let size = match f.fault_type {
                    fcc::health::FaultType::Stuck if throttle => format!("at N1 {:.3}", f.value),
                    fcc::health::FaultType::Stuck => format!("at {:.3} deg", f.value.to_degrees()),
                    fcc::health::FaultType::Runaway => format!("{:.3} deg/s", f.value.to_degrees()),
                    fcc::health::FaultType::RunawayThenStuck => format!(
                        "{:.3} deg/s, at rest at {:.3} deg",
                        f.value.to_degrees(),
                        f.stop_position.to_degrees()
                    ),
                    fcc::health::FaultType::Disconnected => {
                        format!("floating about {:.3} deg", f.value.to_degrees())
                    }
                    fcc::health::FaultType::LossOfEfficiency => format!("factor {:.3}", f.value),
                    fcc::health::FaultType::EngineFailure => {
                        format!("thrust fraction {:.3} left", f.value)
                    }
                    fcc::health::FaultType::Oscillatory => format!(
                        "{:.3} deg at {:.2} Hz{}",
                        f.value.to_degrees(),
                        f.frequency_hz,
                        if f.clipped { ", clipped" } else { "" }
                    ),
                };
                let confidence = if f.confident { "" } else { " (not confirmed)" };
                format!("{} {size}{confidence}", f.fault_type.name())
            }
        };
        text.push_str(&format!(
            "{:<22} {:<10} {:>9} {:>9} {:>9} {:>9}  {identified}\n",
            s.input.name(),
            s.state.name(),
            time(s.t_detected),
            time(s.t_isolated),
            time(s.t_identified),
            time(s.t_cleared),
        ));
    }
    text
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;
    use fcc::health::FaultType;
    use fcc::inputs::Input;

    /// The aileron's and the rudder's channels of the standard bank.
    pub(super) fn config() -> FddConfig {
        let mut config = FddConfig::standard(0.01);
        config
            .channels
            .retain(|c| matches!(c.input, Input::AileronInnerLeft | Input::Rudder));
        config
    }

    /// A recording: both devices follow a first-order actuator; the aileron sticks at 3° from
    /// 1 s and is commanded 0 by the recording from 1.1 s.
    fn recording() -> String {
        let mut text =
            String::from("t,aileron_inner_left.u,aileron_inner_left.u_ac,rudder.u,rudder.u_ac\n");
        let (mut a, mut r) = (0.0f64, 0.0f64);
        for k in 0..300 {
            let t = k as f64 * 0.01;
            let u = 0.1 * (t * 2.0).sin();
            let ua = if t >= 1.1 { 0.0 } else { u };
            let measured_a = if t >= 1.0 { 3f64.to_radians() } else { a };
            text.push_str(&format!("{t},{ua},{measured_a},{u},{r}\n"));
            let pa = (-0.01f64 / 0.06).exp();
            let pr = (-0.01f64 / 0.07).exp();
            a = pa * a + (1.0 - pa) * ua;
            r = pr * r + (1.0 - pr) * u;
        }
        text
    }

    #[test]
    fn replay_detects_and_identifies_the_stuck_aileron() {
        let mut out = Vec::new();
        let outcome = replay(&config(), recording().as_bytes(), &mut out, "rec.csv").unwrap();
        assert_eq!(outcome.samples, 300);
        let aileron = outcome.channels[0];
        assert_eq!(aileron.input, Input::AileronInnerLeft);
        assert!(aileron.t_detected.unwrap().as_secs_f64() < 1.05);
        let fault = aileron.identified.unwrap();
        assert_eq!(fault.fault_type, FaultType::Stuck);
        assert!((fault.value.to_degrees() - 3.0).abs() < 0.1);
        assert_eq!(outcome.channels[1].state, HealthState::Healthy);
        let text = String::from_utf8(out).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next().unwrap(),
            "t,aileron_inner_left.r,aileron_inner_left.theta,aileron_inner_left.i,aileron_inner_left.fault,aileron_inner_left.state,rudder.r,rudder.theta,rudder.i,rudder.fault,rudder.state"
        );
        assert_eq!(lines.count(), 300);
        assert!(report(&outcome, 0.0).contains("stuck at 3.0"));
    }

    #[test]
    fn a_malformed_row_is_named_and_earlier_rows_are_kept() {
        let mut text = recording();
        let mut lines: Vec<&str> = text.lines().collect();
        lines.insert(51, "0.5,0.1,abc,0,0");
        text = lines.join("\n");
        let mut out = Vec::new();
        let err = replay(&config(), text.as_bytes(), &mut out, "rec.csv").unwrap_err();
        let message = err.to_string();
        assert!(
            message.contains("line 52") && message.contains("`abc`"),
            "{message}"
        );
        // The 50 rows before it were written (the writer flushes on drop).
        let written = String::from_utf8(out).unwrap();
        assert_eq!(written.lines().count(), 51);
    }

    #[test]
    fn missing_columns_and_broken_time_are_errors() {
        let err = replay(
            &config(),
            "t,rudder.u,rudder.u_ac\n0,0,0\n".as_bytes(),
            Vec::new(),
            "x.csv",
        )
        .unwrap_err()
        .to_string();
        assert!(
            err.contains("missing column `aileron_inner_left.u`"),
            "{err}"
        );
        let text = "t,aileron_inner_left.u,aileron_inner_left.u_ac,rudder.u,rudder.u_ac\n0,0,0,0,0\n0.05,0,0,0,0\n";
        let err = replay(&config(), text.as_bytes(), Vec::new(), "x.csv")
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("line 3") && err.contains("sample time"),
            "{err}"
        );
        let ragged = "t,aileron_inner_left.u,aileron_inner_left.u_ac,rudder.u,rudder.u_ac\n0,0,0\n";
        let err = replay(&config(), ragged.as_bytes(), Vec::new(), "x.csv")
            .unwrap_err()
            .to_string();
        assert!(err.contains("line 2"), "{err}");
    }
}
