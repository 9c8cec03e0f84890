//! The tiny world of the learner's hand-computed tests (tests/nested.rs,
//! tests/share.rs): a row of `width` cells without panels or light, the
//! animat in cell 0, r_EXT −1 per step except 0.5 on arriving in cell 1; the
//! choices those tests name, and how they check which Q entries changed.
#![allow(dead_code)] // each test file uses its own part

use nestedq::choices::{Choice, skill_choice};
use nestedq::rules::{Completion, Rule, RuleSet};
use nestedq::world::{Action, Configuration, Light, Placement, Switching, World, WorldConfig};

pub const UP: Choice = Action::Up as Choice;
pub const RIGHT: Choice = Action::Right as Choice;
pub const STAY: Choice = Action::Stay as Choice;

/// The skill whose feature is "position p" (Eq. 2: three lights, three floors,
/// then one feature per cell).
pub fn go(p: usize) -> Choice {
    skill_choice(6 + p)
}

/// The entries of `after` that differ from `before`, by index.
pub fn changes(before: &[f64], after: &[f64]) -> Vec<(usize, f64)> {
    before.iter().zip(after).enumerate().filter(|(_, (b, a))| b != a).map(|(i, (_, &a))| (i, a)).collect()
}

/// Asserts that exactly the entries `want` changed, to those values.
pub fn assert_changes(what: &str, before: &[f64], after: &[f64], want: &[(usize, f64)]) {
    let mut want = want.to_vec();
    want.sort_by_key(|&(i, _)| i);
    assert_eq!(changes(before, after), want, "{what}: the entries that changed");
}

pub fn row_world(width: u32) -> (World, RuleSet) {
    let config = WorldConfig {
        width,
        height: 1,
        start: 0,
        configurations: vec![Configuration { name: "Plain".into(), panels: vec![] }],
        initial_configuration: 0,
        lights: vec![Light::None],
        switching: Switching::Fixed,
        after_completion: Placement::Stay,
        walls: vec![],
    };
    let world = World::new(&config, 1).expect("a valid world");
    let rules = RuleSet {
        rules: vec![Rule { light: None, floor: None, position: Some(1), reward: 0.5, completes: false }],
        default_reward: -1.0,
        completion: Completion::MarkedRules,
    };
    rules.validate("rules", config.cells()).expect("valid rules");
    (world, rules)
}
