//! The browser boundary: every `#[wasm_bindgen]` item of the project lives
//! here, and nothing else does. The page holds one opaque [`Playground`]
//! handle; configurations cross as JSON text (so errors name the field, as on
//! the CLI), views as plain objects, bulk data as typed arrays.

use std::collections::VecDeque;

use js_sys::{Float64Array, Uint8Array};
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::choices::{self, Choice, is_primitive};
use crate::config::{Config, LearnerConfig, LearnerKind, MAX_SEED};
use crate::error::{ConfigError, check_int, deserialize_at};
use crate::inspect;
use crate::rules::RuleSet;
use crate::sim::Simulation;
use crate::snapshot::Snapshot;
use crate::world::{Light, Sensors, WorldConfig};
use crate::{link, optimum, presets};

/// Cells of the animat's recent path kept for the world view.
const PATH_LEN: usize = 32;

fn js_error(e: ConfigError) -> JsError {
    JsError::new(&e.to_string())
}

fn to_js<T: Serialize + ?Sized>(value: &T) -> JsValue {
    value.serialize(&serde_wasm_bindgen::Serializer::json_compatible()).expect("views serialise to plain objects")
}

fn parse<T: serde::de::DeserializeOwned>(field: &str, json: &str) -> Result<T, JsError> {
    if json.len() > crate::config::MAX_CONFIG_BYTES {
        return Err(JsError::new(&format!("{field}: text too long ({} bytes)", json.len())));
    }
    deserialize_at(field, &mut serde_json::Deserializer::from_str(json)).map_err(js_error)
}

#[derive(Serialize)]
struct StackEntry {
    depth: usize,
    choice: Choice,
    name: String,
    description: String,
    steps: u32,
}

#[derive(Serialize)]
struct WorldView<'a> {
    width: u32,
    height: u32,
    start: u32,
    position: u32,
    configuration: usize,
    configuration_name: &'a str,
    light: Light,
    light_index: usize,
    /// `floors[c][cell]` for every configuration.
    floors: Vec<Vec<&'static str>>,
    /// Recent cells, oldest first, ending at `position`.
    path: Vec<u32>,
    /// The call stack, outermost first, ending with the last primitive.
    stack: Vec<StackEntry>,
    steps: f64,
    completions: f64,
    reward_sum: f64,
    phase: usize,
    phase_name: &'a str,
}

#[derive(Serialize)]
struct ChoiceInfo {
    id: Choice,
    name: String,
    description: String,
    primitive: bool,
}

/// One running experiment, optionally with a flat learner beside it on an
/// identical world stream ("compare with flat").
#[wasm_bindgen]
pub struct Playground {
    sim: Simulation,
    flat: Option<Simulation>,
    path: VecDeque<u32>,
}

impl Playground {
    fn from_sim(sim: Simulation, flat: Option<Simulation>) -> Playground {
        let mut path = VecDeque::with_capacity(PATH_LEN);
        path.push_back(sim.world().position());
        Playground { sim, flat, path }
    }

    /// The recent path starts again where the animat now is.
    fn restart_path(&mut self) {
        self.path.clear();
        self.path.push_back(self.sim.world().position());
    }

    fn flat_twin(&self) -> Result<Simulation, ConfigError> {
        let mut config = self.sim.config().clone();
        config.learner.kind = LearnerKind::Flat;
        let mut flat = Simulation::new(&config)?;
        flat.set_rules(self.sim.rules().clone())?;
        Ok(flat)
    }

    fn nested(&self) -> Result<&crate::nested::Nested, JsError> {
        self.sim.nested().ok_or_else(|| JsError::new("learner.kind: this view needs the nested learner"))
    }

    fn state(&self, light: u32, configuration: usize, cell: u32) -> Result<crate::world::StateId, ConfigError> {
        let world = self.sim.world();
        check_int("light", light, 0, 2)?;
        check_int("configuration", configuration, 0, world.config().configurations.len() - 1)?;
        check_int("cell", cell as usize, 0, world.layout().cells - 1)?;
        let light = Light::ALL[light as usize];
        Ok(world.layout().state_id(Sensors { light, floor: world.floor_at(configuration, cell), position: cell }))
    }
}

