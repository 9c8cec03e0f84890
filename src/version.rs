//! The engine's version: the crate version and the git commit it was built
//! from (see `build.rs`; "unknown" without git). Shown by the page and by
//! `nestedq --version`, and carried by share links beside, never inside, the
//! configuration ([`crate::link`]), so it enters no checksum.

/// The crate version, "0.1.0".
pub const CRATE: &str = env!("CARGO_PKG_VERSION");
/// The short git commit, "1a2b3c4", or "unknown".
pub const COMMIT: &str = env!("NESTEDQ_COMMIT");
/// Both as one tag, "0.1.0+1a2b3c4": what a share link carries.
pub const TAG: &str = concat!(env!("CARGO_PKG_VERSION"), "+", env!("NESTEDQ_COMMIT"));
