//! The paper's experiments, one seed at a time, and the record each seed
//! leaves: what the claims check and the figures draw, gathered into
//! [`Results`] sorted by seed.

use serde::Serialize;

use super::claims::{self, Mastery};
use crate::config::{Config, LearnerKind, Setting};
use crate::error::ConfigError;
use crate::history::Point;
use crate::inspect::{self, Structure};
use crate::presets;
use crate::sim::Simulation;
use crate::summary::{self, RunSummary};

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

    /// Every experiment, the longest-running first: jobs scheduled in this
    /// order on several threads end with short ones.
    pub const HEAVIEST_FIRST: [Experiment; 5] =
        [Experiment::Transfer, Experiment::Eq16, Experiment::Flat, Experiment::Scratch, Experiment::Routes];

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
    pub fn config(self, seed: u64, scale: f64, setting: Setting) -> Config {
        let preset = match self {
            Experiment::Eq16 | Experiment::Flat => "eq16",
            Experiment::Routes => "routes",
            Experiment::Transfer => "transfer",
            Experiment::Scratch => "eq18",
        };
        let mut c = presets::preset(preset).expect("the presets exist").under(setting);
        c.seed = seed;
        if self == Experiment::Flat {
            c.learner.kind = LearnerKind::Flat;
        }
        for p in &mut c.phases {
            p.steps = ((p.steps as f64 * scale).round() as u64).max(1);
        }
        c
    }

    /// Runs one seed as the report does (the whole `eq18` phase).
    pub fn run(self, seed: u64, scale: f64, setting: Setting) -> Result<Record, ConfigError> {
        self.run_span(seed, scale, Eq18Span::Phase, setting)
    }

    /// Runs one seed, training `span` of the `eq18` phase in the transfer and
    /// scratch experiments (the others have no such phase).
    pub fn run_span(self, seed: u64, scale: f64, span: Eq18Span, setting: Setting) -> Result<Record, ConfigError> {
        let c = self.config(seed, scale, setting);
        Ok(match self {
            Experiment::Eq16 => Record::Eq16(Box::new(run_eq16(&c)?)),
            Experiment::Flat => Record::Flat(Box::new(run_flat(&c)?)),
            Experiment::Routes => Record::Routes(run_routes(&c)?),
            Experiment::Transfer => Record::Transfer(run_transfer(&c, span)?),
            Experiment::Scratch => Record::Scratch(run_scratch(&c, span)?),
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
    /// Claim 1 ([`claims::primitives_perform_minus_one`]).
    pub primitives_exact: bool,
    /// Claim 2.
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
        primitives_exact: claims::primitives_perform_minus_one(stats),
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
    /// Claim 7 ([`claims::routes_built_on_9`]).
    pub built_on_9: bool,
    pub greedy_reward_per_step: f64,
    pub optimum_reward_per_step: Option<f64>,
}

pub fn run_routes(config: &Config) -> Result<RoutesRecord, ConfigError> {
    let (sim, s) = summary::run(config)?;
    Ok(RoutesRecord {
        seed: config.seed,
        built_on_9: claims::routes_built_on_9(&sim),
        greedy_reward_per_step: s.greedy_reward_per_step,
        optimum_reward_per_step: s.optimum_reward_per_step,
    })
}

/// The part of the `eq18` phase over which transfer and scratch are compared
/// (claim 8): its first tenth (100,000 steps at the default length).
pub fn transfer_window(eq18_steps: u64) -> u64 {
    (eq18_steps / 10).max(1)
}

/// How much of the `eq18` phase a transfer or scratch run trains. The
/// window's numbers (all claim 8 reads) are the same either way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Eq18Span {
    /// Only the compared [`transfer_window`]: what the claims need.
    Window,
    /// The whole phase: the report's reward curves.
    Phase,
}

/// One seed of §3.3 with transfer (`eq17`, then `eq18`).
#[derive(Debug, Clone, Serialize)]
pub struct TransferRecord {
    pub seed: u64,
    /// Reward per step over the first [`transfer_window`] steps of `eq18`.
    pub window_reward: f64,
    /// Claim 8b at the end of that window ([`claims::finds_blue_optimally`]).
    pub keeps_find_blue: bool,
    /// Reward per step over the `eq18` steps run, counted from its start.
    pub reward: RewardCurve,
}

/// The last phase's steps and what came before it.
fn last_phase(config: &Config) -> (u64, u64) {
    let last = config.phases.last().map_or(0, |p| p.steps);
    (config.total_steps() - last, last)
}

/// Runs `config` (`eq17`, then `eq18`) through `span` of its last phase.
pub fn run_transfer(config: &Config, span: Eq18Span) -> Result<TransferRecord, ConfigError> {
    let (first, last) = last_phase(config);
    let mut sim = Simulation::new(config)?;
    sim.run(first);
    let ((window_reward, at_window), mut reward) = eq18_phase(&mut sim, last, span);
    for p in &mut reward {
        p.0 -= first;
    }
    Ok(TransferRecord {
        seed: config.seed,
        window_reward,
        keeps_find_blue: claims::finds_blue_optimally(&at_window),
        reward,
    })
}

/// Runs the `eq18` phase of `steps` steps: the window first (its reward and
/// a summary at its end), then, for [`Eq18Span::Phase`], the rest, recording
/// the curve throughout.
fn eq18_phase(sim: &mut Simulation, steps: u64, span: Eq18Span) -> ((f64, RunSummary), RewardCurve) {
    let w = transfer_window(steps).min(steps);
    let mut curve = Vec::new();
    let start = sim.stats().clone();
    run_recording(sim, w, CURVE_POINTS / 10, &mut curve);
    let window_reward = sim.stats().reward_per_step_since(&start);
    let s = summary::summarize(sim, &start);
    if span == Eq18Span::Phase {
        run_recording(sim, steps - w, CURVE_POINTS - CURVE_POINTS / 10, &mut curve);
    }
    ((window_reward, s), curve)
}

/// One seed of `eq18` learned from scratch.
#[derive(Debug, Clone, Serialize)]
pub struct ScratchRecord {
    pub seed: u64,
    pub window_reward: f64,
    pub reward: RewardCurve,
}

/// Runs `config` (`eq18` alone) through `span` of it.
pub fn run_scratch(config: &Config, span: Eq18Span) -> Result<ScratchRecord, ConfigError> {
    let mut sim = Simulation::new(config)?;
    let ((window_reward, _), reward) = eq18_phase(&mut sim, config.total_steps(), span);
    Ok(ScratchRecord { seed: config.seed, window_reward, reward })
}

/// What one seed of one experiment produced.
#[derive(Debug, Clone, Serialize)]
pub enum Record {
    Eq16(Box<Eq16Record>),
    Flat(Box<FlatRecord>),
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
                Record::Flat(x) => r.flat.push(*x),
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
                records.push(e.run(s, scale, Setting::PAPER_LITERAL)?);
            }
        }
        Ok(Results::collect(records))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chunked_runs_cover_every_step_once() {
        let c = Experiment::Eq16.config(1, 0.001, Setting::PAPER_LITERAL);
        let mut sim = Simulation::new(&c).unwrap();
        let mut curve = Vec::new();
        run_recording(&mut sim, 1_005, 100, &mut curve);
        assert_eq!(sim.steps(), 1_005);
        assert_eq!(curve.len(), 100);
        assert_eq!(curve.last().unwrap().0, 1_005);
    }

    #[test]
    fn the_window_alone_measures_what_the_whole_phase_does() {
        let c = Experiment::Transfer.config(3, 0.01, Setting::PAPER_LITERAL);
        let (w, p) = (run_transfer(&c, Eq18Span::Window).unwrap(), run_transfer(&c, Eq18Span::Phase).unwrap());
        assert_eq!((w.window_reward, w.keeps_find_blue), (p.window_reward, p.keeps_find_blue));
        assert_eq!(w.reward[..], p.reward[..w.reward.len()]);
        assert!(w.reward.len() < p.reward.len());
        let c = Experiment::Scratch.config(3, 0.01, Setting::PAPER_LITERAL);
        let (w, p) = (run_scratch(&c, Eq18Span::Window).unwrap(), run_scratch(&c, Eq18Span::Phase).unwrap());
        assert_eq!(w.window_reward, p.window_reward);
    }
}
