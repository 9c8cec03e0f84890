//! Any text as a share link: refused with a message, or a valid, runnable
//! configuration that encodes back to a link decoding to itself.
#![no_main]
use libfuzzer_sys::fuzz_target;
use nestedq::{Simulation, link};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(config) = link::decode(text) {
        assert_eq!(link::decode(&link::encode(&config)).unwrap(), config);
        Simulation::new(&config).expect("a decoded configuration is valid").run(200);
    }
});
