//! Masked argmax with seeded random tie-breaking, and masked max. A mask bit
//! `u` set means choice `u` is available ([`Mask`]).

use rand::RngExt;
use rand_pcg::Pcg64Mcg;

use crate::choices::PRIMITIVES;
use crate::mask::{self, Mask};
use crate::values::Value;
use crate::world::MAX_SIDE;

/// Most choices any world can have: the largest grid has 5 + 6 + 16 · 16 = 267.
pub const MAX_CHOICES: usize = PRIMITIVES + 6 + (MAX_SIDE * MAX_SIDE) as usize;
const _: () = assert!(MAX_CHOICES <= mask::CAPACITY);

/// Sets the scores of the unavailable choices to −∞, so that a scan needs
/// no mask test per choice (few choices are unavailable: the features that
/// hold, the skills on the stack).
#[inline]
fn mask_out(scores: &mut [f64], available: Mask) {
    for (base, mut word) in (!available).words_below(scores.len()) {
        while word != 0 {
            scores[base + word.trailing_zeros() as usize] = f64::NEG_INFINITY;
            word &= word - 1;
        }
    }
}

/// The available index with the largest score; equal maxima are broken
/// uniformly at random with the run's RNG (drawn only when there is a tie).
/// `scores` is used as scratch: the unavailable entries are overwritten.
#[inline(always)]
pub fn argmax(scores: &mut [f64], available: Mask, rng: &mut Pcg64Mcg) -> usize {
    mask_out(scores, available);
    let (mut best, mut first, mut count) = (f64::NEG_INFINITY, 0, 0u32);
    for (u, &s) in scores.iter().enumerate() {
        if s > best {
            (best, first, count) = (s, u, 1);
        } else if s == best {
            count += 1;
        }
    }
    if count == 1 {
        return first;
    }
    // A tie: the k-th of the available choices scoring `best`, in index order.
    let ties: Mask = (available & Mask::low(scores.len())).ones().filter(|&u| scores[u] == best).collect();
    debug_assert!(!ties.is_empty(), "no choice available");
    let k = match ties.count() {
        0 | 1 => 0,
        n => rng.random_range(0..n),
    };
    ties.nth(k).unwrap_or(0)
}

/// The largest available value (Eq. 11's max_u).
#[inline]
pub fn max<V: Value>(values: &[V], available: Mask) -> f64 {
    let mut best = f64::NEG_INFINITY;
    for (u, v) in values.iter().enumerate() {
        let v = v.get();
        if available.has(u) && v > best {
            best = v;
        }
    }
    best
}

/// [`max`], faster for long rows: `values` is copied into `scratch` (at least
/// as long), the unavailable entries set to −∞, and four running maxima kept
/// so the comparisons do not wait on each other.
#[inline]
pub fn max_with<V: Value>(values: &[V], available: Mask, scratch: &mut [f64]) -> f64 {
    let row = &mut scratch[..values.len()];
    V::widen(values, row);
    mask_out(row, available);
    let [a, b, c, d] = lane_maxima::<f64, 4>(row, f64::NEG_INFINITY);
    let (ab, cd) = (if b > a { b } else { a }, if d > c { d } else { c });
    let best = if cd > ab { cd } else { ab };
    if best != 0.0 {
        // Values equal to a non-zero maximum are the same f64, whichever
        // lane found it.
        return best;
    }
    // 0.0 and −0.0 compare equal: return the first, as one scan in order does.
    row.iter().fold(f64::NEG_INFINITY, |b, &v| if v > b { v } else { b })
}

/// The running maxima of `values` in `N` lanes (entry i in lane i mod N),
/// `lowest` where a lane has none: `N` comparisons that do not wait on each
/// other, compare-and-select so that a compiler vectorises them and keeps
/// whichever of ±0 came first.
#[inline(always)]
fn lane_maxima<T: PartialOrd + Copy, const N: usize>(values: &[T], lowest: T) -> [T; N] {
    let mut lanes = [lowest; N];
    let mut chunks = values.chunks_exact(N);
    for c in &mut chunks {
        for j in 0..N {
            lanes[j] = if c[j] > lanes[j] { c[j] } else { lanes[j] };
        }
    }
    for (j, &v) in chunks.remainder().iter().enumerate() {
        lanes[j] = if v > lanes[j] { v } else { lanes[j] };
    }
    lanes
}

/// The index [`max`] takes its value from: the first available entry larger
/// than every one before it, which is the first available entry equal (==)
/// to the maximum. `scratch` as in [`max_with`].
#[inline]
pub fn first_max_index<V: Value>(values: &[V], available: Mask, scratch: &mut [f64]) -> usize {
    let best = max_with(values, available, scratch);
    // `scratch` holds the row with the unavailable entries at −∞.
    scratch[..values.len()].iter().position(|&v| v == best).expect("some choice is available")
}

