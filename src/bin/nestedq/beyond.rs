//! `nestedq reproduce --beyond`: steps and training time to a near-optimal
//! greedy policy under both learner settings, in the paper's world and in
//! larger ones, the share of seeds whose final policy loops, and claim 7
//! re-measured under every setting; written as beyond.md and beyond.json.

use std::path::PathBuf;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use nestedq::config::Setting;
use nestedq::experiments::beyond::{self, Clock, Row, Schedule, SeedOutcome, Target, World};
use nestedq::experiments::runs::{Experiment, Record};
use rayon::prelude::*;

use crate::figures::Figure;
use serde::Serialize;

pub struct Args {
    pub seeds: u64,
    /// The first of the seeds s, s + 1, …, s + seeds − 1.
    pub first_seed: u64,
    pub out: PathBuf,
    pub steps_scale: f64,
    pub command: String,
}

struct Wall(Instant);

impl Clock for Wall {
    fn seconds(&self) -> f64 {
        self.0.elapsed().as_secs_f64()
    }
}

/// Claim 7 (§3.2) under one setting: seeds whose routes run builds on Q20.
#[derive(Serialize)]
struct Claim7 {
    setting: Setting,
    built_on_9: usize,
    seeds: usize,
}

#[derive(Serialize)]
struct Report<'a> {
    command: &'a str,
    version: &'a str,
    schedule: Schedule,
    /// Near-optimal: greedy ≥ max(optimum − near_within, −1 + near_share·(optimum + 1)).
    near_within: f64,
    near_share: f64,
    loop_factor: u64,
    rows: &'a [Row],
    claim_7: &'a [Claim7],
    seeds: &'a [SeedOutcome],
}

enum Job {
    Trial(World, Setting, u64),
    Routes(Setting, u64),
}

enum Done {
    Trial(Box<SeedOutcome>),
    Routes(Setting, bool),
}

fn seed_range(a: &Args) -> std::ops::Range<u64> {
    a.first_seed..a.first_seed + a.seeds
}

pub fn run(a: Args) -> Result<(), String> {
    let started = Instant::now();
    let schedule = Schedule::scaled(a.steps_scale);
    // The longest first (paper-literal on the big worlds), so the threads end together.
    let mut jobs = Vec::new();
    for world in [
        World::Rooms16x16,
        World::Rooms12x12,
        World::Grid8x8,
        World::Rooms,
        World::FourRooms,
        World::Grid8x5,
        World::Grid6x4,
        World::Paper,
    ] {
        for setting in Setting::ALL {
            jobs.extend(seed_range(&a).map(|s| Job::Trial(world, setting, s)));
        }
    }
    for setting in Setting::ALL {
        jobs.extend(seed_range(&a).map(|s| Job::Routes(setting, s)));
    }
    let bar = ProgressBar::with_draw_target(Some(jobs.len() as u64), crate::progress::target()).with_style(
        ProgressStyle::with_template("beyond [{bar:30}] {pos}/{len} runs {elapsed}")
            .expect("the template is valid")
            .progress_chars("=> "),
    );
    let targets: Vec<Target> =
        World::ALL.par_iter().map(|&w| Target::new(w)).collect::<Result<_, _>>().map_err(|e| e.to_string())?;
    let target = |w: World| targets.iter().find(|t| t.world == w).expect("every world has a target");
    let done: Vec<Done> = jobs
        .par_iter()
        .map(|job| {
            let d = match *job {
                Job::Trial(world, setting, seed) => {
                    let clock = Wall(Instant::now());
                    Done::Trial(Box::new(beyond::run_seed(target(world), setting, seed, schedule, &clock)?))
                }
                Job::Routes(setting, seed) => match Experiment::Routes.run(seed, a.steps_scale, setting)? {
                    Record::Routes(r) => Done::Routes(setting, r.built_on_9),
                    _ => unreachable!("a routes run gives a routes record"),
                },
            };
            bar.inc(1);
            Ok(d)
        })
        .collect::<Result<_, nestedq::ConfigError>>()
        .map_err(|e| e.to_string())?;
    bar.finish_and_clear();

    let mut outcomes: Vec<SeedOutcome> = Vec::new();
    let mut claim_7: Vec<Claim7> =
        Setting::ALL.iter().map(|&setting| Claim7 { setting, built_on_9: 0, seeds: 0 }).collect();
    for d in done {
        match d {
            Done::Trial(o) => outcomes.push(*o),
            Done::Routes(setting, built) => {
                let c = claim_7.iter_mut().find(|c| c.setting == setting).expect("every setting has a row");
                c.seeds += 1;
                c.built_on_9 += built as usize;
            }
        }
    }
    let rows = beyond::rows(&outcomes);
    std::fs::create_dir_all(&a.out).map_err(|e| format!("--out {}: {e}", a.out.display()))?;
    let figure = crate::figures::beyond_steps(&a.out, &outcomes, &rows, schedule)?;
    let md = markdown(&a, schedule, &rows, &figure, &claim_7, &outcomes, started.elapsed().as_secs_f64());
    let path = a.out.join("beyond.md");
    std::fs::write(&path, &md).map_err(|e| format!("{}: {e}", path.display()))?;
    let json = Report {
        command: &a.command,
        version: nestedq::version::TAG,
        schedule,
        near_within: nestedq::optimum::NEAR_WITHIN,
        near_share: nestedq::optimum::NEAR_SHARE,
        loop_factor: beyond::LOOP_FACTOR,
        rows: &rows,
        claim_7: &claim_7,
        seeds: &outcomes,
    };
    let text = serde_json::to_string_pretty(&json).expect("the report serialises");
    std::fs::write(a.out.join("beyond.json"), text + "\n").map_err(|e| format!("{}: {e}", a.out.display()))?;
    print!("{}", table(&rows));
    println!("\nreport in {}", path.display());
    eprintln!(
        "{} runs in {:.1} s on {} threads",
        outcomes.len() + claim_7.iter().map(|c| c.seeds).sum::<usize>(),
        started.elapsed().as_secs_f64(),
        rayon::current_num_threads()
    );
    Ok(())
}

