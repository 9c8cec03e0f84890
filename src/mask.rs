//! A set of choices as a fixed-width bit mask, wide enough for every choice
//! of the largest world (16 × 16: 5 + 6 + 256 = 267). Bit u set means
//! choice u is in the set.
//!
//! Serialised as one JSON number while every bit is below 128 (the form
//! `u128` masks had, so the runs and checksums of smaller worlds are
//! unchanged), and as an array of its 64-bit words, lowest first, above.

use std::ops::{BitAnd, BitAndAssign, BitOr, BitOrAssign, Not};

use serde::de;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// 64-bit words in a mask.
const WORDS: usize = 5;

/// How many choices a mask can hold.
pub const CAPACITY: usize = 64 * WORDS;

/// A set of choice indices below [`CAPACITY`].
#[derive(Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Mask([u64; WORDS]);

impl Mask {
    pub const EMPTY: Mask = Mask([0; WORDS]);
    pub const FULL: Mask = Mask([u64::MAX; WORDS]);

    /// The set {u}.
    #[inline(always)]
    pub fn bit(u: usize) -> Mask {
        let mut m = Mask::EMPTY;
        m.0[u >> 6] = 1 << (u & 63);
        m
    }

    /// The set {0, …, n − 1} (every choice when n ≥ [`CAPACITY`]).
    #[inline(always)]
    pub fn low(n: usize) -> Mask {
        let mut m = Mask::EMPTY;
        for (w, word) in m.0.iter_mut().enumerate() {
            // Bits of this word below n: 0 to 64, without a branch.
            let k = n.saturating_sub(64 * w).min(64) as u32;
            *word = u64::MAX.checked_shr(64 - k).unwrap_or(0);
        }
        m
    }

    /// Whether u is in the set.
    #[inline(always)]
    pub fn has(self, u: usize) -> bool {
        self.0[u >> 6] >> (u & 63) & 1 == 1
    }

    #[inline(always)]
    pub fn insert(&mut self, u: usize) {
        self.0[u >> 6] |= 1 << (u & 63);
    }

    #[inline(always)]
    pub fn remove(&mut self, u: usize) {
        self.0[u >> 6] &= !(1 << (u & 63));
    }

    #[inline(always)]
    pub fn is_empty(self) -> bool {
        self.0.iter().all(|&w| w == 0)
    }

    #[inline]
    pub fn count(self) -> u32 {
        self.0.iter().map(|w| w.count_ones()).sum()
    }

    /// The smallest member.
    #[inline]
    pub fn first(self) -> Option<usize> {
        self.0.iter().enumerate().find(|(_, w)| **w != 0).map(|(i, w)| 64 * i + w.trailing_zeros() as usize)
    }

    /// The members below `n`, one 64-bit word at a time: (the word's first
    /// index, its bits below `n`). Only the words that reach below `n`.
    #[inline(always)]
    pub fn words_below(self, n: usize) -> impl Iterator<Item = (usize, u64)> {
        let low = Mask::low(n);
        (0..n.div_ceil(64).min(WORDS)).map(move |w| (64 * w, self.0[w] & low.0[w]))
    }

    /// The members, smallest first.
    #[inline(always)]
    pub fn ones(self) -> Ones {
        Ones { words: self.0, i: 0 }
    }

    /// The `k`-th member (0-based), smallest first.
    pub fn nth(self, k: u32) -> Option<usize> {
        self.ones().nth(k as usize)
    }

    /// The mask as a `u128` when every member is below 128.
    fn narrow(self) -> Option<u128> {
        self.0[2..].iter().all(|&w| w == 0).then(|| (self.0[1] as u128) << 64 | self.0[0] as u128)
    }
}

/// The members of a mask, smallest first, a word at a time (a flattened
/// iterator over the words costs several times as many instructions).
pub struct Ones {
    words: [u64; WORDS],
    i: usize,
}

impl Iterator for Ones {
    type Item = usize;
    #[inline(always)]
    fn next(&mut self) -> Option<usize> {
        while self.i < WORDS {
            let w = self.words[self.i];
            if w != 0 {
                self.words[self.i] = w & (w - 1);
                return Some(64 * self.i + w.trailing_zeros() as usize);
            }
            self.i += 1;
        }
        None
    }
}

