//! The paper's experiments as named configurations (docs/DESIGN.md §2), and
//! two larger worlds beyond the paper's: `rooms` and the field's `four-rooms`.

use crate::config::{CONFIG_VERSION, Config, LearnerConfig, Phase};
use crate::error::ConfigError;
use crate::rules::{Completion, Rule, RuleSet};
use crate::world::{Colour, Configuration, Floor, Light, Panel, Placement, WorldConfig};

/// Every preset name, in the order the paper introduces them, then the
/// worlds beyond it.
pub const PRESETS: [&str; 7] = ["eq16", "eq17", "eq18", "routes", "transfer", "rooms", "four-rooms"];

/// Default training steps per phase: enough for the claims each preset backs
/// (measured over 20 seeds, see docs/DESIGN.md §5).
pub const EQ_STEPS: u64 = 1_000_000;
pub const ROUTES_STEPS: u64 = 300_000;
pub const TRANSFER_PHASE_STEPS: u64 = 1_000_000;
/// `rooms`: as short as the recommended learner allows (seeds 1–20 within
/// 0.05 of the optimum by 50–100 k steps, median 100 k: docs/report/beyond.md;
/// the measurements that chose it, on development formats, in docs/notebook/).
pub const ROOMS_STEPS: u64 = 200_000;
/// `four-rooms`: as short as the recommended learner allows (measured in
/// docs/notebook/2026-12-24-four-rooms.md).
pub const FOUR_ROOMS_STEPS: u64 = 1_000_000;

/// The `rooms` world: 8 × 8 split by a wall down column 4 with one doorway
/// (cell 28, row 3); the animat starts top-left (56) and both panels are in
/// the other room, at the right-hand corners (7 and 63), so every search
/// passes the doorway. World1 has green at 7, World2 blue.
pub fn rooms_world() -> WorldConfig {
    walled_world(8, 56, [7, 63], (0..8).filter(|&row| row != 3).map(|row| row * 8 + 4).collect())
}

/// A square `side` × `side` world with `walls`, the animat starting at
/// `start`, and two panels that World1 colours green and blue and World2
/// the other way round.
fn walled_world(side: u32, start: u32, [a, b]: [u32; 2], walls: Vec<u32>) -> WorldConfig {
    let panels = |at_a, at_b| vec![Panel { cell: a, colour: at_a }, Panel { cell: b, colour: at_b }];
    WorldConfig {
        width: side,
        height: side,
        start,
        configurations: vec![
            Configuration { name: "World1".into(), panels: panels(Colour::Green, Colour::Blue) },
            Configuration { name: "World2".into(), panels: panels(Colour::Blue, Colour::Green) },
        ],
        walls,
        ..WorldConfig::default()
    }
}

/// The field's four rooms (Sutton, Precup & Singh 1999; the layout of the
/// option-critic and intra-option code): an 11 × 11 grid of 104 free cells in
/// four rooms joined by one-cell hallways (cells 16, 52, 56 and 93). Drawn
/// top row first; the engine numbers cells from the bottom-left:
///
/// ```text
/// . . . . . # . . . . .
/// . . . . . # . . . . .
/// . . . . . . . . . . .
/// . . . . . # . . . . .
/// . . . . . # . . . . .
/// # . # # # # . . . . .
/// . . . . . # # # . # #
/// . . . . . # . . . . .
/// . . . . . # . . . . .
/// . . . . . . . . . . .
/// . . . . . # . . . . .
/// ```
///
/// The animat starts in the top-left corner (110); the panels are in the
/// top-right (120) and bottom-right (10) corners, two other rooms, so every
/// search passes a hallway. World1 has green at 120, World2 blue.
pub fn four_rooms_world() -> WorldConfig {
    walled_world(11, 110, [120, 10], vec![5, 27, 38, 49, 50, 51, 53, 54, 55, 57, 58, 59, 60, 71, 82, 104, 115])
}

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
/// out, so the document, of the newest configuration version, says so).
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
        "rooms" => {
            world = rooms_world();
            vec![phase("rooms", ROOMS_STEPS, eq16())]
        }
        "four-rooms" => {
            world = four_rooms_world();
            vec![phase("four-rooms", FOUR_ROOMS_STEPS, eq16())]
        }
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
        // The paper's experiments run the paper's algorithm; the worlds
        // beyond the paper run the recommended learner.
        learner: if matches!(name, "rooms" | "four-rooms") {
            LearnerConfig::recommended()
        } else {
            LearnerConfig::paper_literal()
        },
        phases,
    })
}
