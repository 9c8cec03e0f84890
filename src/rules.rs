//! Reward rules (docs/DESIGN.md §2): an ordered list, the first rule whose conditions
//! all hold on the arrival state gives r_EXT; no match gives the default.

use serde::{Deserialize, Serialize};

use crate::error::{ConfigError, check_int, check_range};
use crate::world::sensors::{Floor, Light, Sensors};

/// Largest |reward| accepted, so no sum of rewards can overflow to infinity.
pub const MAX_REWARD: f64 = 1000.0;
/// Most rules in one set.
pub const MAX_RULES: usize = 64;

/// One rule: conditions left out (`null`) match anything.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rule {
    #[serde(default)]
    pub light: Option<Light>,
    #[serde(default)]
    pub floor: Option<Floor>,
    #[serde(default)]
    pub position: Option<u32>,
    pub reward: f64,
    /// Under `Completion::MarkedRules`, matching this rule completes the task.
    #[serde(default)]
    pub completes: bool,
}

impl Rule {
    pub fn matches(&self, s: Sensors) -> bool {
        self.light.is_none_or(|l| l == s.light)
            && self.floor.is_none_or(|f| f == s.floor)
            && self.position.is_none_or(|p| p == s.position)
    }
}

/// What counts as completing the task (which toggles the light, switches the
/// configuration and places the animat).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Completion {
    /// The floor under the animat has the light's colour (docs/DESIGN.md §1): the same
    /// world dynamics under Eqs. 16, 17 and 18.
    #[default]
    FloorMatchesLight,
    /// Matching a rule marked `completes` (the `routes` preset).
    MarkedRules,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RuleSet {
    pub rules: Vec<Rule>,
    #[serde(default = "default_reward")]
    pub default_reward: f64,
    #[serde(default)]
    pub completion: Completion,
}

fn default_reward() -> f64 {
    -1.0
}

impl RuleSet {
    /// r_EXT and whether the task is completed, judged on the arrival state.
    pub fn judge(&self, s: Sensors) -> (f64, bool) {
        let hit = self.rules.iter().find(|r| r.matches(s));
        let reward = hit.map_or(self.default_reward, |r| r.reward);
        let completed = match self.completion {
            Completion::FloorMatchesLight => {
                matches!((s.light, s.floor), (Light::Blue, Floor::Blue) | (Light::Green, Floor::Green))
            }
            Completion::MarkedRules => hit.is_some_and(|r| r.completes),
        };
        (reward, completed)
    }

    /// `field` is the path of this rule set in the enclosing configuration.
    pub fn validate(&self, field: &str, cells: usize) -> Result<(), ConfigError> {
        if self.rules.len() > MAX_RULES {
            return Err(ConfigError::new(
                format!("{field}.rules"),
                format!("at most {MAX_RULES} rules, got {}", self.rules.len()),
            ));
        }
        check_range(&format!("{field}.default_reward"), self.default_reward, -MAX_REWARD, MAX_REWARD)?;
        for (i, r) in self.rules.iter().enumerate() {
            check_range(&format!("{field}.rules[{i}].reward"), r.reward, -MAX_REWARD, MAX_REWARD)?;
            if let Some(p) = r.position {
                check_int(&format!("{field}.rules[{i}].position"), p as usize, 0, cells - 1)?;
            }
        }
        Ok(())
    }
}
