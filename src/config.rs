//! The whole experiment as one serde type tree (JSON, versioned). Defaults
//! reproduce the paper; `validate` names the field and the allowed range of
//! anything out of bounds.

use serde::{Deserialize, Serialize};

use crate::error::{ConfigError, check_count, check_int, check_range, deserialize_at, from_json_at};
use crate::rules::{MAX_REWARD, RuleSet};
use crate::world::WorldConfig;

/// The configuration format this build reads and writes.
pub const CONFIG_VERSION: u32 = 1;
/// Longest phase accepted (steps).
pub const MAX_PHASE_STEPS: u64 = 1_000_000_000_000;
/// Most phases accepted.
pub const MAX_PHASES: usize = 16;
/// Longest configuration text accepted (a preset is about 2 KB).
pub const MAX_CONFIG_BYTES: usize = 512 * 1024;
/// Largest seed: 2^53 − 1, so a seed survives a trip through JavaScript's
/// numbers (the page, its links) exactly.
pub const MAX_SEED: u64 = (1 << 53) - 1;
/// Caps on the skill caps themselves.
pub const MAX_SKILL_STEPS: u32 = 10_000;
pub const MAX_DEPTH: u32 = 16;

/// Which learner drives the animat.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum LearnerKind {
    #[default]
    Nested,
    /// Plain Q-learning over the 5 primitives on the same state, with r_EXT.
    Flat,
}

/// How a skill call of K primitive steps is discounted (Eq. 11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Discount {
    /// Semi-Markov: R = Σ γ^k r_k inside the call, bootstrap with γ^K (default, measured).
    #[default]
    Smdp,
    /// The paper's literal form: undiscounted sum inside the call, one γ per decision.
    PerDecision,
}

/// Where r_EXT enters r_TOTAL (Eq. 10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum ExternalReward {
    /// Once, at the level that issued the primitive (default).
    #[default]
    Once,
    /// The literal reading: every level adds the arrival step's r_EXT again.
    EveryLevel,
}

/// Which choices' bottom-up response B^u enters a skill's choice (Eq. 8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum BottomUpIn {
    /// Every choice, primitives too (the first reading of the paper, docs/DESIGN.md §5; a variant: a
    /// primitive's B, the reward of one step, lures skills off their routes
    /// into loops — see README "Fidelity notes").
    All,
    /// Skills only (default, measured).
    #[default]
    Skills,
}

/// Learner parameters. Greek letters as in the paper.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LearnerConfig {
    pub kind: LearnerKind,
    /// η_Q, Eq. 12.
    pub eta_q: f64,
    /// η_B, Eq. 15.
    pub eta_b: f64,
    /// γ, Eq. 11.
    pub gamma: f64,
    /// C, the cost of a primitive (Eq. 9).
    pub cost: f64,
    /// R_FEAT, Eq. 7.
    pub r_feat: f64,
    /// κ, the weight of the recency exploration bonus E = κ·√(n − n_last).
    pub kappa: f64,
    /// A skill invocation is aborted after this many primitive steps.
    pub max_skill_steps: u32,
    /// Most skills on the call stack at once.
    pub max_depth: u32,
    /// w_B, the weight of B in a skill's choice (Eq. 8 with B included; the
    /// paper gives no weight; 2 measured best, see README "Fidelity notes").
    pub bottom_up_weight: f64,
    /// Which choices w_B·B^u is added to inside skills.
    pub bottom_up_in: BottomUpIn,
    pub discount: Discount,
    pub external_reward: ExternalReward,
    /// Skills already on the stack may not be chosen (default); `false` allows
    /// self-invocation within the depth cap, as the paper permits.
    pub mask_stack: bool,
}

impl Default for LearnerConfig {
    fn default() -> Self {
        LearnerConfig {
            kind: LearnerKind::Nested,
            eta_q: 0.2,
            eta_b: 0.01,
            gamma: 0.9,
            cost: 1.0,
            r_feat: 1.0,
            kappa: 0.1,
            max_skill_steps: 50,
            max_depth: 5,
            bottom_up_weight: 2.0,
            bottom_up_in: BottomUpIn::Skills,
            discount: Discount::Smdp,
            external_reward: ExternalReward::Once,
            mask_stack: true,
        }
    }
}

