//! Memory of a long run (docs/guide.md "Limits and guarantees"): runs a preset for
//! up to 10^8 steps and prints the peak resident memory of the process at
//! each decade, plus the size of the learner's state, to show that nothing
//! grows with the number of steps.
//! `cargo run --release --example memory -- [steps] [preset] [setting]`
//! (the setting, e.g. `recommended`, replaces the preset's learner options).

use nestedq::config::Setting;
use nestedq::snapshot::Snapshot;
use nestedq::{Simulation, presets};

/// Peak resident set size of this process in KiB (Linux).
fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn main() {
    let mut args = std::env::args().skip(1);
    let steps: u64 = args.next().map_or(100_000_000, |s| s.parse().expect("steps: a whole number"));
    let preset = args.next().unwrap_or_else(|| "eq16".into());
    let mut config = presets::preset(&preset).expect("a preset name");
    if let Some(name) = args.next() {
        config.learner = Setting::from_name(&name).expect("a setting name").apply(&config.learner);
    }
    config.seed = 1;
    let mut sim = Simulation::new(&config).expect("a valid preset");
    println!("preset {preset}, setting {}, seed 1", config.learner.setting().map_or("custom", Setting::name));
    println!("{:>12}  {:>14}  {:>16}", "steps", "peak RSS (MiB)", "snapshot (bytes)");
    let mut done = 0;
    let mut next = 1_000;
    while done < steps {
        let n = next.min(steps) - done;
        sim.run(n);
        done += n;
        let snapshot = Snapshot::new(sim.clone(), None).to_json().len();
        let rss = peak_rss_kib().map_or("?".into(), |k| format!("{:.1}", k as f64 / 1024.0));
        println!("{done:>12}  {rss:>14}  {snapshot:>16}");
        next *= 10;
    }
}
