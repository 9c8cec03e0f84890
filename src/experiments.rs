//! The paper's experiments over many seeds, and the claims of DESIGN §4 as
//! one check each: `tests/claims.rs` and `nestedq reproduce` both call the
//! checks here, so a claim has a single definition. Pure: the CLI owns the
//! threads, the files and the figures; this module only runs one seed of one
//! experiment at a time and aggregates finished records deterministically
//! (records are sorted by seed first, so any order of completion gives the
//! same table).

use std::collections::BTreeMap;

use serde::Serialize;

use crate::choices::{self, Choice, PRIMITIVES};
use crate::config::{Config, LearnerKind};
use crate::error::ConfigError;
use crate::history::Point;
use crate::inspect::{self, Structure};
use crate::paper::{self, FIND_BLUE, FIND_GREEN, NO_LIGHT, POSITION_0, POSITION_14};
use crate::presets;
use crate::sim::Simulation;
use crate::stats::Stats;
use crate::summary::{self, RunSummary};
use crate::world::Placement;

// ---------------------------------------------------------------------------
// The checks, one per claim (DESIGN §4), on one seed's run.

/// Claim 1: every primitive (Q0–Q4) was invoked and returned exactly −1.0
/// every time (Fig. 5).
pub fn primitives_perform_minus_one(stats: &Stats) -> bool {
    (0..PRIMITIVES).all(|u| {
        stats.invocations[u] > 0
            && stats.performance_sum[u] == -(stats.invocations[u] as f64)
            && stats.history.curve(u, stats.steps).iter().all(|p| p.mean.is_none_or(|m| m == -1.0))
    })
}

/// When Q11, Q25, Q9 and Q10 were mastered ([`paper::mastery_step`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mastery {
    pub q11: Option<u64>,
    pub q25: Option<u64>,
    pub q9: Option<u64>,
    pub q10: Option<u64>,
}

impl Mastery {
    pub fn of(stats: &Stats) -> Mastery {
        let at = |u| paper::mastery_step(&stats.history.curve(u, stats.steps));
        Mastery { q11: at(POSITION_0), q25: at(POSITION_14), q9: at(FIND_BLUE), q10: at(FIND_GREEN) }
    }

    /// Claim 2: both spatial skills mastered no later than either find-panel
    /// skill (all four must have been mastered at all).
    pub fn spatial_first(&self) -> bool {
        match (self.q11, self.q25, self.q9, self.q10) {
            (Some(a), Some(b), Some(c), Some(d)) => a.max(b) <= c.min(d),
            _ => false,
        }
    }
}

/// Claim 4 (Fig. 7): in the start state the largest bottom-up response the
/// top level may choose is Q9's (≈ +2) under blue and Q10's (≈ +4) under green.
pub fn bottom_up_peaks(s: &RunSummary) -> bool {
    let Some(bu) = &s.bottom_up else { return false };
    let blue = bu.blue.argmax == FIND_BLUE && (bu.blue.values[FIND_BLUE] - 2.0).abs() < 0.3;
    let green = bu.green.argmax == FIND_GREEN && (bu.green.values[FIND_GREEN] - 4.0).abs() < 0.5;
    blue && green
}

/// Claim 5: Q5 (no light) was tried but never achieved.
pub fn no_light_never_achieved(s: &RunSummary) -> bool {
    s.choices[NO_LIGHT].successes == 0 && s.choices[NO_LIGHT].invocations > 0
}

/// How far below the optimum the greedy reward may be and still count as
/// "close" (claim 6): −0.25 for `eq16`, whose optimum is −0.200.
pub const NEAR_OPTIMUM: f64 = 0.05;
/// The greedy reward below which the flat baseline "does not get there".
pub const FLAT_FAILS_BELOW: f64 = -0.8;

/// Claim 6, nested half: greedy reward per step within [`NEAR_OPTIMUM`] of the
/// optimum (−0.2 for `eq16`, taken as that when the optimum is not known).
pub fn near_optimum(s: &RunSummary) -> bool {
    s.greedy_reward_per_step >= s.optimum_reward_per_step.unwrap_or(-0.2) - NEAR_OPTIMUM
}

/// Claim 6, flat half: the flat learner's greedy reward stays below −0.8.
pub fn flat_fails(f: &RunSummary) -> bool {
    f.greedy_reward_per_step < FLAT_FAILS_BELOW
}

