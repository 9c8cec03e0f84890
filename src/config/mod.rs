//! The whole experiment as one serde type tree (JSON, versioned): world,
//! phases, learner (its fields in `learner.rs`, re-exported here), seed, and
//! the document format — which version reads a left-out field how. Defaults
//! reproduce the paper; `validate` names the field and the allowed range of
//! anything out of bounds.

use serde::{Deserialize, Serialize};

mod learner;
pub use learner::*;

use crate::error::{ConfigError, check_count, check_int, deserialize_at, from_json_at};
use crate::rules::RuleSet;
use crate::world::WorldConfig;

/// The configuration format this build writes. It reads versions 1 and 2:
/// version 1 is the paper-literal learner without walls, exactly as it ran
/// when the format was first written; version 2 adds `world.walls` and the
/// learner fields beyond the paper (`gamma` `"diameter"`, `initial_q`, `initial_q_position_moves`,
/// `crystallise`, `share`, `share_across_completion`, `stratify`,
/// `eta_q_crystallised`, `bottom_up_weight_crystallised`, `position_choices`), and a version-2
/// document that leaves a learner field out gets
/// [`LearnerConfig::recommended`]'s value. The version changes only when a
/// document a released build wrote would change meaning (docs/DESIGN.md,
/// "Versions"); versions 3 to 8 were development formats, never released,
/// and are refused by name.
pub const CONFIG_VERSION: u32 = 2;
/// The development formats before the first release, refused by name.
const UNRELEASED_VERSIONS: std::ops::RangeInclusive<u64> = 3..=8;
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
/// Most memory the nested learner's tables may take (bytes). They grow as
/// skills × rows × choices, each about the number of cells (rows: the
/// states the world can produce, `nested::Rows`), 8 bytes an entry above
/// 64 cells (`nested::narrow`): `four-rooms` takes 28 MiB, an open 12 × 12
/// world 53 MiB, a 16 × 16 four-room world 249 MiB, an open one 278 MiB
/// (417 MiB with a third light); a 16 × 16 world with three lights and 150
/// more panel cells (661 MiB) is refused.
pub const MAX_TABLE_BYTES: u64 = 512 * 1024 * 1024;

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
            return Err(ConfigError::new("version", version_refusal(u64::from(self.version))));
        }
        if self.version < 2
            && let Some(field) = self.version_2_field()
        {
            return Err(ConfigError::new(
                field,
                format!("needs configuration version 2 (this one is version {})", self.version),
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
        self.check_table_memory()?;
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

    /// Refuses a world whose nested tables would not fit in [`MAX_TABLE_BYTES`].
    fn check_table_memory(&self) -> Result<(), ConfigError> {
        if self.learner.kind != LearnerKind::Nested {
            return Ok(());
        }
        let (w, h) = (self.world.width, self.world.height);
        let layout = crate::world::Layout { cells: (w * h) as usize };
        let rows = crate::nested::Rows::for_world(&self.world, layout).len();
        let bytes = crate::nested::table_bytes(layout, rows);
        if bytes <= MAX_TABLE_BYTES {
            return Ok(());
        }
        let mib = |b: u64| b.div_ceil(1024 * 1024);
        Err(ConfigError::new(
            "world.width",
            format!(
                "a {w} × {h} world needs {} MiB for the nested learner's tables, more than this build's {} MiB \
                 (they grow as the cube of the reachable cells and with the lights and panel cells: an open 16 × 16 world with three lights fits)",
                mib(bytes),
                mib(MAX_TABLE_BYTES)
            ),
        ))
    }

    /// Parses and validates a configuration document (a file, a link, the
    /// page's import) of any version this build reads. A document that
    /// leaves a learner field out gets its version's default
    /// ([`LearnerConfig::defaults_for`]: the paper's for version 1, the
    /// recommended learner's for 2), and one that gives an object (a
    /// `crystallise` rule) without every field gets the rest from its
    /// version's. Errors name the offending field.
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
        // Refused before the defaults are filled in: a version this build
        // does not read has none.
        if let Some(v) = version.filter(|v| !(u64::from(OLDEST_CONFIG_VERSION)..=u64::from(CONFIG_VERSION)).contains(v))
        {
            return Err(ConfigError::new("version", version_refusal(v)));
        }
        if let Some(v) = version.filter(|&v| v >= 2)
            && let Some(doc) = tree.as_object_mut()
        {
            let learner = doc.entry("learner").or_insert_with(|| serde_json::json!({}));
            let defaults = LearnerConfig::defaults_for(u32::try_from(v).unwrap_or(u32::MAX));
            if let (Some(given), serde_json::Value::Object(defaults)) =
                (learner.as_object_mut(), serde_json::to_value(defaults).expect("serialises"))
            {
                for (k, v) in defaults {
                    match (given.get_mut(&k), v) {
                        // A partial object (a crystallisation rule): the rest
                        // from this version's.
                        (Some(serde_json::Value::Object(given)), serde_json::Value::Object(default)) => {
                            for (f, d) in default {
                                given.entry(f).or_insert(d);
                            }
                        }
                        (Some(_), _) => {}
                        (None, v) => {
                            given.insert(k, v);
                        }
                    }
                }
            }
        }
        let config: Config = deserialize_at("", tree)?;
        config.validate()?;
        Ok(config)
    }

    /// The configuration as a document [`Config::from_json`] reads back to
    /// the same value: a version-2 document lists every learner field whose
    /// absence would mean the recommended value instead, even at the paper's.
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

    /// The first field set to something version 1 cannot hold (walls, or a
    /// learner field beyond the paper off the paper's value), if any.
    pub fn version_2_field(&self) -> Option<&'static str> {
        let l = &self.learner;
        [
            ("learner.gamma", l.gamma == Gamma::Diameter),
            ("learner.initial_q", l.initial_q != InitialQ::Zero),
            ("learner.crystallise", l.crystallise.is_some()),
            ("world.walls", !self.world.walls.is_empty()),
            ("learner.share", l.share != Share::Off),
            ("learner.stratify", l.stratify.is_some()),
            ("learner.share_across_completion", l.share_across_completion != AcrossCompletion::Always),
            ("learner.eta_q_crystallised", l.eta_q_crystallised != 1.0),
            ("learner.initial_q_position_moves", l.initial_q_position_moves.is_some()),
            ("learner.bottom_up_weight_crystallised", l.bottom_up_weight_crystallised != 1.0),
            ("learner.position_choices", l.position_choices != PositionChoices::All),
        ]
        .into_iter()
        .find_map(|(field, set)| set.then_some(field))
    }

    /// This configuration, upgraded to version 2 if version 1 cannot hold
    /// it (the page's live edits and the CLI's `--setting`: a version-1
    /// experiment that gains walls or a learner field beyond the paper
    /// becomes version 2, instead of invalid). Lossless: every version-1
    /// field means the same in version 2.
    pub fn upgraded_if_needed(self) -> Config {
        let needs = if self.version_2_field().is_some() { 2 } else { 1 };
        Config { version: self.version.max(needs), ..self }
    }

    /// The same experiment with `setting`'s learner fields
    /// ([`Setting::apply`]), upgraded if they need version 2.
    pub fn under(self, setting: Setting) -> Config {
        Config { learner: setting.apply(&self.learner), ..self }.upgraded_if_needed()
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
/// only off the paper's value (`paper_values`) included.
pub fn is_learner_field(name: &str) -> bool {
    let written = serde_json::to_value(LearnerConfig::paper_literal()).expect("learner settings serialise");
    written.get(name).is_some() || paper_values().iter().any(|(field, _)| *field == name)
}

/// The learner fields that serialise only off the paper's value
/// (`skip_serializing_if`), each with the paper's value as a document writes it.
fn paper_values() -> [(&'static str, serde_json::Value); 9] {
    [
        ("initial_q", serde_json::json!("zero")),
        ("crystallise", serde_json::Value::Null),
        ("share", serde_json::json!("off")),
        ("stratify", serde_json::Value::Null),
        ("share_across_completion", serde_json::json!(true)),
        ("eta_q_crystallised", serde_json::json!(1.0)),
        ("initial_q_position_moves", serde_json::Value::Null),
        ("bottom_up_weight_crystallised", serde_json::json!(1.0)),
        ("position_choices", serde_json::json!("all")),
    ]
}

/// Why `version` is not one this build reads, for the `version` field's error.
fn version_refusal(version: u64) -> String {
    let reads = format!("this build reads versions {OLDEST_CONFIG_VERSION} and {CONFIG_VERSION}, got {version}");
    if UNRELEASED_VERSIONS.contains(&version) {
        format!(
            "{reads}: version {version} was a development format, never released; \
             change it to 2 to read the document with the recommended learner's value for any learner field it \
             leaves out"
        )
    } else if version > CONFIG_VERSION.into() {
        format!("{reads} (made by a newer playground)")
    } else {
        reads
    }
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
