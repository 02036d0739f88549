//! The campaign report: `report.md` (the summary table, the identification's confusion matrix
//! and size-error distributions, and the fault matrix) and the plots, each as PNG and SVG: the
//! detection delay histogram, the fault-matrix heat map (share of faults detected per input
//! and kind) and, with oscillatory failures, their detection delay in periods against
//! frequency; `ftc tune` adds the Pareto front.

use std::fmt::Write as _;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::campaign::metrics::{Distribution, Metrics};
use crate::campaign::record::RunRecord;
use crate::campaign::spec::DrawnKind;
use crate::plots::ensure_font;

fn seconds(v: Option<f64>) -> String {
    v.map_or("-".into(), |v| format!("{v:.3}"))
}

fn distribution_row(name: &str, d: &Distribution) -> String {
    format!(
        "| {name} | {} | {} | {} | {} | {} | {} |\n",
        d.count,
        seconds(d.mean),
        seconds(d.min),
        seconds(d.p50),
        seconds(d.p90),
        seconds(d.max)
    )
}

/// The Markdown report.
pub fn markdown(metrics: &Metrics) -> String {
    let m = metrics;
    let mut s = String::new();
    let _ = writeln!(s, "# Campaign report\n");
    let _ = writeln!(s, "| figure | value |\n|---|---|");
    let _ = writeln!(
        s,
        "| runs (failed to fly) | {} ({}) |",
        m.runs, m.failed_runs
    );
    let _ = writeln!(s, "| runs with a fault | {} |", m.fault_runs);
    let _ = writeln!(
        s,
        "| fault-free exposure | {:.3} flight hours |",
        m.exposure_h
    );
    let _ = writeln!(
        s,
        "| false alarms | {} ({:.2} per flight hour) |",
        m.false_alarms, m.false_alarm_rate_per_h
    );
    let _ = writeln!(
        s,
        "| missed detections | {} ({:.1} %) |",
        m.missed_detections,
        100.0 * m.missed_detection_rate
    );
    let _ = writeln!(
        s,
        "| correct isolation of detected faults | {:.1} % |",
        100.0 * m.isolation_correct_rate
    );
    let c = &m.control;
    let _ = writeln!(
        s,
        "| largest deviation: bank, pitch, heading | {:.2}°, {:.2}°, {:.2}° |",
        c.max_deviation[0], c.max_deviation[1], c.max_deviation[2]
    );
    let _ = writeln!(
        s,
        "| largest deviation: altitude, airspeed | {:.1} m, {:.2} m/s |",
        c.max_deviation[3], c.max_deviation[4]
    );
    let _ = writeln!(s, "| loss of control | {} runs |\n", c.loss_of_control);
    let _ = writeln!(
        s,
        "| delay (s) | n | mean | min | median | p90 | max |\n|---|---|---|---|---|---|---|"
    );
    s += &distribution_row("detection", &m.detection_delay_s);
    s += &distribution_row("isolation", &m.isolation_delay_s);
    let _ = writeln!(
        s,
        "\n| identification | detected | right type | median abs. error | max abs. error |\n|---|---|---|---|---|"
    );
    for (kind, id) in &m.identification {
        let _ = writeln!(
            s,
            "| {kind} | {} | {} | {} | {} |",
            id.detected,
            id.right_type,
            id.abs_error.p50.map_or("-".into(), |v| format!("{v:.4}")),
            id.abs_error.max.map_or("-".into(), |v| format!("{v:.4}"))
        );
    }
    s += &confusion_table(m);
    s += &error_table(m);
    let _ = writeln!(
        s,
        "\n| input | fault | runs | detected | isolated right | mean delay (s) | min. detectable | largest missed |\n|---|---|---|---|---|---|---|---|"
    );
    let size = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.4}"));
    for f in &m.faults {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            f.input,
            f.kind,
            f.runs,
            f.detected,
            f.isolated_correctly,
            seconds(f.mean_delay_s),
            size(f.min_detectable_size),
            size(f.largest_missed_size)
        );
    }
    s
}

/// The identification confusion matrix: a row per true kind, a column per type found.
fn confusion_table(m: &Metrics) -> String {
    let mut columns: Vec<&str> = m
        .confusion
        .values()
        .flat_map(|row| row.keys().map(String::as_str))
        .collect();
    columns.sort_unstable();
    columns.dedup();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\n| true kind \\ identified | {} |\n|---|{}",
        columns.join(" | "),
        "---|".repeat(columns.len())
    );
    for (kind, row) in &m.confusion {
        let cells: Vec<String> = columns
            .iter()
            .map(|c| row.get(*c).copied().unwrap_or(0).to_string())
            .collect();
        let _ = writeln!(s, "| {kind} | {} |", cells.join(" | "));
    }
    s
}

