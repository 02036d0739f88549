//! What a run writes to its output directory: the time-series log (`log.csv`), the summary
//! (`summary.json`) and plots (`*.png`, `*.svg`).
//!
//! `log.csv` (or `log.parquet` for long runs) has one row per FCC cycle: `t`; per input
//! `<name>.u` (command), `.u_applied` (ũ, after the limits of eq. 8), `.u_ac` (measured position
//! as the FCC received it), `.r`, `.theta`, `.j_th`, `.i`, `.state` (FDD) and `.stage`
//! (reconfiguration); then the aircraft: latitude and longitude (deg), altitude (m), Euler
//! angles (deg), body rates (deg/s), TAS and CAS (m/s), Mach, α and β (deg), the elastic
//! coordinates η1..η4, engine N1 (%), the lateral mode, the unmet roll and pitch demand; per
//! flight sensor `<sensor>.state`, `.synthetic`, `.fault`, `.value` (the system-wide
//! monitoring's verdict), each sensor relation's `relation.<name>.r` and `.j_th`, and the
//! confirmed relations `relation.decision` (bit k: relation k of
//! `fcc::fdd::sensors::relations::Relation::ALL`). Rows are written as the run goes and never
//! held beyond a Parquet row group (a long Parquet log goes on in parts, `log-2.parquet`, ...,
//! so that the footer's metadata stays bounded: `super::parquet_log`); a run stopped by
//! SIGINT or SIGTERM (`crate::sim::RunOptions::interrupt`) closes both whole at its last
//! cycle: the CSV ends with a whole row, the Parquet file has its footer. The plotted series
//! are decimated as they come (`crate::sim::trace`).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use fcc::fdd::sensors::relations::Relation;
use fcc::fdd::sensors::FlightSensor;
use fcc::inputs::Input;
use plotters::prelude::*;

use crate::assessment::Summary;
use crate::plots::ensure_font;
use crate::sim::run::CycleRecord;
use crate::sim::trace::{ChannelTrace, FlightTrace, MinMaxSeries};

/// One value of a log row: a number, a named state (its code in Parquet, its name in CSV), or
/// nothing (a channel the FDD does not monitor).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cell {
    /// A number.
    Num(f64),
    /// A state: its code and its name.
    Code(u8, &'static str),
    /// No value.
    Missing,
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
    "lateral_mode",
    "unmet_roll_nm",
    "unmet_pitch_nm",
];

/// The log's column names, in order.
pub fn log_columns() -> Vec<String> {
    let mut names = vec!["t".to_string()];
    for input in Input::ALL {
        for field in CHANNEL_FIELDS {
            names.push(format!("{}.{field}", input.name()));
        }
    }
    names.extend(STATE_COLUMNS.iter().map(|s| s.to_string()));
    for sensor in FlightSensor::ALL {
        for field in SENSOR_FIELDS {
            names.push(format!("{}.{field}", sensor.name()));
        }
    }
    for relation in Relation::ALL {
        names.push(format!("relation.{}.r", relation.name()));
        names.push(format!("relation.{}.j_th", relation.name()));
    }
    names.push("relation.decision".into());
    names
}

/// Per flight sensor: its monitoring state, 1 while flown on its analytical estimate, and the
/// identified fault's type and value.
const SENSOR_FIELDS: [&str; 4] = ["state", "synthetic", "fault", "value"];

fn channel_state_code(state: fcc::health::HealthState) -> u8 {
    use fcc::health::HealthState::*;
    match state {
        Healthy => 0,
        Detected => 1,
        Isolated => 2,
        Identified => 3,
        Cleared => 4,
    }
}

fn sensor_state_code(state: fcc::fdd::sensors::SensorState) -> u8 {
    use fcc::fdd::sensors::SensorState::*;
    match state {
        Healthy => 0,
        Suspected => 1,
        Isolated => 2,
    }
}

fn stage_code(stage: fcc::control::reconfiguration::Stage) -> u8 {
    use fcc::control::reconfiguration::Stage::*;
    match stage {
        Nominal => 0,
        Excluded => 1,
        Compensated => 2,
        AwaitingNormal => 3,
        Readmitting => 4,
    }
}

