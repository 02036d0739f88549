//! The series a run plots, decimated as they are recorded, so that their memory is constant in
//! the flight's length and the plots look as if every cycle were drawn.
//!
//! A [`MinMaxSeries`] keeps at most [`PLOT_BUCKETS`] buckets of equal width in samples; each
//! bucket keeps its smallest and its largest value with the time each occurred. When the
//! buckets are all full, neighbours are merged pairwise and the width doubles, so a bucket
//! always covers `width` consecutive samples (the last one up to that many) and a flight of n
//! cycles keeps between `PLOT_BUCKETS / 2` and `PLOT_BUCKETS` buckets once n passes
//! `PLOT_BUCKETS`. Drawn in time order, the two extremes of each bucket trace the envelope of
//! the whole series: no peak is lost, and a series of up to `2 · PLOT_BUCKETS` samples keeps
//! every one (a bucket of two samples holds both as its extremes), so short runs plot exactly
//! as before.
//!
//! NaN (an unmonitored channel, a lost signal) is never an extreme: a bucket keeps the
//! extremes of its numbers, and a bucket of NaN alone is drawn as one NaN point.

use fcc::inputs::Input;

use crate::sim::run::CycleRecord;

/// Buckets a series keeps at most: more than the plots' width in pixels (1,200), so a pixel
/// column gets at least one bucket's extremes.
pub const PLOT_BUCKETS: usize = 4096;

/// A sample of a series: time (s) and value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Time (s).
    pub t: f64,
    /// Value.
    pub v: f64,
}

/// Consecutive samples summarised by their extremes.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Bucket {
    samples: u64,
    /// The first sample's time, for a bucket of NaN alone.
    first_t: f64,
    /// The smallest number and its time; NaN while the bucket has none.
    lo: Point,
    /// The largest number and its time; NaN while the bucket has none.
    hi: Point,
}

impl Bucket {
    fn of(t: f64, v: f64) -> Bucket {
        let point = Point { t, v };
        Bucket {
            samples: 1,
            first_t: t,
            lo: point,
            hi: point,
        }
    }

    fn add(&mut self, t: f64, v: f64) {
        self.samples += 1;
        let point = Point { t, v };
        // Strict comparisons: of equal extremes the earlier is kept.
        if !v.is_nan() && (self.lo.v.is_nan() || v < self.lo.v) {
            self.lo = point;
        }
        if !v.is_nan() && (self.hi.v.is_nan() || v > self.hi.v) {
            self.hi = point;
        }
    }

    /// This bucket followed by `next`.
    fn merged(self, next: &Bucket) -> Bucket {
        let mut merged = self;
        merged.samples += next.samples;
        if !next.lo.v.is_nan() && (merged.lo.v.is_nan() || next.lo.v < merged.lo.v) {
            merged.lo = next.lo;
        }
        if !next.hi.v.is_nan() && (merged.hi.v.is_nan() || next.hi.v > merged.hi.v) {
            merged.hi = next.hi;
        }
        merged
    }

    /// Its extremes in time order (one point when they are the same sample).
    fn points(&self) -> impl Iterator<Item = Point> {
        let (first, second) = if self.lo.v.is_nan() {
            (
                Point {
                    t: self.first_t,
                    v: f64::NAN,
                },
                None,
            )
        } else if self.lo.t == self.hi.t {
            (self.lo, None)
        } else if self.lo.t < self.hi.t {
            (self.lo, Some(self.hi))
        } else {
            (self.hi, Some(self.lo))
        };
        std::iter::once(first).chain(second)
    }
}

/// One plotted series, decimated to at most a fixed number of buckets (see the module's doc).
#[derive(Clone, Debug, PartialEq)]
pub struct MinMaxSeries {
    buckets: Vec<Bucket>,
    capacity: usize,
    /// Samples a full bucket holds.
    width: u64,
    last_t: Option<f64>,
}

impl Default for MinMaxSeries {
    fn default() -> Self {
        MinMaxSeries::with_buckets(PLOT_BUCKETS)
    }
}

