//! The whole experiment as one serde type tree (JSON, versioned). Defaults
//! reproduce the paper; `validate` names the field and the allowed range of
//! anything out of bounds.

use serde::{Deserialize, Serialize};

use crate::error::{ConfigError, check_count, check_int, check_range, deserialize_at, from_json_at};
use crate::rules::{MAX_REWARD, RuleSet};
use crate::world::WorldConfig;

/// The configuration format this build writes. It reads every version from
/// 1: version 1 is the paper-literal learner without walls, exactly as it
/// ran before version 2; version 2 adds `learner.initial_q`,
/// `learner.crystallise`, `learner.share`, `learner.stratify`,
/// `learner.share_across_completion` and `world.walls`, and a version-2
/// document that leaves a learner field out gets
/// [`LearnerConfig::recommended_v2`]'s value; version 3 has the same fields,
/// and a version-3 document that leaves one out gets
/// [`LearnerConfig::recommended_v3`]'s (shared experience on); version 4
/// adds the value `"terminal"` of `learner.share_across_completion`, and
/// a version-4 document that leaves a learner field out gets
/// [`LearnerConfig::recommended`]'s (completing experience shared with the
/// skills it ends). Each version's defaults stay what they were, so every
/// document replays as it did.
pub const CONFIG_VERSION: u32 = 4;
/// The oldest configuration version this build reads.
pub const OLDEST_CONFIG_VERSION: u32 = 1;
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
/// Largest |initial Q| accepted: a sum of rewards of at most
/// [`MAX_REWARD`] discounted by γ ≤ 0.999.
pub const MAX_INITIAL_Q: f64 = 1e6;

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
    /// Where every Q^f(x, u) starts (version 2; the paper's is 0).
    #[serde(skip_serializing_if = "InitialQ::is_zero")]
    pub initial_q: InitialQ,
    /// Crystallisation (paper §4; version 2): a skill's exploration fades
    /// while its returns stop improving and re-opens when they drop. `None`
    /// (JSON `null`): never, the paper's algorithm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crystallise: Option<Crystallise>,
    /// Shared experience between skills (intra-option learning; version 2,
    /// docs/DESIGN.md §8). Absent means off, the paper's algorithm, so a
    /// version-2 document written before it runs as it did.
    #[serde(skip_serializing_if = "Share::is_off")]
    pub share: Share,
    /// Stratification (paper §4; version 2, docs/DESIGN.md §8): a skill is a
    /// choice for other skills only once it is mastered; the top level may
    /// always choose it. `None` (absent): every skill is open to every skill,
    /// the paper's algorithm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stratify: Option<Stratify>,
    /// Whether shared experience includes a step that completes the task and
    /// a run during which the task was completed (version 2, docs/DESIGN.md
    /// §8). Such a step is followed by the completion's jump (the animat put
    /// back, the next configuration and light drawn), which depends on the
    /// configuration the state does not show: a skill that looks past the
    /// arrival learns of a short cut that exists in one configuration only.
    /// `true` (absent): shared like any other step, as the option was first
    /// built, so every document written before it runs as it did; `false`:
    /// such experience is only the own of the skills that took it;
    /// `"terminal"` (version 4): a completing step, or a run that ended on the
    /// completion, is shared with the skills whose feature holds on that
    /// arrival, which end there and never look past it.
    #[serde(skip_serializing_if = "AcrossCompletion::is_always")]
    pub share_across_completion: AcrossCompletion,
}

/// [`LearnerConfig::share_across_completion`]: `true`, `false` or
/// `"terminal"` in a document.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AcrossCompletion {
    /// `true`: completing experience is shared like any other.
    #[default]
    Always,
    /// `"terminal"`: shared only with the skills it ends (their feature
    /// holds on the completing arrival); a run that passed a completion
    /// before its last arrival with none.
    Terminal,
    /// `false`: not shared at all.
    Never,
}

