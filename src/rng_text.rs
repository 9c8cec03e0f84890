//! The seeded PRNG's state in snapshots, written as a JSON string: its 128-bit
//! state is larger than any number JSON tools (or JavaScript) keep exactly,
//! so it travels as text and comes back bit for bit.
//!
//! Use as `#[serde(with = "crate::rng_text")]` on a `Pcg64Mcg` field.

use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Deserializer, Serializer, de::Error};

pub fn serialize<S: Serializer>(rng: &Pcg64Mcg, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(&serde_json::to_string(rng).map_err(serde::ser::Error::custom)?)
}

pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Pcg64Mcg, D::Error> {
    let text = String::deserialize(d)?;
    serde_json::from_str(&text).map_err(|e| D::Error::custom(format!("not a generator state: {e}")))
}