/// The distribution of the size error per kind, of the faults identified with the right type:
/// absolute in the kind's units, relative to the true size.
fn error_table(m: &Metrics) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\n| size error | n | mean | median | p90 | max | median relative | p90 relative | max relative |\n|---|---|---|---|---|---|---|---|---|"
    );
    let value = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.5}"));
    let percent = |v: Option<f64>| v.map_or("-".into(), |v| format!("{:.2} %", 100.0 * v));
    for (kind, id) in &m.identification {
        let (a, r) = (&id.abs_error, &id.relative_error);
        let _ = writeln!(
            s,
            "| {kind} | {} | {} | {} | {} | {} | {} | {} | {} |",
            a.count,
            value(a.mean),
            value(a.p50),
            value(a.p90),
            value(a.max),
            percent(r.p50),
            percent(r.p90),
            percent(r.max)
        );
    }
    s
}

/// Writes the report and its plots to `dir`.
pub fn write(dir: &Path, metrics: &Metrics, records: &[RunRecord]) -> anyhow::Result<()> {
    ftc_scenario::output::write(&dir.join("report.md"), markdown(metrics))?;
    let delays: Vec<f64> = records
        .iter()
        .filter_map(|r| Some(r.t_detect? - r.case.fault?.onset_s))
        .collect();
    both(dir, "detection_delay", &Histogram(&delays))?;
    both(dir, "fault_matrix", &HeatMap(metrics))?;
    let periods = oscillation_periods(records);
    if !periods.is_empty() {
        both(dir, "oscillation_detection_periods", &Periods(&periods))?;
    }
    Ok(())
}

/// Each detected oscillatory failure's frequency (Hz), its detection delay in periods, and
/// whether it was a spoiler's (held against its lower stop, it shows half-waves only).
pub fn oscillation_periods(records: &[RunRecord]) -> Vec<(f64, f64, bool)> {
    records
        .iter()
        .filter_map(|r| {
            let f = r.case.fault?;
            let spoiler = f.input.kind() == fcc::inputs::InputKind::Spoiler;
            let periods = (r.t_detect? - f.onset_s) * f.frequency_hz;
            (f.kind == DrawnKind::Oscillatory).then_some((f.frequency_hz, periods, spoiler))
        })
        .collect()
}

/// What drawing on a backend returns.
pub type Drawn<DB> = Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// A plot that draws on any plotters backend (so one function makes the PNG and the SVG).
pub trait Plot {
    /// Draws on `area`.
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Drawn<DB>;
}

struct Histogram<'a>(&'a [f64]);

impl Plot for Histogram<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Drawn<DB> {
        histogram(area, self.0)
    }
}

struct Periods<'a>(&'a [(f64, f64, bool)]);

impl Plot for Periods<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Drawn<DB> {
        periods(area, self.0)
    }
}

struct HeatMap<'a>(&'a Metrics);

impl Plot for HeatMap<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Drawn<DB> {
        heat_map(area, self.0)
    }
}

/// Draws `plot` into `stem.png` and `stem.svg` under `dir`.
pub fn both(dir: &Path, stem: &str, plot: &impl Plot) -> anyhow::Result<()> {
    ensure_font();
    let png = dir.join(format!("{stem}.png"));
    let svg = dir.join(format!("{stem}.svg"));
    {
        let area = BitMapBackend::new(&png, (1000, 640)).into_drawing_area();
        plot.draw(&area)
            .map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
        area.present()
            .map_err(|e| anyhow::anyhow!("{}: {e}", png.display()))?;
    }
    let area = SVGBackend::new(&svg, (1000, 640)).into_drawing_area();
    plot.draw(&area)
        .map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
    area.present()
        .map_err(|e| anyhow::anyhow!("{}: {e}", svg.display()))?;
    Ok(())
}

