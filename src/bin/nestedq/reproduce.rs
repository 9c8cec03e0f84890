//! `nestedq reproduce`: every experiment of the paper over many seeds, in
//! parallel on all cores, with a progress bar per experiment, written out as
//! a report (index.md, claims.json and the SVG figures).

use std::path::PathBuf;
use std::time::Instant;

use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use nestedq::config::Setting;
use nestedq::experiments::runs::{Experiment, Record, Results};
use nestedq::experiments::{aggregate, claims};
use rayon::prelude::*;

use crate::{figures, report};

pub struct Args {
    pub seeds: u64,
    /// Seeds `first_seed ..= first_seed + seeds − 1`.
    pub first_seed: u64,
    pub out: PathBuf,
    pub steps_scale: f64,
    pub setting: Setting,
    /// The command line as typed, for the report.
    pub command: String,
}

fn progress(seeds: u64) -> (MultiProgress, Vec<(Experiment, ProgressBar)>) {
    let multi = MultiProgress::with_draw_target(crate::progress::target());
    let style = ProgressStyle::with_template("{prefix:>20} [{bar:30}] {pos}/{len} seeds {elapsed}")
        .expect("the template is valid")
        .progress_chars("=> ");
    let bars = Experiment::ALL
        .iter()
        .map(|&e| {
            let b = multi.add(ProgressBar::new(seeds).with_style(style.clone()).with_prefix(e.name()));
            (e, b)
        })
        .collect();
    (multi, bars)
}

/// The commit the binary runs from, if this is a git checkout.
fn commit() -> Option<String> {
    let out = std::process::Command::new("git").args(["rev-parse", "--short", "HEAD"]).output().ok()?;
    out.status.success().then(|| String::from_utf8_lossy(&out.stdout).trim().to_string()).filter(|s| !s.is_empty())
}

pub fn run(a: Args) -> Result<(), String> {
    let started = Instant::now();
    let seeds: Vec<u64> = (a.first_seed..=a.first_seed + a.seeds - 1).collect();
    let jobs: Vec<(Experiment, u64)> =
        Experiment::HEAVIEST_FIRST.iter().flat_map(|&e| seeds.iter().map(move |&s| (e, s))).collect();
    let (_multi, bars) = progress(a.seeds);
    let bar = |e: Experiment| &bars.iter().find(|(x, _)| *x == e).expect("every experiment has a bar").1;
    let records: Vec<Record> = jobs
        .par_iter()
        .map(|&(e, seed)| {
            let r = e.run(seed, a.steps_scale, a.setting);
            bar(e).inc(1);
            r
        })
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    for (_, b) in &bars {
        b.finish();
    }
    let results = Results::collect(records);
    let rows = claims::rows(&results, a.setting);
    let typical = aggregate::typical(&results.eq16);

    std::fs::create_dir_all(&a.out).map_err(|e| format!("--out {}: {e}", a.out.display()))?;
    let figures = figures::write_all(&a.out, &results, typical.unwrap_or(0))?;
    let prov = report::Provenance {
        command: a.command,
        version: env!("CARGO_PKG_VERSION").to_string(),
        commit: commit(),
        seeds: a.seeds,
        first_seed: a.first_seed,
        steps_scale: a.steps_scale,
        setting: a.setting,
    };
    let md = report::markdown(&results, &rows, &figures, typical, &prov);
    let index = a.out.join("index.md");
    std::fs::write(&index, md).map_err(|e| format!("{}: {e}", index.display()))?;
    let claims = serde_json::to_string_pretty(&rows).expect("claim rows serialise");
    std::fs::write(a.out.join("claims.json"), claims + "\n").map_err(|e| format!("{}: {e}", a.out.display()))?;

    print!("{}", report::claims_table(&rows));
    println!(
        "\n{} of {} checks pass; report in {} ({} figures)",
        rows.iter().filter(|r| r.pass()).count(),
        rows.len(),
        index.display(),
        figures.len()
    );
    eprintln!(
        "{} seeds × {} experiments in {:.1} s on {} threads",
        a.seeds,
        Experiment::ALL.len(),
        started.elapsed().as_secs_f64(),
        rayon::current_num_threads()
    );
    Ok(())
}
