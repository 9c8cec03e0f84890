//! The tiny world of the learner's hand-computed tests (tests/nested.rs,
//! tests/share.rs): a row of `width` cells without panels or light, the
//! animat in cell 0, r_EXT −1 per step except 0.5 on arriving in cell 1.

use nestedq::rules::{Completion, Rule, RuleSet};
use nestedq::world::{Configuration, Light, Placement, Switching, World, WorldConfig};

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