impl std::fmt::Debug for Mask {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_set().entries(self.ones()).finish()
    }
}

impl From<u128> for Mask {
    fn from(m: u128) -> Mask {
        let mut w = [0; WORDS];
        w[0] = m as u64;
        w[1] = (m >> 64) as u64;
        Mask(w)
    }
}

impl FromIterator<usize> for Mask {
    fn from_iter<I: IntoIterator<Item = usize>>(iter: I) -> Mask {
        let mut m = Mask::EMPTY;
        for u in iter {
            m.insert(u);
        }
        m
    }
}

macro_rules! wordwise {
    ($tr:ident, $f:ident, $tra:ident, $fa:ident, $op:tt) => {
        impl $tr for Mask {
            type Output = Mask;
            #[inline(always)]
            fn $f(self, o: Mask) -> Mask {
                Mask(std::array::from_fn(|i| self.0[i] $op o.0[i]))
            }
        }
        impl $tra for Mask {
            #[inline(always)]
            fn $fa(&mut self, o: Mask) {
                *self = *self $op o;
            }
        }
    };
}
wordwise!(BitAnd, bitand, BitAndAssign, bitand_assign, &);
wordwise!(BitOr, bitor, BitOrAssign, bitor_assign, |);

impl Not for Mask {
    type Output = Mask;
    #[inline(always)]
    fn not(self) -> Mask {
        Mask(self.0.map(|w| !w))
    }
}

impl Serialize for Mask {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self.narrow() {
            Some(m) => s.serialize_u128(m),
            None => self.0.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for Mask {
    /// Read from the JSON text itself: a number above 2^64 reaches a
    /// self-describing visitor as an f64, which cannot hold every mask.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Mask, D::Error> {
        let raw = Box::<serde_json::value::RawValue>::deserialize(d)?;
        let text = raw.get();
        let wrong = || {
            de::Error::custom(format!(
                "expected a choice mask: an integer from 0 to 2^128 − 1 or an array of {WORDS} 64-bit words, got {}",
                text.chars().take(40).collect::<String>()
            ))
        };
        if text.starts_with('[') {
            serde_json::from_str::<[u64; WORDS]>(text).map(Mask).map_err(|_| wrong())
        } else {
            text.parse::<u128>().map(Mask::from).map_err(|_| wrong())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mask_below_128_serialises_as_the_u128_it_replaced_and_a_wider_one_as_words() {
        let m: Mask = [3, 70, 127].into_iter().collect();
        let u = 1u128 << 3 | 1 << 70 | 1 << 127;
        assert_eq!(serde_json::to_string(&m).unwrap(), serde_json::to_string(&u).unwrap());
        assert_eq!(serde_json::from_str::<Mask>(&u.to_string()).unwrap(), m);
        let wide: Mask = [0, 266].into_iter().collect();
        let text = serde_json::to_string(&wide).unwrap();
        assert_eq!(text, format!("[1,0,0,0,{}]", 1u64 << (266 - 256)));
        assert_eq!(serde_json::from_str::<Mask>(&text).unwrap(), wide);
        assert!(serde_json::from_str::<Mask>("[1,2]").is_err());
        assert!(serde_json::from_str::<Mask>("-1").is_err());
    }

    #[test]
    fn set_operations_agree_with_a_set_of_indices() {
        let a: Mask = [0, 63, 64, 128, 200, 319].into_iter().collect();
        let b = Mask::low(129);
        assert_eq!((a & b).ones().collect::<Vec<_>>(), [0, 63, 64, 128]);
        assert_eq!((a & !b).ones().collect::<Vec<_>>(), [200, 319]);
        assert_eq!((a | Mask::bit(5)).count(), 7);
        assert_eq!(a.first(), Some(0));
        assert_eq!((a & !Mask::low(100)).first(), Some(128));
        assert_eq!(a.nth(4), Some(200));
        assert!(Mask::low(0).is_empty());
        assert_eq!(Mask::low(CAPACITY), Mask::FULL);
        assert!(a.has(319) && !a.has(318));
    }
}
