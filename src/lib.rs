//! # nestedq — Nested Q-learning (Digney, SAB 1996)
//!
//! A pure-Rust engine for the paper's gridworld and learner: no I/O, no
//! JavaScript bindings. The CLI (`src/bin/nestedq/`) is a thin layer over
//! [`Simulation`]; the browser build (`src/wasm.rs`) one over [`session::Session`].
//!
//! Where each of the paper's equations lives:
//! - Eqs. 1–3 (features, choices): [`choices`], [`world::Layout::features_of`]
//! - Eq. 4 (the sensed state x_l): [`world::Layout::state_id`]
//! - Eq. 7 (r_FEAT), Eqs. 8–15 (choice, rewards, Q and B learning): [`nested`]
//! - the recency exploration E of Eq. 8: [`explore`]
//! - how the tables store Q and the counts (f64, or f32 and u32 above 64 cells): [`values`]
//! - Eqs. 16–18 (the tasks): [`presets`]
//! - the experiments over many seeds and the claims of docs/DESIGN.md §4 checked on
//!   them, one table of claims: [`experiments`] ([`experiments::claims`]);
//!   sweeps: [`sweep`]
//! - interval estimates over runs as rliable defines them (IQM, median, stratified
//!   bootstrap, probability of improvement, performance profiles): [`intervals`]
//!
//! ```
//! use nestedq::{presets, Simulation};
//! let mut config = presets::preset("eq16").unwrap();
//! config.phases[0].steps = 20_000;
//! let mut sim = Simulation::new(&config).unwrap();
//! sim.run(20_000);
//! assert_eq!(sim.steps(), 20_000);
//! ```

pub mod choices;
pub mod config;
pub mod error;
pub mod experiments;
pub mod explore;
pub mod flat;
pub mod history;
pub mod inspect;
pub mod intervals;
pub mod link;
pub mod mask;
pub mod nested;
pub mod optimum;
pub mod presets;
pub mod rng_text;
pub mod rules;
pub mod select;
pub mod session;
pub mod shapes;
pub mod sim;
pub mod snapshot;
pub mod stats;
pub mod summary;
pub mod sweep;
pub mod values;
pub mod version;
pub mod world;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use config::Config;
pub use error::ConfigError;
pub use sim::Simulation;
