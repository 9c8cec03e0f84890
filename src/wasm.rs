//! The browser boundary: every `#[wasm_bindgen]` item of the project lives
//! here, and nothing else does. The page holds one opaque [`Playground`]
//! handle over a [`Session`], which decides everything; this module only
//! converts: configurations cross as JSON text (so errors name the field, as
//! on the CLI), views as plain objects, bulk data as typed arrays. A panic
//! hook installed at start-up puts a panic's message in the console and keeps
//! it for the page ([`last_panic`]).

use std::cell::RefCell;

use js_sys::{Float64Array, Uint8Array, Uint32Array};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::choices::Choice;
use crate::config::{Config, LearnerConfig, MAX_SEED, Setting, SettingFields};
use crate::error::{ConfigError, from_json_at};
use crate::rules::RuleSet;
use crate::session::Session;
use crate::world::WorldConfig;
use crate::{link, presets, shapes, sweep};

thread_local! {
    /// The message of the panic that stopped the engine, if one did.
    static LAST_PANIC: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Runs when the module is instantiated: a panic's message ("panicked at
/// file:line:col:\nmessage") goes to the console and is kept for
/// [`last_panic`]; the page sees only a trap ("unreachable") otherwise.
#[wasm_bindgen(start)]
fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let message = info.to_string();
        web_sys::console::error_1(&JsValue::from_str(&format!("nestedq engine {message}")));
        LAST_PANIC.with(|last| {
            if let Ok(mut last) = last.try_borrow_mut() {
                *last = Some(message);
            }
        });
    }));
}

/// The message of the panic that stopped the engine (`undefined`: none).
/// After a panic the instance is unusable (the handle that panicked stays
/// borrowed), so the page stops and offers a reload.
#[wasm_bindgen(js_name = lastPanic)]
pub fn last_panic() -> Option<String> {
    LAST_PANIC.with(|last| last.borrow().clone())
}

fn js_error(e: ConfigError) -> JsError {
    JsError::new(&e.to_string())
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> JsValue {
    value.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).expect("views serialise to plain objects")
}

fn parse<T: serde::de::DeserializeOwned>(field: &str, json: &str) -> Result<T, JsError> {
    from_json_at(field, json, crate::config::MAX_CONFIG_BYTES).map_err(js_error)
}

/// One running experiment ([`Session`]), optionally with a flat learner
/// beside it on an identical world stream ("compare with flat").
#[wasm_bindgen]
pub struct Playground(Session);

#[wasm_bindgen]
impl Playground {
    /// A fresh run of the configuration given as JSON.
    #[wasm_bindgen(constructor)]
    pub fn new(config_json: &str) -> Result<Playground, JsError> {
        let config = Config::from_json(config_json).map_err(js_error)?;
        Ok(Playground(Session::new(&config).map_err(js_error)?))
    }

    /// A fresh run of the experiment a share link (or its hash) describes.
    #[wasm_bindgen(js_name = fromLink)]
    pub fn from_link(link: &str) -> Result<Playground, JsError> {
        Ok(Playground(Session::from_link(link).map_err(js_error)?))
    }

    /// A run continued from a snapshot made by [`Playground::snapshot`].
    #[wasm_bindgen(js_name = fromSnapshot)]
    pub fn from_snapshot(json: &str) -> Result<Playground, JsError> {
        Ok(Playground(Session::from_snapshot(json).map_err(js_error)?))
    }

    /// Configuration, learned tables, statistics and step count, as JSON.
    pub fn snapshot(&self) -> String {
        self.0.snapshot().to_json()
    }

    /// The experiment as it now stands (live edits included), as JSON.
    #[wasm_bindgen(js_name = configJson)]
    pub fn config_json(&self) -> String {
        self.0.config().to_json()
    }

    /// The share-link payload (what goes after `#`) of the experiment.
    pub fn link(&self) -> String {
        self.0.link()
    }

    /// Runs `steps` primitive steps; a flat twin, if on, runs until it has
    /// caught up with the nested learner's step count (at most 4·`steps`).
    pub fn run(&mut self, steps: u32) {
        self.0.run(steps.into());
    }

