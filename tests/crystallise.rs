//! Crystallisation in the learner (paper §4): skills' exploration fades once
//! their returns stop improving and re-opens when the world changes.

use nestedq::config::{Gamma, Setting};
use nestedq::nested::crystal::{CRYSTALLISED, EventKind};
use nestedq::{Simulation, presets};

/// The paper's eq16 experiment with the recommended learner, then (from step
/// `at`) every unrewarded step paying `step_reward` instead of −1 in r_EXT
/// (−5: every skill's returns drop).
fn eq16_then(seed: u64, at: u64, step_reward: f64) -> Simulation {
    let mut c = presets::preset("eq16").unwrap();
    c.seed = seed;
    c.learner = Setting::RECOMMENDED.apply(&c.learner);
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
        let c = same.wide().unwrap().tables.crystal.as_ref().unwrap();
        without += c.log.iter().filter(|e| e.step > at && e.kind == EventKind::Reopened).count();
        let mut sim = eq16_then(seed, at, -5.0);
        sim.run(at);
        let c = sim.wide().unwrap().tables.crystal.as_ref().expect("crystallisation is on");
        let crystallised: Vec<usize> = (0..c.scale.len()).filter(|&s| c.scale[s] <= CRYSTALLISED).collect();
        faded += !crystallised.is_empty() as usize;
        sim.run(100_000);
        let c = sim.wide().unwrap().tables.crystal.as_ref().unwrap();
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
    assert!(sim.wide().unwrap().tables.crystal.is_none());
}

use crate::row_world;

/// Q^"position 2"(0, Right) after one step 0 → 1 on the row of three cells
/// (r_EXT +0.5 in cell 1; η_Q = γ = 0.5, C = R_FEAT = 1, κ = 0, w_B = 0, the
/// top-level choice forced), with crystallisation on, the skill's
/// exploration scale `scale` and `eta_q_crystallised` = `c`.
fn settled_q(c: f64, scale: f64) -> f64 {
    use nestedq::config::{Crystallise, LearnerConfig};
    use nestedq::nested::{Nested, StartValues};
    use row_world::{RIGHT, UP, go};
    let params = LearnerConfig {
        eta_q: 0.5,
        eta_b: 0.5,
        gamma: Gamma::Value(0.5),
        kappa: 0.0,
        bottom_up_weight: 0.0,
        crystallise: Some(Crystallise::default()),
        eta_q_crystallised: c,
        ..LearnerConfig::default()
    };
    params.validate().unwrap();
    let (mut world, rules) = row_world::row_world(3);
    let mut n: Nested = Nested::new(world.layout(), &params, StartValues::uniform(0.0), 7);
    let a = go(2);
    let states = world.layout().states();
    let qi = |x: usize, u: usize| ((a - nestedq::choices::PRIMITIVES) * states + x) * n.model.choices + u;
    let (i, j) = (qi(0, RIGHT), qi(1, UP));
    n.tables.q[i] = 2.0;
    n.tables.q[j] = 0.75;
    n.q_changed();
    n.tables.crystal.as_mut().unwrap().scale[a - nestedq::choices::PRIMITIVES] = scale;
    n.runtime.forced_top = Some(a);
    n.step(&mut world, &rules);
    assert_eq!(world.position(), 1);
    n.tables.q[i]
}

#[test]
fn a_crystallised_skill_learns_at_its_share_of_eta_q_and_a_re_opened_one_at_eta_q() {
    // r_TOTAL = 0.5 − 1 − 1 = −1.5 (r_EXT, C, r_FEAT: not yet in cell 2),
    // e_Q = 0.5·0.75 − 2 − 1.5 = −3.125 (Eq. 11), Q = 2 + η·e_Q (Eq. 12).
    // Exploring in full (scale 1): η = η_Q = 0.5, whatever c.
    assert_eq!(settled_q(0.1, 1.0), 2.0 - 0.5 * 3.125); // 0.4375
    // Crystallised (scale 0): η = 0.5·0.1 = 0.05.
    assert_eq!(settled_q(0.1, 0.0), 2.0 - 0.05 * 3.125); // 1.84375
    // Half-way: η = 0.5·(0.1 + 0.9·0.5) = 0.275.
    assert!((settled_q(0.1, 0.5) - (2.0 - 0.275 * 3.125)).abs() < 1e-12);
    // c = 1 (versions 1–4): η_Q whatever the scale.
    assert_eq!(settled_q(1.0, 0.0), 0.4375);
}

/// The greedy choice of "position 2" in cell 0 of the row of three cells when
/// Q says "Right" (−1) and B says "position 1" (Q −2, B +1, w_B 2), with
/// crystallisation `on`, the skill's exploration scale `scale` and
/// `bottom_up_weight_crystallised` = `c`: Eq. 8's argument is
/// Q + (c + (1 − c)·scale)·w_B·B.
fn settled_choice(on: bool, c: f64, scale: f64) -> nestedq::choices::Choice {
    use nestedq::config::{Crystallise, LearnerConfig};
    use nestedq::nested::{Nested, StartValues};
    use rand::SeedableRng;
    use row_world::{RIGHT, go};
    let params = LearnerConfig {
        crystallise: on.then(Crystallise::default),
        bottom_up_weight_crystallised: c,
        ..LearnerConfig::default()
    };
    params.validate().unwrap();
    assert_eq!(params.bottom_up_weight, 2.0);
    let (world, _) = row_world::row_world(3);
    let mut n: Nested = Nested::new(world.layout(), &params, StartValues::uniform(-10.0), 7);
    let (a, x) = (go(2), 0);
    let states = world.layout().states();
    let qi = |u: usize| ((a - nestedq::choices::PRIMITIVES) * states + x) * n.model.choices + u;
    n.tables.q[qi(RIGHT)] = -1.0;
    n.tables.q[qi(go(1))] = -2.0;
    n.tables.b[x * n.model.choices + go(1)] = 1.0;
    n.q_changed();
    if let Some(cr) = n.tables.crystal.as_mut() {
        cr.scale[a - nestedq::choices::PRIMITIVES] = scale;
    }
    n.greedy_choice(a, x as u32, &mut rand_pcg::Pcg64Mcg::seed_from_u64(1)).0
}

#[test]
fn a_crystallised_skill_weighs_the_bottom_up_term_by_its_share_and_an_exploring_one_in_full() {
    use row_world::{RIGHT, go};
    // Exploring in full (scale 1): −2 + 2·1 = 0 beats −1, whatever c.
    assert_eq!(settled_choice(true, 0.0, 1.0), go(1));
    // Crystallised (scale 0), c = 0: Q alone, −2 against −1.
    assert_eq!(settled_choice(true, 0.0, 0.0), RIGHT);
    // On the way: scale 0.25 gives −2 + 0.5 = −1.5, scale 0.75 −0.5.
    assert_eq!(settled_choice(true, 0.0, 0.25), RIGHT);
    assert_eq!(settled_choice(true, 0.0, 0.75), go(1));
    // c keeps a share at scale 0: 0.4 gives −1.2, 0.6 gives −0.8.
    assert_eq!(settled_choice(true, 0.4, 0.0), RIGHT);
    assert_eq!(settled_choice(true, 0.6, 0.0), go(1));
    // c = 1 (versions 1–7): w_B·B whatever the scale; and no effect without
    // crystallisation.
    assert_eq!(settled_choice(true, 1.0, 0.0), go(1));
    assert_eq!(settled_choice(false, 0.0, 0.0), go(1));
}