impl AcrossCompletion {
    fn is_always(&self) -> bool {
        *self == AcrossCompletion::Always
    }

    /// The name used on the command line and in the page (the JSON value).
    pub fn name(self) -> &'static str {
        match self {
            AcrossCompletion::Always => "true",
            AcrossCompletion::Terminal => "terminal",
            AcrossCompletion::Never => "false",
        }
    }
}

impl Serialize for AcrossCompletion {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            AcrossCompletion::Always => s.serialize_bool(true),
            AcrossCompletion::Terminal => s.serialize_str("terminal"),
            AcrossCompletion::Never => s.serialize_bool(false),
        }
    }
}

impl<'de> Deserialize<'de> for AcrossCompletion {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = AcrossCompletion;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("true, false or \"terminal\"")
            }
            fn visit_bool<E: serde::de::Error>(self, v: bool) -> Result<AcrossCompletion, E> {
                Ok(if v { AcrossCompletion::Always } else { AcrossCompletion::Never })
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<AcrossCompletion, E> {
                match v {
                    "terminal" => Ok(AcrossCompletion::Terminal),
                    _ => Err(E::invalid_value(serde::de::Unexpected::Str(v), &self)),
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// The stratification rule (docs/DESIGN.md §8). After every `window` returns
/// of a skill that ended by its own rule (its feature or its step cap), the
/// share that reached its feature is compared with `reach` (to become
/// mastered) or `keep` (to stay mastered).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Stratify {
    /// Returns per judgement.
    pub window: u32,
    /// Share of a window's returns reaching the feature that masters a skill.
    pub reach: f64,
    /// Share below which a mastered skill is locked again (≤ `reach`).
    pub keep: f64,
}

impl Default for Stratify {
    fn default() -> Self {
        Stratify { window: 50, reach: 0.9, keep: 0.5 }
    }
}

/// Which experience a skill learns from besides its own decisions
/// (docs/DESIGN.md §8, "Shared experience").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Share {
    /// Only its own decisions (the paper's algorithm).
    #[default]
    Off,
    /// Every primitive step (x, a → x′) also updates Q^f(x, a) of every other
    /// skill f whose feature does not hold in x.
    Primitives,
    /// A skill c's run that ended by c's own rule updates Q^f(x₀, c) of the
    /// other skills f it is valid experience for (no primitive sharing).
    Returns,
    /// Returns as in `returns`, and primitive steps shared only with the
    /// position skills: the state determines whether a cell is reached, but
    /// not where a panel is (which configuration is hidden), so primitive
    /// experience of the panel and light skills from other contexts teaches
    /// them a memoryless policy that loops between corners.
    Spatial,
    /// Both: every primitive step, and a skill c's run that ended by c's own rule also updates
    /// Q^f(x₀, c) of the other skills f it is valid experience for.
    All,
}

impl Share {
    fn is_off(&self) -> bool {
        *self == Share::Off
    }
}

/// The named settings of the learner fields beyond the paper (initial_q,
/// crystallise, share, share_across_completion): the paper's algorithm, the
/// recommended defaults for larger worlds (version 4), and versions 3's and 2's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Setting {
    /// Q starts at 0, exploration never fades: the paper's algorithm.
    PaperLiteral,
    /// [`LearnerConfig::recommended`]: diameter start values, crystallisation,
    /// shared experience (returns, and steps for the position skills) that
    /// reaches past a completion only the skills it ends. The defaults of a
    /// version-4 document.
    Recommended,
    /// [`LearnerConfig::recommended_v3`]: the same, with completing
    /// experience not shared at all. The defaults of a version-3 document.
    RecommendedV3,
    /// [`LearnerConfig::recommended_v2`]: diameter start values,
    /// crystallisation, no sharing. The defaults of a version-2 document.
    RecommendedV2,
}

impl Setting {
    pub const ALL: [Setting; 4] =
        [Setting::PaperLiteral, Setting::Recommended, Setting::RecommendedV3, Setting::RecommendedV2];

