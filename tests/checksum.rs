//! The run's checksum, held to constants that the browser build is held to
//! as well (tests/wasm.rs): the same configuration and seed give a
//! bit-identical run natively and in WebAssembly.

use nestedq::config::{Config, LearnerConfig, LearnerKind};
use nestedq::{Simulation, presets};

use crate::checksums::*;

/// The preset as a version-1 document (the paper-literal learner), read back
/// the way a version-1 file or link is.
fn version_1(preset: &str) -> Config {
    let mut c = presets::preset(preset).unwrap();
    c.version = 1;
    c.learner = LearnerConfig { kind: c.learner.kind, ..LearnerConfig::paper_literal() };
    let text = c.to_json();
    assert!(!text.contains("initial_q") && !text.contains("crystallise"), "{text}");
    Config::from_json(&text).unwrap()
}

fn checksum(preset: &str, seed: u64, kind: LearnerKind, steps: u64) -> u64 {
    let mut c = version_1(preset);
    c.seed = seed;
    c.learner.kind = kind;
    let mut sim = Simulation::new(&c).unwrap();
    sim.run(steps);
    sim.checksum()
}

#[test]
fn native_checksums_match_the_constants_the_browser_is_held_to() {
    let nested = checksum("eq16", 7, LearnerKind::Nested, 20_000);
    assert_eq!(nested, EQ16_SEED7_20K, "got {nested:#018x}");
    let flat = checksum("transfer", 3, LearnerKind::Flat, 20_000);
    assert_eq!(flat, FLAT_TRANSFER_SEED3_20K, "got {flat:#018x}");
    // rooms as this build writes it (version 2: walls, the recommended
    // learner), and the same world as a version-2 document that leaves its
    // learner out, which gets the recommended learner: the same run.
    let mut c = presets::preset("rooms").unwrap();
    c.seed = 7;
    assert_eq!(c.version, 2);
    let rooms = run_20k(&Config::from_json(&c.to_json()).unwrap());
    assert_eq!(rooms, ROOMS_SEED7_20K, "got {rooms:#018x}");
    let mut doc: serde_json::Value = serde_json::from_str(&c.to_json()).unwrap();
    doc.as_object_mut().unwrap().remove("learner");
    let bare = Config::from_json(&doc.to_string()).unwrap();
    assert_eq!(bare.learner, LearnerConfig::recommended());
    assert_eq!(run_20k(&bare), ROOMS_SEED7_20K);
}

fn run_20k(c: &Config) -> u64 {
    let mut sim = Simulation::new(c).unwrap();
    sim.run(20_000);
    sim.checksum()
}

#[test]
fn the_checksum_tells_runs_apart() {
    let a = checksum("eq16", 7, LearnerKind::Nested, 20_000);
    assert_ne!(a, checksum("eq16", 8, LearnerKind::Nested, 20_000));
    assert_ne!(a, checksum("eq16", 7, LearnerKind::Nested, 20_001));
}
