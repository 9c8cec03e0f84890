//! Probe for claim 7: from which start cells do Q15 (to 4) and Q25 (to 14)
//! delegate to Q20 (to 9) first? NQ_SET as in routes_rate.
use nestedq::{Simulation, inspect, presets};

fn main() {
    let seeds: u64 = std::env::args().nth(1).map_or(10, |s| s.parse().unwrap());
    let extra = std::env::var("NQ_SET").unwrap_or_default();
    let (mut via9, mut total, mut seeds_any) = (0, 0, 0);
    for seed in 1..=seeds {
        let mut c = presets::preset("routes").unwrap();
        c.seed = seed;
        for kv in extra.split(',').filter(|s| !s.is_empty()) {
            let (k, v) = kv.split_once('=').unwrap();
            c = c.with_setting(k, v).unwrap();
        }
        let mut sim = Simulation::new(&c).unwrap();
        sim.run(c.total_steps());
        let n = sim.nested().unwrap();
        let w = sim.world();
        let mut any = false;
        let mut line = String::new();
        for (skill, light) in [(15usize, 0usize), (25, 1)] {
            for start in 0..15u32 {
                let Ok(t) = inspect::trace(n, w, sim.rules(), skill, 0, start, light) else { continue };
                let calls = t.second_level();
                if t.commands.len() <= 1 {
                    continue;
                }
                total += 1;
                if calls.first() == Some(&20) && t.reached {
                    via9 += 1;
                    any = true;
                    line.push_str(&format!(" Q{skill}@{start}"));
                }
            }
        }
        seeds_any += any as u32;
        println!("seed {seed}:{line}");
    }
    println!("{extra}: {via9}/{total} traces start with Q20; {seeds_any}/{seeds} seeds have one");
}
