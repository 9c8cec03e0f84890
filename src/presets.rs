//! The paper's experiments as named configurations (docs/DESIGN.md §2).

use crate::config::{CONFIG_VERSION, Config, LearnerConfig, Phase};
use crate::error::ConfigError;
use crate::rules::{Completion, Rule, RuleSet};
use crate::world::{Configuration, Floor, Light, Placement, WorldConfig};

/// Every preset name, in the order the paper introduces them.
pub const PRESETS: [&str; 5] = ["eq16", "eq17", "eq18", "routes", "transfer"];

/// Default training steps per phase: enough for the claims each preset backs
/// (measured over 20 seeds, see README "Fidelity notes").
pub const EQ_STEPS: u64 = 1_000_000;
pub const ROUTES_STEPS: u64 = 300_000;
pub const TRANSFER_PHASE_STEPS: u64 = 1_000_000;

fn colour_rule(light: Light, floor: Floor, reward: f64) -> Rule {
    Rule { light: Some(light), floor: Some(floor), position: None, reward, completes: false }
}

/// Eq. 16: +2 blue light on blue floor, +4 green on green, else −1.
pub fn eq16() -> RuleSet {
    RuleSet {
        rules: vec![colour_rule(Light::Blue, Floor::Blue, 2.0), colour_rule(Light::Green, Floor::Green, 4.0)],
        default_reward: -1.0,
        completion: Completion::FloorMatchesLight,
    }
}

/// Eq. 17: +4 blue light on blue floor, else −1.
pub fn eq17() -> RuleSet {
    RuleSet {
        rules: vec![colour_rule(Light::Blue, Floor::Blue, 4.0)],
        default_reward: -1.0,
        completion: Completion::FloorMatchesLight,
    }
}

/// Eq. 18: +4 on either matching colour, else −1.
pub fn eq18() -> RuleSet {
    RuleSet {
        rules: vec![colour_rule(Light::Blue, Floor::Blue, 4.0), colour_rule(Light::Green, Floor::Green, 4.0)],
        default_reward: -1.0,
        completion: Completion::FloorMatchesLight,
    }
}

/// §3.2 (reward not given in the paper): +4 at cell 4 under a blue light, +4 at
/// cell 14 under green; reaching the cued target completes the task.
pub fn routes() -> RuleSet {
    let target =
        |light, cell| Rule { light: Some(light), floor: None, position: Some(cell), reward: 4.0, completes: true };
    RuleSet {
        rules: vec![target(Light::Blue, 4), target(Light::Green, 14)],
        default_reward: -1.0,
        completion: Completion::MarkedRules,
    }
}

fn phase(name: &str, steps: u64, rules: RuleSet) -> Phase {
    Phase { name: name.into(), steps, rules }
}

/// The configuration of a named preset: the paper's experiments with the
/// paper's world and its algorithm ([`LearnerConfig::paper_literal`], written
/// out, so the version-2 document says so).
pub fn preset(name: &str) -> Result<Config, ConfigError> {
    let mut world = WorldConfig::default();
    let phases = match name {
        "eq16" => vec![phase("eq16", EQ_STEPS, eq16())],
        "eq17" => vec![phase("eq17", EQ_STEPS, eq17())],
        "eq18" => vec![phase("eq18", EQ_STEPS, eq18())],
        "routes" => {
            // The routes task is about positions only: no panels to distract.
            // The animat stays where it completed, so it shuttles 4 ↔ 14
            // through 9, the cell "directly between" them.
            world.configurations = vec![Configuration { name: "Plain".into(), panels: vec![] }];
            world.after_completion = Placement::Stay;
            vec![phase("routes", ROUTES_STEPS, routes())]
        }
        "transfer" => vec![phase("eq17", TRANSFER_PHASE_STEPS, eq17()), phase("eq18", TRANSFER_PHASE_STEPS, eq18())],
        _ => {
            return Err(ConfigError::new(
                "preset",
                format!("unknown preset \"{name}\"; one of {}", PRESETS.join(", ")),
            ));
        }
    };
    Ok(Config {
        version: CONFIG_VERSION,
        preset: Some(name.into()),
        seed: 1,
        world,
        learner: LearnerConfig::paper_literal(),
        phases,
    })
}
