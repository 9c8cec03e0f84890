//! Parameter sweeps: the cross product of settings × seeds as numbered runs,
//! sharding them for a batch scheduler's array job (every N-th run), the one
//! JSON line each run leaves ([`line()`]), and merging the shards' lines back
//! into one summary, with interval estimates ([`crate::intervals`]). `nestedq sweep` and `nestedq merge` do the threads and
//! files; [`SeedRun`] runs one line step by step, with bounded curves, for the
//! page's Seeds panel (one Web Worker per seed), and writes the same line.

use std::collections::BTreeMap;
use std::ops::RangeInclusive;

use serde::Serialize;
use serde_json::Value;

use crate::choices::Choice;
use crate::config::{Config, MAX_SEED};
use crate::error::ConfigError;
use crate::experiments::aggregate::Spread;
use crate::intervals::{Bootstrap, Estimates};
use crate::shapes::{self, TraceShape};
use crate::sim::Simulation;
use crate::stats::Stats;
use crate::summary::{self, RunSummary};

/// One `--set PATH=V1,V2,…` axis of the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The dotted path (`learner.eta_q`); short learner names are expanded.
    pub path: String,
    pub values: Vec<Value>,
}

/// The dotted path of a setting: a learner field may be named alone
/// (`eta_q` → `learner.eta_q`, `initial_q`, `share` and `stratify` too);
/// anything else must be a full path.
pub fn expand_path(name: &str) -> String {
    if !name.contains('.') && crate::config::is_learner_field(name) {
        format!("learner.{name}")
    } else {
        name.to_string()
    }
}

/// A value as given on the command line: JSON if it parses (`0.05`, `true`,
/// `"stay"`), else the bare word as a string (`stay`).
pub fn parse_value(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|_| Value::String(text.to_string()))
}

