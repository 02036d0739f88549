//! `ftc tune`: multi-objective tuning of each FDD channel's free parameters (source document
//! section 2.2: α, β, T or γ, J_th, and the confirmation time) on a campaign's flights.
//!
//! **Recordings.** The campaign's flights are flown once in closed loop with the campaign's FDD;
//! each cycle's commands u and measured positions u_ac (as the FCC received them) are kept.
//! A candidate parameter set is then assessed by replaying those recordings through
//! [`fcc::fdd::FddSystem`] with a bank of that one channel (milliseconds per flight). The
//! approximation: the FDD is open loop with respect to its own decisions until an isolation;
//! after it the closed loop would differ (the reconfiguration acts), so detection delays and
//! false alarms are exact up to the first isolation, and nothing after one is used. Channels
//! are independent under strong isolation, so each is tuned on its own.
//!
//! **Objectives** of a channel, all minimised:
//! 1. detection delay: the mean time from onset to isolation over the recorded faults on the
//!    channel, a missed fault counting as the rest of its run;
//! 2. false alarm rate per flight hour: isolations of the channel in the fault-free exposure of
//!    all recordings (fault-free runs, and faulty runs before their onset);
//! 3. minimum detectable fault: per fault kind, the smallest sampled size above which every
//!    fault was isolated, over the top of the kind's size range (1 when the largest was
//!    missed), averaged over the kinds. Loss of efficiency is left out: a component-level
//!    residual cannot see it (the position is unchanged).
//!
//! **Search: NSGA-II** (Deb et al. 2002), written compactly: real-coded, simulated binary
//! crossover and polynomial mutation, fast non-dominated sorting and crowding distance. It is
//! used rather than a sweep because the space has four continuous dimensions per channel and
//! three objectives: a grid fine enough would cost orders of magnitude more replays than a
//! population that concentrates on the front. β is fixed at 1: (α, β, J_th) and
//! (kα, kβ, kJ_th) give the same decisions, so only α/β and J_th/β are free. Everything draws
//! from one seeded stream per channel: the same seed gives the same front.
//!
//! **The chosen point** of each channel's front: no false alarm first (the practice for
//! flight actuator monitoring: zero false alarms), then the shortest delay, then the smallest
//! detectable fault. It is written as an FDD file (`fdd-tuned.toml`, the format of
//! [`ftc_scenario::fdd_file`]: a scenario's `fdd = "..."`, the HIL and `ftc run` load it) and as the
//! firmware's image (`fdd-tuned.img`).

use std::fmt::Write as _;
use std::path::Path;

use fcc::fdd::config::IsolationConfig;
use fcc::fdd::{ChannelConfig, ChannelSample, EvaluatorConfig, FddConfig, FddSystem};
use fcc::inputs::{Input, InputKind, INPUT_COUNT};
use fcc::time::Instant;
use plotters::coord::Shift;
use plotters::prelude::*;
use rayon::prelude::*;

use crate::campaign::draw::Campaign;
use crate::campaign::report::{both, Drawn, Plot};
use crate::campaign::spec::DrawnKind;
use crate::plant::rng::Rng;
use crate::sim::Simulation;

/// One flight's recording.
#[derive(Clone, Debug)]
pub struct Recording {
    /// The run.
    pub run: usize,
    /// The fault's input, kind, normalised size (size over the top of its range) and onset.
    pub fault: Option<(Input, DrawnKind, f64, f64)>,
    /// Simulated time (s).
    pub duration_s: f64,
    /// Per cycle: commands u and measured positions u_ac of every input.
    pub cycles: Vec<([f32; INPUT_COUNT], [f32; INPUT_COUNT])>,
}

/// Flies run `index` and records it.
pub fn record(campaign: &Campaign, index: usize) -> anyhow::Result<Recording> {
    let mut case = campaign.case(index);
    let (_, loaded) = crate::campaign::run_scenario_text(campaign, &mut case)?;
    let mut sim = Simulation::new(&loaded)?;
    let mut cycles = Vec::with_capacity(sim.total_cycles() as usize);
    while !sim.finished() {
        let r = sim.step();
        cycles.push((r.fcc.commands.into_array(), r.measured_positions));
    }
    let fault = case.fault.map(|f| {
        let top = campaign
            .sizes_for(f.input)
            .of(f.kind)
            .map_or(1.0, |r| r[1])
            .max(1e-12);
        (f.input, f.kind, f.size / top, f.onset_s)
    });
    Ok(Recording {
        run: index,
        fault,
        duration_s: loaded.scenario.duration_s,
        cycles,
    })
}

