// Checksums of known runs ([`nestedq::Simulation::checksum`]), shared by the
// native test (tests/checksum.rs) and the browser test (tests/wasm.rs), so the
// two platforms are held to the same values. Regenerate only when the engine
// deliberately changes what a run does, and say so in the commit.

/// eq16, seed 7, nested learner, after 20,000 steps.
pub const EQ16_SEED7_20K: u64 = 0x0358_e668_5912_0c1d;
/// transfer, seed 3, flat learner, after 20,000 steps.
pub const FLAT_TRANSFER_SEED3_20K: u64 = 0xf471_3e40_de7e_8e1c;
/// rooms as a version-2 document (walls; version 2's recommended learner:
/// diameter start values, crystallisation), seed 7, after 20,000 steps.
pub const ROOMS_SEED7_20K: u64 = 0x7199_6a4e_a910_3647;
/// rooms as version 3 writes it (version 3's recommended learner: shared
/// experience that stops at a completion as well), seed 7, after 20,000 steps.
pub const ROOMS_V3_SEED7_20K: u64 = 0x3d2d_b3cd_3121_06d1;
/// rooms as version 4 writes it (version 4's recommended learner: a
/// completing step or run shared with the skills it ends), seed 7, after
/// 20,000 steps.
pub const ROOMS_V4_SEED7_20K: u64 = 0x518d_c278_2d95_9209;
/// rooms as version 5 writes it (version 5's recommended learner: a
/// crystallised skill's η_Q at a tenth), seed 7, after 20,000 steps.
pub const ROOMS_V5_SEED7_20K: u64 = 0x874e_b828_8942_31a6;
/// rooms as version 6 writes it (version 6's recommended learner:
/// crystallisation judged over 800 returns, fading by 0.85), seed 7, after
/// 20,000 steps.
pub const ROOMS_V6_SEED7_20K: u64 = 0xa1d6_c0cc_9c70_2361;
/// rooms as version 7 writes it (version 7's recommended learner: the
/// position skills' primitive choices start at 0), seed 7, after 20,000 steps.
pub const ROOMS_V7_SEED7_20K: u64 = 0xf1a6_6d07_f3d3_3eb2;
/// rooms as version 8 writes it (version 8's recommended learner: a
/// crystallised skill's w_B·B fades with its exploration to a quarter), seed 7, after
/// 20,000 steps.
pub const ROOMS_V8_SEED7_20K: u64 = 0x2a7c_1668_0290_8791;