    /// The whole learner of this setting (every other field at its default).
    pub fn learner(self) -> LearnerConfig {
        match self {
            Setting::PaperLiteral => LearnerConfig::paper_literal(),
            Setting::Recommended => LearnerConfig::recommended(),
            Setting::RecommendedV3 => LearnerConfig::recommended_v3(),
            Setting::RecommendedV2 => LearnerConfig::recommended_v2(),
        }
    }

    /// `learner` with this setting's fields (initial_q, crystallise, share,
    /// share_across_completion); every other field, stratify included, kept.
    pub fn apply(self, learner: &LearnerConfig) -> LearnerConfig {
        let from = self.learner();
        LearnerConfig {
            initial_q: from.initial_q,
            crystallise: from.crystallise,
            share: from.share,
            share_across_completion: from.share_across_completion,
            ..learner.clone()
        }
    }

    /// The name used on the command line and in the page.
    pub fn name(self) -> &'static str {
        match self {
            Setting::PaperLiteral => "paper-literal",
            Setting::Recommended => "recommended",
            Setting::RecommendedV3 => "recommended-v3",
            Setting::RecommendedV2 => "recommended-v2",
        }
    }
}

/// Where the Q values start (docs/DESIGN.md §8). Written in JSON as
/// `"zero"`, `"diameter"` or a number.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum InitialQ {
    /// 0, the paper's: above most true values, so every untried choice looks
    /// best until tried (optimism that 75 choices × 576 states cannot afford).
    #[default]
    Zero,
    /// The discounted cost of crossing the world once by its longest shortest
    /// path D: −(C + R_FEAT + max(0, −min r_EXT))·(1 − γ^D)/(1 − γ), so it
    /// scales with the costs, the rewards and the world.
    Diameter,
    /// A fixed value.
    Value(f64),
}

impl InitialQ {
    fn is_zero(&self) -> bool {
        *self == InitialQ::Zero
    }

    /// The starting value for the experiment `config`: D from its world (a
    /// breadth-first search past the walls), min r_EXT over all its phases.
    pub fn value(&self, config: &Config) -> f64 {
        match *self {
            InitialQ::Zero => 0.0,
            InitialQ::Value(v) => v,
            InitialQ::Diameter => {
                let p = &config.learner;
                let min_ext = config
                    .phases
                    .iter()
                    .flat_map(|ph| ph.rules.rules.iter().map(|r| r.reward).chain([ph.rules.default_reward]))
                    .fold(0.0_f64, f64::min);
                let d = config.world.diameter() as i32;
                // The discounted sum of D steps each costing C + R_FEAT − min r_EXT.
                -(p.cost + p.r_feat - min_ext) * (1.0 - p.gamma.powi(d)) / (1.0 - p.gamma)
            }
        }
    }
}

impl Serialize for InitialQ {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            InitialQ::Zero => s.serialize_str("zero"),
            InitialQ::Diameter => s.serialize_str("diameter"),
            InitialQ::Value(v) => s.serialize_f64(*v),
        }
    }
}

