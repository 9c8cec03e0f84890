//! The learner's parameters (`learner` in a configuration): Greek letters
//! as in the paper, the variants of docs/DESIGN.md §5, the options beyond the
//! paper (docs/DESIGN.md §8: start values, crystallisation, shared
//! experience, stratification), and the named settings: the paper's
//! learner and the recommended one, version 2's defaults.

use serde::{Deserialize, Serialize};

use super::Config;
use crate::error::{ConfigError, check_int, check_range};
use crate::rules::MAX_REWARD;
use crate::world::WorldConfig;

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
    /// into loops — see docs/notebook/2026-12-13-fidelity-notes.md).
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
    /// γ, Eq. 11: a number, or `"diameter"` (the recommended learner's:
    /// longer for worlds wider than the paper's, [`Gamma::Diameter`]).
    pub gamma: Gamma,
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
    /// paper gives no weight; 2 measured best, see docs/notebook/2026-12-13-fidelity-notes.md).
    pub bottom_up_weight: f64,
    /// Which choices w_B·B^u is added to inside skills.
    pub bottom_up_in: BottomUpIn,
    pub discount: Discount,
    pub external_reward: ExternalReward,
    /// Skills already on the stack may not be chosen (default); `false` allows
    /// self-invocation within the depth cap, as the paper permits.
    pub mask_stack: bool,
    /// Where every Q^f(x, u) starts (the paper's is 0, the recommended
    /// `"diameter"`).
    #[serde(skip_serializing_if = "InitialQ::is_zero")]
    pub initial_q: InitialQ,
    /// Crystallisation (paper §4): a skill's exploration fades
    /// while its returns stop improving and re-opens when they drop. `None`
    /// (JSON `null`): never, the paper's algorithm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crystallise: Option<Crystallise>,
    /// Shared experience between skills (intra-option learning,
    /// docs/DESIGN.md §8). Off is the paper's algorithm; the recommended
    /// learner shares `spatial`.
    #[serde(skip_serializing_if = "Share::is_off")]
    pub share: Share,
    /// Stratification (paper §4, docs/DESIGN.md §8): a skill is a
    /// choice for other skills only once it is mastered; the top level may
    /// always choose it. `None` (absent): every skill is open to every skill,
    /// the paper's algorithm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stratify: Option<Stratify>,
    /// Whether shared experience includes a step that completes the task and
    /// a run during which the task was completed (docs/DESIGN.md §8). Such a step is followed by the completion's jump (the animat put
    /// back, the next configuration and light drawn), which depends on the
    /// configuration the state does not show: a skill that looks past the
    /// arrival learns of a short cut that exists in one configuration only.
    /// `true`: shared like any other step; `false`: such experience is only
    /// the own of the skills that took it; `"terminal"` (the recommended
    /// learner's): a completing step, or a run that ended on the
    /// completion, is shared with the skills whose feature holds on that
    /// arrival, which end there and never look past it.
    #[serde(skip_serializing_if = "AcrossCompletion::is_always")]
    pub share_across_completion: AcrossCompletion,
    /// The factor on η_Q of a crystallised skill (docs/DESIGN.md §8): skill f's Q updates (Eq. 12) use η_Q·(c + (1 − c)·s_f), s_f its
    /// exploration scale, so a skill that stops exploring also settles its
    /// values (a constant η_Q keeps them chasing the last few returns, which
    /// vary with the configuration the state does not show), and one whose
    /// exploration re-opens learns at η_Q again. 1: η_Q unchanged (the
    /// paper's); the recommended learner's is 0.1. No effect without
    /// crystallisation.
    #[serde(skip_serializing_if = "is_one")]
    pub eta_q_crystallised: f64,
    /// Where a position skill's primitive choices start (docs/DESIGN.md §8): Q^f(x, a) for every position skill f and primitive
    /// a, while every other entry starts at `initial_q`. A position skill
    /// shares its primitive experience with the others (`share` `spatial` or
    /// `primitives`/`all`), so one step tried corrects such an entry for all
    /// of them, where an optimistic skill entry costs up to a whole skill run
    /// per chooser (measured in docs/notebook/: more runs pass
    /// at 200 k steps, the first near-optimal policy on 8 × 8 comes later).
    /// `None` (JSON `null`): at `initial_q` like every other entry (the
    /// paper's); the recommended learner's is `"zero"`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub initial_q_position_moves: Option<InitialQ>,
    /// The factor on the bottom-up term of a crystallised skill's choice
    /// (docs/DESIGN.md §8): in skill f's choice (Eq. 8) w_B·B^u(x)
    /// is weighted by c + (1 − c)·s_f, s_f its exploration scale, so a skill
    /// that has settled chooses by its own values. B is learned only from
    /// runs that end by their own rule, and whether a run is cut off on its
    /// way depends on the configuration the state does not show, so B over-
    /// rates a choice whose failing runs are cut off (measured in docs/notebook/
    /// 2026-12-20-learning-that-scales-version-8.md); Q, which every run updates, does not. 1: w_B
    /// unchanged (the paper's); the recommended learner's is 0.25. No effect without
    /// crystallisation, nor at the top level, whose choice is B alone.
    #[serde(skip_serializing_if = "is_one")]
    pub bottom_up_weight_crystallised: f64,
    /// What a position skill chooses among: `"all"` (the paper's and the
    /// recommended learner's) or `"moves"`.
    #[serde(skip_serializing_if = "PositionChoices::is_all")]
    pub position_choices: PositionChoices,
}

