//! Recency-based exploration (paper ref. \[13\], docs/DESIGN.md §3):
//! E^f(x, u) = κ·√(n^f(x) − n_last^f(x, u)), where n^f(x) counts the choices
//! chooser f has made in state x and n_last^f(x, u) is that count when f last
//! chose u there. Counting per (chooser, state) rather than global time keeps
//! the bonus from swamping learning in rarely visited states (measured in the
//! prototype, docs/DESIGN.md §3). √ is correctly rounded in IEEE 754, so the bonus is
//! bit-identical on every platform.

use serde::{Deserialize, Serialize};

use crate::values::Count;

/// The counts, stored as `C` ([`crate::values`]: f64, exact up to 2^53, or
/// u32 in the largest worlds).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Recency<C: Count = f64> {
    choices: usize,
    /// Rows per chooser: one per state that has one (the tables' rows).
    states: usize,
    /// n^f(x), `[chooser][row]`. Wide counts are f64 so the bonus loop is
    /// a subtraction and a √ per lane, which vectorises.
    visits: Vec<C>,
    /// n_last^f(x, u), `[chooser][row][choice]`.
    last: Vec<C>,
}

impl<C: Count> Recency<C> {
    pub fn new(choosers: usize, states: usize, choices: usize) -> Recency<C> {
        let zero = C::put(0.0);
        Recency {
            choices,
            states,
            visits: vec![zero; choosers * states],
            last: vec![zero; choosers * states * choices],
        }
    }

    /// Adds κ·√(n − n_last) to each score.
    #[inline]
    pub fn add_bonus(&self, chooser: usize, x: usize, kappa: f64, scores: &mut [f64]) {
        let cs = chooser * self.states + x;
        let n = self.visits[cs].get();
        let last = &self.last[cs * self.choices..][..self.choices];
        for (s, &l) in scores.iter_mut().zip(last) {
            *s += kappa * (n - l.get()).sqrt();
        }
    }

    /// Notes that `chooser` chose `u` in `x`. A count stops at its limit
    /// (2^53 for f64, where it stops counting exactly; u32::MAX) rather than
    /// drift, so every difference stays a non-negative integer however long
    /// the run.
    #[inline]
    pub fn note(&mut self, chooser: usize, x: usize, u: usize) {
        let cs = chooser * self.states + x;
        let n = self.visits[cs].next();
        self.visits[cs] = n;
        self.last[cs * self.choices + u] = n;
    }

    /// Checks counts loaded from a snapshot: the shape `choosers × states ×
    /// choices`, and 0 ≤ n_last ≤ n ≤ the limit so every √ is of a non-negative number.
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
            let n = n.get();
            check_range(&format!("{field}.visits[{cs}]"), n, 0.0, C::LIMIT)?;
            for (u, &l) in self.last[cs * choices..][..choices].iter().enumerate() {
                check_range(&format!("{field}.last[{}]", cs * choices + u), l.get(), 0.0, n)?;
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
    pub fn remapped(&self, from: &[Option<usize>]) -> Recency<C> {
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
        self.visits[chooser * self.states + x].get()
    }
}
