//! Probe for claim 2 (the order of mastery) at a finer time resolution than
//! the report's: `cargo run --release --example mastery_probe -- SETTING STEPS SEEDS`
//! (SETTING a setting's name, `paper-literal` or `recommended`; e.g.
//! `recommended 60000 10`).
//!
//! For each seed of `eq16` trained STEPS steps it prints two orders:
//! - `curve`: the claim's own measure ([`mastery_step`](nestedq::experiments::claims::mastery_step), 75 % of the
//!   way from the first window to the final level of each skill's
//!   performance curve), on a run this short, so that the curve's 256 buckets
//!   are fine (256 steps each at 60 k);
//! - `greedy`: when each skill's greedy policy, traced from the start cell
//!   in both configurations (and, for Q11/Q25, under both lights; Q9/Q10
//!   under the light that cues them, as in Tables 1–4), first does its job in
//!   the fewest steps and keeps doing so at every later checkpoint
//!   (checkpoints four to an octave from 64 steps).
//!
//! `ok` marks a seed whose later of Q11/Q25 is no later than the earlier of
//! Q9/Q10 (claim 2's test), `X` one that is not or has a skill never mastered.
use nestedq::config::Setting;
use nestedq::experiments::claims::{FIND_BLUE, Mastery};
use nestedq::experiments::runs::Experiment;
use nestedq::world::Floor;
use nestedq::{Simulation, inspect};

/// Whether `skill`'s greedy policy from the start does its job in the fewest steps.
fn competent(sim: &Simulation, skill: usize) -> bool {
    let (n, w) = (sim.nested().expect("eq16 is nested"), sim.world());
    let wc = w.config();
    let from = wc.start;
    let dist = wc.distances_from(from);
    let configurations = 0..wc.configurations.len();
    let trace = |k, light| inspect::trace(n, w, sim.rules(), skill, k, from, light).expect("a valid trace");
    match nestedq::choices::cell(skill) {
        // A position skill: the shortest path, in every configuration and light.
        Some(target) => (0..wc.lights.len()).all(|light| {
            configurations.clone().all(|k| {
                let t = trace(k, light);
                t.reached && Some(t.steps) == dist[target as usize]
            })
        }),
        // A find-panel skill: the best search order, the nearer panel first
        // (2·d(near) + d(near, far) over the two configurations).
        None => {
            let floor = if skill == FIND_BLUE { Floor::Blue } else { Floor::Green };
            let at: Vec<u32> = configurations
                .clone()
                .map(|k| (0..wc.cells() as u32).find(|&c| w.floor_at(k, c) == floor).expect("a panel"))
                .collect();
            let d = |c: u32| dist[c as usize].expect("reachable");
            let between = wc.distances_from(at[0])[at[1] as usize].expect("reachable");
            let best = 2 * d(at[0]).min(d(at[1])) + between;
            let light = inspect::default_light_index(w, skill);
            let traces: Vec<_> = configurations.map(|k| trace(k, light)).collect();
            traces.iter().all(|t| t.reached) && traces.iter().map(|t| t.steps).sum::<u32>() == best
        }
    }
}

/// Claim 2's test ([`Mastery::spatial_first`]) as the probe prints it.
fn order(m: &Mastery) -> &'static str {
    if m.spatial_first() { "ok" } else { "X" }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map_or("recommended", String::as_str);
    let setting = Setting::from_name(name).unwrap_or_else(|| {
        let names: Vec<_> = Setting::ALL.iter().map(|s| s.name()).collect();
        eprintln!("SETTING {name:?}: one of {}", names.join(", "));
        std::process::exit(2)
    });
    let steps: u64 = args.get(2).map_or(60_000, |s| s.parse().expect("STEPS"));
    let seeds: u64 = args.get(3).map_or(10, |s| s.parse().expect("SEEDS"));
    let (mut curve_ok, mut greedy_ok) = (0, 0);
    for seed in 1..=seeds {
        let mut c = Experiment::Eq16.config(seed, 1.0, setting);
        c.phases[0].steps = steps;
        let mut sim = Simulation::new(&c).expect("eq16 runs");
        let mut checkpoints = Vec::new();
        let mut at = 64.0f64;
        while at as u64 <= steps {
            sim.run(at as u64 - sim.steps());
            checkpoints.push((sim.steps(), Mastery::SKILLS.map(|u| competent(&sim, u))));
            at *= 2f64.powf(0.25);
        }
        sim.run(steps - sim.steps());
        let curve = Mastery::of(sim.stats());
        // The first checkpoint from which the skill stays competent.
        let greedy = Mastery::by(|u| {
            let i = Mastery::SKILLS.iter().position(|&s| s == u).expect("one of the four");
            let kept = (0..checkpoints.len()).find(|&j| checkpoints[j..].iter().all(|(_, ok)| ok[i]));
            kept.map(|j| checkpoints[j].0)
        });
        curve_ok += curve.spatial_first() as u32;
        greedy_ok += greedy.spatial_first() as u32;
        let text = |m: &Mastery| {
            let steps: Vec<String> =
                Mastery::SKILLS.iter().zip(m.steps()).map(|(u, at)| format!("Q{u} {at:?}")).collect();
            format!("{} {}", steps.join(" "), order(m))
        };
        println!("seed {seed}: curve {} | greedy {}", text(&curve), text(&greedy));
    }
    println!("in the paper's order: curve {curve_ok}/{seeds}, greedy {greedy_ok}/{seeds}");
}
