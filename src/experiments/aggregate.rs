//! Finished records over seeds, summed up deterministically: spreads, the
//! bands of the figures, how often each trace shape occurred, and a typical
//! seed.

use std::collections::BTreeMap;

use serde::Serialize;

use super::runs::{Eq16Record, RewardCurve};
use crate::choices::Choice;
use crate::shapes::{self, PaperShape};
use crate::summary::RunSummary;

/// Mean and spread of some numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Spread {
    pub n: usize,
    pub mean: f64,
    /// Sample standard deviation (0 for a single value).
    pub sd: f64,
    pub min: f64,
    pub max: f64,
}

impl Spread {
    /// `None` for no values.
    pub fn of(values: &[f64]) -> Option<Spread> {
        let n = values.len();
        if n == 0 {
            return None;
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let var = if n > 1 { values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64 } else { 0.0 };
        let (min, max) = values.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
        Some(Spread { n, mean, sd: var.sqrt(), min, max })
    }

    /// "mean ± sd" with `decimals` decimals.
    pub fn text(&self, decimals: usize) -> String {
        format!("{:.*} ± {:.*}", decimals, self.mean, decimals, self.sd)
    }
}

/// "mean ± sd" of `values`, or "–" when there are none.
pub fn spread_text(values: &[f64], decimals: usize) -> String {
    Spread::of(values).map_or_else(|| "–".into(), |s| s.text(decimals))
}

/// Pointwise mean and spread over seeds of curves that share their x values
/// (the same steps give the same buckets); points no seed has are `None`.
pub fn band(curves: &[Vec<(u64, Option<f64>)>]) -> Vec<(u64, Option<Spread>)> {
    let len = curves.iter().map(Vec::len).max().unwrap_or(0);
    (0..len)
        .map(|i| {
            let x = curves.iter().find_map(|c| c.get(i).map(|p| p.0)).unwrap_or(0);
            let ys: Vec<f64> = curves.iter().filter_map(|c| c.get(i).and_then(|p| p.1)).collect();
            (x, Spread::of(&ys))
        })
        .collect()
}

/// The performance curve of choice `u` over the seeds, as [`band`] takes it.
pub fn performance_band(eq16: &[Eq16Record], u: Choice) -> Vec<(u64, Option<Spread>)> {
    let curves: Vec<Vec<(u64, Option<f64>)>> =
        eq16.iter().map(|r| r.performance[u].iter().map(|p| (p.start, p.mean)).collect()).collect();
    band(&curves)
}

/// A reward curve family as [`band`] takes it.
pub fn reward_band(curves: &[&RewardCurve]) -> Vec<(u64, Option<Spread>)> {
    let curves: Vec<Vec<(u64, Option<f64>)>> =
        curves.iter().map(|c| c.iter().map(|&(x, y)| (x, Some(y))).collect()).collect();
    band(&curves)
}

/// One trace's shape and how often it occurred.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShapeCount {
    /// The depth-2 commands, e.g. "Q11 Q25".
    pub sequence: String,
    pub functional: bool,
    pub exact: bool,
    /// Whether the trace reached its feature.
    pub reached: bool,
    pub seeds: usize,
}

/// For each of the four traces ("Q9 World1", …), which depth-2 sequences
/// occurred over the seeds, most common first (ties by sequence): the
/// any-world count of [`crate::shapes::count`], named as the paper does.
pub fn shape_counts(eq16: &[Eq16Record]) -> Vec<(String, Vec<ShapeCount>)> {
    let runs: Vec<Vec<shapes::TraceShape>> =
        eq16.iter().map(|r| r.summary.traces.iter().flatten().map(|t| shapes::of_trace(t, true)).collect()).collect();
    shapes::count(runs.iter().map(Vec::as_slice))
        .into_iter()
        .map(|(label, counts)| {
            let counts = counts
                .into_iter()
                .map(|c| ShapeCount {
                    sequence: c.sequence,
                    functional: matches!(c.paper, Some(PaperShape::Exact | PaperShape::Functional)),
                    exact: c.paper == Some(PaperShape::Exact),
                    reached: c.reached,
                    seeds: c.seeds,
                })
                .collect();
            (label, counts)
        })
        .collect()
}

/// The signature of a run's four traces: their depth-2 sequences.
fn signature(s: &RunSummary) -> Vec<String> {
    s.traces.iter().flatten().map(shapes::second_level_text).collect()
}

/// The index in `eq16` of a typical seed: one whose four traces together are
/// the most common combination (ties: the lowest seed).
pub fn typical(eq16: &[Eq16Record]) -> Option<usize> {
    let mut counts: BTreeMap<Vec<String>, usize> = BTreeMap::new();
    for r in eq16 {
        *counts.entry(signature(&r.summary)).or_default() += 1;
    }
    let best = counts.values().copied().max()?;
    eq16.iter().position(|r| counts[&signature(&r.summary)] == best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spread_is_mean_and_sample_deviation() {
        let s = Spread::of(&[1.0, 2.0, 3.0]).unwrap();
        assert_eq!((s.n, s.mean, s.sd, s.min, s.max), (3, 2.0, 1.0, 1.0, 3.0));
        assert_eq!(Spread::of(&[]), None);
        assert_eq!(Spread::of(&[5.0]).unwrap().sd, 0.0);
    }

    #[test]
    fn band_is_pointwise_over_seeds_and_skips_missing_points() {
        let b = band(&[vec![(0, Some(1.0)), (10, None)], vec![(0, Some(3.0)), (10, Some(4.0))]]);
        assert_eq!(b.len(), 2);
        assert_eq!(b[0].1.unwrap().mean, 2.0);
        assert_eq!((b[1].0, b[1].1.unwrap().n, b[1].1.unwrap().mean), (10, 1, 4.0));
    }
}