#[wasm_bindgen]
impl Playground {
    /// A fresh run of the configuration given as JSON.
    #[wasm_bindgen(constructor)]
    pub fn new(config_json: &str) -> Result<Playground, JsError> {
        let config = Config::from_json(config_json).map_err(js_error)?;
        Ok(Playground::from_sim(Simulation::new(&config).map_err(js_error)?, None))
    }

    /// A fresh run of the experiment a share link (or its hash) describes.
    #[wasm_bindgen(js_name = fromLink)]
    pub fn from_link(link: &str) -> Result<Playground, JsError> {
        let config = link::decode(link).map_err(js_error)?;
        Ok(Playground::from_sim(Simulation::new(&config).map_err(js_error)?, None))
    }

    /// A run continued from a snapshot made by [`Playground::snapshot`].
    #[wasm_bindgen(js_name = fromSnapshot)]
    pub fn from_snapshot(json: &str) -> Result<Playground, JsError> {
        let snap = Snapshot::from_json(json).map_err(js_error)?;
        Ok(Playground::from_sim(snap.simulation, snap.flat))
    }

    /// Configuration, learned tables, statistics and step count, as JSON.
    pub fn snapshot(&self) -> String {
        Snapshot::new(self.sim.clone(), self.flat.clone()).to_json()
    }

    /// The experiment as it now stands (live edits included), as JSON.
    #[wasm_bindgen(js_name = configJson)]
    pub fn config_json(&self) -> String {
        self.sim.config().to_json()
    }

    /// The share-link payload (what goes after `#`) of the experiment.
    pub fn link(&self) -> String {
        link::encode(self.sim.config())
    }

    /// Runs `steps` primitive steps; a flat twin, if on, runs until it has
    /// caught up with the nested learner's step count (at most 4·`steps`).
    pub fn run(&mut self, steps: u32) {
        for _ in 0..steps {
            self.sim.step();
            let p = self.sim.world().position();
            if self.path.back() != Some(&p) {
                if self.path.len() == PATH_LEN {
                    self.path.pop_front();
                }
                self.path.push_back(p);
            }
        }
        if let Some(flat) = &mut self.flat {
            let behind = self.sim.steps().saturating_sub(flat.steps()).min(4 * steps as u64);
            flat.run(behind);
        }
    }

    pub fn steps(&self) -> f64 {
        self.sim.steps() as f64
    }
    #[wasm_bindgen(js_name = rewardSum)]
    pub fn reward_sum(&self) -> f64 {
        self.sim.stats().reward_sum
    }
    #[wasm_bindgen(js_name = flatSteps)]
    pub fn flat_steps(&self) -> Option<f64> {
        self.flat.as_ref().map(|f| f.steps() as f64)
    }
    #[wasm_bindgen(js_name = flatRewardSum)]
    pub fn flat_reward_sum(&self) -> Option<f64> {
        self.flat.as_ref().map(|f| f.stats().reward_sum)
    }
    pub fn seed(&self) -> f64 {
        self.sim.config().seed as f64
    }
    #[wasm_bindgen(js_name = isNested)]
    pub fn is_nested(&self) -> bool {
        self.sim.nested().is_some()
    }

    /// Replaces the rules in force (JSON of a rule set), keeping what was learned.
    #[wasm_bindgen(js_name = setRules)]
    pub fn set_rules(&mut self, rules_json: &str) -> Result<(), JsError> {
        let rules: RuleSet = parse("rules", rules_json)?;
        self.sim.set_rules(rules.clone()).map_err(js_error)?;
        if let Some(f) = &mut self.flat {
            f.set_rules(rules).map_err(js_error)?;
        }
        Ok(())
    }

    /// Changes the learner's parameters live (JSON of the `learner` object).
    #[wasm_bindgen(js_name = setLearner)]
    pub fn set_learner(&mut self, learner_json: &str) -> Result<(), JsError> {
        let params: LearnerConfig = parse("learner", learner_json)?;
        self.sim.set_learner_params(params.clone()).map_err(js_error)?;
        if let Some(f) = &mut self.flat {
            let mut p = params;
            p.kind = LearnerKind::Flat;
            f.set_learner_params(p).map_err(js_error)?;
        }
        Ok(())
    }

