//! How the nested learner's tables store their numbers: a Q value as an
//! f64 or an f32, a recency count as an f64 or a u32. Every computation is
//! in f64 either way; a narrow table rounds what it stores.
//!
//! Worlds of up to 64 cells (every world an earlier build accepted, and the
//! paper's) keep the wide form, so their runs, snapshots and checksums are
//! what they always were; larger worlds keep the narrow one, which halves
//! the bytes per entry (docs/DESIGN.md §10).

use std::fmt::Debug;

use serde::Serialize;
use serde::de::DeserializeOwned;

/// How a table stores a Q value.
pub trait Value:
    Copy + Default + PartialEq + PartialOrd + Debug + Serialize + DeserializeOwned + Send + Sync + 'static
{
    /// How the recency counts of a learner with these values are stored.
    type Count: Count;
    /// −∞, below every stored value.
    const NEG_INFINITY: Self;
    /// The stored value, exactly.
    fn get(self) -> f64;
    /// `v` as stored: itself (f64) or rounded to nearest (f32).
    fn put(v: f64) -> Self;
    /// `to[i] = from[i].get()` for every i.
    fn widen(from: &[Self], to: &mut [f64]);
}

impl Value for f64 {
    type Count = f64;
    const NEG_INFINITY: f64 = f64::NEG_INFINITY;
    #[inline(always)]
    fn get(self) -> f64 {
        self
    }
    #[inline(always)]
    fn put(v: f64) -> f64 {
        v
    }
    #[inline(always)]
    fn widen(from: &[f64], to: &mut [f64]) {
        to.copy_from_slice(from);
    }
}

impl Value for f32 {
    type Count = u32;
    const NEG_INFINITY: f32 = f32::NEG_INFINITY;
    #[inline(always)]
    fn get(self) -> f64 {
        f64::from(self)
    }
    #[inline(always)]
    fn put(v: f64) -> f32 {
        v as f32
    }
    #[inline(always)]
    fn widen(from: &[f32], to: &mut [f64]) {
        for (t, &f) in to.iter_mut().zip(from) {
            *t = f64::from(f);
        }
    }
}

/// How a table stores a recency count (docs/DESIGN.md §3, Eq. 8's E).
pub trait Count: Copy + Default + PartialEq + Debug + Serialize + DeserializeOwned + Send + Sync + 'static {
    /// Where counting stops, so every difference stays a non-negative integer.
    const LIMIT: f64;
    fn get(self) -> f64;
    /// `n`, an integer in [0, LIMIT].
    fn put(n: f64) -> Self;
    /// One more, stopping at [`Count::LIMIT`].
    fn next(self) -> Self;
}

impl Count for f64 {
    /// 2^53: where f64 stops counting exactly.
    const LIMIT: f64 = 9_007_199_254_740_992.0;
    #[inline(always)]
    fn get(self) -> f64 {
        self
    }
    #[inline(always)]
    fn put(n: f64) -> f64 {
        n
    }
    #[inline(always)]
    fn next(self) -> f64 {
        (self + 1.0).min(Self::LIMIT)
    }
}

impl Count for u32 {
    const LIMIT: f64 = u32::MAX as f64;
    #[inline(always)]
    fn get(self) -> f64 {
        f64::from(self)
    }
    #[inline(always)]
    fn put(n: f64) -> u32 {
        n as u32
    }
    #[inline(always)]
    fn next(self) -> u32 {
        self.saturating_add(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn narrow_values_round_to_nearest_and_widen_exactly() {
        assert_eq!(<f32 as Value>::put(0.1).get(), 0.100_000_001_490_116_12);
        assert_eq!(<f32 as Value>::put(-0.0).get().to_bits(), (-0.0f64).to_bits());
        let mut wide = [0.0; 3];
        f32::widen(&[1.5, -2.25, 0.1], &mut wide);
        assert_eq!(wide, [1.5, -2.25, f64::from(0.1f32)]);
        assert_eq!(<f64 as Value>::put(0.1), 0.1);
    }

    #[test]
    fn counts_stop_at_their_limit() {
        assert_eq!(u32::MAX.next(), u32::MAX);
        assert_eq!(7u32.next(), 8);
        assert_eq!(<f64 as Count>::LIMIT.next(), <f64 as Count>::LIMIT);
        assert_eq!(<u32 as Count>::put(<u32 as Count>::LIMIT), u32::MAX);
    }
}
