//! The interval estimates (`src/intervals.rs`) against values worked out by
//! hand on five runs, and the percentile bootstrap against the exact
//! bootstrap distribution where every resample can be enumerated (3 runs:
//! 3³ = 27 equally likely ordered resamples; 5 runs: 5⁵ = 3,125).

use nestedq::intervals::{
    self, Interval, average_probability_of_improvement, bootstrap_ci, iqm, median, probability_of_improvement,
    probability_of_improvement_ci,
};

/// The statistic over every ordered resample of `runs` (n^n of them, each
/// equally likely), sorted: the exact bootstrap distribution.
fn every_resample(runs: &[f64], statistic: fn(&[f64]) -> f64) -> Vec<f64> {
    let n = runs.len();
    let total = n.pow(n as u32);
    let mut out: Vec<f64> = (0..total)
        .map(|mut k| {
            let pick: Vec<f64> = (0..n)
                .map(|_| {
                    let i = k % n;
                    k /= n;
                    runs[i]
                })
                .collect();
            statistic(&pick)
        })
        .collect();
    out.sort_by(f64::total_cmp);
    out
}

/// The exact q-quantile of that distribution: the smallest value whose
/// cumulative probability reaches q. The bootstrap's percentile converges to
/// it as the resamples grow, provided q is not exactly at a jump of the
/// cumulative distribution (which the tests below check).
fn exact_quantile(dist: &[f64], q: f64) -> f64 {
    let m = dist.len() as f64;
    let rank = (q * m).ceil() as usize;
    assert!(((q * m) - (q * m).round()).abs() > 0.1, "q = {q} sits at or near a jump");
    dist[rank.max(1) - 1]
}

#[test]
fn iqm_of_five_runs_drops_one_at_each_end() {
    // [5, 1, 4, 2, 3] sorted is 1 2 3 4 5; ⌊5/4⌋ = 1 dropped at each end:
    // (2 + 3 + 4) / 3 = 3.
    assert_eq!(iqm(&[5.0, 1.0, 4.0, 2.0, 3.0]), 3.0);
    // Unequal values: sorted −1, −0.3, −0.25, −0.2, 0.9; drop −1 and 0.9:
    // (−0.3 − 0.25 − 0.2) / 3 = −0.75 / 3 = −0.25 (the mean would be −0.17).
    let x = [0.9, -0.3, -0.25, -0.2, -1.0];
    assert!((iqm(&x) + 0.25).abs() < 1e-15, "{}", iqm(&x));
    assert_eq!(median(&x), -0.25);
    // Six runs: ⌊6/4⌋ = 1 at each end of 0 1 2 3 4 50: (1 + 2 + 3 + 4) / 4 = 2.5;
    // the median is (2 + 3) / 2 = 2.5 too.
    assert_eq!(iqm(&[50.0, 0.0, 4.0, 1.0, 3.0, 2.0]), 2.5);
    assert_eq!(median(&[50.0, 0.0, 4.0, 1.0, 3.0, 2.0]), 2.5);
}

#[test]
fn bootstrap_median_of_five_runs_matches_the_binomial_by_hand() {
    // Runs 1 2 3 4 5. A resample's median is ≤ k when at least 3 of its 5
    // draws are ≤ k, each with p = k/5:
    //   P(≤ 1) = 10·0.2³·0.8² + 5·0.2⁴·0.8 + 0.2⁵ = 0.0512 + 0.0064 + 0.00032 = 0.05792
    //   P(≤ 2) = 10·0.4³·0.6² + 5·0.4⁴·0.6 + 0.4⁵ = 0.2304 + 0.0768 + 0.01024 = 0.31744
    //   P(≤ 3) = 0.68256, P(≤ 4) = 10·0.8³·0.2² + 5·0.8⁴·0.2 + 0.8⁵ = 0.94208.
    // So the 95 % interval (quantiles 0.025, 0.975) is [1, 5], the 80 %
    // (0.1, 0.9) is [2, 4] and the 50 % (0.25, 0.75) is [2, 4]; the 30 %
    // (0.35, 0.65) is [3, 3].
    let runs = [3.0, 1.0, 5.0, 2.0, 4.0];
    for (level, low, high) in [(0.95, 1.0, 5.0), (0.8, 2.0, 4.0), (0.5, 2.0, 4.0), (0.3, 3.0, 3.0)] {
        let i = bootstrap_ci(&[&runs], median, 100_000, 7, level).unwrap();
        assert_eq!(i, Interval { point: 3.0, low, high }, "level {level}");
    }
    // The same binomial, by enumerating all 3,125 resamples.
    let dist = every_resample(&runs, median);
    let share = |k: f64| dist.iter().filter(|&&v| v <= k).count() as f64 / dist.len() as f64;
    for (k, p) in [(1.0, 0.05792), (2.0, 0.31744), (3.0, 0.68256), (4.0, 0.94208)] {
        assert!((share(k) - p).abs() < 1e-12, "P(median ≤ {k}) = {}", share(k));
    }
}