/// Claim 8, second half: every trace of Q9 reaches the blue panel optimally
/// (2 steps when it is at 0, 8 when at 14).
pub fn finds_blue_optimally(s: &RunSummary) -> bool {
    let mut q9 = s.traces.iter().flatten().filter(|t| t.top == FIND_BLUE).peekable();
    q9.peek().is_some() && q9.all(|t| t.reached && t.steps == if paper::target_at_zero(t) { 2 } else { 8 })
}

/// A required pass rate: at least `num/den` of the seeds (rounded up), and
/// at least one seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Need {
    pub num: usize,
    pub den: usize,
}

impl Need {
    /// How many of `n` must pass.
    pub fn of(self, n: usize) -> usize {
        (self.num * n).div_ceil(self.den).max(1)
    }
}

/// The pass rates the claims need; `tests/claims.rs` asserts these too.
pub mod need {
    use super::Need;
    pub const PRIMITIVES: Need = Need { num: 1, den: 1 };
    pub const SPATIAL_FIRST: Need = Need { num: 8, den: 10 };
    pub const FUNCTIONAL_TRACES: Need = Need { num: 8, den: 10 };
    pub const ALL_FOUR_FUNCTIONAL: Need = Need { num: 1, den: 2 };
    pub const EXACT_TRACES: Need = Need { num: 1, den: 4 };
    pub const BOTTOM_UP: Need = Need { num: 9, den: 10 };
    pub const NO_LIGHT: Need = Need { num: 1, den: 1 };
    pub const NEAR_OPTIMUM: Need = Need { num: 9, den: 10 };
    pub const FLAT_FAILS: Need = Need { num: 9, den: 10 };
    /// "Some seeds": at least one.
    pub const ROUTES_ON_9: Need = Need { num: 0, den: 1 };
    pub const TRANSFER_FASTER: Need = Need { num: 8, den: 10 };
    pub const KEEPS_FIND_BLUE: Need = Need { num: 8, den: 10 };
}

// ---------------------------------------------------------------------------
// The experiments, one seed at a time.

/// The paper's experiments as `reproduce` runs them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
pub enum Experiment {
    /// §3.1: `eq16`, nested learner.
    Eq16,
    /// The flat baseline on `eq16`.
    Flat,
    /// §3.2: `routes`.
    Routes,
    /// §3.3: `eq17`, then `eq18` on the same learner.
    Transfer,
    /// §3.3's comparison: `eq18` from scratch.
    Scratch,
}

impl Experiment {
    pub const ALL: [Experiment; 5] =
        [Experiment::Eq16, Experiment::Flat, Experiment::Routes, Experiment::Transfer, Experiment::Scratch];

    pub fn name(self) -> &'static str {
        match self {
            Experiment::Eq16 => "eq16 (nested)",
            Experiment::Flat => "eq16 (flat)",
            Experiment::Routes => "routes",
            Experiment::Transfer => "transfer eq17→eq18",
            Experiment::Scratch => "eq18 from scratch",
        }
    }

    /// The experiment's configuration for `seed`, each phase's length scaled
    /// by `scale` (1 = the preset's default, at least one step per phase).
    pub fn config(self, seed: u64, scale: f64) -> Config {
        let preset = match self {
            Experiment::Eq16 | Experiment::Flat => "eq16",
            Experiment::Routes => "routes",
            Experiment::Transfer => "transfer",
            Experiment::Scratch => "eq18",
        };
        let mut c = presets::preset(preset).expect("the presets exist");
        c.seed = seed;
        if self == Experiment::Flat {
            c.learner.kind = LearnerKind::Flat;
        }
        for p in &mut c.phases {
            p.steps = ((p.steps as f64 * scale).round() as u64).max(1);
        }
        c
    }

    /// Runs one seed.
    pub fn run(self, seed: u64, scale: f64) -> Result<Record, ConfigError> {
        let c = self.config(seed, scale);
        Ok(match self {
            Experiment::Eq16 => Record::Eq16(Box::new(run_eq16(&c)?)),
            Experiment::Flat => Record::Flat(run_flat(&c)?),
            Experiment::Routes => Record::Routes(run_routes(&c)?),
            Experiment::Transfer => Record::Transfer(run_transfer(&c)?),
            Experiment::Scratch => Record::Scratch(run_scratch(&c)?),
        })
    }
}