/// A channel's three objectives (all minimised).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Objectives {
    /// Mean delay from onset to isolation, a miss counting as the rest of its run (s).
    pub delay_s: f64,
    /// False alarms per flight hour.
    pub false_alarms_per_h: f64,
    /// Mean normalised minimum detectable fault.
    pub min_detectable: f64,
}

impl Objectives {
    fn as_array(&self) -> [f64; 3] {
        [self.delay_s, self.false_alarms_per_h, self.min_detectable]
    }
}

/// The channel `base` with the free parameters `x` (see [`bounds`]).
pub fn channel_with(base: &ChannelConfig, x: &[f64; 4]) -> ChannelConfig {
    let mut c = *base;
    let alpha = x[1] as f32;
    c.evaluator = match base.evaluator {
        EvaluatorConfig::SlidingWindow { .. } => EvaluatorConfig::SlidingWindow {
            alpha,
            beta: 1.0,
            window_s: x[2] as f32,
        },
        EvaluatorConfig::Narendra { .. } => EvaluatorConfig::Narendra {
            alpha,
            beta: 1.0,
            gamma: x[2] as f32,
        },
    };
    c.threshold = (f64::from(reference_threshold(base)) * 10f64.powf(x[0])) as f32;
    c.confirmation_s = x[3] as f32;
    c
}

/// The threshold the search is centred on: the base channel's, per unit β.
fn reference_threshold(base: &ChannelConfig) -> f32 {
    let beta = match base.evaluator {
        EvaluatorConfig::SlidingWindow { beta, .. } | EvaluatorConfig::Narendra { beta, .. } => {
            beta
        }
    };
    base.threshold / beta.max(1e-12)
}

/// The box of the free parameters: log₁₀ of J_th over the base's, α/β, T (s) or γ (1/s), and
/// the confirmation time (s).
pub fn bounds(base: &ChannelConfig, ts_s: f64) -> [[f64; 2]; 4] {
    let engine = base.input.kind() == InputKind::Throttle;
    let memory = match base.evaluator {
        // At least two samples; at most what the firmware's window holds.
        EvaluatorConfig::SlidingWindow { .. } => [
            (2.0 * ts_s).max(0.05),
            (fcc::fdd::evaluation::WINDOW_CAPACITY as f64 * ts_s).min(2.0),
        ],
        EvaluatorConfig::Narendra { .. } => [0.2, 10.0],
    };
    [
        [-1.5, 1.5],
        [0.0, 0.1],
        memory,
        [0.0, if engine { 1.0 } else { 0.3 }],
    ]
}