impl MinMaxSeries {
    /// A series of at most `capacity` buckets (rounded up to an even number, at least 2).
    pub fn with_buckets(capacity: usize) -> MinMaxSeries {
        let capacity = capacity.max(2).next_multiple_of(2);
        MinMaxSeries {
            buckets: Vec::with_capacity(capacity),
            capacity,
            width: 1,
            last_t: None,
        }
    }

    /// Appends the sample `v` at time `t` (samples come in time order).
    pub fn push(&mut self, t: f64, v: f64) {
        self.last_t = Some(t);
        match self.buckets.last_mut() {
            Some(last) if last.samples < self.width => last.add(t, v),
            _ => {
                if self.buckets.len() >= self.capacity {
                    self.halve();
                }
                self.buckets.push(Bucket::of(t, v));
            }
        }
    }

    /// Merges neighbouring buckets pairwise: every bucket was full, so every merged one is.
    fn halve(&mut self) {
        self.buckets = self
            .buckets
            .chunks(2)
            .filter_map(|pair| pair.iter().copied().reduce(|a, b| a.merged(&b)))
            .collect();
        self.width *= 2;
    }

    /// The points to draw: each bucket's extremes, in time order.
    pub fn points(&self) -> impl Iterator<Item = Point> + '_ {
        self.buckets.iter().flat_map(Bucket::points)
    }

    /// The values of [`MinMaxSeries::points`].
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.points().map(|p| p.v)
    }

    /// The first and the last sample's times, if there is a sample.
    pub fn span_s(&self) -> Option<(f64, f64)> {
        Some((self.buckets.first()?.first_t, self.last_t?))
    }

    /// Buckets held.
    pub fn buckets(&self) -> usize {
        self.buckets.len()
    }
}

/// The series a Fig. 7-style plot shows for one input.
#[derive(Clone, Debug, Default)]
pub struct ChannelTrace {
    /// Command u (deg).
    pub u_deg: MinMaxSeries,
    /// Measured position u_ac (deg).
    pub u_ac_deg: MinMaxSeries,
    /// Evaluation θ.
    pub theta: MinMaxSeries,
    /// Threshold J_th.
    pub threshold: MinMaxSeries,
}

impl ChannelTrace {
    /// Appends a cycle of input `input`.
    pub fn push(&mut self, record: &CycleRecord, input: Input) {
        let t = record.t_s;
        self.u_deg
            .push(t, f64::from(record.fcc.commands[input]).to_degrees());
        self.u_ac_deg.push(
            t,
            f64::from(record.measured_positions[input.index()]).to_degrees(),
        );
        let channel = record.fcc.status.channels[input];
        self.theta
            .push(t, channel.map_or(f64::NAN, |c| f64::from(c.theta)));
        self.threshold
            .push(t, channel.map_or(f64::NAN, |c| f64::from(c.threshold)));
    }

    /// The time axis: the first and last cycle's times.
    pub fn span_s(&self) -> (f64, f64) {
        self.u_deg.span_s().unwrap_or((0.0, 1.0))
    }
}

/// The aircraft's attitude, altitude and airspeed over the run.
#[derive(Clone, Debug, Default)]
pub struct FlightTrace {
    /// Bank (deg).
    pub bank_deg: MinMaxSeries,
    /// Pitch (deg).
    pub pitch_deg: MinMaxSeries,
    /// Heading (deg).
    pub heading_deg: MinMaxSeries,
    /// Altitude (m).
    pub altitude_m: MinMaxSeries,
    /// CAS (m/s).
    pub cas_mps: MinMaxSeries,
}

impl FlightTrace {
    /// Appends a cycle.
    pub fn push(&mut self, record: &CycleRecord) {
        let (t, p) = (record.t_s, &record.plant);
        self.bank_deg.push(t, p.euler_rad[0].to_degrees());
        self.pitch_deg.push(t, p.euler_rad[1].to_degrees());
        self.heading_deg.push(t, p.euler_rad[2].to_degrees());
        self.altitude_m.push(t, p.altitude_m);
        self.cas_mps.push(t, p.calibrated_airspeed_mps);
    }