/// Points per reward-over-time curve.
pub const CURVE_POINTS: u64 = 100;

/// External reward per step over time: `(step at the end of the chunk,
/// mean r_EXT per step in the chunk)`.
pub type RewardCurve = Vec<(u64, f64)>;

/// Runs `steps` steps in `chunks` near-equal chunks, appending each chunk's
/// reward per step to `curve` (chunking does not change the run).
pub fn run_recording(sim: &mut Simulation, steps: u64, chunks: u64, curve: &mut RewardCurve) {
    let chunks = chunks.clamp(1, steps.max(1));
    let mut done = 0;
    for k in 1..=chunks {
        let end = steps * k / chunks;
        let before = (sim.steps(), sim.stats().reward_sum);
        sim.run(end - done);
        done = end;
        let n = sim.steps() - before.0;
        if n > 0 {
            curve.push((sim.steps(), (sim.stats().reward_sum - before.1) / n as f64));
        }
    }
}

/// Runs `config` as [`summary::run`] does (the last 10% is the summary's
/// window), recording the reward curve on the way.
fn run_summarised(config: &Config) -> Result<(Simulation, RunSummary, RewardCurve), ConfigError> {
    let mut sim = Simulation::new(config)?;
    let total = config.total_steps();
    let mut curve = Vec::new();
    run_recording(&mut sim, total - total / 10, CURVE_POINTS * 9 / 10, &mut curve);
    let window = sim.stats().clone();
    run_recording(&mut sim, total / 10, CURVE_POINTS / 10, &mut curve);
    let s = summary::summarize(&sim, &window);
    Ok((sim, s, curve))
}

/// Greedy steps behind the structure graph (Fig. 8a).
pub const STRUCTURE_STEPS: u64 = 10_000;

/// One seed of §3.1 (`eq16`, nested).
#[derive(Debug, Clone, Serialize)]
pub struct Eq16Record {
    pub seed: u64,
    pub summary: RunSummary,
    pub primitives_exact: bool,
    pub mastery: Mastery,
    /// Per choice, its performance curve (Figs. 5–6).
    pub performance: Vec<Vec<Point>>,
    pub reward: RewardCurve,
    /// The greedy hierarchy in use (Fig. 8a).
    pub structure: Structure,
}

pub fn run_eq16(config: &Config) -> Result<Eq16Record, ConfigError> {
    let (sim, summary, reward) = run_summarised(config)?;
    let stats = sim.stats();
    let nested = sim.nested().ok_or_else(|| ConfigError::new("learner.kind", "eq16 runs need the nested learner"))?;
    Ok(Eq16Record {
        seed: config.seed,
        primitives_exact: primitives_perform_minus_one(stats),
        mastery: Mastery::of(stats),
        performance: (0..stats.invocations.len()).map(|u| stats.history.curve(u, stats.steps)).collect(),
        reward,
        structure: inspect::structure(nested, sim.world(), sim.rules(), STRUCTURE_STEPS),
        summary,
    })
}

/// One seed of the flat baseline on `eq16`.
#[derive(Debug, Clone, Serialize)]
pub struct FlatRecord {
    pub seed: u64,
    pub summary: RunSummary,
    pub reward: RewardCurve,
}

pub fn run_flat(config: &Config) -> Result<FlatRecord, ConfigError> {
    let (_, summary, reward) = run_summarised(config)?;
    Ok(FlatRecord { seed: config.seed, summary, reward })
}

/// One seed of §3.2 (`routes`).
#[derive(Debug, Clone, Serialize)]
pub struct RoutesRecord {
    pub seed: u64,
    /// Claim 7 ([`paper::routes_built_on_9`]).
    pub built_on_9: bool,
    pub greedy_reward_per_step: f64,
    pub optimum_reward_per_step: Option<f64>,
}

pub fn run_routes(config: &Config) -> Result<RoutesRecord, ConfigError> {
    let (sim, s) = summary::run(config)?;
    Ok(RoutesRecord {
        seed: config.seed,
        built_on_9: paper::routes_built_on_9(&sim),
        greedy_reward_per_step: s.greedy_reward_per_step,
        optimum_reward_per_step: s.optimum_reward_per_step,
    })
}

