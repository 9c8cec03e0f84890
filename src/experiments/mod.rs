//! The paper's experiments over many seeds and its claims (docs/DESIGN.md §4) checked
//! on them. Pure: the CLI owns the threads, the files and the figures; this
//! module runs one seed of one experiment at a time and aggregates finished
//! records deterministically (records are sorted by seed first, so any order
//! of completion gives the same table).
//!
//! - [`claims`]: the table of claims, each with its check, pass rate and the
//!   paper's words, and the helpers that read a run in the paper's numbering;
//!   `tests/claims.rs` and `nestedq reproduce` both use it
//! - [`runs`]: the experiments, one seed at a time, and their records
//! - [`aggregate`]: spreads, bands, shape counts, a typical seed
//! - [`reference`](mod@reference): the optimum reward per step of each task

pub mod aggregate;
pub mod beyond;
pub mod claims;
pub mod reference;
pub mod runs;
