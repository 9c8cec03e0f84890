// Checksums of known runs ([`nestedq::Simulation::checksum`]), shared by the
// native test (tests/checksum.rs) and the browser test (tests/wasm.rs), so the
// two platforms are held to the same values. Regenerate only when the engine
// deliberately changes what a run does, and say so in the commit.

/// eq16, seed 7, nested learner, after 20,000 steps.
pub const EQ16_SEED7_20K: u64 = 0x0358_e668_5912_0c1d;
/// transfer, seed 3, flat learner, after 20,000 steps.
pub const FLAT_TRANSFER_SEED3_20K: u64 = 0xf471_3e40_de7e_8e1c;
/// rooms as the preset writes it (a version-2 document: walls, the
/// recommended learner), seed 7, after 20,000 steps.
pub const ROOMS_SEED7_20K: u64 = 0xb02f_7d4d_8e8c_552e;
