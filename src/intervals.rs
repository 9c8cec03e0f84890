//! Interval estimates over runs, as rliable defines them (Agarwal et al.,
//! "Deep RL at the edge of the statistical precipice", NeurIPS 2021): the
//! interquartile mean and the median with percentile-bootstrap confidence
//! intervals, stratified over tasks (worlds) where several are pooled; the
//! probability of improvement of one setting over another; performance
//! profiles over scores normalised as the share of the attainable gain.
//! Shared by `nestedq merge` and the page; the resampling is seeded and
//! portable, so the same runs, resample count and seed give bit-identical
//! intervals natively and in wasm.
//!
//! Inputs are finite numbers: the checked entry points ([`bootstrap_ci`],
//! [`probability_of_improvement`], [`performance_profile`], …) return `None`
//! for empty or non-finite inputs rather than a NaN. The two statistics
//! themselves ([`iqm`], [`median`]) are plain `fn(&[f64]) -> f64` so that
//! they can be bootstrapped; they return NaN for an empty slice or one that
//! holds a NaN (never a number computed with the NaN dropped).

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

/// Bootstrap resamples unless told otherwise.
pub const DEFAULT_RESAMPLES: u32 = 10_000;
/// Most resamples a caller may ask for (`nestedq merge --resamples`).
pub const MAX_RESAMPLES: u32 = 1_000_000;
/// The confidence level of an interval unless told otherwise.
pub const DEFAULT_LEVEL: f64 = 0.95;

/// A point estimate and its confidence interval `[low, high]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Interval {
    pub point: f64,
    pub low: f64,
    pub high: f64,
}

impl Interval {
    /// `point [low, high]` with `decimals` decimals.
    pub fn text(&self, decimals: usize) -> String {
        format!("{:.*} [{:.*}, {:.*}]", decimals, self.point, decimals, self.low, decimals, self.high)
    }
}

/// How a report resamples: the count and the seed it states.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Bootstrap {
    pub resamples: u32,
    pub seed: u64,
}

impl Default for Bootstrap {
    fn default() -> Bootstrap {
        Bootstrap { resamples: DEFAULT_RESAMPLES, seed: 0 }
    }
}

/// The IQM and the median of some runs, each with its 95 % interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimates {
    pub iqm: Interval,
    pub median: Interval,
}

impl Estimates {
    /// Both statistics of one task's runs, resampled as `b` says at
    /// [`DEFAULT_LEVEL`]; `None` for no runs or a non-finite value.
    pub fn of(runs: &[f64], b: Bootstrap) -> Option<Estimates> {
        let [iqm, median] = bootstrap_cis(&[runs], [iqm, median], b.resamples, b.seed, DEFAULT_LEVEL)?;
        Some(Estimates { iqm, median })
    }
}

fn all_finite(x: &[f64]) -> bool {
    x.iter().all(|v| v.is_finite())
}

fn sorted(x: &[f64]) -> Vec<f64> {
    let mut s = x.to_vec();
    s.sort_by(f64::total_cmp);
    s
}

/// The interquartile mean, exactly as scipy's `trim_mean(x, 0.25)` (and
/// rliable's IQM): sorted, ⌊n/4⌋ values dropped at each end, the mean of the
/// rest. For n = 1, 2, 3 nothing is dropped (the plain mean); for n = 5 one
/// at each end. NaN for no values or when any value is NaN.
pub fn iqm(x: &[f64]) -> f64 {
    if x.is_empty() || x.iter().any(|v| v.is_nan()) {
        return f64::NAN;
    }
    let s = sorted(x);
    let cut = s.len() / 4;
    let kept = &s[cut..s.len() - cut];
    kept.iter().sum::<f64>() / kept.len() as f64
}

/// The median: the middle value, or the mean of the two middle values for
/// an even count. NaN for no values or when any value is NaN.
pub fn median(x: &[f64]) -> f64 {
    if x.is_empty() || x.iter().any(|v| v.is_nan()) {
        return f64::NAN;
    }
    let s = sorted(x);
    let m = s.len() / 2;
    if s.len() % 2 == 1 { s[m] } else { (s[m - 1] + s[m]) / 2.0 }
}

/// The `q`-quantile (0 ≤ q ≤ 1) of sorted, non-empty `s` by numpy's default
/// `np.percentile(…, method="linear")` (Hyndman and Fan's type 7): the
/// virtual index h = (m − 1)·q between s[⌊h⌋] and s[⌊h⌋ + 1], interpolated
/// linearly, with numpy's own form of the interpolation (from the upper
/// value when the fraction is ½ or more).
fn percentile(s: &[f64], q: f64) -> f64 {
    let h = (s.len() - 1) as f64 * q;
    let lo = (h.floor() as usize).min(s.len() - 1);
    let hi = (lo + 1).min(s.len() - 1);
    let t = h - lo as f64;
    let (a, b) = (s[lo], s[hi]);
    if t >= 0.5 { b - (b - a) * (1.0 - t) } else { a + (b - a) * t }
}