fn steps_text(v: f64) -> String {
    if v >= 1e6 { format!("{:.2} M", v / 1e6) } else { format!("{:.0} k", v / 1e3) }
}

fn table(rows: &[Row]) -> String {
    let mut s = String::from(
        "| world | setting | reached | steps to threshold: median [IQR] | training s to threshold: median [IQR] | final policy loops |\n|---|---|---|---|---|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {}/{} | {} [{} – {}] | {:.1} [{:.1} – {:.1}] | {}/{} |\n",
            r.world.name(),
            r.setting.name(),
            r.reached,
            r.seeds,
            steps_text(r.steps[1]),
            steps_text(r.steps[0]),
            steps_text(r.steps[2]),
            r.seconds[1],
            r.seconds[0],
            r.seconds[2],
            r.loops,
            r.seeds
        ));
    }
    s
}

fn markdown(
    a: &Args,
    sch: Schedule,
    rows: &[Row],
    figure: &Figure,
    claim_7: &[Claim7],
    outcomes: &[SeedOutcome],
    wall: f64,
) -> String {
    let mut s = String::from("# Beyond the paper: learning that scales\n\n");
    s.push_str(&format!(
        "Training steps until the greedy policy is near the optimum reward per step (within {} of it, or {} % of the way from −1 to it where that is stricter: `optimum::near_optimal`), under each learner setting ({}), over seeds {}–{}. Every {} training steps the greedy policy (exploration off, learning frozen) runs {} steps on a copy of the world; the steps to threshold are those of the first of two consecutive passes, and training stops there. A seed that never passes twice in a row within the budget of {} steps counts as the budget; the paper-literal learner's budget in the worlds above 64 cells is {} steps, to keep the report short (it has not reached the optimum of `four-rooms` by 2 M steps). Training seconds exclude the evaluations; seeds run in parallel on {} threads, so they are the seconds of one thread sharing the machine. The final policy *loops* when, from the start in some configuration and light, it does not complete the task within {}× the shortest path. Generated by `nestedq reproduce --beyond`.\n\n",
        nestedq::optimum::NEAR_WITHIN,
        nestedq::optimum::NEAR_SHARE * 100.0,
        Setting::ALL.map(Setting::name).join(", "),
        a.first_seed,
        a.first_seed + a.seeds - 1,
        steps_text(sch.every as f64),
        sch.eval,
        steps_text(sch.budget as f64),
        steps_text(World::FourRooms.budget(Setting::PAPER_LITERAL, sch) as f64),
        rayon::current_num_threads(),
        beyond::LOOP_FACTOR,
    ));
    s.push_str(&table(rows));
    s.push_str("\nPaper-literal over recommended, medians (steps; training seconds):\n\n");
    for w in World::ALL {
        if let Some((steps, secs)) = beyond::speedup(rows, w) {
            // A paper-literal seed that never got there counts as its budget:
            // then the ratios are only lower bounds.
            let short = rows.iter().any(|r| r.world == w && r.setting == Setting::PAPER_LITERAL && r.reached < r.seeds);
            let bound = if short { "at least " } else { "" };
            s.push_str(&format!(
                "- {}: {bound}{steps:.1}× fewer steps, {bound}{secs:.1}× less training time\n",
                w.name()
            ));
        }
    }
    s.push_str(&format!("\n![{}]({})\n\n{}\n", figure.title, figure.file, figure.caption));
    s.push_str("\n## Claim 7 (§3.2) under each setting\n\nSeeds whose `routes` run builds Q15 or Q25 on Q20 (cell 9) and then one step (the paper: \"some seeds\"):\n\n");
    for c in claim_7 {
        s.push_str(&format!("- {}: {} of {}\n", c.setting.name(), c.built_on_9, c.seeds));
    }
    s.push_str("\n## The worlds\n\n");
    for w in World::ALL {
        s.push_str(&format!("- {}: {}\n", w.name(), w.source()));
    }
    s.push_str("\n<details><summary>Every seed</summary>\n\n| world | setting | seed | reached at | training s | final greedy | optimum | loops in (configuration, light) |\n|---|---|---|---|---|---|---|---|\n");
    for o in outcomes {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {:.1} | {:.3} | {:.3} | {} |\n",
            o.world.name(),
            o.setting.name(),
            o.seed,
            o.reached_at.map_or("never".into(), |v| steps_text(v as f64)),
            o.seconds_to_threshold,
            o.final_greedy,
            o.optimum,
            o.loops_in.map_or("—".into(), |(c, l)| format!("({c}, {l})"))
        ));
    }
    s.push_str("\n</details>\n\n## How this report was produced\n\n");
    s.push_str(&format!(
        "```sh\n{}\n```\n\n- nestedq {}\n- budget {} steps, evaluation every {} steps over {} greedy steps (`--steps-scale` {})\n- {:.0} s of wall time in all\n",
        a.command,
        nestedq::version::TAG,
        sch.budget,
        sch.every,
        sch.eval,
        a.steps_scale,
        wall
    ));
    s
}
