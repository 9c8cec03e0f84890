//! Any text as a snapshot file: refused with a field, or safe to continue.
#![no_main]
use libfuzzer_sys::fuzz_target;
use nestedq::snapshot::Snapshot;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(snap) = Snapshot::from_json(text) {
        let mut sim = snap.simulation;
        sim.run(200);
        assert!(sim.stats().reward_sum.is_finite());
    }
});
