//! Writes seed inputs for the fuzz targets (fuzz/): every preset as a
//! configuration and as a link, small snapshots mid-run (version 2 with
//! walls and crystallisation state too, and one with shared experience that stops at a completion and stratification), and the version-1 link of
//! tests/fixtures/v1/ (its snapshot, 97 KB, is the same format as `nested`).
//! `cargo run --example fuzz_seeds -- fuzz/seeds` (the Makefile's `fuzz`).

use std::fs;
use std::path::Path;

use nestedq::config::{AcrossCompletion, Crystallise, InitialQ, LearnerConfig, Share, Stratify};
use nestedq::snapshot::Snapshot;
use nestedq::world::{Colour, Configuration, Panel, WorldConfig};
use nestedq::{Simulation, link, presets};

fn main() -> std::io::Result<()> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "fuzz/seeds".into());
    let out = Path::new(&out);
    for dir in ["config", "link", "snapshot"] {
        fs::create_dir_all(out.join(dir))?;
    }
    for name in presets::PRESETS {
        let config = presets::preset(name).expect("a preset");
        fs::write(out.join("config").join(name), config.to_json())?;
        fs::write(out.join("link").join(name), link::encode(&config))?;
    }
    // Snapshots of a 2 × 1 world, small enough for the fuzzer to mutate.
    let mut config = presets::preset("eq16").expect("a preset");
    config.world = WorldConfig {
        width: 2,
        height: 1,
        start: 0,
        configurations: vec![
            Configuration { name: "A".into(), panels: vec![Panel { cell: 1, colour: Colour::Blue }] },
            Configuration { name: "B".into(), panels: vec![Panel { cell: 0, colour: Colour::Green }] },
        ],
        ..WorldConfig::default()
    };
    for (kind, name) in [(nestedq::config::LearnerKind::Nested, "nested"), (nestedq::config::LearnerKind::Flat, "flat")]
    {
        config.learner.kind = kind;
        let mut sim = Simulation::new(&config).expect("a valid configuration");
        sim.run(37);
        fs::write(out.join("snapshot").join(name), Snapshot::new(sim, None).to_json())?;
    }
    // Version 2: a 2 × 2 world with a wall, the recommended learner with a
    // short crystallisation window so its state is filled in.
    config.world = WorldConfig {
        width: 2,
        height: 2,
        walls: vec![1],
        lights: vec![nestedq::world::Light::Blue],
        configurations: vec![Configuration { name: "A".into(), panels: vec![Panel { cell: 3, colour: Colour::Blue }] }],
        ..config.world.clone()
    };
    config.learner = LearnerConfig {
        kind: nestedq::config::LearnerKind::Nested,
        // A short start value keeps the snapshot small for the fuzzer.
        initial_q: InitialQ::Value(-2.5),
        crystallise: Some(Crystallise { window: 2, ..Crystallise::default() }),
        ..LearnerConfig::recommended()
    };
    let mut sim = Simulation::new(&config).expect("a valid configuration");
    sim.run(150);
    fs::write(out.join("snapshot").join("nested-recommended"), Snapshot::new(sim, None).to_json())?;
    fs::write(out.join("config").join("walls"), config.to_json())?;
    fs::write(out.join("link").join("walls"), link::encode(&config))?;
    // The same with shared experience and stratification (a short window, so
    // some skill is judged), whose state the snapshot also carries.
    config.learner = LearnerConfig {
        share: Share::All,
        stratify: Some(Stratify { window: 2, ..Stratify::default() }),
        share_across_completion: AcrossCompletion::Terminal,
        ..config.learner.clone()
    };
    let mut sim = Simulation::new(&config).expect("a valid configuration");
    sim.run(150);
    let text = Snapshot::new(sim, None).to_json();
    Snapshot::from_json(&text).expect("the seed snapshot loads: the fuzzer starts from a valid input");
    fs::write(out.join("snapshot").join("share-stratify"), text)?;
    fs::write(out.join("link").join("share-stratify"), link::encode(&config))?;
    fs::write(out.join("link").join("v1"), include_str!("../tests/fixtures/v1/eq16-seed7.link"))?;
    println!("seeds written under {}", out.display());
    Ok(())
}
