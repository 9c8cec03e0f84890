//! The run's checksum, held to constants that the browser build is held to
//! as well (tests/wasm.rs): the same configuration and seed give a
//! bit-identical run natively and in WebAssembly.

use nestedq::config::{Config, LearnerConfig, LearnerKind};
use nestedq::{Simulation, presets};

include!("common/checksums.rs");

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
    // Version 8 (the preset as this build writes it): walls, diameter start
    // values but the position skills' moves at 0, crystallisation judged
    // over 800 returns that settles η_Q and fades w_B·B, shared experience
    // that reaches past a completion only the skills it ends.
    // The checksum covers the configuration, so the phase keeps the length
    // `rooms` had when these constants were taken (1 M; 200 k since version 4).
    let mut c = presets::preset("rooms").unwrap();
    c.seed = 7;
    c.phases[0].steps = 1_000_000;
    assert_eq!(c.version, 8);
    let rooms = run_20k(&Config::from_json(&c.to_json()).unwrap());
    assert_eq!(rooms, ROOMS_V8_SEED7_20K, "got {rooms:#018x}");
    // Versions 7 to 2, as documents leaving their learner out: each
    // version's recommended learner, exactly as before the next version.
    for (version, learner, want) in [
        (7, LearnerConfig::recommended_v7(), ROOMS_V7_SEED7_20K),
        (6, LearnerConfig::recommended_v6(), ROOMS_V6_SEED7_20K),
        (5, LearnerConfig::recommended_v5(), ROOMS_V5_SEED7_20K),
        (4, LearnerConfig::recommended_v4(), ROOMS_V4_SEED7_20K),
        (3, LearnerConfig::recommended_v3(), ROOMS_V3_SEED7_20K),
        (2, LearnerConfig::recommended_v2(), ROOMS_SEED7_20K),
    ] {
        let mut doc: serde_json::Value = serde_json::from_str(&c.to_json()).unwrap();
        doc["version"] = version.into();
        doc.as_object_mut().unwrap().remove("learner");
        let old = Config::from_json(&doc.to_string()).unwrap();
        assert_eq!(old.learner, learner, "version {version}");
        let rooms = run_20k(&old);
        assert_eq!(rooms, want, "version {version}: got {rooms:#018x}");
    }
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