/// `V1,V2,…` split at the commas outside JSON objects, arrays and strings,
/// so a value may itself be JSON with commas (`{"window":20,"reach":0.9}`).
fn split_values(text: &str) -> Vec<&str> {
    let (mut parts, mut from, mut depth, mut in_string, mut escaped) = (Vec::new(), 0, 0usize, false, false);
    for (i, c) in text.char_indices() {
        match c {
            _ if escaped => escaped = false,
            '\\' if in_string => escaped = true,
            '"' => in_string = !in_string,
            '{' | '[' if !in_string => depth += 1,
            '}' | ']' if !in_string => depth = depth.saturating_sub(1),
            ',' if !in_string && depth == 0 => {
                parts.push(&text[from..i]);
                from = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&text[from..]);
    parts
}

/// Parses `PATH=V1,V2,…` and checks every value against `base`, so a bad
/// path or value is refused before anything runs. Errors name `--set`.
pub fn parse_axis(arg: &str, base: &Config) -> Result<Axis, ConfigError> {
    let err = |m: String| ConfigError::new("--set", m);
    let (name, values) = arg
        .split_once('=')
        .ok_or_else(|| err(format!("expected PATH=V1,V2,… (e.g. eta_q=0.05,0.1), got \"{arg}\"")))?;
    let path = expand_path(name.trim());
    if path.is_empty() {
        return Err(err(format!("no setting named in \"{arg}\"")));
    }
    let values: Vec<Value> = split_values(values).into_iter().map(|v| parse_value(v.trim())).collect();
    for v in &values {
        base.with_setting(&path, &v.to_string()).map_err(|e| err(format!("{path}={v}: {e}")))?;
    }
    Ok(Axis { path, values })
}

/// One run of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSpec {
    /// Position in the whole sweep, from 0.
    pub index: usize,
    pub seed: u64,
    /// `(path, value)` for every axis, in the order given.
    pub settings: Vec<(String, Value)>,
}

impl RunSpec {
    /// `base` with this run's settings and seed.
    pub fn config(&self, base: &Config) -> Result<Config, ConfigError> {
        let mut c = base.clone();
        for (path, v) in &self.settings {
            c = c.with_setting(path, &v.to_string())?;
        }
        c.seed = self.seed;
        Ok(c)
    }

    /// The settings as a JSON object, keyed by path.
    pub fn settings_json(&self) -> Value {
        Value::Object(self.settings.iter().cloned().collect())
    }
}

/// The seeds `first ..= first + count − 1`, refused (naming `first_field`)
/// when the last would pass [`MAX_SEED`] (2^53 − 1, what a JavaScript number
/// holds exactly), or naming `count_field` when `count` is not in
/// `[1, max_count]`.
pub fn seed_range(
    first: u64,
    count: u64,
    max_count: u64,
    (first_field, count_field): (&str, &str),
) -> Result<RangeInclusive<u64>, ConfigError> {
    crate::error::check_int(count_field, count, 1, max_count)?;
    let most = MAX_SEED - (count - 1);
    if first > most {
        return Err(ConfigError::new(
            first_field,
            format!(
                "must be at most {most} for {count} seeds (the last seed, first + {} − 1, may be at most 2^53 − 1 = {MAX_SEED}), got {first}",
                count
            ),
        ));
    }
    Ok(first..=first + count - 1)
}

/// The cross product of the axes (the last axis varies fastest) × `seeds`
/// (fastest of all), numbered from 0.
pub fn grid(axes: &[Axis], seeds: RangeInclusive<u64>) -> Vec<RunSpec> {
    let mut combos: Vec<Vec<(String, Value)>> = vec![Vec::new()];
    for a in axes {
        combos = combos
            .into_iter()
            .flat_map(|c| {
                a.values.iter().map(move |v| {
                    let mut c = c.clone();
                    c.push((a.path.clone(), v.clone()));
                    c
                })
            })
            .collect();
    }
    combos
        .into_iter()
        .flat_map(|settings| seeds.clone().map(move |seed| (seed, settings.clone())))
        .enumerate()
        .map(|(index, (seed, settings))| RunSpec { index, seed, settings })
        .collect()
}

/// `--shard I/N`: this shard takes the runs whose index ≡ I (mod N), so N
/// shards `0/N … (N−1)/N` together take every run exactly once.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    pub fn parse(text: &str) -> Result<Shard, ConfigError> {
        let err = |m: String| ConfigError::new("--shard", m);
        let (i, n) = text.split_once('/').ok_or_else(|| err(format!("expected I/N (e.g. 0/4), got \"{text}\"")))?;
        let n: usize = n.trim().parse().map_err(|_| err(format!("N must be an integer ≥ 1, got \"{n}\"")))?;
        if n == 0 {
            return Err(err("N must be an integer ≥ 1, got 0".into()));
        }
        let i: usize =
            i.trim().parse().map_err(|_| err(format!("I must be an integer in [0, {}], got \"{i}\"", n - 1)))?;
        if i >= n {
            return Err(err(format!("I must be an integer in [0, {}], got {i}", n - 1)));
        }
        Ok(Shard { index: i, count: n })
    }

    pub fn takes(&self, run: usize) -> bool {
        run % self.count == self.index
    }

    /// This shard's share of `runs`.
    pub fn select(&self, runs: Vec<RunSpec>) -> Vec<RunSpec> {
        runs.into_iter().filter(|r| self.takes(r.index)).collect()
    }
}

/// The JSON line of one sweep run, the one record `nestedq merge` reads: the
/// `run --json` object ([`RunSummary`]) plus `index` (the run's place in the
/// sweep), `of` (the sweep's runs) and `settings` (its axes' values). Both
/// `nestedq sweep` and the page's Seeds panel write it with this.
pub fn line(spec: &RunSpec, of: usize, summary: &RunSummary) -> Value {
    let mut v = serde_json::to_value(summary).expect("summaries serialise");
    let o = v.as_object_mut().expect("a summary is an object");
    o.insert("index".into(), spec.index.into());
    o.insert("of".into(), of.into());
    o.insert("settings".into(), spec.settings_json());
    v
}

/// One group of a merged sweep: the runs that share their settings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Group {
    pub settings: Value,
    pub runs: usize,
    pub greedy_reward_per_step: Option<Spread>,
    /// Its IQM and median with their 95 % intervals.
    pub greedy_reward_per_step_intervals: Option<Estimates>,
    pub reward_per_step: Option<Spread>,
    pub reward_per_step_intervals: Option<Estimates>,
    pub optimum_reward_per_step: Option<f64>,
}

/// Shards combined: the lines sorted by run index, the groups (in order of
/// first run), which run indices are missing from `0..of`, and how the
/// intervals were resampled.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    pub lines: Vec<Value>,
    pub groups: Vec<Group>,
    pub missing: Vec<usize>,
    pub bootstrap: Bootstrap,
}

