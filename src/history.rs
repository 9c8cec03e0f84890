//! Per-choice performance over time (Figs. 5–6) in bounded memory: time is cut
//! into at most `BUCKETS` equal buckets shared by every choice; when the run
//! outgrows them, neighbouring buckets merge and the width doubles.

use serde::{Deserialize, Serialize};

/// Buckets kept per choice, whatever the length of the run.
pub const BUCKETS: usize = 256;

#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct Bucket {
    count: u64,
    sum: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct History {
    /// Steps per bucket is 2^shift.
    shift: u32,
    /// `buckets[choice][i]` covers steps `[i·width, (i+1)·width)`.
    buckets: Vec<Vec<Bucket>>,
}

/// One bucket as the views see it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Point {
    /// First step the bucket covers.
    pub start: u64,
    /// Invocations that returned in it.
    pub count: u64,
    /// Mean performance (r_LOW returned), NaN-free: `None` when empty.
    pub mean: Option<f64>,
}

impl History {
    pub fn new(choices: usize) -> History {
        History { shift: 0, buckets: vec![Vec::new(); choices] }
    }

    /// Steps per bucket.
    pub fn width(&self) -> u64 {
        1 << self.shift
    }

    /// Records that choice `u` returned `performance` at step `t`.
    #[inline]
    pub fn record(&mut self, u: usize, t: u64, performance: f64) {
        let mut i = (t >> self.shift) as usize;
        // The common case: the bucket exists already (and so i < BUCKETS).
        if let Some(b) = self.buckets[u].get_mut(i) {
            b.count += 1;
            b.sum += performance;
            return;
        }
        while i >= BUCKETS {
            self.merge();
            i = (t >> self.shift) as usize;
        }
        let row = &mut self.buckets[u];
        if row.len() <= i {
            row.resize(i + 1, Bucket::default());
        }
        row[i].count += 1;
        row[i].sum += performance;
    }

    fn merge(&mut self) {
        for row in &mut self.buckets {
            let merged = row
                .chunks(2)
                .map(|p| Bucket { count: p.iter().map(|b| b.count).sum(), sum: p.iter().map(|b| b.sum).sum() })
                .collect();
            *row = merged;
        }
        self.shift += 1;
    }

    /// The curve of one choice, bucket by bucket up to step `now`.
    pub fn curve(&self, u: usize, now: u64) -> Vec<Point> {
        let n = ((now >> self.shift) + 1).min(BUCKETS as u64) as usize;
        (0..n)
            .map(|i| {
                let b = self.buckets[u].get(i).cloned().unwrap_or_default();
                Point {
                    start: (i as u64) << self.shift,
                    count: b.count,
                    mean: (b.count > 0).then(|| b.sum / b.count as f64),
                }
            })
            .collect()
    }

    pub fn choices(&self) -> usize {
        self.buckets.len()
    }

    /// Checks a history loaded from a snapshot.
    pub(crate) fn check(&self, field: &str, choices: usize) -> Result<(), crate::ConfigError> {
        use crate::error::{ConfigError, check_int, check_len};
        check_len(&format!("{field}.buckets"), self.buckets.len(), choices)?;
        check_int(&format!("{field}.shift"), self.shift, 0, 63)?;
        for (u, row) in self.buckets.iter().enumerate() {
            check_int(&format!("{field}.buckets[{u}]"), row.len(), 0, BUCKETS)?;
            if let Some(i) = row.iter().position(|b| !b.sum.is_finite()) {
                return Err(ConfigError::new(format!("{field}.buckets[{u}][{i}].sum"), "must be a finite number"));
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn history_stays_bounded_and_keeps_means() {
        let mut h = History::new(2);
        for t in 0..100_000u64 {
            h.record(0, t, -1.0);
            h.record(1, t, (t % 2) as f64);
        }
        assert!(h.buckets.iter().all(|r| r.len() <= BUCKETS));
        let c0 = h.curve(0, 99_999);
        assert!(c0.len() <= BUCKETS);
        assert!(c0.iter().all(|p| p.mean == Some(-1.0)));
        assert_eq!(c0.iter().map(|p| p.count).sum::<u64>(), 100_000);
        let c1 = h.curve(1, 99_999);
        assert!(c1.iter().all(|p| p.mean.is_some_and(|m| (m - 0.5).abs() < 0.01)));
    }
}