    pub fn steps(&self) -> f64 {
        self.0.steps() as f64
    }
    #[wasm_bindgen(js_name = rewardSum)]
    pub fn reward_sum(&self) -> f64 {
        self.0.reward_sum()
    }
    #[wasm_bindgen(js_name = flatSteps)]
    pub fn flat_steps(&self) -> Option<f64> {
        self.0.flat_steps().map(|n| n as f64)
    }
    #[wasm_bindgen(js_name = flatRewardSum)]
    pub fn flat_reward_sum(&self) -> Option<f64> {
        self.0.flat_reward_sum()
    }
    pub fn seed(&self) -> f64 {
        self.0.seed() as f64
    }
    #[wasm_bindgen(js_name = isNested)]
    pub fn is_nested(&self) -> bool {
        self.0.is_nested()
    }

    /// Replaces the rules in force (JSON of a rule set), keeping what was learned.
    #[wasm_bindgen(js_name = setRules)]
    pub fn set_rules(&mut self, rules_json: &str) -> Result<(), JsError> {
        let rules: RuleSet = parse("rules", rules_json)?;
        self.0.set_rules(rules).map_err(js_error)
    }

    /// Changes the learner's parameters live (JSON of the `learner` object).
    #[wasm_bindgen(js_name = setLearner)]
    pub fn set_learner(&mut self, learner_json: &str) -> Result<(), JsError> {
        let params: LearnerConfig = parse("learner", learner_json)?;
        self.0.set_learner(params).map_err(js_error)
    }

    /// Edits the world live (JSON of the `world` object); same grid size only.
    #[wasm_bindgen(js_name = setWorld)]
    pub fn set_world(&mut self, world_json: &str) -> Result<(), JsError> {
        let world: WorldConfig = parse("world", world_json)?;
        self.0.set_world(world).map_err(js_error)
    }

    /// Puts the animat at `cell` under configuration `configuration` and the
    /// `light_index`-th light of the sequence.
    pub fn place(&mut self, cell: u32, configuration: usize, light_index: usize) -> Result<(), JsError> {
        self.0.place(cell, configuration, light_index).map_err(js_error)
    }

    #[wasm_bindgen(js_name = resetLearner)]
    pub fn reset_learner(&mut self) {
        self.0.reset_learner();
    }

    #[wasm_bindgen(js_name = resetWorld)]
    pub fn reset_world(&mut self) {
        self.0.reset_world();
    }

    /// Starts (from step 0, on the same world stream) or drops a flat learner
    /// beside the nested one.
    #[wasm_bindgen(js_name = setCompareFlat)]
    pub fn set_compare_flat(&mut self, on: bool) -> Result<(), JsError> {
        self.0.set_compare_flat(on).map_err(js_error)
    }

    /// The grid, the animat, its recent path and the live call stack.
    #[wasm_bindgen(js_name = worldView)]
    pub fn world_view(&self) -> JsValue {
        to_js(&self.0.world_view())
    }

    /// Every choice: id, name ("Q9"), what it does, whether it is primitive.
    pub fn choices(&self) -> JsValue {
        to_js(&self.0.choices())
    }

    /// Figs. 5–6: mean performance per choice and time bucket, row-major
    /// `[choice][bucket]`, NaN where a choice returned nothing in a bucket.
    /// Buckets are [`Playground::performance_width`] steps wide.
    pub fn performance(&self) -> Float64Array {
        Float64Array::from(&self.0.performance()[..])
    }

    /// Steps per bucket of [`Playground::performance`].
    #[wasm_bindgen(js_name = performanceWidth)]
    pub fn performance_width(&self) -> f64 {
        self.0.performance_width() as f64
    }

    /// Invocations per choice so far.
    pub fn invocations(&self) -> Float64Array {
        let counts: Vec<f64> = self.0.invocations().iter().map(|&n| n as f64).collect();
        Float64Array::from(&counts[..])
    }

    /// Fig. 7: B^u(x) for every choice u in the state seen under light
    /// `light` (0 none, 1 blue, 2 green) on `cell` of configuration `configuration`.
    #[wasm_bindgen(js_name = bottomUp)]
    pub fn bottom_up(&self, light: u32, configuration: usize, cell: u32) -> Result<Float64Array, JsError> {
        Ok(Float64Array::from(&*self.0.bottom_up(light, configuration, cell).map_err(js_error)?))
    }

