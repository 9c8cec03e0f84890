//! Crystallisation in the learner (paper §4): skills' exploration fades once
//! their returns stop improving and re-opens when the world changes.

use nestedq::config::Setting;
use nestedq::nested::crystal::{CRYSTALLISED, EventKind};
use nestedq::{Simulation, presets};

/// The paper's eq16 experiment with the recommended learner, then (from step
/// `at`) every unrewarded step paying `step_reward` instead of −1 in r_EXT
/// (−5: every skill's returns drop).
fn eq16_then(seed: u64, at: u64, step_reward: f64) -> Simulation {
    let mut c = presets::preset("eq16").unwrap();
    c.seed = seed;
    c.learner = Setting::Recommended.apply(&c.learner);
    c.phases[0].steps = at;
    let mut dearer = c.phases[0].clone();
    dearer.name = "dearer".into();
    dearer.rules.default_reward = step_reward;
    c.phases.push(dearer);
    Simulation::new(&c).unwrap()
}

#[test]
fn exploration_fades_and_re_opens_after_the_rewards_change() {
    let (at, seeds) = (300_000, 1..=5u64);
    let (mut faded, mut reopened, mut with_change, mut without) = (0, 0, 0, 0);
    for seed in seeds.clone() {
        // The control: the same run with nothing changed.
        let mut same = eq16_then(seed, at, -1.0);
        same.run(at + 100_000);
        let c = same.nested().unwrap().tables.crystal.as_ref().unwrap();
        without += c.log.iter().filter(|e| e.step > at && e.kind == EventKind::Reopened).count();
        let mut sim = eq16_then(seed, at, -5.0);
        sim.run(at);
        let c = sim.nested().unwrap().tables.crystal.as_ref().expect("crystallisation is on");
        let crystallised: Vec<usize> = (0..c.scale.len()).filter(|&s| c.scale[s] <= CRYSTALLISED).collect();
        faded += !crystallised.is_empty() as usize;
        sim.run(100_000);
        let c = sim.nested().unwrap().tables.crystal.as_ref().unwrap();
        let after: Vec<_> = c.log.iter().filter(|e| e.step > at && e.kind == EventKind::Reopened).collect();
        println!("seed {seed}: crystallised at {at}: {crystallised:?}; re-opened after the change: {after:?}");
        reopened += after.iter().any(|e| crystallised.contains(&(e.skill as usize))) as usize;
        with_change += after.len();
    }
    println!("re-opens in the 100,000 steps after the change: {with_change}; without a change: {without}");
    assert!(with_change >= 2 * without, "the change re-opened {with_change}, no change {without}");
    assert_eq!(faded, 5, "seeds with a crystallised skill after {at} steps");
    assert!(reopened >= 4, "seeds where a crystallised skill re-opened after the change: {reopened}/5");
}

#[test]
fn the_paper_literal_setting_has_no_crystallisation_state() {
    let mut sim = Simulation::new(&presets::preset("eq16").unwrap()).unwrap();
    sim.run(10_000);
    assert!(sim.nested().unwrap().tables.crystal.is_none());
}
