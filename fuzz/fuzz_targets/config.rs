//! Any text as a configuration: refused with a field, or valid and runnable.
#![no_main]
use libfuzzer_sys::fuzz_target;
use nestedq::{Config, Simulation};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(config) = Config::from_json(text) {
        let mut sim = Simulation::new(&config).expect("a parsed configuration is valid");
        sim.run(200);
    }
});