fn is_one(x: &f64) -> bool {
    *x == 1.0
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

/// What a position skill chooses among (docs/DESIGN.md §8, "Position
/// skills that choose only moves").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum PositionChoices {
    /// Every choice open to a skill, other skills included (the paper's).
    #[default]
    All,
    /// The five primitive moves only: a position skill's feature is one
    /// cell, reached by moves; its greedy routes use nothing else.
    Moves,
}

impl PositionChoices {
    fn is_all(&self) -> bool {
        *self == PositionChoices::All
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

/// A named learner: a row of [`Setting::ALL`] — its name on the command
/// line and in the page, one line on what it is, and the learner fields
/// beyond the paper it sets ([`SettingFields`]). A new named setting is a new
/// row; nothing else lists them.
#[derive(Debug, Clone, Copy)]
pub struct Setting {
    name: &'static str,
    about: &'static str,
    learner: fn() -> LearnerConfig,
}

impl PartialEq for Setting {
    fn eq(&self, other: &Setting) -> bool {
        self.name == other.name
    }
}

impl Eq for Setting {}

impl Setting {
    /// [`LearnerConfig::paper_literal`]: the paper's algorithm.
    pub const PAPER_LITERAL: Setting = Setting {
        name: "paper-literal",
        about: "Every Q starts at 0, exploration never fades, each skill learns from its own decisions only: \
                the algorithm as the paper gives it (every version-1 experiment runs it).",
        learner: LearnerConfig::paper_literal,
    };
    /// [`LearnerConfig::recommended`]: the defaults of a version-2 document.
    pub const RECOMMENDED: Setting = Setting {
        name: "recommended",
        about: "Every Q starts at minus the discounted cost of crossing the world once (initial_q \"diameter\") \
                but the position skills' moves at 0; a skill's exploration fades once its returns stop improving, \
                and its learning rate (to a tenth) and the weight of B in its choice (to a quarter) with it \
                (crystallisation); skills share experience, a step or run that completes the task only with the \
                skills it ends: the defaults for worlds larger than the paper's (of a version-2 experiment).",
        learner: LearnerConfig::recommended,
    };
    /// Every named setting, in the order the CLI, the page and the report list them.
    pub const ALL: [Setting; 2] = [Setting::PAPER_LITERAL, Setting::RECOMMENDED];

    /// The whole learner of this setting (every other field at its default).
    pub fn learner(self) -> LearnerConfig {
        (self.learner)()
    }

    /// The name used on the command line, in the page and in reports.
    pub fn name(self) -> &'static str {
        self.name
    }

    /// One line on what this setting is (`--help`, the page's tooltip).
    pub fn about(self) -> &'static str {
        self.about
    }