/// Combines sweep lines (each a `run --json` object with `index`, `of` and
/// `settings`). A run index seen twice is an error, unless both lines are
/// identical (the same shard given twice). Every figure of every group gets
/// its IQM and median with 95 % intervals ([`Estimates::of`]), resampled
/// from the group's runs in run-index order with `bootstrap`'s count and
/// seed (the same seed for each), so a group's intervals depend only on its
/// own runs: not on the order of the files nor on the other groups. The runs
/// of a group share their settings, hence their world: one task, no strata.
pub fn merge(lines: Vec<Value>, bootstrap: Bootstrap) -> Result<Merged, ConfigError> {
    let mut by_index: BTreeMap<u64, Value> = BTreeMap::new();
    let mut of = 0;
    for (k, line) in lines.into_iter().enumerate() {
        let index = line
            .get("index")
            .and_then(Value::as_u64)
            .ok_or_else(|| ConfigError::new(format!("line {}", k + 1), "has no run \"index\": not a sweep line"))?;
        of = of.max(line.get("of").and_then(Value::as_u64).unwrap_or(0));
        if by_index.get(&index).is_some_and(|old| *old != line) {
            return Err(ConfigError::new(
                format!("line {}", k + 1),
                format!("run {index} appears twice with different results (overlapping shards of different sweeps?)"),
            ));
        }
        by_index.insert(index, line);
    }
    let end = by_index.keys().next_back().map_or(0, |i| i + 1).max(of);
    let missing = (0..end).filter(|i| !by_index.contains_key(i)).map(|i| i as usize).collect();
    let lines: Vec<Value> = by_index.into_values().collect();
    let mut order: Vec<String> = Vec::new();
    let mut groups: BTreeMap<String, Vec<&Value>> = BTreeMap::new();
    for l in &lines {
        let key = l.get("settings").cloned().unwrap_or(Value::Null).to_string();
        if !groups.contains_key(&key) {
            order.push(key.clone());
        }
        groups.entry(key).or_default().push(l);
    }
    let num =
        |ls: &[&Value], f: &str| -> Vec<f64> { ls.iter().filter_map(|l| l.get(f).and_then(Value::as_f64)).collect() };
    let groups = order
        .iter()
        .map(|k| {
            let ls = &groups[k];
            let (greedy, reward) = (num(ls, "greedy_reward_per_step"), num(ls, "reward_per_step"));
            Group {
                settings: ls[0].get("settings").cloned().unwrap_or(Value::Null),
                runs: ls.len(),
                greedy_reward_per_step: Spread::of(&greedy),
                greedy_reward_per_step_intervals: Estimates::of(&greedy, bootstrap),
                reward_per_step: Spread::of(&reward),
                reward_per_step_intervals: Estimates::of(&reward, bootstrap),
                optimum_reward_per_step: ls
                    .iter()
                    .find_map(|l| l.get("optimum_reward_per_step").and_then(Value::as_f64)),
            }
        })
        .collect();
    Ok(Merged { lines, groups, missing, bootstrap })
}

/// `IQM p [low, high]; median p [low, high]` with 3 decimals, or "–".
fn estimates_text(e: Option<Estimates>) -> String {
    e.map_or("–".into(), |e| format!("IQM {}; median {}", e.iqm.text(3), e.median.text(3)))
}