/// The part of the `eq18` phase over which transfer and scratch are compared
/// (claim 8): its first tenth (100,000 steps at the default length).
pub fn transfer_window(eq18_steps: u64) -> u64 {
    (eq18_steps / 10).max(1)
}

/// One seed of §3.3 with transfer (`eq17`, then `eq18`).
#[derive(Debug, Clone, Serialize)]
pub struct TransferRecord {
    pub seed: u64,
    /// Reward per step over the first [`transfer_window`] steps of `eq18`.
    pub window_reward: f64,
    /// Claim 8b at the end of that window ([`finds_blue_optimally`]).
    pub keeps_find_blue: bool,
    /// Reward per step over the `eq18` phase, steps counted from its start.
    pub reward: RewardCurve,
}

/// The last phase's steps and what came before it.
fn last_phase(config: &Config) -> (u64, u64) {
    let last = config.phases.last().map_or(0, |p| p.steps);
    (config.total_steps() - last, last)
}

pub fn run_transfer(config: &Config) -> Result<TransferRecord, ConfigError> {
    let (first, last) = last_phase(config);
    let mut sim = Simulation::new(config)?;
    sim.run(first);
    let (window, mut reward) = eq18_phase(&mut sim, last);
    let before = window.0;
    let keeps = finds_blue_optimally(&window.1);
    for p in &mut reward {
        p.0 -= first;
    }
    Ok(TransferRecord { seed: config.seed, window_reward: before, keeps_find_blue: keeps, reward })
}

/// Runs the `eq18` phase: the window first (its reward and a summary at its
/// end), then the rest, recording the curve throughout.
fn eq18_phase(sim: &mut Simulation, steps: u64) -> ((f64, RunSummary), RewardCurve) {
    let w = transfer_window(steps).min(steps);
    let mut curve = Vec::new();
    let start = sim.stats().clone();
    run_recording(sim, w, CURVE_POINTS / 10, &mut curve);
    let window_reward = sim.stats().reward_per_step_since(&start);
    let s = summary::summarize(sim, &start);
    run_recording(sim, steps - w, CURVE_POINTS - CURVE_POINTS / 10, &mut curve);
    ((window_reward, s), curve)
}

/// One seed of `eq18` learned from scratch.
#[derive(Debug, Clone, Serialize)]
pub struct ScratchRecord {
    pub seed: u64,
    pub window_reward: f64,
    pub reward: RewardCurve,
}

pub fn run_scratch(config: &Config) -> Result<ScratchRecord, ConfigError> {
    let mut sim = Simulation::new(config)?;
    let ((window_reward, _), reward) = eq18_phase(&mut sim, config.total_steps());
    Ok(ScratchRecord { seed: config.seed, window_reward, reward })
}

/// What one seed of one experiment produced.
#[derive(Debug, Clone, Serialize)]
pub enum Record {
    Eq16(Box<Eq16Record>),
    Flat(FlatRecord),
    Routes(RoutesRecord),
    Transfer(TransferRecord),
    Scratch(ScratchRecord),
}

impl Record {
    pub fn seed(&self) -> u64 {
        match self {
            Record::Eq16(r) => r.seed,
            Record::Flat(r) => r.seed,
            Record::Routes(r) => r.seed,
            Record::Transfer(r) => r.seed,
            Record::Scratch(r) => r.seed,
        }
    }
}

/// Every record of a reproduction, by experiment, each sorted by seed.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Results {
    pub eq16: Vec<Eq16Record>,
    pub flat: Vec<FlatRecord>,
    pub routes: Vec<RoutesRecord>,
    pub transfer: Vec<TransferRecord>,
    pub scratch: Vec<ScratchRecord>,
}

impl Results {
    /// Sorts the records (in any order) into a deterministic whole.
    pub fn collect(records: impl IntoIterator<Item = Record>) -> Results {
        let mut r = Results::default();
        for rec in records {
            match rec {
                Record::Eq16(x) => r.eq16.push(*x),
                Record::Flat(x) => r.flat.push(x),
                Record::Routes(x) => r.routes.push(x),
                Record::Transfer(x) => r.transfer.push(x),
                Record::Scratch(x) => r.scratch.push(x),
            }
        }
        r.eq16.sort_by_key(|x| x.seed);
        r.flat.sort_by_key(|x| x.seed);
        r.routes.sort_by_key(|x| x.seed);
        r.transfer.sort_by_key(|x| x.seed);
        r.scratch.sort_by_key(|x| x.seed);
        r
    }

