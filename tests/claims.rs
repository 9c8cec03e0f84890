//! The paper's claims (DESIGN §4), each checked over several fixed seeds with
//! the pass rate asserted. Figures measured over 20 seeds are in the README's
//! "Fidelity notes"; the thresholds here sit below them with room for the
//! spread, never at a single lucky seed. Each check and its required rate is
//! defined once in `nestedq::experiments`, which `nestedq reproduce` uses too.

use nestedq::config::{Config, LearnerKind};
use nestedq::experiments::{self, Mastery, Need, need};
use nestedq::paper;
use nestedq::summary::{self, RunSummary};
use nestedq::{Simulation, presets};

const SEEDS: std::ops::RangeInclusive<u64> = 1..=10;

fn config(preset: &str, seed: u64) -> Config {
    let mut c = presets::preset(preset).unwrap();
    c.seed = seed;
    c
}

fn run(c: &Config) -> (Simulation, RunSummary) {
    summary::run(c).unwrap()
}

/// Asserts that `passed` of `total` meets the rate `need`, printing it.
fn assert_rate(claim: &str, passed: usize, total: usize, need: Need) {
    let needed = need.of(total);
    println!("{claim}: {passed}/{total} (need {needed})");
    assert!(passed >= needed, "{claim}: only {passed}/{total} passed, need {needed}");
}

#[test]
fn primitives_always_perform_minus_one() {
    let mut passed = 0;
    for seed in 1..=5 {
        let mut c = config("eq16", seed);
        c.phases[0].steps = 200_000;
        let (sim, _) = run(&c);
        passed += experiments::primitives_perform_minus_one(sim.stats()) as usize;
    }
    assert_rate("primitives perform exactly -1.0", passed, 5, need::PRIMITIVES);
}

#[test]
fn spatial_skills_are_mastered_before_find_panel_skills() {
    let mut passed = 0;
    for seed in SEEDS {
        let mut c = config("eq16", seed);
        c.phases[0].steps = 200_000;
        let (sim, _) = run(&c);
        let m = Mastery::of(sim.stats());
        println!("seed {seed}: mastered Q11 {:?} Q25 {:?} Q9 {:?} Q10 {:?}", m.q11, m.q25, m.q9, m.q10);
        passed += m.spatial_first() as usize;
    }
    assert_rate("Q11 and Q25 mastered before Q9 and Q10", passed, 10, need::SPATIAL_FIRST);
}

#[test]
fn find_panel_skills_search_through_sub_skills_as_in_tables_1_to_4() {
    let (mut functional, mut exact, mut all_four) = (0, 0, 0);
    for seed in SEEDS {
        let (_, s) = run(&config("eq16", seed));
        let f = paper::functional_count(&s);
        functional += f;
        all_four += (f == 4) as usize;
        exact += paper::exact_count(&s);
        for t in s.traces.iter().flatten() {
            println!("seed {seed} Q{} {}: {} ({:?})", t.top, t.world, paper::second_level_text(t), paper::shape(t));
        }
    }
    // Measured over seeds 1–20 with the defaults: 74/80 functional, 40/80 exact.
    assert_rate("traces with the functional shape of Tables 1-4", functional, 40, need::FUNCTIONAL_TRACES);
    assert_rate("seeds with all four traces functional", all_four, 10, need::ALL_FOUR_FUNCTIONAL);
    assert_rate("traces exactly the paper's (Q11, then Q25)", exact, 40, need::EXACT_TRACES);
}

#[test]
fn bottom_up_response_peaks_at_find_blue_under_blue_and_find_green_under_green() {
    let mut passed = 0;
    for seed in SEEDS {
        let (_, s) = run(&config("eq16", seed));
        passed += experiments::bottom_up_peaks(&s) as usize;
    }
    assert_rate("argmax B is Q9 (~+2) under blue and Q10 (~+4) under green", passed, 10, need::BOTTOM_UP);
}

#[test]
fn no_light_skill_is_never_achieved() {
    let mut passed = 0;
    for seed in SEEDS {
        let (_, s) = run(&config("eq16", seed));
        passed += experiments::no_light_never_achieved(&s) as usize;
    }
    assert_rate("Q5 invoked but never achieved", passed, 10, need::NO_LIGHT);
}

#[test]
fn nested_gets_near_the_optimum_and_flat_does_not() {
    let (mut nested_ok, mut flat_fails) = (0, 0);
    for seed in SEEDS {
        let (_, s) = run(&config("eq16", seed));
        nested_ok += experiments::near_optimum(&s) as usize;
        let mut c = config("eq16", seed);
        c.learner.kind = LearnerKind::Flat;
        let (_, f) = run(&c);
        println!("seed {seed}: nested {:.3}, flat {:.3}", s.greedy_reward_per_step, f.greedy_reward_per_step);
        flat_fails += experiments::flat_fails(&f) as usize;
    }
    // The optimum with the reset to start is -0.200: "near" is >= -0.25.
    assert_rate("nested greedy reward per step >= optimum - 0.05", nested_ok, 10, need::NEAR_OPTIMUM);
    assert_rate("flat greedy reward per step < -0.8", flat_fails, 10, need::FLAT_FAILS);
}

/// Claim 7 does not emerge in this engine (0/20 seeds under the defaults and
/// under every variant tried; README "Fidelity notes" says why). The test
/// stays, unweakened, so the shortfall is visible: `cargo test -- --ignored`.
#[test]
#[ignore = "claim 7 (§3.2) does not emerge: 0/20 seeds, see README Fidelity notes"]
fn routes_to_positions_4_and_14_are_sometimes_built_on_position_9() {
    let seeds_with = (1..=20).filter(|&seed| paper::routes_built_on_9(&run(&config("routes", seed)).0)).count();
    assert_rate("seeds where Q15 or Q25 is built on Q20", seeds_with, 20, need::ROUTES_ON_9);
}

#[test]
fn transfer_from_eq17_learns_eq18_faster_than_from_scratch_and_keeps_find_blue() {
    // The first tenth of the eq18 phase, as the report compares.
    let phase = experiments::transfer_window(presets::TRANSFER_PHASE_STEPS);
    let mut faster = 0;
    let mut kept = 0;
    for seed in SEEDS {
        let mut t = config("transfer", seed);
        t.phases[0].steps = presets::TRANSFER_PHASE_STEPS;
        t.phases[1].steps = phase;
        let mut transfer = Simulation::new(&t).unwrap();
        transfer.run(t.phases[0].steps);
        let before = transfer.stats().clone();
        transfer.run(phase);
        let transfer_reward = transfer.stats().reward_per_step_since(&before);

        let mut s = config("eq18", seed);
        s.phases[0].steps = phase;
        let mut scratch = Simulation::new(&s).unwrap();
        scratch.run(phase);
        let scratch_reward = scratch.stats().reward_sum / phase as f64;
        println!(
            "seed {seed}: first {phase} steps of eq18: transfer {transfer_reward:.3}, scratch {scratch_reward:.3}"
        );
        faster += (transfer_reward > scratch_reward) as usize;

        let s = summary::summarize(&transfer, &before);
        kept += experiments::finds_blue_optimally(&s) as usize;
    }
    assert_rate("eq18 after eq17 earns more in its first steps than from scratch", faster, 10, need::TRANSFER_FASTER);
    assert_rate("Q9 still finds the blue panel optimally after the switch", kept, 10, need::KEEPS_FIND_BLUE);
}