    /// 1 for each choice the top level may choose in that state (Eq. 8's
    /// availability: a skill whose feature already holds is not offered).
    pub fn available(&self, light: u32, configuration: usize, cell: u32) -> Result<Uint8Array, JsError> {
        let mask: Vec<u8> =
            self.0.available(light, configuration, cell).map_err(js_error)?.into_iter().map(u8::from).collect();
        Ok(Uint8Array::from(&mask[..]))
    }

    /// Figs. 8–10: who invokes whom in a greedy rollout of `steps` steps.
    pub fn structure(&self, steps: u32) -> Result<JsValue, JsError> {
        Ok(to_js(&self.0.structure(steps.into()).map_err(js_error)?))
    }

    /// Tables 1–4: the greedy trace of `top` from `start` under configuration
    /// `configuration` and the `light_index`-th light; includes `table`, the
    /// paper's text format.
    pub fn trace(&self, top: Choice, configuration: usize, start: u32, light_index: usize) -> Result<JsValue, JsError> {
        Ok(to_js(&self.0.trace(top, configuration, start, light_index).map_err(js_error)?))
    }

    /// The default light index for tracing `top` (its task's light).
    #[wasm_bindgen(js_name = defaultTraceLight)]
    pub fn default_trace_light(&self, top: Choice) -> usize {
        self.0.default_trace_light(top)
    }

    /// Skill `skill`'s greedy choice and value in every cell under light
    /// `light` (0 none, 1 blue, 2 green) and configuration `configuration`.
    pub fn policy(&self, skill: Choice, light: u32, configuration: usize) -> Result<JsValue, JsError> {
        Ok(to_js(&self.0.policy(skill, light, configuration).map_err(js_error)?))
    }

    /// Mean r_EXT per step of the greedy policy over `steps` steps, learning frozen.
    #[wasm_bindgen(js_name = greedyRewardPerStep)]
    pub fn greedy_reward_per_step(&self, steps: u32) -> f64 {
        self.0.greedy_reward_per_step(steps.into())
    }

    /// The best achievable reward per step under the rules in force, if the
    /// world is small enough to solve.
    #[wasm_bindgen(js_name = optimumRewardPerStep)]
    pub fn optimum_reward_per_step(&self) -> Option<f64> {
        self.0.optimum_reward_per_step()
    }

    /// The free cells reachable from the start, ascending: where the animat
    /// can be placed (every cell when there are no walls).
    #[wasm_bindgen(js_name = freeCells)]
    pub fn free_cells(&self) -> Uint32Array {
        Uint32Array::from(&self.0.free_cells()[..])
    }

    /// The named setting the learner's version-2 fields match
    /// ("paper-literal", "recommended"), or `undefined` when neither.
    pub fn setting(&self) -> Option<String> {
        self.0.setting().map(|s| s.name().to_string())
    }

    /// γ in this world: `learner.gamma`, or what `"diameter"` makes of it here.
    pub fn gamma(&self) -> f64 {
        self.0.gamma()
    }

    /// Where `learner.initial_q` starts every Q value for this world and these
    /// rules (taken by the tables at the next reset of the learner).
    #[wasm_bindgen(js_name = initialQ)]
    pub fn initial_q(&self) -> f64 {
        self.0.initial_q()
    }

    /// Where `learner.initial_q_position_moves` starts the position skills'
    /// primitive choices (`initialQ()` when it is null), likewise.
    #[wasm_bindgen(js_name = initialQPositionMoves)]
    pub fn initial_q_position_moves(&self) -> f64 {
        self.0.initial_q_position_moves()
    }

    /// Every skill's exploration scale and the newest crystallisation events
    /// (`{ threshold, skills, log }`), or `null` when crystallisation is off
    /// or the learner is flat.
    pub fn crystal(&self) -> JsValue {
        to_js(&self.0.crystal())
    }

    /// [`Session::checksum`] as 16 hex digits (the native build gives the same).
    pub fn checksum(&self) -> String {
        format!("{:016x}", self.0.checksum())
    }
}