    /// The fields this setting sets (what the page lists for it).
    pub fn fields(self) -> SettingFields {
        let l = self.learner();
        SettingFields {
            gamma: l.gamma,
            initial_q: l.initial_q,
            crystallise: l.crystallise,
            share: l.share,
            share_across_completion: l.share_across_completion,
            eta_q_crystallised: l.eta_q_crystallised,
            initial_q_position_moves: l.initial_q_position_moves,
            bottom_up_weight_crystallised: l.bottom_up_weight_crystallised,
            position_choices: l.position_choices,
        }
    }

    /// `learner` with this setting's [`SettingFields`]; every other field,
    /// stratify included, kept.
    pub fn apply(self, learner: &LearnerConfig) -> LearnerConfig {
        let SettingFields {
            gamma,
            initial_q,
            crystallise,
            share,
            share_across_completion,
            eta_q_crystallised,
            initial_q_position_moves,
            bottom_up_weight_crystallised,
            position_choices,
        } = self.fields();
        LearnerConfig {
            gamma,
            initial_q,
            crystallise,
            share,
            share_across_completion,
            eta_q_crystallised,
            initial_q_position_moves,
            bottom_up_weight_crystallised,
            position_choices,
            ..learner.clone()
        }
    }

    /// The setting called `name` ([`Setting::name`]), if any.
    pub fn from_name(name: &str) -> Option<Setting> {
        Setting::ALL.into_iter().find(|s| s.name == name)
    }
}

/// Written as its name.
impl Serialize for Setting {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name)
    }
}

/// The learner fields a named [`Setting`] sets: γ and the options beyond
/// the paper but stratification.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SettingFields {
    pub gamma: Gamma,
    pub initial_q: InitialQ,
    pub crystallise: Option<Crystallise>,
    pub share: Share,
    pub share_across_completion: AcrossCompletion,
    pub eta_q_crystallised: f64,
    pub initial_q_position_moves: Option<InitialQ>,
    pub bottom_up_weight_crystallised: f64,
    pub position_choices: PositionChoices,
}

/// The discount γ of Eq. 11 (docs/DESIGN.md §8). Written in JSON as a
/// number or `"diameter"`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gamma {
    /// A fixed value in [0, 1).
    Value(f64),
    /// By the world's diameter D (its longest shortest path, in moves):
    /// the paper's 0.9 for a world at most [`Gamma::WIDEST_AT_PAPER`] moves
    /// across, 1 − [`Gamma::HORIZONS`]/D beyond, so a route across the world
    /// stays worth about as much against a loop as it is at 0.9 in a world
    /// of that width: γ^D ≈ e^−1.5 ≈ 0.22 either way. At 0.9 in a 16 × 16
    /// world (D = 30) a 30-step route is worth barely more than never
    /// arriving (docs/notebook/2026-12-24-narrow-tables.md).
    Diameter,
}

impl Gamma {
    /// The paper's γ.
    pub const PAPER: f64 = 0.9;
    /// D·(1 − γ): how many moves across the world, in units of γ's horizon
    /// 1/(1 − γ), a `"diameter"` γ allows.
    pub const HORIZONS: f64 = 1.5;
    /// The widest world, in moves across, that keeps the paper's γ under
    /// `"diameter"`: 1 − 1.5/15 = 0.9.
    pub const WIDEST_AT_PAPER: u32 = 15;

    /// The number γ is in a world `diameter` moves across.
    pub fn for_diameter(self, diameter: u32) -> f64 {
        match self {
            Gamma::Value(g) => g,
            Gamma::Diameter if diameter <= Gamma::WIDEST_AT_PAPER => Gamma::PAPER,
            Gamma::Diameter => 1.0 - Gamma::HORIZONS / f64::from(diameter),
        }
    }