/// Fills `row` with the values of one cycle, in the order of [`log_columns`].
pub fn log_row(record: &CycleRecord, row: &mut Vec<Cell>) {
    use Cell::{Code, Missing, Num};
    row.clear();
    row.push(Num(record.t_s));
    let status = &record.fcc.status;
    for input in Input::ALL {
        row.push(Num(f64::from(record.fcc.commands[input])));
        let measured = Num(f64::from(record.measured_positions[input.index()]));
        match status.channels[input] {
            Some(c) => row.extend([
                Num(f64::from(c.applied)),
                measured,
                Num(f64::from(c.residual)),
                Num(f64::from(c.theta)),
                Num(f64::from(c.threshold)),
                Num(f64::from(u8::from(c.decision))),
                Code(channel_state_code(c.state), c.state.name()),
            ]),
            None => row.extend([
                Missing, measured, Missing, Missing, Missing, Missing, Missing,
            ]),
        }
        let stage = status.reconfiguration[input].stage;
        row.push(Code(stage_code(stage), stage.name()));
    }
    let p = &record.plant;
    row.push(Num(p.latitude_rad.to_degrees()));
    row.push(Num(p.longitude_rad.to_degrees()));
    row.push(Num(p.altitude_m));
    row.extend(p.euler_rad.iter().map(|v| Num(v.to_degrees())));
    row.extend(p.body_rates_rad_s.iter().map(|v| Num(v.to_degrees())));
    row.push(Num(p.true_airspeed_mps));
    row.push(Num(p.calibrated_airspeed_mps));
    row.push(Num(p.mach));
    row.push(Num(p.alpha_rad.to_degrees()));
    row.push(Num(p.beta_rad.to_degrees()));
    row.extend(p.eta.iter().map(|v| Num(*v)));
    row.extend(p.n1_pct.iter().map(|v| Num(*v)));
    row.push(match record.cockpit.modes.lateral {
        fcc::control::autopilot::LateralMode::RateCommandBankHold => Code(0, "rate_command"),
        fcc::control::autopilot::LateralMode::HeadingHold { .. } => Code(1, "heading_hold"),
    });
    row.push(Num(f64::from(status.unmet.roll_nm)));
    row.push(Num(f64::from(status.unmet.pitch_nm)));
    for (k, sensor) in status.sensors.iter().enumerate() {
        let state = sensor.state;
        let code = sensor_state_code(state);
        row.push(Code(code, state.name()));
        row.push(Num(f64::from(status.quality.synthetic >> k & 1)));
        match sensor.identified {
            Some(f) => {
                row.push(Code(f.fault_type.code(), f.fault_type.name()));
                row.push(Num(f64::from(f.value)));
            }
            None => row.extend([Missing, Missing]),
        }
    }
    for (r, j) in status.sensor_relations {
        row.push(Num(f64::from(r)));
        row.push(Num(f64::from(j)));
    }
    row.push(Num(f64::from(status.sensor_decision)));
}

/// The time-series log as CSV.
pub struct CsvLog {
    writer: csv::Writer<BufWriter<File>>,
    cells: Vec<Cell>,
    text: Vec<String>,
}

impl std::fmt::Debug for CsvLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("CsvLog")
    }
}

impl CsvLog {
    /// Creates `path` and writes the header.
    pub fn create(path: &Path) -> std::io::Result<CsvLog> {
        let file = ftc_scenario::output::create(path)?;
        let mut writer = csv::Writer::from_writer(BufWriter::new(file));
        let header = log_columns();
        writer.write_record(&header)?;
        Ok(CsvLog {
            writer,
            cells: Vec::with_capacity(header.len()),
            text: Vec::with_capacity(header.len()),
        })
    }

    /// Appends one cycle.
    pub fn write(&mut self, record: &CycleRecord) -> std::io::Result<()> {
        log_row(record, &mut self.cells);
        self.text.clear();
        // Shortest representation that reads back to the same f64.
        self.text.extend(self.cells.iter().map(|cell| match cell {
            Cell::Num(v) => format!("{v}"),
            Cell::Code(_, name) => (*name).to_string(),
            Cell::Missing => String::new(),
        }));
        self.writer.write_record(&self.text)?;
        Ok(())
    }

    /// Flushes what was written.
    pub fn flush(&mut self) -> std::io::Result<()> {
        self.writer.flush()
    }
}

pub use super::parquet_log::ParquetLog;

