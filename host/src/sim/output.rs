//! What a run writes to its output directory: the time-series log (`log.csv`), the summary
//! (`summary.json`) and plots (`*.png`, `*.svg`).
//!
//! `log.csv` has one row per FCC cycle: `t`; per input `<name>.u` (command), `.u_applied` (ũ,
//! after the limits of eq. 8), `.u_ac` (measured position as the FCC received it), `.r`,
//! `.theta`, `.j_th`, `.i`, `.state` (FDD) and `.stage` (reconfiguration); then the aircraft:
//! latitude and longitude (deg), altitude (m), Euler angles (deg), body rates (deg/s), TAS and
//! CAS (m/s), Mach, α and β (deg), the elastic coordinates η1..η4, engine N1 (%). Rows are
//! written as the run goes, so an interrupted run keeps what it flew.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use fcc::inputs::{Input, INPUT_COUNT};
use plotters::prelude::*;
use plotters::style::{register_font, FontStyle};

use crate::sim::run::CycleRecord;
use crate::sim::summary::Summary;

/// The time-series log being written.
pub struct CsvLog {
    writer: csv::Writer<BufWriter<File>>,
    row: Vec<String>,
}

impl std::fmt::Debug for CsvLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("CsvLog")
    }
}

const CHANNEL_FIELDS: [&str; 9] = [
    "u",
    "u_applied",
    "u_ac",
    "r",
    "theta",
    "j_th",
    "i",
    "state",
    "stage",
];

const STATE_COLUMNS: [&str; 25] = [
    "lat_deg",
    "lon_deg",
    "alt_m",
    "phi_deg",
    "theta_deg",
    "psi_deg",
    "p_deg_s",
    "q_deg_s",
    "r_deg_s",
    "tas_mps",
    "cas_mps",
    "mach",
    "alpha_deg",
    "beta_deg",
    "eta_1",
    "eta_2",
    "eta_3",
    "eta_4",
    "n1_1_pct",
    "n1_2_pct",
    "n1_3_pct",
    "n1_4_pct",
    "bank_cmd_mode",
    "unmet_roll_nm",
    "unmet_pitch_nm",
];

impl CsvLog {
    /// Creates `path` and writes the header.
    pub fn create(path: &Path) -> std::io::Result<CsvLog> {
        let file = File::create(path)?;
        let mut writer = csv::Writer::from_writer(BufWriter::new(file));
        let mut header = vec!["t".to_string()];
        for input in Input::ALL {
            for field in CHANNEL_FIELDS {
                header.push(format!("{}.{field}", input.name()));
            }
        }
        header.extend(STATE_COLUMNS.iter().map(|s| s.to_string()));
        writer.write_record(&header)?;
        Ok(CsvLog {
            writer,
            row: Vec::with_capacity(header.len()),
        })
    }

    /// Appends one cycle.
    pub fn write(&mut self, record: &CycleRecord) -> std::io::Result<()> {
        let row = &mut self.row;
        row.clear();
        row.push(format!("{:.3}", record.t_s));
        let status = &record.fcc.status;
        for k in 0..INPUT_COUNT {
            row.push(format!("{:e}", record.fcc.commands[k]));
            match status.channels[k] {
                Some(c) => {
                    row.push(format!("{:e}", c.applied));
                    row.push(format!("{:e}", record.measured_positions[k]));
                    row.push(format!("{:e}", c.residual));
                    row.push(format!("{:e}", c.theta));
                    row.push(format!("{:e}", c.threshold));
                    row.push(u8::from(c.decision).to_string());
                    row.push(c.state.name().to_string());
                }
                None => {
                    row.push(String::new());
                    row.push(format!("{:e}", record.measured_positions[k]));
                    for _ in 0..5 {
                        row.push(String::new());
                    }
                }
            }
            row.push(status.reconfiguration[k].stage.name().to_string());
        }
        let p = &record.plant;
        let deg = |v: f64| format!("{:.6}", v.to_degrees());
        row.push(format!("{:.9}", p.latitude_rad.to_degrees()));
        row.push(format!("{:.9}", p.longitude_rad.to_degrees()));
        row.push(format!("{:.3}", p.altitude_m));
        row.extend(p.euler_rad.iter().map(|v| deg(*v)));
        row.extend(p.body_rates_rad_s.iter().map(|v| deg(*v)));
        row.push(format!("{:.4}", p.true_airspeed_mps));
        row.push(format!("{:.4}", p.calibrated_airspeed_mps));
        row.push(format!("{:.5}", p.mach));
        row.push(deg(p.alpha_rad));
        row.push(deg(p.beta_rad));
        row.extend(p.eta.iter().map(|v| format!("{v:e}")));
        row.extend(p.n1_pct.iter().map(|v| format!("{v:.3}")));
        row.push(
            match record.cockpit.modes.lateral {
                fcc::control::autopilot::LateralMode::RateCommandBankHold => "rate_command",
                fcc::control::autopilot::LateralMode::HeadingHold { .. } => "heading_hold",
            }
            .to_string(),
        );
        row.push(format!("{:e}", status.unmet.roll_nm));
        row.push(format!("{:e}", status.unmet.pitch_nm));
        self.writer.write_record(&*row)?;
        Ok(())
    }