/// The merged groups as a Markdown table: every figure's mean ± sd, and its
/// IQM and median with 95 % intervals, then a line stating how the
/// intervals were resampled.
pub fn summary_table(m: &Merged) -> String {
    let mut s = String::from(
        "| settings | runs | greedy reward/step (mean ± sd, min…max) | greedy reward/step: IQM, median [95% CI] \
         | reward/step, last 10% (mean ± sd) | reward/step, last 10%: IQM, median [95% CI] | optimum |\n\
         |---|---|---|---|---|---|---|\n",
    );
    for g in &m.groups {
        let settings = match &g.settings {
            Value::Object(o) if !o.is_empty() => {
                o.iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>().join(" ")
            }
            _ => "(defaults)".into(),
        };
        let greedy =
            g.greedy_reward_per_step.map_or("–".into(), |s| format!("{} ({:.3}…{:.3})", s.text(3), s.min, s.max));
        let reward = g.reward_per_step.map_or("–".into(), |s| s.text(3));
        let (greedy_ci, reward_ci) =
            (estimates_text(g.greedy_reward_per_step_intervals), estimates_text(g.reward_per_step_intervals));
        let opt = g.optimum_reward_per_step.map_or("–".into(), |o| format!("{o:.3}"));
        s.push_str(&format!("| {settings} | {} | {greedy} | {greedy_ci} | {reward} | {reward_ci} | {opt} |\n", g.runs));
    }
    if !m.groups.is_empty() {
        let b = m.bootstrap;
        s.push_str(&format!(
            "\nIQM: the mean of the middle 50% of a group's runs (⌊n/4⌋ dropped at each end). \
             95% intervals: percentile bootstrap over each group's runs, {} resamples, seed {}.",
            b.resamples, b.seed
        ));
        let one = |s: Option<Spread>| s.is_some_and(|s| s.n == 1);
        if m.groups.iter().any(|g| one(g.greedy_reward_per_step) || one(g.reward_per_step)) {
            s.push_str(" A figure of one run has that run as its interval.");
        }
        s.push('\n');
    }
    if !m.missing.is_empty() {
        let shown: Vec<String> = m.missing.iter().take(20).map(|i| i.to_string()).collect();
        s.push_str(&format!(
            "\n{} run(s) missing: {}{}\n",
            m.missing.len(),
            shown.join(", "),
            if m.missing.len() > 20 { ", …" } else { "" }
        ));
    }
    s
}

// ---------------------------------------------------------------------------
// One run of a sweep, step by step (the page's Seeds panel).

/// Seeds the page's Seeds panel runs at most.
pub const MAX_PAGE_SEEDS: u64 = 64;
/// Steps the Seeds panel runs at most over all its seeds (N × the
/// experiment's steps): about ten minutes on two cores at the page's speed.
pub const MAX_PAGE_TOTAL_STEPS: u64 = 2_000_000_000;

/// The seeds the Seeds panel runs for `config` (its seed `s`, then s+1, …,
/// s+N−1): `count` must be in `[1, MAX_PAGE_SEEDS]` (naming `seeds`), the
/// last seed at most 2^53 − 1 (naming `seed`), and `count` runs of
/// `config` at most [`MAX_PAGE_TOTAL_STEPS`] steps in all (naming `phases`).
pub fn page_seeds(config: &Config, count: u64) -> Result<RangeInclusive<u64>, ConfigError> {
    let seeds = seed_range(config.seed, count, MAX_PAGE_SEEDS, ("seed", "seeds"))?;
    let total = config.total_steps().saturating_mul(count);
    if total > MAX_PAGE_TOTAL_STEPS {
        return Err(ConfigError::new(
            "phases",
            format!(
                "{count} seeds × {} steps = {total} steps, more than the page runs ({MAX_PAGE_TOTAL_STEPS} in all): \
                 run fewer seeds or shorter phases here, or all of them with `nestedq sweep --link … --first-seed {} --seeds {count}`",
                config.total_steps(),
                config.seed
            ),
        ));
    }
    Ok(seeds)
}

/// Points of the reward-over-time curve a [`SeedRun`] keeps.
pub const SEED_REWARD_POINTS: u64 = 100;
/// Points of the greedy-reward-over-time curve a [`SeedRun`] keeps.
pub const SEED_GREEDY_POINTS: u64 = 20;
/// Greedy steps behind each point of that curve but the last (which is the
/// summary's [`summary::GREEDY_STEPS`]-step figure).
pub const SEED_GREEDY_STEPS: u64 = 1_000;
/// Points per choice of the performance curves a [`SeedRun`] keeps.
pub const SEED_PERFORMANCE_POINTS: usize = 64;

/// The greedy policy's reward per step at one point of a run, beside the
/// optimum of the rules then in force (`None`: too large to solve) and
/// whether it is near it ([`crate::optimum::near_optimal`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GreedyPoint {
    pub step: u64,
    pub greedy: f64,
    pub optimum: Option<f64>,
    pub near: Option<bool>,
}

impl GreedyPoint {
    pub fn new(step: u64, greedy: f64, optimum: Option<f64>) -> GreedyPoint {
        GreedyPoint { step, greedy, optimum, near: optimum.map(|o| crate::optimum::near_optimal(greedy, o)) }
    }
}