/// One task's share of a resample, appended to `into`: as many draws with
/// replacement from `runs` as it has, each index uniform by `random_range`
/// over `u32` (the same draws on every platform); `idx` is scratch.
fn resample_into(rng: &mut Pcg64Mcg, runs: &[f64], idx: &mut Vec<usize>, into: &mut Vec<f64>) {
    let n = runs.len();
    idx.clear();
    idx.extend((0..n).map(|_| rng.random_range(0..n as u32) as usize));
    into.extend(idx.iter().map(|&i| runs[i]));
}

fn level_ok(resamples: u32, level: f64) -> bool {
    resamples >= 1 && level > 0.0 && level < 1.0
}

/// The interval from resampled statistics: their (1 − level)/2 and
/// (1 + level)/2 quantiles (`percentile`); `None` if any is NaN.
fn interval(point: f64, mut stats: Vec<f64>, level: f64) -> Option<Interval> {
    if point.is_nan() || stats.iter().any(|v| v.is_nan()) {
        return None;
    }
    stats.sort_by(f64::total_cmp);
    let tail = (1.0 - level) / 2.0;
    Some(Interval { point, low: percentile(&stats, tail), high: percentile(&stats, 1.0 - tail) })
}

/// A percentile-bootstrap confidence interval of `statistic` over the runs
/// of several tasks (strata), as rliable's `StratifiedBootstrap`: each of
/// `resamples` resamples draws, independently for every task, as many runs
/// with replacement from that task's runs as it has, pools the draws of all
/// tasks (in task order) and applies `statistic` to the pool. The interval
/// is the (1 − level)/2 and (1 + level)/2 quantiles of the resampled
/// statistics by numpy's default `np.percentile` (linear: the virtual index
/// (m − 1)·q into the m sorted statistics, interpolated between its two
/// neighbours); the point is `statistic` of all the runs pooled. One task
/// is the plain bootstrap; a task with one run always draws that run, so a
/// single run gives the interval `[point, point]`.
///
/// The draws come from `Pcg64Mcg::seed_from_u64(seed)` in a fixed order
/// (resample by resample, task by task, run by run), so the same inputs,
/// count and seed give the same interval bit for bit on every platform.
/// `None` for no tasks, a task with no runs, a non-finite value,
/// `resamples` = 0, `level` outside (0, 1), or a NaN from `statistic`.
pub fn bootstrap_ci(
    tasks: &[&[f64]],
    statistic: fn(&[f64]) -> f64,
    resamples: u32,
    seed: u64,
    level: f64,
) -> Option<Interval> {
    bootstrap_cis(tasks, [statistic], resamples, seed, level).map(|[i]| i)
}

/// [`bootstrap_ci`] of several statistics over the same resamples: each
/// interval is the one [`bootstrap_ci`] gives for its statistic with this
/// seed, the draws made once. `None` as there, if for any statistic.
pub fn bootstrap_cis<const N: usize>(
    tasks: &[&[f64]],
    statistics: [fn(&[f64]) -> f64; N],
    resamples: u32,
    seed: u64,
    level: f64,
) -> Option<[Interval; N]> {
    if tasks.is_empty() || tasks.iter().any(|t| t.is_empty() || !all_finite(t)) || !level_ok(resamples, level) {
        return None;
    }
    let pooled: Vec<f64> = tasks.concat();
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let (mut pool, mut idx) = (Vec::with_capacity(pooled.len()), Vec::new());
    let mut stats = statistics.map(|_| Vec::with_capacity(resamples as usize));
    for _ in 0..resamples {
        pool.clear();
        for t in tasks {
            resample_into(&mut rng, t, &mut idx, &mut pool);
        }
        for (s, f) in stats.iter_mut().zip(statistics) {
            s.push(f(&pool));
        }
    }
    let mut out = [Interval { point: 0.0, low: 0.0, high: 0.0 }; N];
    for ((o, s), f) in out.iter_mut().zip(stats).zip(statistics) {
        *o = interval(f(&pooled), s, level)?;
    }
    Some(out)
}

/// The probability that a run of A scores more than a run of B, as rliable
/// (the Mann–Whitney U statistic over n_A·n_B): over every pair (a, b),
/// unpaired, 1 when a > b, ½ when a = b, 0 otherwise, averaged. Scores are
/// higher-is-better: negate a lower-is-better figure (steps to near-optimal),
/// and give a run that hit the budget the budget, so such runs tie with each
/// other. `None` when either side is empty or holds a non-finite value.
pub fn probability_of_improvement(a: &[f64], b: &[f64]) -> Option<f64> {
    if a.is_empty() || b.is_empty() || !all_finite(a) || !all_finite(b) {
        return None;
    }
    Some(pairs_above(a, b) / (a.len() as f64 * b.len() as f64))
}

