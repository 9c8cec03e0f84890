//! The paper's claims (docs/DESIGN.md §4), each asserted over fixed seeds with its
//! pass rate. Every check and rate is one entry of
//! `nestedq::experiments::claims::CLAIMS`, the table `nestedq reproduce`
//! prints, and the seeds are trained once, by the report's own runs, into one
//! shared set of records. Figures measured over 20 seeds are in docs/DESIGN.md §5,
//! and in docs/notebook/; the rates sit below them with room for the spread, never
//! at a single lucky seed.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicUsize, Ordering};

use nestedq::config::Setting;
use nestedq::experiments::claims::{self, CLAIMS, Claim};
use nestedq::experiments::runs::{Eq18Span, Experiment, Results};
use nestedq::shapes;

const SEEDS: std::ops::RangeInclusive<u64> = 1..=10;

/// Runs every `(experiment, seed)` job at the presets' default lengths on
/// all cores, through the compared window of `eq18` (all claim 8 reads).
fn run_all(jobs: &[(Experiment, u64)], setting: Setting) -> Results {
    let next = AtomicUsize::new(0);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let records: Vec<_> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut out = Vec::new();
                    while let Some(&(e, seed)) = jobs.get(next.fetch_add(1, Ordering::Relaxed)) {
                        out.push(e.run_span(seed, 1.0, Eq18Span::Window, setting).expect("the presets run"));
                    }
                    out
                })
            })
            .collect();
        workers.into_iter().flat_map(|w| w.join().expect("a run panicked")).collect()
    });
    Results::collect(records)
}

/// Seeds 1–10 of §3.1 (`eq16`, nested and flat) and §3.3 (transfer and
/// scratch) with the paper's algorithm, trained once for all the tests below.
fn results() -> &'static Results {
    static RESULTS: OnceLock<Results> = OnceLock::new();
    RESULTS.get_or_init(|| train(Setting::PAPER_LITERAL))
}

fn train(setting: Setting) -> Results {
    // Routes only feeds claim 7, which has its own (ignored) test.
    let order = Experiment::HEAVIEST_FIRST.into_iter().filter(|&e| e != Experiment::Routes);
    let jobs: Vec<_> = order.flat_map(|e| SEEDS.map(move |s| (e, s))).collect();
    run_all(&jobs, setting)
}

/// Asserts that `claim` meets its pass rate in `r`, counted over `total`
/// seeds (or traces), printing the row and the seeds that failed.
fn assert_claim(claim: &Claim, r: &Results, total: usize) {
    let row = claim.row(r, Setting::PAPER_LITERAL);
    let failed: Vec<String> = claim
        .pass
        .per_seed(r)
        .iter()
        .filter(|(_, passed, of)| passed < of)
        .map(|(seed, passed, of)| format!("{seed} ({passed}/{of})"))
        .collect();
    println!(
        "claim {}: {}: {}/{} (need {}); {}; seeds short: {}",
        row.claim,
        row.check,
        row.passed,
        row.total,
        row.needed,
        row.measured,
        if failed.is_empty() { "none".into() } else { failed.join(", ") }
    );
    assert_eq!(row.total, total, "claim {}: {}: counted over the wrong records", row.claim, row.check);
    assert!(
        row.pass(),
        "claim {}: {}: only {}/{} passed, need {}",
        row.claim,
        row.check,
        row.passed,
        row.total,
        row.needed
    );
}

#[test]
fn primitives_always_perform_minus_one() {
    assert_claim(&claims::PRIMITIVES_MINUS_ONE, results(), 10);
}

#[test]
fn spatial_skills_are_mastered_before_find_panel_skills() {
    let r = results();
    for x in &r.eq16 {
        let m = x.mastery;
        println!("seed {}: mastered Q11 {:?} Q25 {:?} Q9 {:?} Q10 {:?}", x.seed, m.q11, m.q25, m.q9, m.q10);
    }
    assert_claim(&claims::SPATIAL_FIRST, r, 10);
}

#[test]
fn find_panel_skills_search_through_sub_skills_as_in_tables_1_to_4() {
    let r = results();
    for x in &r.eq16 {
        for t in x.summary.traces.iter().flatten() {
            println!(
                "seed {} Q{} {}: {} ({:?})",
                x.seed,
                t.top,
                t.world,
                shapes::second_level_text(t),
                shapes::shape(t)
            );
        }
    }
    // Measured over seeds 1–20 with the defaults: 74/80 functional, 40/80 exact.
    assert_claim(&claims::FUNCTIONAL_TRACES, r, 40);
    assert_claim(&claims::ALL_FOUR_FUNCTIONAL, r, 10);
    assert_claim(&claims::EXACT_TRACES, r, 40);
}