    /// Edits the world live (JSON of the `world` object); same grid size only.
    #[wasm_bindgen(js_name = setWorld)]
    pub fn set_world(&mut self, world_json: &str) -> Result<(), JsError> {
        let world: WorldConfig = parse("world", world_json)?;
        self.sim.set_world(world.clone()).map_err(js_error)?;
        if let Some(f) = &mut self.flat {
            f.set_world(world).map_err(js_error)?;
        }
        self.restart_path();
        Ok(())
    }

    /// Puts the animat at `cell` under configuration `configuration` and the
    /// `light_index`-th light of the sequence.
    pub fn place(&mut self, cell: u32, configuration: usize, light_index: usize) -> Result<(), JsError> {
        self.sim.place(cell, configuration, light_index).map_err(js_error)?;
        self.restart_path();
        Ok(())
    }

    #[wasm_bindgen(js_name = resetLearner)]
    pub fn reset_learner(&mut self) {
        self.sim.reset_learner();
        if let Some(f) = &mut self.flat {
            f.reset_learner();
        }
    }

    #[wasm_bindgen(js_name = resetWorld)]
    pub fn reset_world(&mut self) {
        self.sim.reset_world();
        if let Some(f) = &mut self.flat {
            f.reset_world();
        }
        self.restart_path();
    }

    /// Starts (from step 0, on the same world stream) or drops a flat learner
    /// beside the nested one.
    #[wasm_bindgen(js_name = setCompareFlat)]
    pub fn set_compare_flat(&mut self, on: bool) -> Result<(), JsError> {
        self.flat = if on { Some(self.flat_twin().map_err(js_error)?) } else { None };
        Ok(())
    }

    /// The grid, the animat, its recent path and the live call stack.
    #[wasm_bindgen(js_name = worldView)]
    pub fn world_view(&self) -> JsValue {
        let world = self.sim.world();
        let wc = world.config();
        let floors = (0..wc.configurations.len())
            .map(|c| inspect::floors(world, c).into_iter().map(|f| f.name()).collect())
            .collect();
        let mut stack: Vec<StackEntry> = match self.sim.nested() {
            Some(n) => n
                .runtime
                .stack
                .iter()
                .enumerate()
                .map(|(i, f)| StackEntry {
                    depth: i + 1,
                    choice: f.skill,
                    name: choices::name(f.skill),
                    description: choices::description(f.skill),
                    steps: f.steps,
                })
                .collect(),
            None => Vec::new(),
        };
        let last = match self.sim.learner() {
            crate::sim::Learner::Nested(n) => n.runtime.last_primitive,
            crate::sim::Learner::Flat(f) => f.last_action,
        };
        if let Some(u) = last {
            stack.push(StackEntry {
                depth: stack.len() + 1,
                choice: u,
                name: choices::name(u),
                description: choices::description(u),
                steps: 1,
            });
        }
        let phase = self.sim.phase();
        to_js(&WorldView {
            width: wc.width,
            height: wc.height,
            start: wc.start,
            position: world.position(),
            configuration: world.configuration(),
            configuration_name: &wc.configurations[world.configuration()].name,
            light: world.light(),
            light_index: world.light_index(),
            floors,
            path: self.path.iter().copied().collect(),
            stack,
            steps: self.sim.steps() as f64,
            completions: self.sim.completions() as f64,
            reward_sum: self.sim.stats().reward_sum,
            phase,
            phase_name: &self.sim.config().phases[phase].name,
        })
    }

    /// Every choice: id, name ("Q9"), what it does, whether it is primitive.
    pub fn choices(&self) -> JsValue {
        let n = self.sim.stats().invocations.len();
        let list: Vec<ChoiceInfo> = (0..n)
            .map(|u| ChoiceInfo {
                id: u,
                name: choices::name(u),
                description: choices::description(u),
                primitive: is_primitive(u),
            })
            .collect();
        to_js(&list)
    }

    /// Figs. 5–6: mean performance per choice and time bucket, row-major
    /// `[choice][bucket]`, NaN where a choice returned nothing in a bucket.
    /// Buckets are [`Playground::performance_width`] steps wide.
    pub fn performance(&self) -> Float64Array {
        let stats = self.sim.stats();
        let now = stats.steps.saturating_sub(1);
        let mut out = Vec::new();
        for u in 0..stats.history.choices() {
            out.extend(stats.history.curve(u, now).iter().map(|p| p.mean.unwrap_or(f64::NAN)));
        }
        Float64Array::from(&out[..])
    }