impl LearnerConfig {
    pub fn validate(&self) -> Result<(), ConfigError> {
        check_range("learner.eta_q", self.eta_q, 0.0, 1.0)?;
        check_range("learner.eta_b", self.eta_b, 0.0, 1.0)?;
        if !(self.gamma.is_finite() && self.gamma >= 0.0 && self.gamma < 1.0) {
            return Err(ConfigError::new("learner.gamma", format!("must be a number in [0, 1), got {}", self.gamma)));
        }
        check_range("learner.cost", self.cost, 0.0, MAX_REWARD)?;
        check_range("learner.r_feat", self.r_feat, 0.0, MAX_REWARD)?;
        check_range("learner.kappa", self.kappa, 0.0, 100.0)?;
        check_int("learner.max_skill_steps", self.max_skill_steps, 1, MAX_SKILL_STEPS)?;
        check_int("learner.max_depth", self.max_depth, 0, MAX_DEPTH)?;
        check_range("learner.bottom_up_weight", self.bottom_up_weight, 0.0, 10.0)?;
        Ok(())
    }
}

/// A stretch of the run under one rule set. Phases run in order on the same
/// learner (nothing is reset between them: the §3.3 transfer experiment).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Phase {
    pub name: String,
    pub steps: u64,
    pub rules: RuleSet,
}

/// One experiment: world, rules over time, learner and seed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    pub version: u32,
    /// The preset this configuration started from, for labelling only.
    #[serde(default)]
    pub preset: Option<String>,
    #[serde(default)]
    pub seed: u64,
    #[serde(default)]
    pub world: WorldConfig,
    #[serde(default)]
    pub learner: LearnerConfig,
    pub phases: Vec<Phase>,
}

impl Config {
    /// Total steps over all phases.
    pub fn total_steps(&self) -> u64 {
        self.phases.iter().map(|p| p.steps).sum()
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        if self.version != CONFIG_VERSION {
            return Err(ConfigError::new(
                "version",
                format!("this build reads version {CONFIG_VERSION}, got {}", self.version),
            ));
        }
        if let Some(p) = &self.preset
            && p.chars().count() > 32
        {
            return Err(ConfigError::new("preset", "must be at most 32 characters"));
        }
        check_int("seed", self.seed, 0, MAX_SEED)?;
        self.world.validate()?;
        self.learner.validate()?;
        check_count("phases", self.phases.len(), 1, MAX_PHASES, "phases")?;
        for (i, p) in self.phases.iter().enumerate() {
            let field = format!("phases[{i}]");
            if p.name.chars().count() > 32 {
                return Err(ConfigError::new(format!("{field}.name"), "must be at most 32 characters"));
            }
            check_int(&format!("{field}.steps"), p.steps, 0, MAX_PHASE_STEPS)?;
            p.rules.validate(&format!("{field}.rules"), self.world.cells())?;
        }
        Ok(())
    }

    /// Parses and validates JSON. Errors name the offending field.
    pub fn from_json(text: &str) -> Result<Config, ConfigError> {
        let config: Config = from_json_at("", text, MAX_CONFIG_BYTES)?;
        config.validate()?;
        Ok(config)
    }

    /// A copy with the value at dotted `path` (`learner.kappa`,
    /// `world.after_completion`) replaced by `value`, given as JSON (`0.05`,
    /// `"stay"`), and validated again.
    pub fn with_setting(&self, path: &str, value: &str) -> Result<Config, ConfigError> {
        let value: serde_json::Value =
            serde_json::from_str(value).map_err(|e| ConfigError::new(path, format!("not a JSON value: {e}")))?;
        let mut tree = serde_json::to_value(self).expect("a Config always serialises");
        let mut slot = &mut tree;
        for part in path.split('.') {
            slot = slot.get_mut(part).ok_or_else(|| ConfigError::new(path, "no such setting"))?;
        }
        *slot = value;
        let config: Config = deserialize_at("", tree)?;
        config.validate()?;
        Ok(config)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a Config always serialises")
    }
}