    /// The number γ is in `world` (a breadth-first search past its walls).
    pub fn in_world(self, world: &WorldConfig) -> f64 {
        match self {
            Gamma::Value(g) => g,
            Gamma::Diameter => self.for_diameter(world.diameter()),
        }
    }

    /// The number of a resolved γ ([`LearnerConfig::for_world`]), as every
    /// learner holds it; `"diameter"`, which a built learner never holds,
    /// reads as the paper's.
    pub fn number(self) -> f64 {
        match self {
            Gamma::Value(g) => g,
            Gamma::Diameter => Gamma::PAPER,
        }
    }
}

impl Serialize for Gamma {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Gamma::Value(g) => s.serialize_f64(*g),
            Gamma::Diameter => s.serialize_str("diameter"),
        }
    }
}

impl<'de> Deserialize<'de> for Gamma {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let word = |w: &str| (w == "diameter").then_some(Gamma::Diameter);
        d.deserialize_any(WordOrNumber { expecting: "a number in [0, 1) or \"diameter\"", word, number: Gamma::Value })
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

    /// A fixed value must lie within ±[`MAX_INITIAL_Q`]; `field` names it.
    fn validate(&self, field: &str) -> Result<(), ConfigError> {
        match *self {
            InitialQ::Value(v) => check_range(field, v, -MAX_INITIAL_Q, MAX_INITIAL_Q),
            InitialQ::Zero | InitialQ::Diameter => Ok(()),
        }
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
                let d = config.world.diameter();
                let gamma = p.gamma.for_diameter(d);
                // The discounted sum of D steps each costing C + R_FEAT − min r_EXT.
                -(p.cost + p.r_feat - min_ext) * (1.0 - gamma.powi(d as i32)) / (1.0 - gamma)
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
        let word = |w: &str| match w {
            "zero" => Some(InitialQ::Zero),
            "diameter" => Some(InitialQ::Diameter),
            _ => None,
        };
        d.deserialize_any(WordOrNumber {
            expecting: "\"zero\", \"diameter\" or a number",
            word,
            number: InitialQ::Value,
        })
    }
}

/// A JSON value that is one of some words or a number ([`Gamma`], [`InitialQ`]).
struct WordOrNumber<T, W: Fn(&str) -> Option<T>> {
    expecting: &'static str,
    word: W,
    number: fn(f64) -> T,
}