    /// Runs every experiment for every seed, one after the other (the CLI
    /// does the same jobs in parallel; the results are identical).
    pub fn run_serial(seeds: &[u64], scale: f64) -> Result<Results, ConfigError> {
        let mut records = Vec::new();
        for e in Experiment::ALL {
            for &s in seeds {
                records.push(e.run(s, scale)?);
            }
        }
        Ok(Results::collect(records))
    }
}

// ---------------------------------------------------------------------------
// Aggregation.

/// Mean and spread of some numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    pub n: usize,
    pub mean: f64,
    /// Sample standard deviation (0 for a single value).
    pub sd: f64,
    pub min: f64,
    pub max: f64,
}

impl Spread {
    /// `None` for no values.
    pub fn of(values: &[f64]) -> Option<Spread> {
        let n = values.len();
        if n == 0 {
            return None;
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let var = if n > 1 { values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64 } else { 0.0 };
        let (min, max) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        Some(Spread { n, mean, sd: var.sqrt(), min, max })
    }

    /// "mean ± sd" with `decimals` decimals.
    pub fn text(&self, decimals: usize) -> String {
        format!("{:.*} ± {:.*}", decimals, self.mean, decimals, self.sd)
    }
}

/// "mean ± sd" of `values`, or "–" when there are none.
pub fn spread_text(values: &[f64], decimals: usize) -> String {
    Spread::of(values).map_or_else(|| "–".into(), |s| s.text(decimals))
}

/// Pointwise mean and spread over seeds of curves that share their x values
/// (the same steps give the same buckets); points no seed has are `None`.
pub fn band(curves: &[Vec<(u64, Option<f64>)>]) -> Vec<(u64, Option<Spread>)> {
    let len = curves.iter().map(Vec::len).max().unwrap_or(0);
    (0..len)
        .map(|i| {
            let x = curves.iter().find_map(|c| c.get(i).map(|p| p.0)).unwrap_or(0);
            let ys: Vec<f64> = curves.iter().filter_map(|c| c.get(i).and_then(|p| p.1)).collect();
            (x, Spread::of(&ys))
        })
        .collect()
}

/// The performance curve of choice `u` over the seeds, as [`band`] takes it.
pub fn performance_band(eq16: &[Eq16Record], u: Choice) -> Vec<(u64, Option<Spread>)> {
    let curves: Vec<Vec<(u64, Option<f64>)>> =
        eq16.iter().map(|r| r.performance[u].iter().map(|p| (p.start, p.mean)).collect()).collect();
    band(&curves)
}

/// A reward curve family as [`band`] takes it.
pub fn reward_band(curves: &[&RewardCurve]) -> Vec<(u64, Option<Spread>)> {
    let curves: Vec<Vec<(u64, Option<f64>)>> =
        curves.iter().map(|c| c.iter().map(|&(x, y)| (x, Some(y))).collect()).collect();
    band(&curves)
}

/// The labels of the four traces of Tables 1–4, in [`paper::shapes`] order.
pub fn trace_labels(s: &RunSummary) -> Vec<String> {
    paper::shapes(s).into_iter().map(|(l, _)| l).collect()
}

/// One trace's shape and how often it occurred.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShapeCount {
    /// The depth-2 commands, e.g. "Q11 Q25".
    pub sequence: String,
    pub functional: bool,
    pub exact: bool,
    pub seeds: usize,
}

/// For each of the four traces ("Q9 World1", …), which depth-2 sequences
/// occurred over the seeds, most common first (ties by sequence).
pub fn shape_counts(eq16: &[Eq16Record]) -> Vec<(String, Vec<ShapeCount>)> {
    let mut by: BTreeMap<String, BTreeMap<(String, bool, bool), usize>> = BTreeMap::new();
    for r in eq16 {
        for t in r.summary.traces.iter().flatten() {
            let label = format!("Q{} {}", t.top, t.world);
            let sh = paper::shape(t);
            *by.entry(label).or_default().entry((paper::second_level_text(t), sh.functional, sh.exact)).or_default() +=
                1;
        }
    }
    by.into_iter()
        .map(|(label, m)| {
            let mut v: Vec<ShapeCount> = m
                .into_iter()
                .map(|((sequence, functional, exact), seeds)| ShapeCount { sequence, functional, exact, seeds })
                .collect();
            v.sort_by(|a, b| b.seeds.cmp(&a.seeds).then_with(|| a.sequence.cmp(&b.sequence)));
            (label, v)
        })
        .collect()
}