/// What only the browser tests use; `make site` does not build it.
#[cfg(feature = "test-hooks")]
#[wasm_bindgen]
impl Playground {
    /// Panics with `message` while the handle is borrowed, as a bug inside
    /// [`Playground::run`] would.
    #[wasm_bindgen(js_name = forcePanic)]
    pub fn force_panic(&mut self, message: &str) {
        panic!("{message}");
    }
}

/// One seed of the page's Seeds panel ([`sweep::SeedRun`]), run in a Web
/// Worker with its own instance of this module: the experiment a share link
/// describes with its seed replaced, every phase at its length.
#[wasm_bindgen]
pub struct SeedRun(sweep::SeedRun);

#[wasm_bindgen]
impl SeedRun {
    /// The `index`-th of the `of` seeds s, s+1, …, s+of−1 of the experiment
    /// `link` describes (s its seed): the run, and the line, that `nestedq
    /// sweep --link <link> --first-seed s --seeds <of>` makes for that seed.
    #[wasm_bindgen(constructor)]
    pub fn new(link: &str, index: u32, of: u32) -> Result<SeedRun, JsError> {
        let base = link::decode(link).map_err(js_error)?;
        let seeds = sweep::seed_range(base.seed, of.into(), u64::MAX, ("seed", "seeds")).map_err(js_error)?;
        let spec = sweep::grid(&[], seeds)
            .into_iter()
            .nth(index as usize)
            .ok_or_else(|| js_error(ConfigError::new("index", format!("must be below {of}, got {index}"))))?;
        Ok(SeedRun(sweep::SeedRun::new(&base, spec, of as usize).map_err(js_error)?))
    }

    pub fn seed(&self) -> f64 {
        self.0.seed() as f64
    }
    pub fn steps(&self) -> f64 {
        self.0.steps() as f64
    }
    /// Steps of the whole run (every phase).
    pub fn total(&self) -> f64 {
        self.0.total() as f64
    }

    /// Runs at most `steps` more steps; true once the run is complete.
    pub fn advance(&mut self, steps: u32) -> bool {
        self.0.advance(steps.into())
    }

    /// The finished run's row (`{ seed, line, shapes, reward, greedy,
    /// performance }`, `line` the sweep's JSON line as text), or `null`
    /// before the end.
    pub fn row(&self) -> JsValue {
        to_js(&self.0.row())
    }
}

/// What only the browser tests use; `make site` does not build it.
#[cfg(feature = "test-hooks")]
#[wasm_bindgen]
impl SeedRun {
    /// Panics with `message`, as a bug inside [`SeedRun::advance`] would.
    #[wasm_bindgen(js_name = forcePanic)]
    pub fn force_panic(&mut self, message: &str) {
        panic!("{message}");
    }
}

/// The seeds the Seeds panel runs for the experiment `link` describes, `count`
/// of them from its seed ([`sweep::page_seeds`]): refused naming `seeds`
/// outside [1, 64], `seed` past 2^53 − 1, `phases` when too long to run.
#[wasm_bindgen(js_name = pageSeeds)]
pub fn page_seeds(link: &str, count: f64) -> Result<Vec<f64>, JsError> {
    let config = link::decode(link).map_err(js_error)?;
    let max = sweep::MAX_PAGE_SEEDS;
    if count.fract() != 0.0 || !(1.0..=max as f64).contains(&count) {
        return Err(js_error(ConfigError::new("seeds", format!("must be an integer in [1, {max}], got {count}"))));
    }
    Ok(sweep::page_seeds(&config, count as u64).map_err(js_error)?.map(|s| s as f64).collect())
}

/// The trace-shape table over seeds ([`shapes::count`]) of the rows'
/// shapes, given as JSON (an array of each row's `shapes`):
/// `[[trace, [{ sequence, reached, paper?, seeds }]]]`.
#[wasm_bindgen(js_name = shapeTable)]
pub fn shape_table(shapes_json: &str) -> Result<JsValue, JsError> {
    let runs: Vec<Vec<shapes::TraceShape>> = parse("shapes", shapes_json)?;
    Ok(to_js(&shapes::count(runs.iter().map(Vec::as_slice))))
}

/// Every preset's name, in the paper's order.
#[wasm_bindgen(js_name = presetNames)]
pub fn preset_names() -> Vec<String> {
    presets::PRESETS.iter().map(|s| s.to_string()).collect()
}