    /// Steps per bucket of [`Playground::performance`].
    #[wasm_bindgen(js_name = performanceWidth)]
    pub fn performance_width(&self) -> f64 {
        self.sim.stats().history.width() as f64
    }

    /// Invocations per choice so far.
    pub fn invocations(&self) -> Float64Array {
        let v: Vec<f64> = self.sim.stats().invocations.iter().map(|&n| n as f64).collect();
        Float64Array::from(&v[..])
    }

    /// Fig. 7: B^u(x) for every choice u in the state seen under light
    /// `light` (0 none, 1 blue, 2 green) on `cell` of configuration `configuration`.
    #[wasm_bindgen(js_name = bottomUp)]
    pub fn bottom_up(&self, light: u32, configuration: usize, cell: u32) -> Result<Float64Array, JsError> {
        let x = self.state(light, configuration, cell).map_err(js_error)?;
        Ok(Float64Array::from(self.nested()?.b_row(x)))
    }

    /// 1 for each choice the top level may choose in that state (Eq. 8's
    /// availability: a skill whose feature already holds is not offered).
    pub fn available(&self, light: u32, configuration: usize, cell: u32) -> Result<Uint8Array, JsError> {
        let x = self.state(light, configuration, cell).map_err(js_error)?;
        let mask = self.nested()?.model.available(x, 0, 0);
        let v: Vec<u8> = (0..self.sim.stats().invocations.len()).map(|u| (mask >> u & 1) as u8).collect();
        Ok(Uint8Array::from(&v[..]))
    }

    /// Figs. 8–10: who invokes whom in a greedy rollout of `steps` steps.
    pub fn structure(&self, steps: u32) -> Result<JsValue, JsError> {
        let n = self.nested()?;
        let s = inspect::structure(n, self.sim.world(), self.sim.rules(), steps.min(100_000) as u64);
        Ok(to_js(&s))
    }

    /// Tables 1–4: the greedy trace of `top` from `start` under configuration
    /// `configuration` and the `light_index`-th light; includes `table`, the
    /// paper's text format.
    pub fn trace(&self, top: Choice, configuration: usize, start: u32, light_index: usize) -> Result<JsValue, JsError> {
        let n = self.nested()?;
        let world = self.sim.world();
        check_int("start", start as usize, 0, world.layout().cells - 1).map_err(js_error)?;
        let t = inspect::trace(n, world, self.sim.rules(), top, configuration, start, light_index).map_err(js_error)?;
        #[derive(Serialize)]
        struct TraceView<'a> {
            #[serde(flatten)]
            trace: &'a inspect::Trace,
            table: String,
        }
        Ok(to_js(&TraceView { table: t.table(), trace: &t }))
    }

    /// The default light index for tracing `top` (its task's light).
    #[wasm_bindgen(js_name = defaultTraceLight)]
    pub fn default_trace_light(&self, top: Choice) -> usize {
        inspect::default_light_index(self.sim.world(), top)
    }

    /// Skill `skill`'s greedy choice and value in every cell under light
    /// `light` (0 none, 1 blue, 2 green) and configuration `configuration`.
    pub fn policy(&self, skill: Choice, light: u32, configuration: usize) -> Result<JsValue, JsError> {
        check_int("light", light, 0, 2).map_err(js_error)?;
        let p = inspect::policy(self.nested()?, self.sim.world(), skill, Light::ALL[light as usize], configuration)
            .map_err(js_error)?;
        Ok(to_js(&p))
    }

    /// Mean r_EXT per step of the greedy policy over `steps` steps, learning frozen.
    #[wasm_bindgen(js_name = greedyRewardPerStep)]
    pub fn greedy_reward_per_step(&self, steps: u32) -> f64 {
        self.sim.greedy_reward_per_step(steps.min(100_000) as u64)
    }

    /// The best achievable reward per step under the rules in force, if the
    /// world is small enough to solve.
    #[wasm_bindgen(js_name = optimumRewardPerStep)]
    pub fn optimum_reward_per_step(&self) -> Option<f64> {
        let budget = optimum::Budget::INTERACTIVE;
        optimum::optimal_reward_per_step_within(&self.sim.config().world, self.sim.rules(), budget).ok()
    }

    /// [`Simulation::checksum`] as 16 hex digits (the native build gives the same).
    pub fn checksum(&self) -> String {
        format!("{:016x}", self.sim.checksum())
    }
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