    /// The time axis: the first and last cycle's times.
    pub fn span_s(&self) -> (f64, f64) {
        self.bank_deg.span_s().unwrap_or((0.0, 1.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn points(series: &MinMaxSeries) -> Vec<(f64, f64)> {
        series.points().map(|p| (p.t, p.v)).collect()
    }

    fn series_of(capacity: usize, values: &[f64]) -> MinMaxSeries {
        let mut series = MinMaxSeries::with_buckets(capacity);
        for (k, &v) in values.iter().enumerate() {
            series.push(k as f64, v);
        }
        series
    }

    #[test]
    fn up_to_twice_the_buckets_every_sample_is_kept() {
        // Four buckets: 4 samples one each, then 8 two each (both samples are the extremes).
        let values = [3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0];
        let series = series_of(4, &values);
        assert_eq!(series.buckets(), 4);
        let expected: Vec<(f64, f64)> = values
            .iter()
            .enumerate()
            .map(|(k, &v)| (k as f64, v))
            .collect();
        assert_eq!(points(&series), expected);
    }

    #[test]
    fn each_bucket_keeps_its_min_and_max_in_time_order() {
        // The ninth sample halves the four buckets of two into two of four:
        // t 0..3 = [3, 1, 4, 1]: min 1 at t 1 (the earlier of the two 1s), max 4 at t 2;
        // t 4..7 = [5, 9, 2, 6]: max 9 at t 5, then min 2 at t 6; then t 8 alone: 5.
        let series = series_of(4, &[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0, 6.0, 5.0]);
        assert_eq!(series.buckets(), 3);
        assert_eq!(
            points(&series),
            vec![(1.0, 1.0), (2.0, 4.0), (5.0, 9.0), (6.0, 2.0), (8.0, 5.0)]
        );
        assert_eq!(series.span_s(), Some((0.0, 8.0)));
    }

    #[test]
    fn nan_is_never_an_extreme_and_a_bucket_of_nan_alone_is_one_nan_point() {
        // Two buckets of two after the fifth sample halves four of one:
        // [NaN, 2] -> 2 at t 1; [NaN, NaN] -> NaN at t 2; then t 4 alone: -1.
        let series = series_of(4, &[f64::NAN, 2.0, f64::NAN, f64::NAN, -1.0]);
        let got = points(&series);
        assert_eq!(got.len(), 3);
        assert_eq!(got[0], (1.0, 2.0));
        assert_eq!(got[1].0, 2.0);
        assert!(got[1].1.is_nan());
        assert_eq!(got[2], (4.0, -1.0));
    }

    #[test]
    fn a_long_flight_keeps_a_bounded_number_of_points_and_its_extremes() {
        // 400 Hz for ten hours: a sine of period 1,000 samples, with one spike at sample
        // 7,777,777 of +50 and one at 12,345,678 of -50.
        let n = 14_400_000u64;
        let mut series = MinMaxSeries::default();
        for k in 0..n {
            let v = match k {
                7_777_777 => 50.0,
                12_345_678 => -50.0,
                _ => (k as f64 * std::f64::consts::TAU / 1000.0).sin(),
            };
            series.push(k as f64 / 400.0, v);
        }
        assert!(series.buckets() <= PLOT_BUCKETS);
        assert!(series.buckets() > PLOT_BUCKETS / 2);
        let points: Vec<Point> = series.points().collect();
        assert!(points.len() <= 2 * PLOT_BUCKETS);
        let max = points.iter().max_by(|a, b| a.v.total_cmp(&b.v)).unwrap();
        let min = points.iter().min_by(|a, b| a.v.total_cmp(&b.v)).unwrap();
        assert_eq!((max.t, max.v), (7_777_777.0 / 400.0, 50.0));
        assert_eq!((min.t, min.v), (12_345_678.0 / 400.0, -50.0));
        assert!(points.windows(2).all(|w| w[0].t < w[1].t));
        assert_eq!(series.span_s(), Some((0.0, (n - 1) as f64 / 400.0)));
    }
}