/// Every choice's mean performance over time (Figs. 5–6), at most
/// [`SEED_PERFORMANCE_POINTS`] points: `values[choice][i]` covers the steps
/// from `starts[i]` (`None`: it returned nothing there).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PerformanceCurves {
    pub starts: Vec<u64>,
    pub values: Vec<Vec<Option<f64>>>,
}

/// What one seed left: its sweep [`line()`] (as the JSON text `nestedq sweep`
/// writes), its trace shapes and the curves the Seeds panel draws.
#[derive(Debug, Clone, Serialize)]
pub struct SeedRow {
    pub seed: u64,
    pub line: String,
    pub shapes: Vec<TraceShape>,
    /// `(step at the end of the chunk, mean r_EXT per step in it)`.
    pub reward: Vec<(u64, f64)>,
    pub greedy: Vec<GreedyPoint>,
    pub performance: PerformanceCurves,
}

/// One run of a sweep taken in slices: the same steps as `nestedq sweep`
/// (so the same checksum and the same line), with bounded curves recorded on
/// the way. Slicing never changes the run.
#[derive(Debug, Clone)]
pub struct SeedRun {
    spec: RunSpec,
    of: usize,
    sim: Simulation,
    total: u64,
    /// Stats at the start of the last 10% ([`summary::run_reporting`]'s window).
    window: Option<Stats>,
    reward: Vec<(u64, f64)>,
    /// (step, reward sum) where the current reward chunk began.
    chunk_start: (u64, f64),
    greedy: Vec<GreedyPoint>,
    /// The optimum under each phase's rules, once asked for.
    optima: Vec<Option<Option<f64>>>,
}

impl SeedRun {
    /// Run `spec` of a sweep of `of` runs over `base`, at step 0.
    pub fn new(base: &Config, spec: RunSpec, of: usize) -> Result<SeedRun, ConfigError> {
        let config = spec.config(base)?;
        let sim = Simulation::new(&config)?;
        let phases = config.phases.len();
        let mut run = SeedRun {
            spec,
            of,
            total: config.total_steps(),
            sim,
            window: None,
            reward: Vec::new(),
            chunk_start: (0, 0.0),
            greedy: Vec::new(),
            optima: vec![None; phases],
        };
        run.mark();
        Ok(run)
    }

    pub fn seed(&self) -> u64 {
        self.spec.seed
    }

    /// Steps taken.
    pub fn steps(&self) -> u64 {
        self.sim.steps()
    }

    /// Steps of the whole run (every phase).
    pub fn total(&self) -> u64 {
        self.total
    }

    pub fn done(&self) -> bool {
        self.sim.steps() >= self.total
    }

    /// The step where the `k`-th of `points` evenly spaced points falls.
    fn point(&self, k: u64, points: u64) -> u64 {
        (self.total as u128 * k as u128 / points as u128) as u64
    }

    /// The next step at which something is recorded.
    fn next_mark(&self) -> u64 {
        let now = self.sim.steps();
        let next = |points: u64| {
            let k = (now as u128 * points as u128 / self.total.max(1) as u128) as u64;
            (k..=points).map(|k| self.point(k, points)).find(|&s| s > now).unwrap_or(self.total)
        };
        let w = self.total - self.total / 10;
        let mut m = next(SEED_REWARD_POINTS).min(next(SEED_GREEDY_POINTS)).min(self.total);
        if now < w {
            m = m.min(w);
        }
        m
    }

    /// Records whatever falls on the current step.
    fn mark(&mut self) {
        let now = self.sim.steps();
        if self.window.is_none() && now == self.total - self.total / 10 {
            self.window = Some(self.sim.stats().clone());
        }
        let on = |points: u64| (1..=points).any(|k| self.point(k, points) == now);
        let (on_reward, on_greedy) = (on(SEED_REWARD_POINTS), on(SEED_GREEDY_POINTS));
        if now > self.chunk_start.0 && (on_reward || now == self.total) {
            let sum = self.sim.stats().reward_sum;
            self.reward.push((now, (sum - self.chunk_start.1) / (now - self.chunk_start.0) as f64));
            self.chunk_start = (now, sum);
        }
        if now > 0 && now < self.total && on_greedy && self.greedy.last().is_none_or(|g| g.step < now) {
            let greedy = self.sim.greedy_reward_per_step(SEED_GREEDY_STEPS);
            let optimum = self.optimum();
            self.greedy.push(GreedyPoint::new(now, greedy, optimum));
        }
    }

