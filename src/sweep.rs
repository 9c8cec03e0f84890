//! Parameter sweeps: the cross product of settings × seeds as numbered runs,
//! sharding them for a batch scheduler's array job (every N-th run), and
//! merging the shards' JSON lines back into one summary. Pure arithmetic and
//! aggregation; `nestedq sweep` and `nestedq merge` do the running and files.

use std::collections::BTreeMap;

use serde::Serialize;
use serde_json::Value;

use crate::config::{Config, LearnerConfig};
use crate::error::ConfigError;
use crate::experiments::aggregate::Spread;

/// One `--set PATH=V1,V2,…` axis of the grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    /// The dotted path (`learner.eta_q`); short learner names are expanded.
    pub path: String,
    pub values: Vec<Value>,
}

/// The dotted path of a setting: a learner field may be named alone
/// (`eta_q` → `learner.eta_q`, `initial_q` too: the recommended learner lists
/// every field); anything else must be a full path.
pub fn expand_path(name: &str) -> String {
    let learner = serde_json::to_value(LearnerConfig::recommended()).expect("learner settings serialise");
    if !name.contains('.') && learner.get(name).is_some() { format!("learner.{name}") } else { name.to_string() }
}

/// A value as given on the command line: JSON if it parses (`0.05`, `true`,
/// `"stay"`), else the bare word as a string (`stay`).
pub fn parse_value(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|_| Value::String(text.to_string()))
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
    let values: Vec<Value> = values.split(',').map(|v| parse_value(v.trim())).collect();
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

/// The cross product of the axes (the last axis varies fastest) × seeds
/// 1..=`seeds` (fastest of all), numbered from 0.
pub fn grid(axes: &[Axis], seeds: u64) -> Vec<RunSpec> {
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
        .flat_map(|settings| (1..=seeds).map(move |seed| (seed, settings.clone())))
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

/// One group of a merged sweep: the runs that share their settings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Group {
    pub settings: Value,
    pub runs: usize,
    pub greedy_reward_per_step: Option<Spread>,
    pub reward_per_step: Option<Spread>,
    pub optimum_reward_per_step: Option<f64>,
}

/// Shards combined: the lines sorted by run index, the groups (in order of
/// first run), and which run indices are missing from `0..of`.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    pub lines: Vec<Value>,
    pub groups: Vec<Group>,
    pub missing: Vec<usize>,
}

/// Combines sweep lines (each a `run --json` object with `index`, `of` and
/// `settings`). A run index seen twice is an error, unless both lines are
/// identical (the same shard given twice).
pub fn merge(lines: Vec<Value>) -> Result<Merged, ConfigError> {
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
            Group {
                settings: ls[0].get("settings").cloned().unwrap_or(Value::Null),
                runs: ls.len(),
                greedy_reward_per_step: Spread::of(&num(ls, "greedy_reward_per_step")),
                reward_per_step: Spread::of(&num(ls, "reward_per_step")),
                optimum_reward_per_step: ls
                    .iter()
                    .find_map(|l| l.get("optimum_reward_per_step").and_then(Value::as_f64)),
            }
        })
        .collect();
    Ok(Merged { lines, groups, missing })
}

/// The merged groups as a Markdown table.
pub fn summary_table(m: &Merged) -> String {
    let mut s = String::from(
        "| settings | runs | greedy reward/step (mean ± sd, min…max) | reward/step, last 10% (mean ± sd) | optimum |\n|---|---|---|---|---|\n",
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
        let opt = g.optimum_reward_per_step.map_or("–".into(), |o| format!("{o:.3}"));
        s.push_str(&format!("| {settings} | {} | {greedy} | {reward} | {opt} |\n", g.runs));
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
        let g = grid(&axes(), 10);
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
        let runs = grid(&axes(), 10);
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
    }

    fn line(index: u64, eta: f64, greedy: f64) -> Value {
        json!({"index": index, "of": 4, "seed": index % 2 + 1, "settings": {"learner.eta_q": eta},
               "greedy_reward_per_step": greedy, "reward_per_step": greedy - 0.1, "optimum_reward_per_step": -0.2})
    }

    #[test]
    fn merge_sorts_shards_groups_by_settings_and_names_missing_runs() {
        let shard1 = [line(1, 0.1, -0.3), line(3, 0.2, -0.5)];
        let shard0 = [line(0, 0.1, -0.2), line(2, 0.2, -0.4)];
        let m = merge(shard1.iter().chain(&shard0).cloned().collect()).unwrap();
        assert_eq!(m.lines.iter().map(|l| l["index"].as_u64().unwrap()).collect::<Vec<_>>(), [0, 1, 2, 3]);
        assert_eq!(m.groups.len(), 2);
        assert_eq!(m.groups[0].runs, 2);
        assert!((m.groups[0].greedy_reward_per_step.unwrap().mean + 0.25).abs() < 1e-12);
        assert!((m.groups[1].greedy_reward_per_step.unwrap().mean + 0.45).abs() < 1e-12);
        assert!(m.missing.is_empty());
        assert!(summary_table(&m).contains("learner.eta_q=0.1 | 2 | -0.250"));

        let partial = merge(shard0.to_vec()).unwrap();
        assert_eq!(partial.missing, [1, 3]);
        assert!(summary_table(&partial).contains("2 run(s) missing: 1, 3"));
        // The same shard twice is harmless; a clash is not.
        assert_eq!(merge([shard0.clone(), shard0.clone()].concat()).unwrap().lines.len(), 2);
        assert!(merge(vec![line(0, 0.1, -0.2), line(0, 0.1, -0.9)]).is_err());
    }
}