impl<T, W: Fn(&str) -> Option<T>> serde::de::Visitor<'_> for WordOrNumber<T, W> {
    type Value = T;
    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(self.expecting)
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<T, E> {
        (self.word)(v).ok_or_else(|| E::invalid_value(serde::de::Unexpected::Str(v), &self))
    }
    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<T, E> {
        Ok((self.number)(v))
    }
    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<T, E> {
        Ok((self.number)(v as f64))
    }
    fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<T, E> {
        Ok((self.number)(v as f64))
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

/// The recommended rule (and, in a version-2 document, the value of a field
/// its `crystallise` object leaves out): judged over 800 returns, fading by
/// 0.85, so a skill crystallises after about 15,000 returns without
/// improvement, by when its choices off the routes it found first have been
/// tried (docs/notebook/).
impl Default for Crystallise {
    fn default() -> Self {
        Crystallise { window: 800, improve: 1.0, reopen: 4.0, fade: 0.85 }
    }
}

impl Default for LearnerConfig {
    fn default() -> Self {
        LearnerConfig {
            kind: LearnerKind::Nested,
            eta_q: 0.2,
            eta_b: 0.01,
            gamma: Gamma::Value(Gamma::PAPER),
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
            eta_q_crystallised: 1.0,
            initial_q_position_moves: None,
            bottom_up_weight_crystallised: 1.0,
            position_choices: PositionChoices::All,
        }
    }
}

impl LearnerConfig {
    /// The paper's algorithm as reconstructed (the learner of every version-1
    /// configuration): Q starts at 0, exploration never fades.
    pub fn paper_literal() -> LearnerConfig {
        LearnerConfig::default()
    }

    /// The recommended learner, the defaults of a version-2 document
    /// (docs/DESIGN.md §8; measured in docs/notebook/): Q starts at the
    /// diameter bound but the position skills' primitive moves at 0;
    /// crystallisation ([`Crystallise::default`]) that settles a crystallised
    /// skill's η_Q to a tenth and its w_B·B to a quarter; shared experience
    /// (returns, and steps for the position skills) that reaches past a
    /// completion only the skills it ends.
    pub fn recommended() -> LearnerConfig {
        LearnerConfig {
            gamma: Gamma::Diameter,
            initial_q: InitialQ::Diameter,
            initial_q_position_moves: Some(InitialQ::Zero),
            crystallise: Some(Crystallise::default()),
            share: Share::Spatial,
            share_across_completion: AcrossCompletion::Terminal,
            eta_q_crystallised: 0.1,
            bottom_up_weight_crystallised: 0.25,
            ..LearnerConfig::default()
        }
    }

    /// The learner fields a document of `version` gets for those it leaves
    /// out: the paper's for version 1, the recommended learner's for 2.
    pub fn defaults_for(version: u32) -> LearnerConfig {
        match version {
            0 | 1 => LearnerConfig::paper_literal(),
            _ => LearnerConfig::recommended(),
        }
    }

    /// The parameters a learner for `world` is built with: these, with γ
    /// resolved to its number there ([`Gamma::in_world`]). A learner holds
    /// them, so a snapshot holds the number it ran with.
    pub fn for_world(&self, world: &WorldConfig) -> LearnerConfig {
        LearnerConfig { gamma: Gamma::Value(self.gamma.in_world(world)), ..self.clone() }
    }

    /// Which named setting this learner's fields are, if any.
    pub fn setting(&self) -> Option<Setting> {
        Setting::ALL.into_iter().find(|s| s.apply(self) == *self)
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        check_range("learner.eta_q", self.eta_q, 0.0, 1.0)?;
        check_range("learner.eta_b", self.eta_b, 0.0, 1.0)?;
        if let Gamma::Value(g) = self.gamma
            && !(g.is_finite() && (0.0..1.0).contains(&g))
        {
            return Err(ConfigError::new(
                "learner.gamma",
                format!("must be a number in [0, 1) or \"diameter\", got {g}"),
            ));
        }
        check_range("learner.cost", self.cost, 0.0, MAX_REWARD)?;
        check_range("learner.r_feat", self.r_feat, 0.0, MAX_REWARD)?;
        check_range("learner.kappa", self.kappa, 0.0, 100.0)?;
        check_int("learner.max_skill_steps", self.max_skill_steps, 1, MAX_SKILL_STEPS)?;
        check_int("learner.max_depth", self.max_depth, 0, MAX_DEPTH)?;
        check_range("learner.bottom_up_weight", self.bottom_up_weight, 0.0, 10.0)?;
        self.initial_q.validate("learner.initial_q")?;
        if let Some(moves) = self.initial_q_position_moves {
            moves.validate("learner.initial_q_position_moves")?;
        }
        if let Some(c) = &self.crystallise {
            check_int("learner.crystallise.window", c.window, 2, 1_000_000)?;
            check_range("learner.crystallise.improve", c.improve, 0.0, 100.0)?;
            check_range("learner.crystallise.reopen", c.reopen, 0.0, 100.0)?;
            check_range("learner.crystallise.fade", c.fade, 0.0, 1.0)?;
        }
        check_range("learner.eta_q_crystallised", self.eta_q_crystallised, 0.0, 1.0)?;
        check_range("learner.bottom_up_weight_crystallised", self.bottom_up_weight_crystallised, 0.0, 1.0)?;
        if let Some(st) = &self.stratify {
            check_int("learner.stratify.window", st.window, 1, 1_000_000)?;
            check_range("learner.stratify.reach", st.reach, 0.0, 1.0)?;
            check_range("learner.stratify.keep", st.keep, 0.0, st.reach)?;
        }
        Ok(())
    }
}