/// A preset's configuration as JSON.
#[wasm_bindgen(js_name = presetJson)]
pub fn preset_json(name: &str) -> Result<String, JsError> {
    Ok(presets::preset(name).map_err(js_error)?.to_json())
}

/// The named learner settings, `[{ name, about, initial_q, crystallise,
/// share, share_across_completion, eta_q_crystallised,
/// initial_q_position_moves, bottom_up_weight_crystallised }]`: each row of
/// [`Setting::ALL`] (the paper's algorithm, "paper-literal"; the defaults for
/// larger worlds, "recommended") with what it is and the fields beyond the
/// paper it sets.
#[wasm_bindgen(js_name = learnerSettings)]
pub fn learner_settings() -> JsValue {
    #[derive(Serialize)]
    struct Named {
        name: &'static str,
        about: &'static str,
        #[serde(flatten)]
        fields: SettingFields,
    }
    let all: Vec<Named> =
        Setting::ALL.iter().map(|&s| Named { name: s.name(), about: s.about(), fields: s.fields() }).collect();
    to_js(&all)
}

/// The configuration a share link describes, as JSON (validated).
#[wasm_bindgen(js_name = decodeLink)]
pub fn decode_link(link: &str) -> Result<String, JsError> {
    Ok(link::decode(link).map_err(js_error)?.to_json())
}

/// The share-link payload of a configuration given as JSON (validated).
#[wasm_bindgen(js_name = encodeLink)]
pub fn encode_link(config_json: &str) -> Result<String, JsError> {
    Ok(link::encode(&Config::from_json(config_json).map_err(js_error)?))
}

/// The engine tag of a share link (`0.1.0+1a2b3c4`), or `undefined` for a link
/// made before links carried one; the tag is outside the configuration.
#[wasm_bindgen(js_name = linkEngine)]
pub fn link_engine(link: &str) -> Result<Option<String>, JsError> {
    link::engine(link).map_err(js_error)
}

/// This engine's version: `{ crate, commit, tag }` ([`crate::version`]).
#[wasm_bindgen(js_name = engineVersion)]
pub fn engine_version() -> JsValue {
    #[derive(Serialize)]
    struct Version {
        #[serde(rename = "crate")]
        krate: &'static str,
        commit: &'static str,
        tag: &'static str,
    }
    to_js(&Version { krate: crate::version::CRATE, commit: crate::version::COMMIT, tag: crate::version::TAG })
}

/// Checks a configuration (JSON) without running it; the error names the field.
#[wasm_bindgen(js_name = validateConfig)]
pub fn validate_config(config_json: &str) -> Result<(), JsError> {
    Config::from_json(config_json).map(|_| ()).map_err(js_error)
}

/// A fresh seed from the browser's entropy, for the "new seed" button only;
/// the run itself uses its seeded PRNG.
#[wasm_bindgen(js_name = freshSeed)]
pub fn fresh_seed() -> Result<f64, JsError> {
    let mut bytes = [0u8; 8];
    getrandom::fill(&mut bytes).map_err(|e| JsError::new(&format!("no entropy source: {e}")))?;
    Ok((u64::from_le_bytes(bytes) & MAX_SEED) as f64)
}

/// Every limit the engine enforces, for the editors' input bounds.
#[wasm_bindgen]
pub fn limits() -> JsValue {
    #[derive(Serialize)]
    struct Limits {
        max_side: u32,
        max_lights: usize,
        max_configurations: usize,
        max_rules: usize,
        max_reward: f64,
        max_phases: usize,
        max_skill_steps: u32,
        max_depth: u32,
        max_seed: f64,
        max_link_chars: usize,
    }
    to_js(&Limits {
        max_side: crate::world::MAX_SIDE,
        max_lights: crate::world::MAX_LIGHTS,
        max_configurations: crate::world::MAX_CONFIGURATIONS,
        max_rules: crate::rules::MAX_RULES,
        max_reward: crate::rules::MAX_REWARD,
        max_phases: crate::config::MAX_PHASES,
        max_skill_steps: crate::config::MAX_SKILL_STEPS,
        max_depth: crate::config::MAX_DEPTH,
        max_seed: MAX_SEED as f64,
        max_link_chars: link::MAX_LINK_CHARS,
    })
}