/// [`first_max_index`] without the copy and the mask where that is enough:
/// the row's first entry equal (==) to its unmasked maximum is the answer
/// when it is available (two passes a compiler vectorises); otherwise the
/// masked scan decides. Faster where the unavailable entries are seldom the
/// largest (shared experience's row maxima: 0.2 % of rescans on 8 × 8); not
/// where they often are (Eq. 11's max on the stack from Q = 0, whose
/// unavailable entries stay at 0 while the rest fall).
#[inline]
pub fn first_max_index_fast<V: Value>(values: &[V], available: Mask, scratch: &mut [f64]) -> usize {
    // In the stored type: widening is exact and keeps the order, so the
    // entries equal to the maximum are the same either way.
    let lanes = lane_maxima::<V, 8>(values, V::NEG_INFINITY);
    // ±0 compare equal, so whichever a lane kept finds the same entries.
    let best = lanes.iter().fold(V::NEG_INFINITY, |b, &v| if v > b { v } else { b });
    let first = values
        .chunks(8)
        .enumerate()
        .find(|(_, c)| c.iter().fold(false, |hit, &v| hit | (v == best)))
        .and_then(|(i, c)| Some(8 * i + c.iter().position(|&v| v == best)?))
        .unwrap_or(0);
    if available.has(first) { first } else { first_max_index(values, available, scratch) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn ties_are_broken_uniformly_and_masked_choices_never_win() {
        let mut rng = Pcg64Mcg::seed_from_u64(7);
        let scores = [1.0, 3.0, 3.0, 5.0, 3.0];
        let avail = Mask::from(0b10111); // choice 3 (the best) is masked out
        let mut seen = [0u32; 5];
        for _ in 0..3000 {
            seen[argmax(&mut scores.clone(), avail, &mut rng)] += 1;
        }
        assert_eq!(seen[0], 0);
        assert_eq!(seen[3], 0);
        for u in [1, 2, 4] {
            assert!((800..1200).contains(&seen[u]), "choice {u} won {} of 3000", seen[u]);
        }
        assert_eq!(max(&scores, avail), 3.0);
        assert_eq!(max_with(&scores, avail, &mut [0.0; 5]), 3.0);
    }

    #[test]
    fn the_first_max_index_is_where_the_scan_takes_its_value_from() {
        let mut scratch = [0.0; MAX_CHOICES];
        let values: [f64; 6] = [-0.0, 0.0, -1.0, 0.0, 2.0, 2.0];
        let m = Mask::from;
        assert_eq!(first_max_index(&values, m(0b001111), &mut scratch), 0, "−0.0 first: 0.0 is not larger");
        assert_eq!(first_max_index(&values, m(0b001110), &mut scratch), 1);
        assert_eq!(first_max_index(&values, m(0b111111), &mut scratch), 4, "the first of equal maxima");
        assert_eq!(first_max_index(&values, m(0b100100), &mut scratch), 5, "masked entries never win");
        for avail in (1..64u128).map(Mask::from) {
            let u = first_max_index(&values, avail, &mut scratch);
            assert_eq!(values[u].to_bits(), max(&values, avail).to_bits(), "mask {avail:?}");
            assert_eq!(first_max_index_fast(&values, avail, &mut scratch), u, "one pass, mask {avail:?}");
        }
    }

    #[test]
    fn the_one_pass_first_max_index_agrees_with_the_masked_scan() {
        use rand::RngExt;
        let mut rng = Pcg64Mcg::seed_from_u64(3);
        let mut scratch = [0.0; MAX_CHOICES];
        // Few distinct values (ties, ±0, maxima masked out), every row length
        // up to 75 (every remainder of the four lanes), random masks.
        let pool = [-0.0, 0.0, -1.5, 2.0, -7.25, 2.0];
        for _ in 0..20_000 {
            let n = rng.random_range(1..76);
            let values: Vec<f64> = (0..n).map(|_| pool[rng.random_range(0..pool.len())]).collect();
            let mut avail: Mask = (0..n).filter(|_| rng.random_range(0..4) > 0).collect();
            avail.insert(rng.random_range(0..n));
            let want = first_max_index(&values, avail, &mut scratch);
            assert_eq!(first_max_index_fast(&values, avail, &mut scratch), want, "{values:?} {avail:?}");
            assert_eq!(max_with(&values, avail, &mut scratch).to_bits(), max(&values, avail).to_bits(), "{values:?}");
            let narrow: Vec<f32> = values.iter().map(|&v| v as f32).collect();
            assert_eq!(first_max_index_fast(&narrow, avail, &mut scratch), want, "f32 {values:?}");
        }
    }
}
