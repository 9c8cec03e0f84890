//! How often §3.2's routes (Q15/Q25 built on Q20) emerge, over seeds:
//!     NQ_SET=... cargo run --release --example routes_rate -- 20
use nestedq::{paper, presets, Simulation};
fn main() {
    let seeds: u64 = std::env::args().nth(1).map_or(20, |s| s.parse().unwrap());
    let extra = std::env::var("NQ_SET").unwrap_or_default();
    let mut hits = 0;
    for seed in 1..=seeds {
        let mut c = presets::preset("routes").unwrap();
        c.seed = seed;
        let mut v = serde_json::to_value(&c).unwrap();
        for kv in extra.split(',').filter(|s| !s.is_empty()) {
            let (k, x) = kv.split_once('=').unwrap();
            let mut slot = &mut v;
            for part in k.split('.') { slot = slot.get_mut(part).unwrap(); }
            *slot = serde_json::from_str(x).unwrap();
        }
        let c: nestedq::Config = serde_json::from_value(v).unwrap();
        let mut sim = Simulation::new(&c).unwrap();
        sim.run(c.total_steps());
        hits += paper::routes_built_on_9(&sim) as usize;
    }
    println!("{extra}: {hits}/{seeds} seeds built on Q20");
}