/// Replays every recording through a one-channel bank of `channel`.
pub fn evaluate(channel: &ChannelConfig, ts_s: f32, recordings: &[Recording]) -> Objectives {
    let mut channels = heapless::Vec::new();
    let _ = channels.push(*channel);
    let config = FddConfig {
        ts_s,
        channels,
        isolation: IsolationConfig::Strong,
        signal_timeout_s: 0.1,
        sensors: fcc::fdd::sensors::SensorMonitorConfig::standard(),
        oscillation: fcc::fdd::oscillation::OscillationConfig::standard(ts_s),
        damage: fcc::fdd::damage::DamageConfig::standard(),
    };
    let input = channel.input;
    let period_us = (f64::from(ts_s) * 1e6).round() as u64;
    let ts = f64::from(ts_s);
    let (mut delay_sum, mut faults) = (0.0, 0usize);
    let (mut alarms, mut exposure_s) = (0usize, 0.0);
    let mut by_kind: std::collections::BTreeMap<DrawnKind, Vec<(f64, bool)>> = Default::default();
    for rec in recordings {
        let Ok(mut fdd) = FddSystem::new(&config) else {
            // An invalid candidate is as bad as can be.
            return Objectives {
                delay_s: f64::INFINITY,
                false_alarms_per_h: f64::INFINITY,
                min_detectable: f64::INFINITY,
            };
        };
        let onset = rec.fault.map_or(rec.duration_s, |f| f.3);
        let mine = rec.fault.filter(|f| f.0 == input);
        // Other channels' faults change the closed loop from their onset on: stop there.
        let end = if mine.is_some() {
            rec.duration_s
        } else {
            onset
        };
        let mut isolated_at = None;
        for (k, (u, y)) in rec.cycles.iter().enumerate() {
            let t = k as f64 * ts;
            if t >= end {
                break;
            }
            let sample = ChannelSample {
                command: u[input.index()],
                measured: y[input.index()],
            };
            let status = fdd.step(Instant::of_step(k as u64, period_us), &[sample]);
            if status.first().is_some_and(|s| s.state.excluded()) {
                isolated_at = Some(t);
                break;
            }
        }
        exposure_s += onset.min(rec.duration_s);
        match (mine, isolated_at) {
            (_, Some(t)) if t < onset - 1e-9 => {
                alarms += 1;
                if let Some(f) = mine {
                    faults += 1;
                    delay_sum += rec.duration_s - f.3;
                    by_kind.entry(f.1).or_default().push((f.2, false));
                }
            }
            (Some(f), isolated) => {
                faults += 1;
                delay_sum += isolated.map_or(rec.duration_s, |t| t) - f.3;
                by_kind
                    .entry(f.1)
                    .or_default()
                    .push((f.2, isolated.is_some()));
            }
            (None, _) => {}
        }
    }
    let mut mdf_sum = 0.0;
    let mut kinds = 0usize;
    for (kind, sizes) in &by_kind {
        if *kind == DrawnKind::LossOfEfficiency {
            continue;
        }
        let largest_missed = sizes
            .iter()
            .filter(|s| !s.1)
            .map(|s| s.0)
            .fold(f64::NEG_INFINITY, f64::max);
        let mdf = sizes
            .iter()
            .filter(|s| s.1 && s.0 > largest_missed)
            .map(|s| s.0)
            .fold(f64::INFINITY, f64::min);
        mdf_sum += if mdf.is_finite() { mdf.min(1.0) } else { 1.0 };
        kinds += 1;
    }
    Objectives {
        delay_s: if faults == 0 {
            0.0
        } else {
            delay_sum / faults as f64
        },
        false_alarms_per_h: if exposure_s > 0.0 {
            alarms as f64 / (exposure_s / 3600.0)
        } else {
            0.0
        },
        min_detectable: if kinds == 0 {
            0.0
        } else {
            mdf_sum / kinds as f64
        },
    }
}

fn dominates(a: &[f64; 3], b: &[f64; 3]) -> bool {
    a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y)
}

