//! Masked argmax with seeded random tie-breaking, and masked max. A mask bit
//! `u` set means choice `u` is available; at most 80 choices (the largest
//! grid has 5 + 6 + 64 = 75).

use rand::RngExt;
use rand_pcg::Pcg64Mcg;

/// Most choices any world can have.
pub const MAX_CHOICES: usize = 80;

/// Whether bit `u` of `mask` is set, without a 128-bit variable shift.
#[inline(always)]
fn bit(mask: u128, u: usize) -> bool {
    let word = if u < 64 { mask as u64 } else { (mask >> 64) as u64 };
    word >> (u & 63) & 1 == 1
}

/// The available index with the largest score; equal maxima are broken
/// uniformly at random with the run's RNG (drawn only when there is a tie).
#[inline]
pub fn argmax(scores: &[f64], available: u128, rng: &mut Pcg64Mcg) -> usize {
    let mut best = f64::NEG_INFINITY;
    let mut ties = [0u8; MAX_CHOICES];
    let mut count = 0usize;
    for (u, &s) in scores.iter().enumerate() {
        if !bit(available, u) {
            continue;
        }
        if s > best {
            best = s;
            ties[0] = u as u8;
            count = 1;
        } else if s == best {
            ties[count] = u as u8;
            count += 1;
        }
    }
    debug_assert!(count > 0, "no choice available");
    if count == 1 { ties[0] as usize } else { ties[rng.random_range(0..count as u32) as usize] as usize }
}

/// The largest available value (Eq. 11's max_u).
#[inline]
pub fn max(values: &[f64], available: u128) -> f64 {
    let mut best = f64::NEG_INFINITY;
    for (u, &v) in values.iter().enumerate() {
        if bit(available, u) && v > best {
            best = v;
        }
    }
    best
}

/// A mask with the low `n` bits set.
pub fn low_bits(n: usize) -> u128 {
    if n >= 128 { u128::MAX } else { (1u128 << n) - 1 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn ties_are_broken_uniformly_and_masked_choices_never_win() {
        let mut rng = Pcg64Mcg::seed_from_u64(7);
        let scores = [1.0, 3.0, 3.0, 5.0, 3.0];
        let avail = 0b10111; // choice 3 (the best) is masked out
        let mut seen = [0u32; 5];
        for _ in 0..3000 {
            seen[argmax(&scores, avail, &mut rng)] += 1;
        }
        assert_eq!(seen[0], 0);
        assert_eq!(seen[3], 0);
        for u in [1, 2, 4] {
            assert!((800..1200).contains(&seen[u]), "choice {u} won {} of 3000", seen[u]);
        }
        assert_eq!(max(&scores, avail), 3.0);
    }
}