/// The signature of a run's four traces: their depth-2 sequences.
fn signature(s: &RunSummary) -> Vec<String> {
    s.traces.iter().flatten().map(paper::second_level_text).collect()
}

/// The index in `eq16` of a typical seed: one whose four traces together are
/// the most common combination (ties: the lowest seed).
pub fn typical(eq16: &[Eq16Record]) -> Option<usize> {
    let mut counts: BTreeMap<Vec<String>, usize> = BTreeMap::new();
    for r in eq16 {
        *counts.entry(signature(&r.summary)).or_default() += 1;
    }
    let best = counts.values().copied().max()?;
    eq16.iter().position(|r| counts[&signature(&r.summary)] == best)
}

/// The paper's trace table (Tables 1–4) of one trace summary.
pub fn trace_table(t: &crate::summary::TraceSummary) -> String {
    let mut s = String::from("Level Down\tCommand\tComments\n");
    for (i, c) in t.commands.iter().enumerate() {
        let mut comment = choices::description(c.choice);
        if t.reached && i + 1 == t.commands.len() {
            comment.push_str(" and at goal");
        }
        s.push_str(&format!("{}\t{}> Q{}\t{}\n", c.depth, "-".repeat(c.depth), c.choice, comment));
    }
    s
}

// ---------------------------------------------------------------------------
// The claims table.

/// One row of the claims table: one check of one claim over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimRow {
    /// The claim's number in DESIGN §4.
    pub claim: u8,
    pub check: String,
    pub paper: String,
    /// What was measured besides the pass count.
    pub measured: String,
    pub passed: usize,
    pub total: usize,
    pub needed: usize,
}

impl ClaimRow {
    pub fn pass(&self) -> bool {
        self.total > 0 && self.passed >= self.needed
    }
}

fn row(claim: u8, check: &str, paper: &str, measured: String, passed: usize, total: usize, need: Need) -> ClaimRow {
    ClaimRow { claim, check: check.into(), paper: paper.into(), measured, passed, total, needed: need.of(total) }
}

fn count<T>(xs: &[T], f: impl Fn(&T) -> bool) -> usize {
    xs.iter().filter(|x| f(x)).count()
}

