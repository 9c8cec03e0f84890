//! The recommended learner's cost per primitive step against the
//! paper-literal one's, side by side in one process (issue 27's 8 × 8
//! figure): both trained on the same world and seed (200,000 steps, so that
//! both hierarchies exist; 0 times learning from scratch), then timed in
//! alternating batches, so that a machine that slows down for a
//! while slows both alike. Prints each setting's median and fastest batch
//! and the ratio of the medians.
//!
//! `cargo run --release --example cost_ratio -- [world.json] [rounds] [warm-up]`
//! (default: examples/worlds/8x8-opposite-free.json, 40 rounds of 25,000
//! steps after 200,000).

use nestedq::Simulation;
use nestedq::config::{Config, Setting};
use std::time::Instant;

const BATCH: u64 = 25_000;

fn main() {
    let mut args = std::env::args().skip(1);
    let path = args.next().unwrap_or_else(|| "examples/worlds/8x8-opposite-free.json".into());
    let rounds: usize = args.next().map_or(40, |s| s.parse().expect("rounds: a whole number"));
    let warm_up: u64 = args.next().map_or(200_000, |s| s.parse().expect("warm-up: a whole number of steps"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let config = Config::from_json(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
    let settings = [Setting::PAPER_LITERAL, Setting::RECOMMENDED];
    let mut sims: Vec<Simulation> = settings
        .iter()
        .map(|s| {
            let mut c = config.clone().under(*s);
            c.seed = 1;
            let mut sim = Simulation::new(&c).expect("a valid world");
            sim.run(warm_up);
            sim
        })
        .collect();
    let mut times = vec![Vec::with_capacity(rounds); settings.len()];
    for _ in 0..rounds {
        for (sim, t) in sims.iter_mut().zip(&mut times) {
            let start = Instant::now();
            sim.run(BATCH);
            t.push(start.elapsed().as_secs_f64() / BATCH as f64);
        }
    }
    println!("{path}: {rounds} rounds of {BATCH} steps each after {warm_up}");
    let mut medians = Vec::new();
    for (s, t) in settings.iter().zip(&mut times) {
        t.sort_by(f64::total_cmp);
        let (median, fastest) = (t[t.len() / 2], t[0]);
        println!("{:>14}: median {:.0} ns/step, fastest {:.0} ns/step", s.name(), median * 1e9, fastest * 1e9);
        medians.push(median);
    }
    println!("recommended / paper-literal: {:.2} (medians)", medians[1] / medians[0]);
}