impl<'de> Deserialize<'de> for InitialQ {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl serde::de::Visitor<'_> for V {
            type Value = InitialQ;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("\"zero\", \"diameter\" or a number")
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<InitialQ, E> {
                match v {
                    "zero" => Ok(InitialQ::Zero),
                    "diameter" => Ok(InitialQ::Diameter),
                    _ => Err(E::invalid_value(serde::de::Unexpected::Str(v), &self)),
                }
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<InitialQ, E> {
                Ok(InitialQ::Value(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<InitialQ, E> {
                Ok(InitialQ::Value(v as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<InitialQ, E> {
                Ok(InitialQ::Value(v as f64))
            }
        }
        d.deserialize_any(V)
    }
}

/// The crystallisation rule (paper §4, docs/DESIGN.md §8). After every
/// `window` returns of a skill (ended by its own feature or step cap, not cut
/// off from outside), the window's mean return is compared with the previous
/// window's, in standard errors s of the difference of the two means: below
/// by more than `reopen`·s, the skill's exploration re-opens (scale 1, and
/// its recency counts restart so no choice carries a bonus built up while
/// frozen); not above by `improve`·s, the scale is multiplied by `fade`;
/// else it is kept. The skill's κ is κ·scale.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Crystallise {
    /// Returns per window.
    pub window: u32,
    /// Improvement, in standard errors, that counts as still learning.
    pub improve: f64,
    /// Drop, in standard errors, that re-opens exploration.
    pub reopen: f64,
    /// Factor on the exploration scale per window without improvement.
    pub fade: f64,
}

impl Default for Crystallise {
    fn default() -> Self {
        Crystallise { window: 200, improve: 1.0, reopen: 4.0, fade: 0.7 }
    }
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
            initial_q: InitialQ::Zero,
            crystallise: None,
            share: Share::Off,
            stratify: None,
            share_across_completion: AcrossCompletion::Always,
        }
    }
}

impl LearnerConfig {
    /// The paper's algorithm as reconstructed (the learner of every version-1
    /// configuration): Q starts at 0, exploration never fades.
    pub fn paper_literal() -> LearnerConfig {
        LearnerConfig::default()
    }

    /// The version-4 defaults: version 3's, with a completing step or run
    /// shared with the skills it ends (measured in README "Learning that scales").
    pub fn recommended() -> LearnerConfig {
        LearnerConfig { share_across_completion: AcrossCompletion::Terminal, ..LearnerConfig::recommended_v3() }
    }

    /// The version-3 defaults: version 2's plus shared experience (`spatial`)
    /// that stops at a completion.
    pub fn recommended_v3() -> LearnerConfig {
        LearnerConfig {
            share: Share::Spatial,
            share_across_completion: AcrossCompletion::Never,
            ..LearnerConfig::recommended_v2()
        }
    }

    /// The version-2 defaults: the paper's learner with Q starting at the
    /// diameter bound and crystallisation on.
    pub fn recommended_v2() -> LearnerConfig {
        LearnerConfig {
            initial_q: InitialQ::Diameter,
            crystallise: Some(Crystallise::default()),
            ..LearnerConfig::default()
        }
    }

    /// The learner fields a document of `version` gets for those it leaves out.
    pub fn defaults_for(version: u32) -> LearnerConfig {
        match version {
            0 | 1 => LearnerConfig::paper_literal(),
            2 => LearnerConfig::recommended_v2(),
            3 => LearnerConfig::recommended_v3(),
            _ => LearnerConfig::recommended(),
        }
    }

    /// Which named setting this learner's fields are, if any.
    pub fn setting(&self) -> Option<Setting> {
        Setting::ALL.into_iter().find(|s| s.apply(self) == *self)
    }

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
        if let InitialQ::Value(v) = self.initial_q {
            check_range("learner.initial_q", v, -MAX_INITIAL_Q, MAX_INITIAL_Q)?;
        }
        if let Some(c) = &self.crystallise {
            check_int("learner.crystallise.window", c.window, 2, 1_000_000)?;
            check_range("learner.crystallise.improve", c.improve, 0.0, 100.0)?;
            check_range("learner.crystallise.reopen", c.reopen, 0.0, 100.0)?;
            check_range("learner.crystallise.fade", c.fade, 0.0, 1.0)?;
        }
        if let Some(st) = &self.stratify {
            check_int("learner.stratify.window", st.window, 1, 1_000_000)?;
            check_range("learner.stratify.reach", st.reach, 0.0, 1.0)?;
            check_range("learner.stratify.keep", st.keep, 0.0, st.reach)?;
        }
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
        if !(OLDEST_CONFIG_VERSION..=CONFIG_VERSION).contains(&self.version) {
            let newer = if self.version > CONFIG_VERSION { " (made by a newer playground)" } else { "" };
            return Err(ConfigError::new(
                "version",
                format!(
                    "this build reads versions {OLDEST_CONFIG_VERSION} to {CONFIG_VERSION}, got {}{newer}",
                    self.version
                ),
            ));
        }
        if self.version < 2
            && let Some(field) = self.version_2_field()
        {
            return Err(ConfigError::new(
                field,
                format!("needs configuration version 2 (this one is version {})", self.version),
            ));
        }
        if self.version < 4 && self.learner.share_across_completion == AcrossCompletion::Terminal {
            return Err(ConfigError::new(
                "learner.share_across_completion",
                format!("\"terminal\" needs configuration version 4 (this one is version {})", self.version),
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
            check_rules_off_walls(&format!("{field}.rules"), &p.rules, &self.world)?;
        }
        Ok(())
    }

    /// Parses and validates a configuration document (a file, a link, the
    /// page's import) of any version this build reads. A document that
    /// leaves a learner field out gets its version's default
    /// ([`LearnerConfig::defaults_for`]: the paper's for version 1,
    /// [`LearnerConfig::recommended_v2`]'s for 2, [`LearnerConfig::recommended`]'s
    /// for 3). Errors name the offending field.
    pub fn from_json(text: &str) -> Result<Config, ConfigError> {
        let mut tree: serde_json::Value = from_json_at("", text, MAX_CONFIG_BYTES)?;
        let version = match tree.get("version") {
            None => {
                return Err(ConfigError::new(
                    "version",
                    format!(
                        "missing: the configuration format's version ({OLDEST_CONFIG_VERSION} to {CONFIG_VERSION})"
                    ),
                ));
            }
            Some(v) => v.as_u64(),
        };
        if let Some(v) = version.filter(|&v| v >= 2)
            && let Some(doc) = tree.as_object_mut()
        {
            let learner = doc.entry("learner").or_insert_with(|| serde_json::json!({}));
            // A version past this build's is refused by `validate` below.
            let defaults = LearnerConfig::defaults_for(u32::try_from(v).unwrap_or(u32::MAX));
            if let (Some(given), serde_json::Value::Object(defaults)) =
                (learner.as_object_mut(), serde_json::to_value(defaults).expect("serialises"))
            {
                for (k, v) in defaults {
                    given.entry(k).or_insert(v);
                }
            }
        }
        let config: Config = deserialize_at("", tree)?;
        config.validate()?;
        Ok(config)
    }

    /// The configuration as a document [`Config::from_json`] reads back to
    /// the same value: a version-2 or 3 document lists every learner field
    /// whose absence would mean its version's default instead, even at the
    /// paper's value.
    pub fn to_document(&self) -> serde_json::Value {
        if self.version >= 2 {
            self.full_tree()
        } else {
            serde_json::to_value(self).expect("a Config always serialises")
        }
    }

    /// The tree with every learner field left out at the paper's value
    /// written out where its version's default ([`LearnerConfig::defaults_for`],
    /// which serialises exactly the fields it sets off the paper's value) would
    /// read otherwise, and with `world.walls`.
    fn full_tree(&self) -> serde_json::Value {
        let mut tree = serde_json::to_value(self).expect("a Config always serialises");
        let defaults = serde_json::to_value(LearnerConfig::defaults_for(self.version)).expect("serialises");
        if let Some(learner) = tree.get_mut("learner").and_then(|l| l.as_object_mut()) {
            for (field, paper) in paper_values() {
                if defaults.get(field).is_some() {
                    learner.entry(field).or_insert(paper);
                }
            }
        }
        if let Some(world) = tree.get_mut("world").and_then(|w| w.as_object_mut()) {
            world.entry("walls").or_insert(serde_json::json!([]));
        }
        tree
    }

    /// The same experiment as a version-2 configuration (lossless: every
    /// version-1 field means the same in version 2).
    pub fn upgraded(&self) -> Config {
        Config { version: self.version.max(2), ..self.clone() }
    }

    /// The first field set to something version 1 cannot hold (a start
    /// value other than zero, crystallisation, walls), if any.
    pub fn version_2_field(&self) -> Option<&'static str> {
        [
            ("learner.initial_q", self.learner.initial_q != InitialQ::Zero),
            ("learner.crystallise", self.learner.crystallise.is_some()),
            ("world.walls", !self.world.walls.is_empty()),
            ("learner.share", self.learner.share != Share::Off),
            ("learner.stratify", self.learner.stratify.is_some()),
            ("learner.share_across_completion", self.learner.share_across_completion != AcrossCompletion::Always),
        ]
        .into_iter()
        .find_map(|(field, set)| set.then_some(field))
    }

    /// This configuration, upgraded to the oldest version that can hold it
    /// if its own cannot (the page's live edits and the CLI's `--setting`: a
    /// version-1 experiment that gains walls or a version-2 learner field
    /// becomes version 2, one that shares completions with the skills they
    /// end version 4, instead of invalid). Lossless: a version means what
    /// it did in every later one.
    pub fn upgraded_if_needed(self) -> Config {
        let needs = if self.learner.share_across_completion == AcrossCompletion::Terminal {
            4
        } else if self.version_2_field().is_some() {
            2
        } else {
            1
        };
        Config { version: self.version.max(needs), ..self }
    }

    /// A copy with the value at dotted `path` (`learner.kappa`,
    /// `world.after_completion`) replaced by `value`, given as JSON (`0.05`,
    /// `"stay"`), and validated again.
    pub fn with_setting(&self, path: &str, value: &str) -> Result<Config, ConfigError> {
        let value: serde_json::Value =
            serde_json::from_str(value).map_err(|e| ConfigError::new(path, format!("not a JSON value: {e}")))?;
        let mut tree = self.full_tree();
        // Every field a document leaves out at the paper's value can be set too.
        if let Some(learner) = tree.get_mut("learner").and_then(|l| l.as_object_mut()) {
            for (field, paper) in paper_values() {
                learner.entry(field).or_insert(paper);
            }
        }
        let mut slot = &mut tree;
        for part in path.split('.') {
            slot = slot.get_mut(part).ok_or_else(|| ConfigError::new(path, "no such setting"))?;
        }
        *slot = value;
        let config: Config = deserialize_at("", tree)?;
        config.validate()?;
        Ok(config)
    }

    /// The document, pretty-printed.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(&self.to_document()).expect("a Config always serialises")
    }

    /// The document, compact (links).
    pub fn to_json_compact(&self) -> String {
        self.to_document().to_string()
    }
}

/// Whether `name` is a learner field (`eta_q`, `share`, …), those written
/// only off the paper's value ([`paper_values`]) included.
pub fn is_learner_field(name: &str) -> bool {
    let written = serde_json::to_value(LearnerConfig::paper_literal()).expect("learner settings serialise");
    written.get(name).is_some() || paper_values().iter().any(|(field, _)| *field == name)
}

/// The learner fields that serialise only off the paper's value
/// (`skip_serializing_if`), each with the paper's value as a document writes it.
fn paper_values() -> [(&'static str, serde_json::Value); 5] {
    [
        ("initial_q", serde_json::json!("zero")),
        ("crystallise", serde_json::Value::Null),
        ("share", serde_json::json!("off")),
        ("stratify", serde_json::Value::Null),
        ("share_across_completion", serde_json::json!(true)),
    ]
}

/// A rule conditioned on a wall's position could never fire.
fn check_rules_off_walls(field: &str, rules: &RuleSet, world: &WorldConfig) -> Result<(), ConfigError> {
    for (i, r) in rules.rules.iter().enumerate() {
        if let Some(p) = r.position
            && world.is_wall(p)
        {
            return Err(ConfigError::new(
                format!("{field}.rules[{i}].position"),
                format!("cell {p} is a wall; the animat can never be there"),
            ));
        }
    }
    Ok(())
}