    /// Flushes what was written.
    pub fn flush(&mut self) -> std::io::Result<()> {
        self.writer.flush()
    }
}

/// Writes `summary.json`.
pub fn write_summary(path: &Path, summary: &Summary) -> std::io::Result<()> {
    let mut file = BufWriter::new(File::create(path)?);
    serde_json::to_writer_pretty(&mut file, summary)?;
    file.write_all(b"\n")?;
    file.flush()
}

/// The font the plots use (DejaVu Sans, shipped with the project: see its license file).
const FONT: &[u8] = include_bytes!("../../assets/DejaVuSans.ttf");

pub(crate) fn ensure_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are valid TrueType; a failure would only lose the labels.
        let _ = register_font("sans-serif", FontStyle::Normal, FONT);
    });
}

/// The series a Fig. 7-style plot shows for one input.
#[derive(Clone, Debug, Default)]
pub struct ChannelTrace {
    /// Time (s).
    pub t: Vec<f64>,
    /// Command u (deg).
    pub u_deg: Vec<f64>,
    /// Measured position u_ac (deg).
    pub u_ac_deg: Vec<f64>,
    /// Evaluation θ.
    pub theta: Vec<f64>,
    /// Threshold J_th.
    pub threshold: Vec<f64>,
}

impl ChannelTrace {
    /// Appends a cycle of input `input`.
    pub fn push(&mut self, record: &CycleRecord, input: Input) {
        let k = input.index();
        self.t.push(record.t_s);
        self.u_deg
            .push(f64::from(record.fcc.commands[k]).to_degrees());
        self.u_ac_deg
            .push(f64::from(record.measured_positions[k]).to_degrees());
        let channel = record.fcc.status.channels[k];
        self.theta
            .push(channel.map(|c| f64::from(c.theta)).unwrap_or(f64::NAN));
        self.threshold
            .push(channel.map(|c| f64::from(c.threshold)).unwrap_or(f64::NAN));
    }
}

/// An event line drawn across both panels.
#[derive(Clone, Debug)]
pub struct Event {
    /// Label (`t_f,act`, `t_f,det`, ...).
    pub label: String,
    /// Time (s).
    pub t: f64,
}

fn extent(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo.is_finite() && hi > lo {
        let margin = 0.08 * (hi - lo);
        (lo - margin, hi + margin)
    } else if lo.is_finite() {
        (lo - 1.0, lo + 1.0)
    } else {
        (-1.0, 1.0)
    }
}

fn draw_fig7<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    trace: &ChannelTrace,
    events: &[Event],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 22))?;
    let (upper, lower) = root.split_vertically(root.dim_in_pixel().1 / 2);
    let t0 = trace.t.first().copied().unwrap_or(0.0);
    let t1 = trace.t.last().copied().unwrap_or(1.0).max(t0 + 1e-3);

    let (y0, y1) = extent(trace.u_deg.iter().chain(&trace.u_ac_deg).copied());
    let mut top = ChartBuilder::on(&upper)
        .margin(12)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .caption("command u and surface position u_ac", ("sans-serif", 16))
        .build_cartesian_2d(t0..t1, y0..y1)?;
    top.configure_mesh()
        .y_desc("deg")
        .x_desc("t (s)")
        .label_style(("sans-serif", 13))
        .draw()?;
    top.draw_series(LineSeries::new(
        trace.t.iter().copied().zip(trace.u_deg.iter().copied()),
        BLUE.stroke_width(2),
    ))?
    .label("u")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLUE.stroke_width(2)));
    top.draw_series(LineSeries::new(
        trace.t.iter().copied().zip(trace.u_ac_deg.iter().copied()),
        RED.stroke_width(2),
    ))?
    .label("u_ac")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], RED.stroke_width(2)));
    for (k, event) in events.iter().enumerate() {
        top.draw_series(std::iter::once(PathElement::new(
            [(event.t, y0), (event.t, y1)],
            BLACK.mix(0.5),
        )))?;
        // Events come close together (detection follows activation by a fraction of a
        // second): stagger the labels so they stay readable.
        let height = 0.05 + 0.07 * (k % 4) as f64;
        top.draw_series(std::iter::once(Text::new(
            event.label.clone(),
            (event.t, y1 - height * (y1 - y0)),
            ("sans-serif", 13),
        )))?;
    }
    top.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()?;

    let theta_hi = trace
        .theta
        .iter()
        .chain(&trace.threshold)
        .filter(|v| v.is_finite())
        .fold(0.0f64, |a, &b| a.max(b));
    let threshold = trace
        .threshold
        .iter()
        .copied()
        .find(|v| v.is_finite())
        .unwrap_or(1.0);
    // θ spans orders of magnitude; show it up to five thresholds so the crossing is visible.
    let y_hi = theta_hi.min(5.0 * threshold).max(1.5 * threshold);
    let mut bottom = ChartBuilder::on(&lower)
        .margin(12)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .caption(
            "evaluation θ against the threshold J_th (clipped at 5 J_th)",
            ("sans-serif", 16),
        )
        .build_cartesian_2d(t0..t1, 0.0..y_hi)?;
    bottom
        .configure_mesh()
        .x_desc("t (s)")
        .y_label_formatter(&|v| format!("{v:.1e}"))
        .label_style(("sans-serif", 13))
        .draw()?;
    bottom
        .draw_series(LineSeries::new(
            trace
                .t
                .iter()
                .copied()
                .zip(trace.theta.iter().map(|v| v.min(y_hi))),
            GREEN.stroke_width(2),
        ))?
        .label("θ")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], GREEN.stroke_width(2)));
    bottom
        .draw_series(LineSeries::new(
            trace.t.iter().copied().zip(trace.threshold.iter().copied()),
            BLACK.stroke_width(1),
        ))?
        .label("J_th")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLACK.stroke_width(1)));
    for event in events {
        bottom.draw_series(std::iter::once(PathElement::new(
            [(event.t, 0.0), (event.t, y_hi)],
            BLACK.mix(0.5),
        )))?;
    }
    bottom
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 13))
        .draw()?;
    root.present()
}