    /// The optimum under the rules in force (solved once per phase).
    fn optimum(&mut self) -> Option<f64> {
        let phase = self.sim.phase();
        let (world, rules) = (&self.sim.config().world, self.sim.rules());
        *self.optima[phase].get_or_insert_with(|| crate::optimum::optimal_reward_per_step(world, rules).ok())
    }

    /// Runs at most `steps` more steps (never past the end); true when the
    /// run is complete.
    pub fn advance(&mut self, mut steps: u64) -> bool {
        while steps > 0 && !self.done() {
            let n = (self.next_mark() - self.sim.steps()).min(steps);
            self.sim.run(n);
            steps -= n;
            self.mark();
        }
        self.done()
    }

    /// The sweep line of the finished run ([`line()`]); `None` before the end.
    pub fn summary(&self) -> Option<RunSummary> {
        self.done().then(|| summary::summarize(&self.sim, self.window.as_ref().expect("the window precedes the end")))
    }

    /// The finished run's row; `None` before the end.
    pub fn row(&self) -> Option<SeedRow> {
        let s = self.summary()?;
        let mut greedy = self.greedy.clone();
        greedy.push(GreedyPoint::new(self.total, s.greedy_reward_per_step, s.optimum_reward_per_step));
        Some(SeedRow {
            seed: self.spec.seed,
            line: serde_json::to_string(&line(&self.spec, self.of, &s)).expect("values serialise"),
            shapes: shapes::of_run(&s, &self.sim.config().world),
            reward: self.reward.clone(),
            greedy,
            performance: self.performance(),
        })
    }