/// Σ over pairs of [a > b] + ½ [a = b].
fn pairs_above(a: &[f64], b: &[f64]) -> f64 {
    let mut wins = 0u64; // twice the sum, so that it stays an integer
    for &x in a {
        for &y in b {
            wins += match x.partial_cmp(&y) {
                Some(std::cmp::Ordering::Greater) => 2,
                Some(std::cmp::Ordering::Equal) => 1,
                _ => 0,
            };
        }
    }
    wins as f64 / 2.0
}

/// The probability of improvement averaged over tasks, as rliable: each
/// task's `(A runs, B runs)` gives its [`probability_of_improvement`], and
/// the tasks count equally. `None` for no tasks or when any task's is.
pub fn average_probability_of_improvement(tasks: &[(&[f64], &[f64])]) -> Option<f64> {
    if tasks.is_empty() {
        return None;
    }
    let sum = tasks.iter().map(|(a, b)| probability_of_improvement(a, b)).sum::<Option<f64>>()?;
    Some(sum / tasks.len() as f64)
}

/// [`average_probability_of_improvement`] with its percentile-bootstrap
/// interval: every resample draws, for every task, A's runs and then B's
/// runs independently with replacement (stratified over tasks and over the
/// two sides, as rliable), as [`bootstrap_ci`] does, from
/// `Pcg64Mcg::seed_from_u64(seed)`. `None` as for
/// [`average_probability_of_improvement`], or for `resamples` = 0 or
/// `level` outside (0, 1).
pub fn probability_of_improvement_ci(
    tasks: &[(&[f64], &[f64])],
    resamples: u32,
    seed: u64,
    level: f64,
) -> Option<Interval> {
    let point = average_probability_of_improvement(tasks)?;
    if !level_ok(resamples, level) {
        return None;
    }
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let (mut ra, mut rb, mut idx) = (Vec::new(), Vec::new(), Vec::new());
    let stats = (0..resamples)
        .map(|_| {
            let mut sum = 0.0;
            for (a, b) in tasks {
                ra.clear();
                resample_into(&mut rng, a, &mut idx, &mut ra);
                rb.clear();
                resample_into(&mut rng, b, &mut idx, &mut rb);
                sum += pairs_above(&ra, &rb) / (a.len() as f64 * b.len() as f64);
            }
            sum / tasks.len() as f64
        })
        .collect();
    interval(point, stats, level)
}

/// A score as the share of the attainable gain: (r − (−1)) / (optimum − (−1)),
/// where −1 per step is what a learner that never completes the task earns,
/// so 0 is never completing and 1 is the optimum. `None` when the optimum is
/// −1 or less (there is no gain to attain) or either number is not finite.
pub fn normalised_score(r: f64, optimum: f64) -> Option<f64> {
    (r.is_finite() && optimum.is_finite() && optimum > -1.0).then(|| (r + 1.0) / (optimum + 1.0))
}