/// Writes `summary.json`.
pub fn write_summary(path: &Path, summary: &Summary) -> std::io::Result<()> {
    let mut file = BufWriter::new(ftc_scenario::output::create(path)?);
    serde_json::to_writer_pretty(&mut file, summary)?;
    file.write_all(b"\n")?;
    file.flush()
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
    let (t0, t1) = trace.span_s();
    let t1 = t1.max(t0 + 1e-3);

    let (y0, y1) = extent(trace.u_deg.values().chain(trace.u_ac_deg.values()));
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
        trace.u_deg.points().map(|p| (p.t, p.v)),
        BLUE.stroke_width(2),
    ))?
    .label("u")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLUE.stroke_width(2)));
    top.draw_series(LineSeries::new(
        trace.u_ac_deg.points().map(|p| (p.t, p.v)),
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
        .values()
        .chain(trace.threshold.values())
        .filter(|v| v.is_finite())
        .fold(0.0f64, f64::max);
    let threshold = trace
        .threshold
        .values()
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
            trace.theta.points().map(|p| (p.t, p.v.min(y_hi))),
            GREEN.stroke_width(2),
        ))?
        .label("θ")
        .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], GREEN.stroke_width(2)));
    bottom
        .draw_series(LineSeries::new(
            trace.threshold.points().map(|p| (p.t, p.v)),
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

/// What `flight.png` draws: the flight, the same flight without its faults (when it was
/// flown), and the faults' event times.
#[derive(Clone, Copy, Debug)]
pub struct FlightPlot<'a> {
    /// The flight.
    pub flight: &'a FlightTrace,
    /// The fault-free twin the summary's deviations are measured against.
    pub reference: Option<&'a FlightTrace>,
    /// Every fault's events (t_f,act, t_f,det, ...), labelled with its input.
    pub events: &'a [Event],
}

/// The five panels' series of `trace`, with their axis names.
fn flight_series(trace: &FlightTrace) -> [(&'static str, &MinMaxSeries); 5] {
    [
        ("bank (deg)", &trace.bank_deg),
        ("pitch (deg)", &trace.pitch_deg),
        ("heading (deg)", &trace.heading_deg),
        ("altitude (m)", &trace.altitude_m),
        ("CAS (m/s)", &trace.cas_mps),
    ]
}

fn draw_flight<DB: DrawingBackend>(
    root: DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    plot: &FlightPlot<'_>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", 22))?;
    let panels = root.split_evenly((5, 1));
    let (t0, t1) = plot.flight.span_s();
    let t1 = t1.max(t0 + 1e-3);
    let twins = plot.reference.map(flight_series);
    for (k, (panel, (name, values))) in panels.iter().zip(flight_series(plot.flight)).enumerate() {
        let twin = twins.as_ref().and_then(|t| t.get(k)).map(|(_, s)| *s);
        let (y0, y1) = extent(
            values
                .values()
                .chain(twin.into_iter().flat_map(MinMaxSeries::values)),
        );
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
        if let Some(twin) = twin {
            chart
                .draw_series(LineSeries::new(
                    twin.points().map(|p| (p.t, p.v)),
                    BLACK.mix(0.45).stroke_width(2),
                ))?
                .label("without the faults")
                .legend(|(x, y)| {
                    PathElement::new([(x, y), (x + 18, y)], BLACK.mix(0.45).stroke_width(2))
                });
        }
        chart
            .draw_series(LineSeries::new(
                values.points().map(|p| (p.t, p.v)),
                BLUE.stroke_width(2),
            ))?
            .label("flown")
            .legend(|(x, y)| PathElement::new([(x, y), (x + 18, y)], BLUE.stroke_width(2)));
        for (n, event) in plot.events.iter().enumerate() {
            chart.draw_series(std::iter::once(PathElement::new(
                [(event.t, y0), (event.t, y1)],
                RED.mix(0.5),
            )))?;
            // The labels on the top panel only, staggered as in the Fig. 7 plot.
            if k == 0 {
                let height = 0.08 + 0.12 * (n % 6) as f64;
                chart.draw_series(std::iter::once(Text::new(
                    event.label.clone(),
                    (event.t, y1 - height * (y1 - y0)),
                    ("sans-serif", 12),
                )))?;
            }
        }
        if k == 0 && twin.is_some() {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 12))
                .draw()?;
        }
    }
    root.present()
}

