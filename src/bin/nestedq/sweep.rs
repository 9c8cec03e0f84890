//! `nestedq sweep` (settings × seeds, optionally one shard of them, one JSON
//! line per run) and `nestedq merge` (shards back together, with a summary
//! and its interval estimates).

use std::path::PathBuf;

use nestedq::Config;
use nestedq::intervals::Bootstrap;
use nestedq::summary;
use nestedq::sweep::{self, Axis, Shard};
use rayon::prelude::*;
use serde_json::Value;

pub struct Args {
    pub base: Config,
    pub sets: Vec<String>,
    pub seeds: u64,
    pub first_seed: u64,
    pub shard: Option<String>,
    pub out: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<(), String> {
    let axes: Vec<Axis> =
        a.sets.iter().map(|s| sweep::parse_axis(s, &a.base)).collect::<Result<_, _>>().map_err(|e| e.to_string())?;
    let shard = a.shard.as_deref().map(Shard::parse).transpose().map_err(|e| e.to_string())?.unwrap_or(Shard::ALL);
    let seeds =
        sweep::seed_range(a.first_seed, a.seeds, u64::MAX, ("--first-seed", "--seeds")).map_err(|e| e.to_string())?;
    let all = sweep::grid(&axes, seeds);
    let of = all.len();
    let mine = shard.select(all);
    let configs: Vec<Config> =
        mine.iter().map(|r| r.config(&a.base)).collect::<Result<_, _>>().map_err(|e| e.to_string())?;
    let bar = crate::progress::steps("sweep", configs.iter().map(Config::total_steps).sum());
    let lines: Vec<String> = mine
        .par_iter()
        .zip(&configs)
        .map(|(spec, c)| {
            let (_, s) = summary::run_reporting(c, |n| bar.inc(n)).map_err(|e| e.to_string())?;
            Ok(serde_json::to_string(&sweep::line(spec, of, &s)).expect("values serialise"))
        })
        .collect::<Result<_, String>>()?;
    bar.finish_and_clear();
    let mut text = lines.join("\n");
    text.push('\n');
    match &a.out {
        Some(p) => std::fs::write(p, text).map_err(|e| format!("--out {}: {e}", p.display()))?,
        None => print!("{text}"), // a closed pipe or a failed write: see main's quiet_stdout_errors
    }
    eprintln!("{} of {of} runs (shard {}/{})", mine.len(), shard.index, shard.count);
    Ok(())
}

/// Largest shard file `merge` reads (a run's line is a few KB).
const MAX_RUNS_FILE_BYTES: usize = 256 << 20;

pub fn merge(files: &[PathBuf], out: Option<&PathBuf>, bootstrap: Bootstrap) -> Result<(), String> {
    let mut lines = Vec::new();
    for f in files {
        let text = crate::read_text(f, MAX_RUNS_FILE_BYTES)?;
        for (k, line) in text.lines().enumerate() {
            if line.trim().is_empty() {
                continue;
            }
            let v: Value =
                serde_json::from_str(line).map_err(|e| format!("{}:{}: not JSON: {e}", f.display(), k + 1))?;
            lines.push(v);
        }
    }
    let m = sweep::merge(lines, bootstrap).map_err(|e| e.to_string())?;
    if let Some(p) = out {
        let text: String = m.lines.iter().map(|l| serde_json::to_string(l).expect("values serialise") + "\n").collect();
        std::fs::write(p, text).map_err(|e| format!("--out {}: {e}", p.display()))?;
    }
    print!("{}", sweep::summary_table(&m));
    Ok(())
}