#[test]
fn bootstrap_percentiles_approach_the_exact_distribution_of_all_27_resamples_of_3_runs() {
    // Every ordered resample of 3 runs, 27 equally likely; IQM keeps all 3
    // (the mean), the median the middle one. With 200,000 resamples each
    // exact quantile (away from the jumps at multiples of 1/27) is met by
    // the bootstrap's percentile within a small tolerance: the resampled
    // statistic takes only the 27 outcomes' values, so the tolerance is
    // there only for the interpolation between two equal neighbours.
    let runs = [0.0, 1.0, 5.0];
    for statistic in [iqm as fn(&[f64]) -> f64, median] {
        let dist = every_resample(&runs, statistic);
        assert_eq!(dist.len(), 27);
        for level in [0.95, 0.9, 0.8, 0.5] {
            let tail = (1.0 - level) / 2.0;
            let i = bootstrap_ci(&[&runs], statistic, 200_000, 11, level).unwrap();
            let (low, high) = (exact_quantile(&dist, tail), exact_quantile(&dist, 1.0 - tail));
            assert!(
                (i.low - low).abs() < 1e-9 && (i.high - high).abs() < 1e-9,
                "level {level}: {i:?} vs [{low}, {high}]"
            );
        }
    }
    // By hand for the mean, at 80 %: the smallest outcomes are 0 (once: 000),
    // 1/3 (3×: one 1), 2/3 (3×: two 1s), 1 (1×: 111), 5/3 (3×: one 5) …;
    // quantile 0.1 = rank ⌈2.7⌉ = 3, which is 1/3.
    let dist = every_resample(&runs, iqm);
    assert!((exact_quantile(&dist, 0.1) - 1.0 / 3.0).abs() < 1e-15);
    let i = bootstrap_ci(&[&runs], iqm, 200_000, 11, 0.8).unwrap();
    assert!((i.low - 1.0 / 3.0).abs() < 1e-9, "{i:?}");
    assert_eq!(i.point, 2.0);
}

#[test]
fn bootstrap_is_bit_identical_for_a_seed_and_differs_for_another() {
    let runs = [0.13, -0.71, 0.42, -0.05, 0.88, -0.33, 0.27, 0.61, -0.92, 0.04];
    let a = bootstrap_ci(&[&runs], iqm, 10_000, 0, 0.95).unwrap();
    let b = bootstrap_ci(&[&runs], iqm, 10_000, 0, 0.95).unwrap();
    assert_eq!((a.low.to_bits(), a.high.to_bits()), (b.low.to_bits(), b.high.to_bits()));
    let c = bootstrap_ci(&[&runs], iqm, 10_000, 1, 0.95).unwrap();
    assert_eq!(a.point, c.point, "the point does not resample");
    assert!(a.low != c.low || a.high != c.high, "seed 0 {a:?} = seed 1 {c:?}");
    assert!(a.low < a.point && a.point < a.high, "{a:?}");
}

#[test]
fn probability_of_improvement_by_hand_with_ties_and_over_tasks() {
    // A = 0.5, 0.5, 1 over B = 0.5, 0: pairs (0.5, 0.5) ½, (0.5, 0) 1, twice,
    // and (1, 0.5) 1, (1, 0) 1: (½ + 1 + ½ + 1 + 1 + 1) / 6 = 5/6.
    let p = probability_of_improvement(&[0.5, 0.5, 1.0], &[0.5, 0.0]).unwrap();
    assert!((p - 5.0 / 6.0).abs() < 1e-15, "{p}");
    // The reverse: B over A, 1 − 5/6 = 1/6 (ties split evenly).
    let q = probability_of_improvement(&[0.5, 0.0], &[0.5, 0.5, 1.0]).unwrap();
    assert!((q - 1.0 / 6.0).abs() < 1e-15, "{q}");
    // Two tasks count equally, whatever their run counts: (5/6 + 0) / 2.
    let t: [(&[f64], &[f64]); 2] = [(&[0.5, 0.5, 1.0], &[0.5, 0.0]), (&[0.0], &[1.0, 2.0, 3.0, 4.0])];
    let avg = average_probability_of_improvement(&t).unwrap();
    assert!((avg - 5.0 / 12.0).abs() < 1e-15, "{avg}");
}

#[test]
fn probability_of_improvement_interval_matches_its_enumeration() {
    // A = 0, 1 over B = 0.5 (one run, so B always resamples to itself). A's
    // four ordered resamples 00, 01, 10, 11 give 0, ½, ½, 1: probabilities
    // ¼, ½, ¼. At 95 % the quantiles 0.025 and 0.975 are 0 and 1; at 40 %
    // (0.3 and 0.7) both are ½.
    let t: [(&[f64], &[f64]); 1] = [(&[0.0, 1.0], &[0.5])];
    let wide = probability_of_improvement_ci(&t, 100_000, 5, 0.95).unwrap();
    assert_eq!(wide, Interval { point: 0.5, low: 0.0, high: 1.0 });
    let narrow = probability_of_improvement_ci(&t, 100_000, 5, 0.4).unwrap();
    assert_eq!(narrow, Interval { point: 0.5, low: 0.5, high: 0.5 });
    let again = probability_of_improvement_ci(&t, 100_000, 5, 0.95).unwrap();
    assert_eq!(wide, again);
}

#[test]
fn performance_profile_of_normalised_scores_by_hand() {
    // Optimum −0.2: the attainable gain from −1 is 0.8. Rewards −1, −0.6,
    // −0.36, −0.2 are shares 0, 0.5, 0.8, 1 of it.
    let scores: Vec<f64> =
        [-1.0, -0.6, -0.36, -0.2].iter().map(|&r| intervals::normalised_score(r, -0.2).unwrap()).collect();
    for (s, want) in scores.iter().zip([0.0, 0.5, 0.8, 1.0]) {
        assert!((s - want).abs() < 1e-12, "{scores:?}");
    }
    // Above τ = 0: 3 of 4; above 0.6: 2 of 4 (0.8, 1); above 0.9: 1; above 1: none.
    assert_eq!(
        intervals::performance_profile(&scores, &[-0.1, 0.0, 0.6, 0.9, 1.0]).unwrap(),
        [1.0, 0.75, 0.5, 0.25, 0.0]
    );
}