#[test]
fn bottom_up_response_peaks_at_find_blue_under_blue_and_find_green_under_green() {
    assert_claim(&claims::BOTTOM_UP_PEAKS, results(), 10);
}

#[test]
fn no_light_skill_is_never_achieved() {
    assert_claim(&claims::NO_LIGHT_NEVER_ACHIEVED, results(), 10);
}

#[test]
fn nested_gets_near_the_optimum_and_flat_does_not() {
    let r = results();
    for (n, f) in r.eq16.iter().zip(&r.flat) {
        println!(
            "seed {}: nested {:.3}, flat {:.3}",
            n.seed, n.summary.greedy_reward_per_step, f.summary.greedy_reward_per_step
        );
    }
    // The optimum with the reset to start is -0.200: "near" is >= -0.25.
    assert_claim(&claims::NEAR_OPTIMUM, r, 10);
    assert_claim(&claims::FLAT_FAILS, r, 10);
}

/// Claim 7 does not emerge in this engine (0/20 seeds under the defaults and
/// under every variant tried; docs/DESIGN.md §5 says why). The test
/// stays, unweakened, so the shortfall is visible: `cargo test -- --ignored`.
#[test]
#[ignore = "claim 7 (§3.2) does not emerge: 0/20 seeds, see docs/DESIGN.md §5"]
fn routes_to_positions_4_and_14_are_sometimes_built_on_position_9() {
    let jobs: Vec<_> = (1..=20).map(|s| (Experiment::Routes, s)).collect();
    assert_claim(&claims::ROUTES_ON_9, &run_all(&jobs, Setting::PAPER_LITERAL), 20);
}

/// Asserts every claim of the table under `setting` at the paper-literal
/// rate but claim 7 (which has its own test) and those about the paper's
/// algorithm alone ([`Claim::paper_only`]), whose rows are printed with
/// their reason, not asserted.
fn every_claim_under(setting: Setting) {
    let r = train(setting);
    for claim in &CLAIMS {
        if claim.check == claims::ROUTES_ON_9.check {
            continue;
        }
        let row = claim.row(&r, setting);
        if let Some(why) = row.not_asserted {
            println!(
                "claim {} (not asserted: {why}): {}: {}/{}; {}",
                row.claim, row.check, row.passed, row.total, row.measured
            );
            continue;
        }
        let total = claim.row(results(), Setting::PAPER_LITERAL).total;
        assert_claim(claim, &r, total);
    }
}

/// The recommended learner (diameter start values but the position skills'
/// moves at 0, crystallisation that settles η_Q and w_B·B, shared experience
/// that reaches past a completion only the skills it ends) on the paper's
/// experiments: every claim holds at the paper-literal rate but claim 2, the
/// order of mastery, a claim about the paper's slow, optimistic learner:
/// printed with its reason, not asserted. Claim 8's first half holds: from
/// scratch the position skills first try their moves (measured:
/// transfer −0.020 ± 0.008, scratch −0.050 ± 0.007 per step over the first
/// tenth, 10 of 10 seeds; docs/notebook/). Claim 2 is 0 of 10
/// here (Q25 is at its final level within the first 32 k-step window) and 6
/// of 10 measured at 256-step resolution (`examples/mastery_probe.rs`).
#[test]
fn the_recommended_setting_keeps_every_claim_but_the_order_of_mastery() {
    assert!(claims::SPATIAL_FIRST.paper_only.is_some(), "claim 2 is printed under this setting");
    every_claim_under(Setting::RECOMMENDED);
}

#[test]
fn transfer_from_eq17_learns_eq18_faster_than_from_scratch_and_keeps_find_blue() {
    let r = results();
    for (t, s) in r.transfer.iter().zip(&r.scratch) {
        println!(
            "seed {}: first tenth of eq18: transfer {:.3}, scratch {:.3}; Q9 kept: {}",
            t.seed, t.window_reward, s.window_reward, t.keeps_find_blue
        );
    }
    assert_claim(&claims::TRANSFER_FASTER, r, 10);
    assert_claim(&claims::KEEPS_FIND_BLUE, r, 10);
}