/// Every claim of DESIGN §4, as measured in `r`. Claim 7 is listed whatever it
/// measures; nothing here is tuned to pass.
pub fn claims(r: &Results) -> Vec<ClaimRow> {
    let e = &r.eq16;
    let n = e.len();
    let prim_means: Vec<f64> =
        e.iter().flat_map(|x| (0..PRIMITIVES).filter_map(|u| x.summary.choices[u].mean_performance)).collect();
    let spatial: Vec<f64> = e.iter().filter_map(|x| Some(x.mastery.q11?.max(x.mastery.q25?) as f64)).collect();
    let panels: Vec<f64> = e.iter().filter_map(|x| Some(x.mastery.q9?.min(x.mastery.q10?) as f64)).collect();
    let functional: Vec<f64> = e.iter().map(|x| paper::functional_count(&x.summary) as f64).collect();
    let exact: Vec<f64> = e.iter().map(|x| paper::exact_count(&x.summary) as f64).collect();
    let b = |blue: bool, u: Choice| -> Vec<f64> {
        e.iter()
            .filter_map(|x| {
                x.summary.bottom_up.as_ref().map(|b| if blue { b.blue.values[u] } else { b.green.values[u] })
            })
            .collect()
    };
    let q5: Vec<f64> = e.iter().map(|x| x.summary.choices[NO_LIGHT].invocations as f64).collect();
    let greedy: Vec<f64> = e.iter().map(|x| x.summary.greedy_reward_per_step).collect();
    let optimum = e.iter().find_map(|x| x.summary.optimum_reward_per_step);
    let flat: Vec<f64> = r.flat.iter().map(|x| x.summary.greedy_reward_per_step).collect();
    let tw: Vec<f64> = r.transfer.iter().map(|x| x.window_reward).collect();
    let sw: Vec<f64> = r.scratch.iter().map(|x| x.window_reward).collect();
    let faster = r
        .transfer
        .iter()
        .filter(|t| r.scratch.iter().any(|s| s.seed == t.seed && t.window_reward > s.window_reward))
        .count();
    let q5_achieved: u64 = e.iter().map(|x| x.summary.choices[NO_LIGHT].successes).sum();
    vec![
        row(
            1,
            "primitives (Q0–Q4) return exactly −1.0 on every invocation",
            "“the primitive actions responded consistently with a performance of −1.0” (Fig. 5)",
            format!("mean performance of Q0–Q4: {}", spread_text(&prim_means, 3)),
            count(e, |x| x.primitives_exact),
            n,
            need::PRIMITIVES,
        ),
        row(
            2,
            "Q11 and Q25 mastered no later than Q9 and Q10",
            "“The first skills mastered were … Q11 and Q25”; Q9, Q10 “subsequently mastered” (Figs. 5–6)",
            format!(
                "mastered at step: later of Q11/Q25 {}; earlier of Q9/Q10 {}",
                spread_text(&spatial, 0),
                spread_text(&panels, 0)
            ),
            count(e, |x| x.mastery.spatial_first()),
            n,
            need::SPATIAL_FIRST,
        ),
        row(
            3,
            "traces of Q9/Q10 from cell 10 search optimally through sub-skills (2 steps to 0, 8 to 14, depth ≥ 3)",
            "Tables 1–4",
            format!("functional traces per seed: {} of 4", spread_text(&functional, 2)),
            functional.iter().sum::<f64>() as usize,
            4 * n,
            need::FUNCTIONAL_TRACES,
        ),
        row(
            3,
            "seeds with all four traces functional",
            "Tables 1–4",
            format!("functional traces per seed: {} of 4", spread_text(&functional, 2)),
            count(e, |x| paper::functional_count(&x.summary) == 4),
            n,
            need::ALL_FOUR_FUNCTIONAL,
        ),
        row(
            3,
            "traces exactly the paper's (Q11 to reach 0, then Q25 to reach 14)",
            "Tables 1–4",
            format!("exact traces per seed: {} of 4", spread_text(&exact, 2)),
            exact.iter().sum::<f64>() as usize,
            4 * n,
            need::EXACT_TRACES,
        ),
        row(
            4,
            "in the start state argmax B is Q9 (≈ +2) under blue and Q10 (≈ +4) under green",
            "“the predominant bottom-up response for the green signal corresponded to Q10 … for the blue signal … Q9” (Fig. 7)",
            format!(
                "B of Q9 under blue {}; B of Q10 under green {}",
                spread_text(&b(true, FIND_BLUE), 2),
                spread_text(&b(false, FIND_GREEN), 2)
            ),
            count(e, |x| bottom_up_peaks(&x.summary)),
            n,
            need::BOTTOM_UP,
        ),
        row(
            5,
            "Q5 (no light) invoked but never achieved",
            "“Q5, find no signal light could never be learned”",
            format!("Q5 invocations per seed {}; achieved {q5_achieved} times in all", spread_text(&q5, 0)),
            count(e, |x| no_light_never_achieved(&x.summary)),
            n,
            need::NO_LIGHT,
        ),
        row(
            6,
            "nested greedy reward per step within 0.05 of the optimum",
            "the animat learns to “maximize its rewards over time” (§3.1)",
            format!(
                "greedy reward per step {} (optimum {})",
                spread_text(&greedy, 3),
                optimum.map_or_else(|| "unknown".into(), |o| format!("{o:.3}"))
            ),
            count(e, |x| near_optimum(&x.summary)),
            n,
            need::NEAR_OPTIMUM,
        ),
        row(
            6,
            "flat Q-learner's greedy reward per step stays below −0.8",
            "a monolithic evaluation function “would have a constantly changing correct action. Such a moving target would make convergence impossible” (§3.1)",
            format!("flat greedy reward per step {}", spread_text(&flat, 3)),
            count(&r.flat, |x| flat_fails(&x.summary)),
            r.flat.len(),
            need::FLAT_FAILS,
        ),
        row(
            7,
            "routes: Q15 or Q25 calls Q20 (cell 9) and then one step",
            "“Skills Q15 and Q25 then learned to use Q20 to arrive close to their goal” (§3.2, Fig. 9)",
            format!("seeds built on Q20: {} of {}", count(&r.routes, |x| x.built_on_9), r.routes.len()),
            count(&r.routes, |x| x.built_on_9),
            r.routes.len(),
            need::ROUTES_ON_9,
        ),
        row(
            8,
            "first tenth of eq18 after eq17 earns more per step than eq18 from scratch",
            "“With most of the control strategy already learned from the previous task …” (§3.3)",
            format!(
                "reward per step in that window: transfer {}, scratch {}",
                spread_text(&tw, 3),
                spread_text(&sw, 3)
            ),
            faster,
            r.transfer.len(),
            need::TRANSFER_FASTER,
        ),
        row(
            8,
            "Q9 still finds the blue panel optimally after the switch",
            "the hierarchy of Fig. 10(a) is extended, not relearned (Fig. 10(b))",
            format!("seeds keeping Q9: {} of {}", count(&r.transfer, |x| x.keeps_find_blue), r.transfer.len()),
            count(&r.transfer, |x| x.keeps_find_blue),
            r.transfer.len(),
            need::KEEPS_FIND_BLUE,
        ),
    ]
}

