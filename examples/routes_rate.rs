//! How often §3.2's routes (Q15/Q25 built on Q20) emerge, over seeds:
//!     NQ_SET=learner.bottom_up_weight=0 cargo run --release --example routes_rate -- 20
use nestedq::experiments::claims;
use nestedq::{Simulation, presets};

fn main() {
    let seeds: u64 = std::env::args().nth(1).map_or(20, |s| s.parse().expect("seed count"));
    let extra = std::env::var("NQ_SET").unwrap_or_default();
    let mut hits = 0;
    for seed in 1..=seeds {
        let mut c = presets::preset("routes").unwrap();
        c.seed = seed;
        for kv in extra.split(',').filter(|s| !s.is_empty()) {
            let (k, v) = kv.split_once('=').expect("key=value");
            c = c.with_setting(k, v).unwrap_or_else(|e| panic!("NQ_SET: {e}"));
        }
        let mut sim = Simulation::new(&c).unwrap();
        sim.run(c.total_steps());
        hits += claims::routes_built_on_9(&sim) as usize;
    }
    println!("{extra}: {hits}/{seeds} seeds built on Q20");
}
