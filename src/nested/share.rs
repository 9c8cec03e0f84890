//! The row maximum that shared experience reads (docs/DESIGN.md §8): for
//! every skill f and state x, which entry of Q^f(x, ·) is the largest over
//! the choices f may make there *alone on the stack* (its "standard" mask,
//! [`Model::alone`]). Eq. 11's max for an off-stack f is then one lookup
//! instead of a 75-wide scan per skill per step.
//!
//! The cache holds the index the direct scan ([`crate::select::max`]: the
//! first strictly larger entry, in index order) would find, so the value read
//! is the same f64 as the direct max, −0.0 and 0.0 included. It is derived
//! from the Q tables: never stored in a snapshot, built at the first learning
//! step with shared experience on, dropped whenever the mask it is for could
//! change (the caps, the stack masking) or the tables are replaced.

use super::Model;
use crate::choices::{Choice, PRIMITIVES};
use crate::select;
use crate::world::StateId;

/// Per (skill, state), the index of the standard-mask maximum of Q^f(x, ·).
#[derive(Debug, Clone, PartialEq)]
pub struct RowBest {
    best: Vec<u8>,
    /// The value at `best` (the same f64): read without touching the Q table.
    value: Vec<f64>,
    /// The skills stratification locked when it was built (part of the mask).
    locked: u128,
}

impl RowBest {
    /// The cache for tables `q` (the model's layout: skill, then state, then choice).
    pub fn build(m: &Model, q: &[f64], locked: u128) -> RowBest {
        let ns = m.layout.states();
        let mut best = vec![0u8; m.skills() * ns];
        let mut value = vec![0.0; m.skills() * ns];
        for s in 0..m.skills() {
            for x in 0..ns as StateId {
                let k = s * ns + x as usize;
                best[k] = scan(m, q, PRIMITIVES + s, x, locked);
                value[k] = q[m.q_index(PRIMITIVES + s, x) + best[k] as usize];
            }
        }
        RowBest { best, value, locked }
    }

    #[inline]
    fn key(m: &Model, skill: Choice, x: StateId) -> usize {
        (skill - PRIMITIVES) * m.layout.states() + x as usize
    }

    /// max_u Q^skill(x, u) over the standard mask: the same value as
    /// `select::max(row, m.alone(x, skill, locked))`.
    #[inline]
    pub fn max(&self, m: &Model, skill: Choice, x: StateId) -> f64 {
        self.value[Self::key(m, skill, x)]
    }

    /// Q^skill(x, u) has just changed from `old` to its value in `q`. An
    /// increase, or a change off the argmax, is O(1); the argmax entry
    /// decreasing rescans the row.
    #[inline]
    pub fn wrote(&mut self, m: &Model, q: &[f64], skill: Choice, x: StateId, u: Choice, old: f64) {
        let k = Self::key(m, skill, x);
        let new = q[m.q_index(skill, x) + u];
        let b = self.best[k] as usize;
        if u == b {
            // Every earlier available entry is below `old`, every later one
            // at most `old`: it stays the first maximum unless it fell.
            if new < old {
                self.best[k] = scan(m, q, skill, x, self.locked);
                self.value[k] = q[m.q_index(skill, x) + self.best[k] as usize];
            } else {
                self.value[k] = new;
            }
        } else if (new > self.value[k] || (new == self.value[k] && u < b))
            && m.alone(x, skill, self.locked) >> u & 1 == 1
        {
            self.best[k] = u as u8;
            self.value[k] = new;
        }
    }

    /// Whether every entry is what a scan of `q` finds (tests, checks).
    pub fn matches(&self, m: &Model, q: &[f64], locked: u128) -> bool {
        *self == RowBest::build(m, q, locked)
    }

    /// The locked skills it was built for.
    pub fn locked(&self) -> u128 {
        self.locked
    }
}

/// The index the direct scan finds: the first available entry larger than
/// every one before it.
fn scan(m: &Model, q: &[f64], skill: Choice, x: StateId, locked: u128) -> u8 {
    let row = &q[m.q_index(skill, x)..][..m.choices];
    let avail = m.alone(x, skill, locked);
    let mut scratch = [0.0; select::MAX_CHOICES];
    let u = select::first_max_index(row, avail, &mut scratch);
    debug_assert_eq!(row[u].to_bits(), select::max(row, avail).to_bits());
    u as u8
}