    fn performance(&self) -> PerformanceCurves {
        let stats = self.sim.stats();
        let now = stats.steps.saturating_sub(1);
        let curves: Vec<Vec<crate::history::Point>> =
            (0..stats.history.choices()).map(|u: Choice| stats.history.curve(u, now)).collect();
        let len = curves.first().map_or(0, Vec::len);
        let per = len.div_ceil(SEED_PERFORMANCE_POINTS).max(1);
        let starts = (0..len).step_by(per).map(|i| curves[0][i].start).collect();
        let values = curves
            .iter()
            .map(|c| {
                c.chunks(per)
                    .map(|ps| {
                        let n: u64 = ps.iter().map(|p| p.count).sum();
                        let sum: f64 = ps.iter().map(|p| p.mean.unwrap_or(0.0) * p.count as f64).sum();
                        (n > 0).then(|| sum / n as f64)
                    })
                    .collect()
            })
            .collect();
        PerformanceCurves { starts, values }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;
    use serde_json::json;

    fn axes() -> Vec<Axis> {
        let base = presets::preset("eq16").unwrap();
        vec![parse_axis("eta_q=0.05,0.1,0.2", &base).unwrap(), parse_axis("learner.kappa=0.05,0.1", &base).unwrap()]
    }

    #[test]
    fn grid_is_the_cross_product_of_settings_and_seeds() {
        let g = grid(&axes(), 1..=10);
        assert_eq!(g.len(), 3 * 2 * 10);
        assert!(g.iter().enumerate().all(|(i, r)| r.index == i));
        assert_eq!(g[0].settings, vec![("learner.eta_q".into(), json!(0.05)), ("learner.kappa".into(), json!(0.05))]);
        assert_eq!((g[9].seed, g[10].seed), (10, 1));
        assert_eq!(g[10].settings[1].1, json!(0.1));
        let c = g[59].config(&presets::preset("eq16").unwrap()).unwrap();
        assert_eq!((c.learner.eta_q, c.learner.kappa, c.seed), (0.2, 0.1, 10));
    }

    #[test]
    fn every_run_is_in_exactly_one_shard() {
        let runs = grid(&axes(), 1..=10);
        for n in 1..=7 {
            let mut seen = vec![0; runs.len()];
            for i in 0..n {
                for r in (Shard { index: i, count: n }).select(runs.clone()) {
                    seen[r.index] += 1;
                }
            }
            assert!(seen.iter().all(|&k| k == 1), "{n} shards: {seen:?}");
        }
    }

    #[test]
    fn bad_shards_are_refused_naming_the_flag_and_range() {
        let e = Shard::parse("3/2").unwrap_err();
        assert_eq!(e.field, "--shard");
        assert!(e.message.contains("[0, 1]"), "{e}");
        assert!(Shard::parse("0/0").unwrap_err().message.contains("≥ 1"));
        assert!(Shard::parse("x").is_err());
        assert_eq!(Shard::parse("1/4").unwrap(), Shard { index: 1, count: 4 });
    }

    #[test]
    fn bad_settings_are_refused_naming_the_flag() {
        let base = presets::preset("eq16").unwrap();
        let e = parse_axis("learner.no_such=1", &base).unwrap_err();
        assert_eq!(e.field, "--set");
        assert!(e.message.contains("no such setting"), "{e}");
        let e = parse_axis("gamma=0.5,1", &base).unwrap_err();
        assert!(e.message.contains("learner.gamma") && e.message.contains("[0, 1)"), "{e}");
        assert!(parse_axis("world.after_completion=stay,start", &base).is_ok());
        // JSON values keep their own commas; the axis splits only between values.
        let a = parse_axis(r#"stratify={"window":20,"reach":0.9,"keep":0.5},null"#, &base).unwrap();
        assert_eq!(a.values, [serde_json::json!({"window": 20, "reach": 0.9, "keep": 0.5}), Value::Null]);
        assert_eq!(split_values(r#""a,b",[1,2],{"k":"}"},3"#), [r#""a,b""#, "[1,2]", r#"{"k":"}"}"#, "3"]);
    }

    #[test]
    fn every_learner_field_may_be_named_alone_and_nothing_else_is_expanded() {
        for field in ["eta_q", "kappa", "initial_q", "crystallise", "share", "stratify", "share_across_completion"] {
            assert_eq!(expand_path(field), format!("learner.{field}"));
        }
        assert_eq!(expand_path("seed"), "seed", "not a learner field");
        assert_eq!(expand_path("walls"), "walls", "a world field needs its full path");
        assert_eq!(expand_path("world.walls"), "world.walls");
    }

    fn line(index: u64, eta: f64, greedy: f64) -> Value {
        json!({"index": index, "of": 4, "seed": index % 2 + 1, "settings": {"learner.eta_q": eta},
               "greedy_reward_per_step": greedy, "reward_per_step": greedy - 0.1, "optimum_reward_per_step": -0.2})
    }

    #[test]
    fn merge_sorts_shards_groups_by_settings_and_names_missing_runs() {
        let shard1 = [line(1, 0.1, -0.3), line(3, 0.2, -0.5)];
        let shard0 = [line(0, 0.1, -0.2), line(2, 0.2, -0.4)];
        let b = Bootstrap::default();
        let m = merge(shard1.iter().chain(&shard0).cloned().collect(), b).unwrap();
        assert_eq!(m.lines.iter().map(|l| l["index"].as_u64().unwrap()).collect::<Vec<_>>(), [0, 1, 2, 3]);
        assert_eq!(m.groups.len(), 2);
        assert_eq!(m.groups[0].runs, 2);
        assert!((m.groups[0].greedy_reward_per_step.unwrap().mean + 0.25).abs() < 1e-12);
        assert!((m.groups[1].greedy_reward_per_step.unwrap().mean + 0.45).abs() < 1e-12);
        assert!(m.missing.is_empty());
        let table = summary_table(&m);
        assert!(table.contains("learner.eta_q=0.1 | 2 | -0.250"), "{table}");
        // Two runs, −0.2 and −0.3: the four ordered resamples give IQM (the
        // mean, for two) and median −0.2, −0.25, −0.25, −0.3, so the 95%
        // interval runs from the 2.5th to the 97.5th percentile: −0.3 to −0.2.
        assert!(table.contains("| IQM -0.250 [-0.300, -0.200]; median -0.250 [-0.300, -0.200] |"), "{table}");
        assert!(table.contains("10000 resamples, seed 0."), "{table}");
        assert!(!table.contains("one run"), "{table}");
        // The files' order changes nothing.
        let again = merge(shard0.iter().chain(&shard1).cloned().collect(), b).unwrap();
        assert_eq!(summary_table(&again), table);

        let partial = merge(shard0.to_vec(), b).unwrap();
        assert_eq!(partial.missing, [1, 3]);
        let table = summary_table(&partial);
        assert!(table.contains("2 run(s) missing: 1, 3"), "{table}");
        assert!(table.contains("| IQM -0.200 [-0.200, -0.200]; median -0.200 [-0.200, -0.200] |"), "{table}");
        assert!(table.contains("A figure of one run has that run as its interval."), "{table}");
        // The same shard twice is harmless; a clash is not.
        assert_eq!(merge([shard0.clone(), shard0.clone()].concat(), b).unwrap().lines.len(), 2);
        assert!(merge(vec![line(0, 0.1, -0.2), line(0, 0.1, -0.9)], b).is_err());
    }

    fn short(name: &str, steps: u64) -> Config {
        let mut c = presets::preset(name).unwrap();
        let n = c.phases.len() as u64;
        for p in &mut c.phases {
            p.steps = steps / n;
        }
        c
    }

    #[test]
    fn a_seed_run_in_slices_writes_the_line_the_sweep_writes() {
        for (name, steps, slice) in [("eq16", 20_003, 777), ("transfer", 6_000, 1_000), ("eq16", 7, 3)] {
            let base = short(name, steps);
            let spec = grid(&[], 5..=7).remove(1);
            let mut run = SeedRun::new(&base, spec.clone(), 3).unwrap();
            assert!(run.row().is_none());
            while !run.advance(slice) {}
            assert_eq!(run.steps(), base.total_steps());
            let row = run.row().unwrap();
            let (_, s) = summary::run(&spec.config(&base).unwrap()).unwrap();
            let cli = super::line(&spec, 3, &s);
            assert_eq!(serde_json::from_str::<Value>(&row.line).unwrap(), cli, "{name}");
            assert_eq!(row.line, serde_json::to_string(&cli).unwrap());
            assert_eq!((cli["seed"].as_u64(), cli["index"].as_u64(), cli["of"].as_u64()), (Some(6), Some(1), Some(3)));
            assert!(row.reward.len() <= SEED_REWARD_POINTS as usize && !row.reward.is_empty());
            assert_eq!(row.reward.last().unwrap().0, base.total_steps());
            assert!(row.greedy.len() <= SEED_GREEDY_POINTS as usize + 1);
            assert_eq!(row.greedy.last().unwrap().greedy, s.greedy_reward_per_step);
            assert!(row.performance.values.iter().all(|v| v.len() == row.performance.starts.len()));
            assert!(row.performance.starts.len() <= SEED_PERFORMANCE_POINTS);
            assert_eq!(row.shapes.len(), s.traces.as_ref().unwrap().len());
            assert!(row.shapes.iter().all(|t| t.paper.is_some()), "the paper's world names its shapes");
            // The last 10% is the same window as the CLI's.
            assert_eq!(serde_json::from_str::<Value>(&row.line).unwrap()["reward_per_step"], cli["reward_per_step"]);
        }
    }

    #[test]
    fn seed_ranges_are_refused_past_2_to_the_53_naming_the_field() {
        assert_eq!(seed_range(7, 3, 64, ("seed", "seeds")).unwrap(), 7..=9);
        assert_eq!(seed_range(MAX_SEED, 1, 64, ("seed", "seeds")).unwrap(), MAX_SEED..=MAX_SEED);
        let e = seed_range(MAX_SEED - 2, 4, 64, ("--first-seed", "--seeds")).unwrap_err();
        assert_eq!(e.field, "--first-seed");
        assert!(e.message.contains(&format!("at most {}", MAX_SEED - 3)) && e.message.contains("2^53"), "{e}");
        for n in [0, 65] {
            let e = seed_range(1, n, 64, ("seed", "seeds")).unwrap_err();
            assert_eq!(e.field, "seeds");
            assert!(e.message.contains("[1, 64]"), "{e}");
        }
        let mut c = presets::preset("eq16").unwrap();
        assert_eq!(page_seeds(&c, 8).unwrap(), 1..=8);
        c.phases[0].steps = 1_000_000_000_000;
        let e = page_seeds(&c, 2).unwrap_err();
        assert_eq!(e.field, "phases");
        assert!(e.message.contains("nestedq sweep") && e.message.contains("2000000000"), "{e}");
    }
}