// ---------------------------------------------------------------------------
// Reference values.

/// The optimum reward per step of each task (relative value iteration over
/// the belief, [`crate::optimum`]), for the report's reference table.
pub fn optimum_table() -> Vec<(String, Option<f64>)> {
    let mut out = Vec::new();
    let mut add = |label: &str, preset: &str, placement: Option<Placement>| {
        let mut c = presets::preset(preset).expect("the presets exist");
        if let Some(p) = placement {
            c.world.after_completion = p;
        }
        let rules = &c.phases.last().expect("presets have phases").rules;
        out.push((label.to_string(), crate::optimum::optimal_reward_per_step(&c.world, rules).ok()));
    };
    add("eq16 (Eq. 16), reset to start after completion (the default)", "eq16", None);
    add("eq16, no reset (`stay`)", "eq16", Some(Placement::Stay));
    add("eq16, reset to a random cell", "eq16", Some(Placement::Random));
    add("eq17 (Eq. 17)", "eq17", None);
    add("eq18 (Eq. 18), also the second phase of transfer", "eq18", None);
    add("routes (§3.2)", "routes", None);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn need_rounds_up_and_asks_for_at_least_one_seed() {
        assert_eq!(need::FUNCTIONAL_TRACES.of(40), 32);
        assert_eq!(need::ALL_FOUR_FUNCTIONAL.of(10), 5);
        assert_eq!(need::EXACT_TRACES.of(40), 10);
        assert_eq!(need::BOTTOM_UP.of(10), 9);
        assert_eq!(need::BOTTOM_UP.of(20), 18);
        assert_eq!(need::ROUTES_ON_9.of(20), 1);
        assert_eq!(need::PRIMITIVES.of(5), 5);
    }

    #[test]
    fn spread_is_mean_and_sample_deviation() {
        let s = Spread::of(&[1.0, 2.0, 3.0]).unwrap();
        assert_eq!((s.n, s.mean, s.sd, s.min, s.max), (3, 2.0, 1.0, 1.0, 3.0));
        assert_eq!(Spread::of(&[]), None);
        assert_eq!(Spread::of(&[5.0]).unwrap().sd, 0.0);
    }

    #[test]
    fn band_is_pointwise_over_seeds_and_skips_missing_points() {
        let b = band(&[vec![(0, Some(1.0)), (10, None)], vec![(0, Some(3.0)), (10, Some(4.0))]]);
        assert_eq!(b.len(), 2);
        assert_eq!(b[0].1.unwrap().mean, 2.0);
        assert_eq!((b[1].0, b[1].1.unwrap().n, b[1].1.unwrap().mean), (10, 1, 4.0));
    }

    #[test]
    fn chunked_runs_cover_every_step_once() {
        let c = Experiment::Eq16.config(1, 0.001);
        let mut sim = Simulation::new(&c).unwrap();
        let mut curve = Vec::new();
        run_recording(&mut sim, 1_005, 100, &mut curve);
        assert_eq!(sim.steps(), 1_005);
        assert_eq!(curve.len(), 100);
        assert_eq!(curve.last().unwrap().0, 1_005);
    }
}