/// Writes the flight plot as `flight.png` and `flight.svg` in `dir`.
pub fn plot_flight(dir: &Path, title: &str, plot: &FlightPlot<'_>) -> anyhow::Result<()> {
    ensure_font();
    let png = dir.join("flight.png");
    let svg = dir.join("flight.svg");
    draw_flight(
        BitMapBackend::new(&png, (1200, 1000)).into_drawing_area(),
        title,
        plot,
    )
    .map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
    draw_flight(
        SVGBackend::new(&svg, (1200, 1000)).into_drawing_area(),
        title,
        plot,
    )
    .map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::run::Simulation;
    use ftc_scenario::from_text;
    use parquet::file::reader::{FileReader, SerializedFileReader};
    use parquet::record::RowAccessor;

    #[test]
    fn the_flight_plot_draws_the_twin_and_every_event_on_every_panel() {
        let mut flight = FlightTrace::default();
        let mut twin = FlightTrace::default();
        let text = "name = \"plot\"\nseed = 1\nduration_s = 0.5\n\
                    [initial]\naltitude_m = 10000.0\nairspeed_mps = 240.0\n";
        let loaded = from_text(text, "plot").unwrap();
        let mut sim = Simulation::new(&loaded).unwrap();
        while !sim.finished() {
            let record = *sim.step();
            flight.push(&record);
            twin.push(&record);
        }
        let events = [
            Event {
                label: "rudder t_f,act".into(),
                t: 0.1,
            },
            Event {
                label: "rudder t_f,det".into(),
                t: 0.2,
            },
        ];
        let dir = std::env::temp_dir().join(format!("ftc-flight-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let polylines = |plot: &FlightPlot<'_>| {
            plot_flight(&dir, "t", plot).unwrap();
            let svg = std::fs::read_to_string(dir.join("flight.svg")).unwrap();
            (svg.matches("<polyline").count(), svg)
        };
        let (alone, svg) = polylines(&FlightPlot {
            flight: &flight,
            reference: None,
            events: &[],
        });
        assert!(!svg.contains("without the faults"));
        let (both, svg) = polylines(&FlightPlot {
            flight: &flight,
            reference: Some(&twin),
            events: &events,
        });
        assert!(svg.contains("without the faults") && svg.contains("rudder t_f,det"));
        // Per panel the twin and both events' lines; two legend samples.
        assert_eq!(both, alone + 5 * (1 + events.len()) + 2, "{alone} {both}");
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn parquet_and_csv_logs_hold_every_cycle_with_the_same_values() {
        let text = "name = \"log\"\nseed = 2\nduration_s = 62.0\n\
                    [initial]\naltitude_m = 10000.0\nairspeed_mps = 240.0\n\
                    [[actuator_fault]]\ninput = \"rudder\"\nkind = \"stuck_at\"\nposition = 0.05\nt_on_s = 1.0\n";
        let loaded = from_text(text, "log").unwrap();
        let dir = std::env::temp_dir().join(format!("ftc-log-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut csv_log = CsvLog::create(&dir.join("log.csv")).unwrap();
        let mut parquet_log = ParquetLog::create(&dir.join("log.parquet")).unwrap();
        let mut sim = Simulation::new(&loaded).unwrap();
        let mut rudder_theta = Vec::new();
        while !sim.finished() {
            let record = *sim.step();
            csv_log.write(&record).unwrap();
            parquet_log.write(&record).unwrap();
            rudder_theta.push(f64::from(
                record.fcc.status.channels[fcc::inputs::Input::Rudder]
                    .unwrap()
                    .theta,
            ));
        }
        csv_log.flush().unwrap();
        parquet_log.finish().unwrap();
        // 6200 cycles: one full row group of 6000 and the rest.
        let reader =
            SerializedFileReader::new(File::open(dir.join("log.parquet")).unwrap()).unwrap();
        let metadata = reader.metadata();
        assert_eq!(metadata.file_metadata().num_rows(), 6200);
        assert_eq!(metadata.num_row_groups(), 2);
        let columns = log_columns();
        let theta = columns.iter().position(|c| c == "rudder.theta").unwrap();
        let state = columns.iter().position(|c| c == "rudder.state").unwrap();
        let mut theta_read = Vec::new();
        let mut last_state = f64::NAN;
        for row in reader.get_row_iter(None).unwrap() {
            let row = row.unwrap();
            theta_read.push(row.get_double(theta).unwrap());
            last_state = row.get_double(state).unwrap();
        }
        assert_eq!(theta_read, rudder_theta);
        // The stuck rudder ends the run identified (code 3).
        assert_eq!(last_state, 3.0);
        let csv = std::fs::read_to_string(dir.join("log.csv")).unwrap();
        assert_eq!(csv.lines().count(), 6201);
        assert!(csv.lines().last().unwrap().contains("identified"));
    }
}
