//! Recency-based exploration (paper ref. \[13\], docs/DESIGN.md §3):
//! E^f(x, u) = κ·√(n^f(x) − n_last^f(x, u)), where n^f(x) counts the choices
//! chooser f has made in state x and n_last^f(x, u) is that count when f last
//! chose u there. Counting per (chooser, state) rather than global time keeps
//! the bonus from swamping learning in rarely visited states (measured in the
//! prototype, docs/DESIGN.md §3). √ is correctly rounded in IEEE 754, so the bonus is
//! bit-identical on every platform.

use serde::{Deserialize, Serialize};

/// 2^53: where f64 stops counting exactly; counts stop there.
const COUNT_LIMIT: f64 = 9_007_199_254_740_992.0;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Recency {
    choices: usize,
    /// Rows per chooser: one per state that has one (the tables' rows).
    states: usize,
    /// n^f(x), `[chooser][row]`. Counts are kept as f64 (exact up to 2^53)
    /// so the bonus loop is a subtraction and a √ per lane, which vectorises.
    visits: Vec<f64>,
    /// n_last^f(x, u), `[chooser][row][choice]`.
    last: Vec<f64>,
}

impl Recency {
    pub fn new(choosers: usize, states: usize, choices: usize) -> Recency {
        Recency { choices, states, visits: vec![0.0; choosers * states], last: vec![0.0; choosers * states * choices] }
    }

    /// Adds κ·√(n − n_last) to each score.
    #[inline]
    pub fn add_bonus(&self, chooser: usize, x: usize, kappa: f64, scores: &mut [f64]) {
        let cs = chooser * self.states + x;
        let n = self.visits[cs];
        let last = &self.last[cs * self.choices..][..self.choices];
        for (s, &l) in scores.iter_mut().zip(last) {
            *s += kappa * (n - l).sqrt();
        }
    }

    /// Notes that `chooser` chose `u` in `x`. A count stops at 2^53 (where
    /// f64 stops counting exactly) rather than drift, so every difference
    /// stays a non-negative integer however long the run.
    #[inline]
    pub fn note(&mut self, chooser: usize, x: usize, u: usize) {
        let cs = chooser * self.states + x;
        let n = (self.visits[cs] + 1.0).min(COUNT_LIMIT);
        self.visits[cs] = n;
        self.last[cs * self.choices + u] = n;
    }

    /// Checks counts loaded from a snapshot: the shape `choosers × states ×
    /// choices`, and 0 ≤ n_last ≤ n ≤ 2^53 so every √ is of a non-negative number.
    pub(crate) fn check(
        &self,
        field: &str,
        choosers: usize,
        states: usize,
        choices: usize,
    ) -> Result<(), crate::ConfigError> {
        use crate::error::{check_len, check_range};
        check_len(&format!("{field}.choices"), self.choices, choices)?;
        check_len(&format!("{field}.states"), self.states, states)?;
        check_len(&format!("{field}.visits"), self.visits.len(), choosers * states)?;
        check_len(&format!("{field}.last"), self.last.len(), choosers * states * choices)?;
        for (cs, &n) in self.visits.iter().enumerate() {
            check_range(&format!("{field}.visits[{cs}]"), n, 0.0, COUNT_LIMIT)?;
            for (u, &l) in self.last[cs * choices..][..choices].iter().enumerate() {
                check_range(&format!("{field}.last[{}]", cs * choices + u), l, 0.0, n)?;
            }
        }
        Ok(())
    }

    /// Restarts `chooser`'s clock: every choice counts as just tried in every
    /// state, so no bonus built up while its exploration was off carries over
    /// (crystallisation's re-open).
    pub fn restart(&mut self, chooser: usize) {
        for x in 0..self.states {
            let cs = chooser * self.states + x;
            let n = self.visits[cs];
            self.last[cs * self.choices..][..self.choices].fill(n);
        }
    }

    /// The counts for new rows: row r of the result is row `from[r]` of
    /// these, or fresh (no choice made yet) where that is `None`.
    pub fn remapped(&self, from: &[Option<usize>]) -> Recency {
        let (nc, choosers) = (self.choices, self.visits.len() / self.states.max(1));
        let mut r = Recency::new(choosers, from.len(), nc);
        for c in 0..choosers {
            for (new, old) in from.iter().enumerate() {
                if let Some(old) = *old {
                    let (n, o) = (c * from.len() + new, c * self.states + old);
                    r.visits[n] = self.visits[o];
                    r.last[n * nc..][..nc].copy_from_slice(&self.last[o * nc..][..nc]);
                }
            }
        }
        r
    }

    /// How many choices `chooser` has made in `x`.
    pub fn visits(&self, chooser: usize, x: usize) -> f64 {
        self.visits[chooser * self.states + x]
    }
}