/// Writes a Fig. 7-style plot of one input as `<stem>.png` and `<stem>.svg` in `dir`.
pub fn plot_channel(
    dir: &Path,
    stem: &str,
    title: &str,
    trace: &ChannelTrace,
    events: &[Event],
) -> anyhow::Result<()> {
    ensure_font();
    let png = dir.join(format!("{stem}.png"));
    let svg = dir.join(format!("{stem}.svg"));
    draw_fig7(
        BitMapBackend::new(&png, (1200, 800)).into_drawing_area(),
        title,
        trace,
        events,
    )
    .map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
    draw_fig7(
        SVGBackend::new(&svg, (1200, 800)).into_drawing_area(),
        title,
        trace,
        events,
    )
    .map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
    Ok(())
}

/// The aircraft's attitude, altitude and airspeed over the run.
#[derive(Clone, Debug, Default)]
pub struct FlightTrace {
    /// Time (s).
    pub t: Vec<f64>,
    /// Bank (deg).
    pub bank_deg: Vec<f64>,
    /// Pitch (deg).
    pub pitch_deg: Vec<f64>,
    /// Heading (deg).
    pub heading_deg: Vec<f64>,
    /// Altitude (m).
    pub altitude_m: Vec<f64>,
    /// CAS (m/s).
    pub cas_mps: Vec<f64>,
}

impl FlightTrace {
    /// Appends a cycle.
    pub fn push(&mut self, record: &CycleRecord) {
        let p = &record.plant;
        self.t.push(record.t_s);
        self.bank_deg.push(p.euler_rad[0].to_degrees());
        self.pitch_deg.push(p.euler_rad[1].to_degrees());
        self.heading_deg.push(p.euler_rad[2].to_degrees());
        self.altitude_m.push(p.altitude_m);
        self.cas_mps.push(p.calibrated_airspeed_mps);
    }
}

fn draw_flight<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    trace: &FlightTrace,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 22))?;
    let panels = root.split_evenly((5, 1));
    let t0 = trace.t.first().copied().unwrap_or(0.0);
    let t1 = trace.t.last().copied().unwrap_or(1.0).max(t0 + 1e-3);
    let series: [(&str, &Vec<f64>); 5] = [
        ("bank (deg)", &trace.bank_deg),
        ("pitch (deg)", &trace.pitch_deg),
        ("heading (deg)", &trace.heading_deg),
        ("altitude (m)", &trace.altitude_m),
        ("CAS (m/s)", &trace.cas_mps),
    ];
    for (panel, (name, values)) in panels.iter().zip(series) {
        let (y0, y1) = extent(values.iter().copied());
        let mut chart = ChartBuilder::on(panel)
            .margin(8)
            .x_label_area_size(22)
            .y_label_area_size(70)
            .build_cartesian_2d(t0..t1, y0..y1)?;
        chart
            .configure_mesh()
            .y_desc(name)
            .label_style(("sans-serif", 12))
            .draw()?;
        chart.draw_series(LineSeries::new(
            trace.t.iter().copied().zip(values.iter().copied()),
            BLUE.stroke_width(2),
        ))?;
    }
    root.present()
}

/// Writes the flight plot as `flight.png` and `flight.svg` in `dir`.
pub fn plot_flight(dir: &Path, title: &str, trace: &FlightTrace) -> anyhow::Result<()> {
    ensure_font();
    let png = dir.join("flight.png");
    let svg = dir.join("flight.svg");
    draw_flight(
        BitMapBackend::new(&png, (1200, 1000)).into_drawing_area(),
        title,
        trace,
    )
    .map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
    draw_flight(
        SVGBackend::new(&svg, (1200, 1000)).into_drawing_area(),
        title,
        trace,
    )
    .map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
    Ok(())
}