/// A performance profile, as rliable's score distribution: for every τ of
/// `taus`, the share of `scores` (runs of all tasks pooled) above τ
/// (strictly). `None` for no scores or a non-finite score or τ.
pub fn performance_profile(scores: &[f64], taus: &[f64]) -> Option<Vec<f64>> {
    if scores.is_empty() || !all_finite(scores) || !all_finite(taus) {
        return None;
    }
    Some(taus.iter().map(|&t| scores.iter().filter(|&&s| s > t).count() as f64 / scores.len() as f64).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn iqm_drops_a_quarter_at_each_end_as_trim_mean() {
        // n = 8: ⌊8/4⌋ = 2 dropped at each end of 1 2 3 4 5 6 7 100,
        // so (3 + 4 + 5 + 6) / 4 = 4.5 (the plain mean would be 16).
        assert_eq!(iqm(&[100.0, 1.0, 7.0, 2.0, 6.0, 3.0, 5.0, 4.0]), 4.5);
        // n = 3: nothing dropped, (1 + 2 + 9) / 3 = 4.
        assert_eq!(iqm(&[9.0, 1.0, 2.0]), 4.0);
        // n = 4: one dropped at each end of 1 2 3 10: (2 + 3) / 2 = 2.5.
        assert_eq!(iqm(&[10.0, 3.0, 1.0, 2.0]), 2.5);
        assert_eq!(iqm(&[-0.5]), -0.5);
    }

    #[test]
    fn median_is_the_middle_or_the_mean_of_the_two_middle_values() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
        assert_eq!(median(&[7.0]), 7.0);
    }

    #[test]
    fn empty_or_nan_inputs_give_nan_or_none_never_a_number() {
        assert!(iqm(&[]).is_nan() && median(&[]).is_nan());
        assert!(iqm(&[1.0, f64::NAN, 2.0, 3.0, 4.0]).is_nan(), "a NaN is not trimmed away");
        assert!(median(&[1.0, f64::NAN, 2.0]).is_nan());
        assert_eq!(bootstrap_ci(&[], iqm, 10, 0, 0.95), None);
        assert_eq!(bootstrap_ci(&[&[]], iqm, 10, 0, 0.95), None);
        assert_eq!(bootstrap_ci(&[&[1.0, f64::NAN]], median, 10, 0, 0.95), None);
        assert_eq!(bootstrap_ci(&[&[1.0, f64::INFINITY]], median, 10, 0, 0.95), None);
        assert_eq!(bootstrap_ci(&[&[1.0, 2.0]], iqm, 0, 0, 0.95), None);
        assert_eq!(bootstrap_ci(&[&[1.0, 2.0]], iqm, 10, 0, 1.0), None);
        assert_eq!(probability_of_improvement(&[], &[1.0]), None);
        assert_eq!(probability_of_improvement(&[f64::NAN], &[1.0]), None);
        assert_eq!(average_probability_of_improvement(&[]), None);
        assert_eq!(probability_of_improvement_ci(&[(&[1.0], &[])], 10, 0, 0.95), None);
        assert_eq!(performance_profile(&[], &[0.5]), None);
        assert_eq!(normalised_score(-0.5, -1.0), None);
        assert_eq!(normalised_score(f64::NAN, -0.5), None);
    }

    #[test]
    fn percentile_is_numpys_linear_interpolation() {
        // np.percentile([1, 2, 4, 8], [0, 25, 50, 90, 100]) = [1, 1.75, 3, 6.8, 8]:
        // h = 3q: 0 → 1; 0.75 → 1 + 0.75·1; 1.5 → 2 + 0.5·2; 2.7 → 4 + 0.7·4.
        let s = [1.0, 2.0, 4.0, 8.0];
        for (q, want) in [(0.0, 1.0), (0.25, 1.75), (0.5, 3.0), (0.9, 6.8), (1.0, 8.0)] {
            assert!((percentile(&s, q) - want).abs() < 1e-12, "q = {q}");
        }
        assert_eq!(percentile(&[5.0], 0.975), 5.0);
    }

    #[test]
    fn one_run_gives_the_point_as_its_interval() {
        let i = bootstrap_ci(&[&[-0.25]], iqm, 100, 3, 0.95).unwrap();
        assert_eq!(i, Interval { point: -0.25, low: -0.25, high: -0.25 });
    }

    #[test]
    fn stratified_resamples_keep_every_tasks_share() {
        // Task A is all 0, task B all 10: a stratified resample always holds
        // two of each, so its mean is always 5; pooling the four runs instead
        // would draw all-A or all-B resamples (mean 0 or 10) one time in eight.
        let i = bootstrap_ci(&[&[0.0, 0.0], &[10.0, 10.0]], iqm, 2_000, 1, 0.99).unwrap();
        assert_eq!(i, Interval { point: 5.0, low: 5.0, high: 5.0 });
        let pooled = bootstrap_ci(&[&[0.0, 0.0, 10.0, 10.0]], iqm, 2_000, 1, 0.99).unwrap();
        assert!(pooled.low < 5.0 && pooled.high > 5.0, "{pooled:?}");
    }

    #[test]
    fn probability_of_improvement_counts_ties_as_half() {
        // a = 1: beats 0 → 1; a = 2: ties 2, 2 and beats 0 → ½ + ½ + 1 = 2;
        // a = 3: beats all three → 3. (1 + 2 + 3) / 9 = 2/3.
        let p = probability_of_improvement(&[1.0, 2.0, 3.0], &[2.0, 2.0, 0.0]).unwrap();
        assert!((p - 2.0 / 3.0).abs() < 1e-15, "{p}");
        assert_eq!(probability_of_improvement(&[1.0], &[1.0]), Some(0.5));
        assert_eq!(probability_of_improvement(&[0.0, 0.0], &[1.0]), Some(0.0));
    }

    #[test]
    fn performance_profile_counts_scores_strictly_above_each_tau() {
        let p = performance_profile(&[0.1, 0.5, 0.5, 0.9], &[0.0, 0.3, 0.5, 0.9]).unwrap();
        assert_eq!(p, [1.0, 0.75, 0.25, 0.0]);
    }

    #[test]
    fn normalised_score_is_the_share_of_the_gain_from_minus_one() {
        assert_eq!(normalised_score(-1.0, -0.2), Some(0.0));
        assert_eq!(normalised_score(-0.2, -0.2), Some(1.0));
        // (−0.6 + 1) / (−0.2 + 1) = 0.4 / 0.8 = ½.
        assert!((normalised_score(-0.6, -0.2).unwrap() - 0.5).abs() < 1e-12);
    }
}
