//! Every native integration test, one module per file of tests/, linked into
//! one binary (`cargo test --test integration`; one file's tests:
//! `cargo test --release --test integration claims::`). Fifteen binaries
//! compiled the engine's generic code fifteen times and linked fifteen times
//! (docs/guide.md "Tests"). tests/wasm.rs is its own target: it builds for
//! wasm32 only.

// Shared by the modules below (and, for the checksums, by tests/wasm.rs).
#[path = "common/checksums.rs"]
mod checksums;
#[path = "common/row_world.rs"]
mod row_world;

mod beyond;
mod checksum;
mod claims;
mod cli;
mod config;
mod crystallise;
mod experiments;
mod intervals;
mod large;
mod nested;
mod properties;
mod session;
mod share;
mod versions;
mod walls;
mod world;