fn histogram<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, delays: &[f64]) -> Drawn<DB> {
    area.fill(&WHITE)?;
    let max = delays.iter().copied().fold(0.0f64, f64::max).max(0.05);
    let bins = 30usize;
    let width = max / bins as f64;
    let mut counts = vec![0u32; bins];
    for d in delays {
        let k = ((d / width) as usize).min(bins - 1);
        counts[k] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(1).max(1);
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!("Detection delay ({} detected faults)", delays.len()),
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(0.0..max, 0u32..top + top / 10 + 1)?;
    chart
        .configure_mesh()
        .x_desc("delay from onset to first indication (s)")
        .y_desc("faults")
        .label_style(("sans-serif", 14))
        .draw()?;
    chart.draw_series(counts.iter().enumerate().map(|(k, &n)| {
        let x0 = k as f64 * width;
        Rectangle::new([(x0, 0), (x0 + width, n)], BLUE.mix(0.6).filled())
    }))?;
    Ok(())
}

/// Detection delay in periods against frequency, on a logarithmic frequency axis, with the
/// bar of three periods; spoilers in orange.
fn periods<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    points: &[(f64, f64, bool)],
) -> Drawn<DB> {
    area.fill(&WHITE)?;
    let (low, high) = points.iter().fold((f64::INFINITY, 0.0f64), |(l, h), p| {
        (l.min(p.0), h.max(p.0))
    });
    let top = points.iter().map(|p| p.1).fold(3.5f64, f64::max) * 1.1;
    let mut chart = ChartBuilder::on(area)
        .caption(
            format!(
                "Oscillatory failures: detection delay in periods ({} detected)",
                points.len()
            ),
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d((0.8 * low..1.25 * high).log_scale(), 0.0..top)?;
    chart
        .configure_mesh()
        .x_desc("oscillation frequency (Hz)")
        .y_desc("periods from onset to first indication")
        .label_style(("sans-serif", 14))
        .draw()?;
    chart.draw_series(LineSeries::new(
        [(0.8 * low, 3.0), (1.25 * high, 3.0)],
        RED.stroke_width(2),
    ))?;
    for (spoilers, colour, label) in [
        (false, BLUE, "ailerons, elevators, stabilizer, rudder"),
        (
            true,
            RGBColor(230, 120, 0),
            "spoilers (half-waves at their stop)",
        ),
    ] {
        chart
            .draw_series(
                points
                    .iter()
                    .filter(|p| p.2 == spoilers)
                    .map(|&(f, n, _)| Circle::new((f, n), 3, colour.mix(0.6).filled())),
            )?
            .label(label)
            .legend(move |(x, y)| Circle::new((x, y), 4, colour.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;
    Ok(())
}

fn heat_map<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, metrics: &Metrics) -> Drawn<DB> {
    area.fill(&WHITE)?;
    let mut inputs: Vec<&str> = Vec::new();
    let mut kinds: Vec<&str> = Vec::new();
    for f in &metrics.faults {
        if !inputs.contains(&f.input.as_str()) {
            inputs.push(&f.input);
        }
        if !kinds.contains(&f.kind.as_str()) {
            kinds.push(&f.kind);
        }
    }
    let (ni, nk) = (inputs.len().max(1) as i32, kinds.len().max(1) as i32);
    let mut chart = ChartBuilder::on(area)
        .caption("Share of faults detected", ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(160)
        .y_label_area_size(150)
        .build_cartesian_2d((0..ni).into_segmented(), (0..nk).into_segmented())?;
    let name = |names: &[&str], v: &SegmentValue<i32>| match v {
        SegmentValue::CenterOf(i) => names
            .get(*i as usize)
            .map_or(String::new(), |s| s.to_string()),
        _ => String::new(),
    };
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(ni as usize + 1)
        .y_labels(nk as usize + 1)
        .x_label_formatter(&|v| name(&inputs, v))
        .y_label_formatter(&|v| name(&kinds, v))
        .label_style(("sans-serif", 12))
        .x_label_style(
            ("sans-serif", 12)
                .into_font()
                .transform(FontTransform::Rotate90)
                .into_text_style(area)
                .pos(Pos::new(HPos::Right, VPos::Center)),
        )
        .draw()?;
    for f in &metrics.faults {
        let (Some(i), Some(k)) = (
            inputs.iter().position(|s| *s == f.input),
            kinds.iter().position(|s| *s == f.kind),
        ) else {
            continue;
        };
        let (i, k) = (i as i32, k as i32);
        let share = if f.runs == 0 {
            0.0
        } else {
            f.detected as f64 / f.runs as f64
        };
        let colour = RGBColor(
            (255.0 * (1.0 - share)) as u8,
            (200.0 * share + 40.0) as u8,
            60,
        );
        chart.draw_series(std::iter::once(Rectangle::new(
            [
                (SegmentValue::Exact(i), SegmentValue::Exact(k)),
                (SegmentValue::Exact(i + 1), SegmentValue::Exact(k + 1)),
            ],
            colour.filled(),
        )))?;
        chart.draw_series(std::iter::once(Text::new(
            format!("{}/{}", f.detected, f.runs),
            (SegmentValue::CenterOf(i), SegmentValue::CenterOf(k)),
            ("sans-serif", 11)
                .into_font()
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center)),
        )))?;
    }
    Ok(())
}