/// Fast non-dominated sorting: the fronts, best first, as indices into `points`.
pub fn fronts(points: &[[f64; 3]]) -> Vec<Vec<usize>> {
    let n = points.len();
    let mut dominated_by = vec![0usize; n];
    let mut dominates_list = vec![Vec::new(); n];
    for i in 0..n {
        for j in 0..n {
            if dominates(&points[i], &points[j]) {
                dominates_list[i].push(j);
            } else if dominates(&points[j], &points[i]) {
                dominated_by[i] += 1;
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&i| dominated_by[i] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &i in &current {
            for &j in &dominates_list[i] {
                dominated_by[j] -= 1;
                if dominated_by[j] == 0 {
                    next.push(j);
                }
            }
        }
        next.sort_unstable();
        fronts.push(current);
        current = next;
    }
    fronts
}

// `m` is the objective: it indexes every point of the front, not one sequence.
#[allow(clippy::needless_range_loop)]
fn crowding(points: &[[f64; 3]], front: &[usize]) -> Vec<f64> {
    let mut distance = vec![0.0; front.len()];
    for m in 0..3 {
        let mut order: Vec<usize> = (0..front.len()).collect();
        order.sort_by(|&a, &b| points[front[a]][m].total_cmp(&points[front[b]][m]));
        let (lo, hi) = (
            points[front[order[0]]][m],
            points[front[order[order.len() - 1]]][m],
        );
        distance[order[0]] = f64::INFINITY;
        distance[order[order.len() - 1]] = f64::INFINITY;
        let span = hi - lo;
        if !(span.is_finite() && span > 0.0) {
            continue;
        }
        for w in 1..order.len().saturating_sub(1) {
            distance[order[w]] +=
                (points[front[order[w + 1]]][m] - points[front[order[w - 1]]][m]) / span;
        }
    }
    distance
}

/// NSGA-II settings.
#[derive(Clone, Copy, Debug)]
pub struct Search {
    /// Population size (even).
    pub population: usize,
    /// Generations.
    pub generations: usize,
    /// Seed.
    pub seed: u64,
}

/// One channel's front.
#[derive(Clone, Debug)]
pub struct ChannelFront {
    /// The base channel.
    pub base: ChannelConfig,
    /// The non-dominated parameter sets and their objectives.
    pub front: Vec<([f64; 4], Objectives)>,
    /// The chosen point's index in `front`.
    pub chosen: usize,
    /// The base channel's own objectives.
    pub base_objectives: Objectives,
}

/// NSGA-II over one channel's free parameters.
pub fn optimise(
    base: &ChannelConfig,
    ts_s: f32,
    recordings: &[Recording],
    search: &Search,
) -> ChannelFront {
    let b = bounds(base, f64::from(ts_s));
    let mut rng = Rng::new(search.seed, 0x5455_4e45 ^ base.input.index() as u64);
    let n = search.population.max(4) & !1;
    let clamp = |x: &mut [f64; 4]| {
        for (v, r) in x.iter_mut().zip(&b) {
            *v = v.clamp(r[0], r[1]);
        }
    };
    let eval = |x: &[f64; 4]| evaluate(&channel_with(base, x), ts_s, recordings).as_array();
    let mut pop: Vec<[f64; 4]> = (0..n)
        .map(|_| core::array::from_fn(|d| b[d][0] + (b[d][1] - b[d][0]) * rng.uniform_open()))
        .collect();
    // The base's own parameters seed the population, so the front is never worse than it.
    let base_x = {
        let memory = match base.evaluator {
            EvaluatorConfig::SlidingWindow { window_s, .. } => window_s,
            EvaluatorConfig::Narendra { gamma, .. } => gamma,
        };
        let alpha = match base.evaluator {
            EvaluatorConfig::SlidingWindow { alpha, beta, .. }
            | EvaluatorConfig::Narendra { alpha, beta, .. } => alpha / beta.max(1e-12),
        };
        let mut x = [
            0.0,
            f64::from(alpha),
            f64::from(memory),
            f64::from(base.confirmation_s),
        ];
        clamp(&mut x);
        x
    };
    pop[0] = base_x;
    let mut objectives: Vec<[f64; 3]> = pop.iter().map(eval).collect();
    let rank_and_crowd = |objs: &[[f64; 3]]| {
        let mut rank = vec![0usize; objs.len()];
        let mut crowd = vec![0.0; objs.len()];
        for (r, front) in fronts(objs).iter().enumerate() {
            for (&i, d) in front.iter().zip(crowding(objs, front)) {
                rank[i] = r;
                crowd[i] = d;
            }
        }
        (rank, crowd)
    };
    for _ in 0..search.generations {
        let (rank, crowd) = rank_and_crowd(&objectives);
        let better = |i: usize, j: usize| {
            if rank[i] != rank[j] {
                rank[i] < rank[j]
            } else {
                crowd[i] > crowd[j]
            }
        };
        let pick = |rng: &mut Rng| {
            let i = (rng.next_u64() % n as u64) as usize;
            let j = (rng.next_u64() % n as u64) as usize;
            if better(i, j) {
                i
            } else {
                j
            }
        };
        let mut children = Vec::with_capacity(n);
        while children.len() < n {
            let (p1, p2) = (pop[pick(&mut rng)], pop[pick(&mut rng)]);
            let (mut c1, mut c2) = (p1, p2);
            // Simulated binary crossover, η = 15.
            for d in 0..4 {
                if rng.uniform_open() < 0.5 {
                    let u = rng.uniform_open();
                    let beta = if u <= 0.5 {
                        (2.0 * u).powf(1.0 / 16.0)
                    } else {
                        (1.0 / (2.0 * (1.0 - u))).powf(1.0 / 16.0)
                    };
                    c1[d] = 0.5 * ((1.0 + beta) * p1[d] + (1.0 - beta) * p2[d]);
                    c2[d] = 0.5 * ((1.0 - beta) * p1[d] + (1.0 + beta) * p2[d]);
                }
            }
            // Polynomial mutation, η = 20, one dimension in four on average.
            for c in [&mut c1, &mut c2] {
                for d in 0..4 {
                    if rng.uniform_open() < 0.25 {
                        let u = rng.uniform_open();
                        let delta = if u < 0.5 {
                            (2.0 * u).powf(1.0 / 21.0) - 1.0
                        } else {
                            1.0 - (2.0 * (1.0 - u)).powf(1.0 / 21.0)
                        };
                        c[d] += delta * (b[d][1] - b[d][0]);
                    }
                }
                clamp(c);
            }
            children.push(c1);
            children.push(c2);
        }
        let child_objectives: Vec<[f64; 3]> = children.iter().map(eval).collect();
        pop.extend(children);
        objectives.extend(child_objectives);
        let (rank, crowd) = rank_and_crowd(&objectives);
        let mut order: Vec<usize> = (0..pop.len()).collect();
        order.sort_by(|&i, &j| {
            rank[i]
                .cmp(&rank[j])
                .then(crowd[j].total_cmp(&crowd[i]))
                .then(i.cmp(&j))
        });
        order.truncate(n);
        pop = order.iter().map(|&i| pop[i]).collect();
        objectives = order.iter().map(|&i| objectives[i]).collect();
    }
    let first = fronts(&objectives).into_iter().next().unwrap_or_default();
    let mut front: Vec<([f64; 4], Objectives)> = first
        .iter()
        .map(|&i| {
            let o = objectives[i];
            (
                pop[i],
                Objectives {
                    delay_s: o[0],
                    false_alarms_per_h: o[1],
                    min_detectable: o[2],
                },
            )
        })
        .collect();
    front.sort_by(|a, b| {
        a.1.delay_s
            .total_cmp(&b.1.delay_s)
            .then(a.1.min_detectable.total_cmp(&b.1.min_detectable))
    });
    front.dedup_by(|a, b| a.1 == b.1);
    let chosen = (0..front.len())
        .min_by(|&i, &j| {
            let (a, b) = (&front[i].1, &front[j].1);
            a.false_alarms_per_h
                .total_cmp(&b.false_alarms_per_h)
                .then(a.delay_s.total_cmp(&b.delay_s))
                .then(a.min_detectable.total_cmp(&b.min_detectable))
        })
        .unwrap_or(0);
    ChannelFront {
        base: *base,
        front,
        chosen,
        base_objectives: evaluate(base, ts_s, recordings),
    }
}

/// What `ftc tune` produced.
#[derive(Clone, Debug)]
pub struct TuneOutcome {
    /// The tuned FDD configuration.
    pub config: FddConfig,
    /// Each tuned channel's front.
    pub fronts: Vec<ChannelFront>,
    /// Flights recorded and the wall time of recording and of the search (s).
    pub flights: usize,
    /// Wall time of the recordings (s).
    pub record_s: f64,
    /// Wall time of the search (s).
    pub search_s: f64,
}

/// Records the campaign's flights (at most `runs`), tunes the channels of the inputs it
/// fails, writes `fdd-tuned.toml`, `fdd-tuned.img`, `pareto.csv` and the Pareto plot to `out`.
pub fn tune(
    campaign: &Campaign,
    out: &Path,
    runs: Option<usize>,
    threads: usize,
    search: &Search,
) -> anyhow::Result<TuneOutcome> {
    ftc_scenario::output::prepare_dir(out, "--out")?;
    let total = runs.unwrap_or(campaign.file.runs).min(campaign.file.runs);
    let pool = crate::campaign::pool(threads)?;
    let start = std::time::Instant::now();
    let recordings: Vec<Recording> = pool.install(|| {
        (0..total)
            .into_par_iter()
            .map(|i| record(campaign, i))
            .collect::<anyhow::Result<Vec<_>>>()
    })?;
    let record_s = start.elapsed().as_secs_f64();
    let mut case = campaign.case(0);
    let (_, loaded) = crate::campaign::run_scenario_text(campaign, &mut case)?;
    let mut config = loaded.fdd.clone();
    let ts_s = config.ts_s;
    let inputs = &campaign.file.fault.inputs;
    let start = std::time::Instant::now();
    let bases: Vec<ChannelConfig> = config
        .channels
        .iter()
        .filter(|c| inputs.contains(&c.input))
        .copied()
        .collect();
    let fronts: Vec<ChannelFront> = pool.install(|| {
        bases
            .par_iter()
            .map(|base| optimise(base, ts_s, &recordings, search))
            .collect()
    });
    let search_s = start.elapsed().as_secs_f64();
    for f in &fronts {
        if let (Some(slot), Some(point)) = (
            config.channels.iter_mut().find(|c| c.input == f.base.input),
            f.front.get(f.chosen),
        ) {
            *slot = channel_with(&f.base, &point.0);
        }
    }
    config
        .validate()
        .map_err(|e| anyhow::anyhow!("tuned configuration: {e}"))?;
    let file = ftc_scenario::fdd_file::FddFile::from_config(&config);
    let text = format!(
        "# Tuned by ftc tune on campaign {:?} ({} flights, seed {}); see docs/campaign.md.\n{}",
        campaign.file.name,
        total,
        search.seed,
        toml::to_string(&file)?
    );
    ftc_scenario::output::write(&out.join("fdd-tuned.toml"), text)?;
    let mut image = vec![0u8; fcc::fdd::config::MAX_IMAGE_BYTES];
    let len = config
        .write_image(&mut image)
        .map_err(|e| anyhow::anyhow!("tuned configuration image: {e}"))?;
    ftc_scenario::output::write(&out.join("fdd-tuned.img"), &image[..len])?;
    let mut csv = String::from(
        "input,chosen,log10_threshold_ratio,alpha,memory,confirmation_s,threshold,delay_s,false_alarms_per_h,min_detectable\n",
    );
    for f in &fronts {
        for (k, (x, o)) in f.front.iter().enumerate() {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{:e},{},{},{}",
                f.base.input.name(),
                u8::from(k == f.chosen),
                x[0],
                x[1],
                x[2],
                x[3],
                channel_with(&f.base, x).threshold,
                o.delay_s,
                o.false_alarms_per_h,
                o.min_detectable
            );
        }
    }
    ftc_scenario::output::write(&out.join("pareto.csv"), csv)?;
    both(out, "pareto", &ParetoPlot(&fronts))?;
    Ok(TuneOutcome {
        config,
        fronts,
        flights: total,
        record_s,
        search_s,
    })
}

struct ParetoPlot<'a>(&'a [ChannelFront]);

impl Plot for ParetoPlot<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Drawn<DB> {
        area.fill(&WHITE)?;
        let points: Vec<&Objectives> = self
            .0
            .iter()
            .flat_map(|f| f.front.iter().map(|p| &p.1))
            .collect();
        let max_delay = points
            .iter()
            .map(|o| o.delay_s)
            .filter(|d| d.is_finite())
            .fold(0.1f64, f64::max);
        let mut chart = ChartBuilder::on(area)
            .caption(
                "Pareto fronts: delay vs minimum detectable fault (red: false alarms)",
                ("sans-serif", 20),
            )
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..max_delay * 1.05, 0.0..1.05f64)?;
        chart
            .configure_mesh()
            .x_desc("mean delay from onset to isolation (s)")
            .y_desc("minimum detectable fault / top of range")
            .label_style(("sans-serif", 14))
            .draw()?;
        chart.draw_series(points.iter().map(|o| {
            let colour = if o.false_alarms_per_h > 0.0 {
                RED
            } else {
                BLUE
            };
            Circle::new(
                (o.delay_s.min(max_delay), o.min_detectable),
                3,
                colour.filled(),
            )
        }))?;
        chart.draw_series(self.0.iter().filter_map(|f| {
            let o = &f.front.get(f.chosen)?.1;
            Some(Cross::new(
                (o.delay_s.min(max_delay), o.min_detectable),
                7,
                BLACK.stroke_width(2),
            ))
        }))?;
        Ok(())
    }
}
