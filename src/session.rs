//! One interactive experiment, as the page drives it: the simulation, an
//! optional flat learner beside it on an identical world stream ("compare with
//! flat"), the animat's recent path, and every view as a plain serialisable
//! struct. The browser boundary (`src/wasm.rs`) only converts to and from
//! JavaScript; everything it shows is decided here, natively and under test.

use std::collections::VecDeque;

use serde::Serialize;

use crate::choices::{self, Choice, PRIMITIVES, is_primitive};
use crate::config::{Config, LearnerConfig, LearnerKind, Setting};
use crate::error::{ConfigError, check_int};
use crate::inspect::{self, PolicyCell, Structure, Trace};
use crate::link;
use crate::nested::crystal::{CRYSTALLISED, EventKind};
use crate::optimum;
use crate::rules::RuleSet;
use crate::sim::NestedRef;
use crate::sim::{Learner, Simulation};
use crate::snapshot::Snapshot;
use crate::world::{Light, WorldConfig};

/// Cells of the animat's recent path kept for the world view.
pub const PATH_LEN: usize = 32;
/// Most steps a greedy rollout of a view may take (structure, greedy reward),
/// so that one request cannot stall the page.
pub const MAX_ROLLOUT_STEPS: u64 = 100_000;
/// The flat twin runs at most this many steps per step of the main learner
/// while it catches up.
pub const CATCH_UP_FACTOR: u64 = 4;

/// One line of the live call stack.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StackEntry {
    /// 1 for the outermost invocation.
    pub depth: usize,
    pub choice: Choice,
    /// "Q9".
    pub name: String,
    /// "Find blue panel".
    pub description: String,
    /// Primitive steps the invocation has run (1 for the last primitive).
    pub steps: u32,
}

impl StackEntry {
    fn new(depth: usize, choice: Choice, steps: u32) -> StackEntry {
        StackEntry { depth, choice, name: choices::name(choice), description: choices::description(choice), steps }
    }
}

/// The grid, the animat, its recent path and the live call stack. Counts are
/// f64 so that JavaScript reads them as plain numbers.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorldView {
    pub width: u32,
    pub height: u32,
    pub start: u32,
    pub position: u32,
    pub configuration: usize,
    pub configuration_name: String,
    pub light: Light,
    pub light_index: usize,
    /// `floors[c][cell]` for every configuration.
    pub floors: Vec<Vec<&'static str>>,
    /// Cells that block movement, ascending.
    pub walls: Vec<u32>,
    /// Recent cells, oldest first, ending at `position`.
    pub path: Vec<u32>,
    /// The call stack, outermost first, ending with the last primitive.
    pub stack: Vec<StackEntry>,
    pub steps: f64,
    pub completions: f64,
    pub reward_sum: f64,
    pub phase: usize,
    pub phase_name: String,
}

/// A choice as the page lists it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChoiceInfo {
    pub id: Choice,
    /// "Q9".
    pub name: String,
    /// "Find blue panel".
    pub description: String,
    pub primitive: bool,
    /// "primitive", "light", "floor" or "position" ([`choices::group`]).
    pub group: &'static str,
    /// The feature a skill pursues, "blue floor", "position 4"; none for a primitive.
    pub feature: Option<String>,
    /// The light's or floor's name for a light or floor skill ([`choices::colour`]).
    pub colour: Option<&'static str>,
    /// The cell of a position skill.
    pub cell: Option<u32>,
}

/// One skill's exploration under crystallisation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SkillCrystal {
    pub choice: Choice,
    /// "Q9".
    pub name: String,
    /// The factor on κ, in [0, 1].
    pub scale: f64,
    /// `scale` ≤ [`CrystalView::threshold`].
    pub crystallised: bool,
    /// How often its exploration re-opened.
    pub reopened: f64,
}

/// One entry of the crystallisation log.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrystalEvent {
    /// Primitive steps taken when it happened.
    pub step: f64,
    pub choice: Choice,
    /// "Q9".
    pub name: String,
    pub kind: EventKind,
}

/// Crystallisation (paper §4) as the page shows it: every skill's
/// exploration scale and the newest fades and re-openings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CrystalView {
    /// A skill whose scale is at or below this is crystallised.
    pub threshold: f64,
    /// Every skill, in choice order.
    pub skills: Vec<SkillCrystal>,
    /// The newest events, oldest first.
    pub log: Vec<CrystalEvent>,
}

/// A greedy trace together with its table in the paper's text format.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TraceView {
    #[serde(flatten)]
    pub trace: Trace,
    pub table: String,
}

/// One running experiment, optionally with a flat twin: a flat learner that
/// starts from step 0 on the same world stream and sees every edit of the
/// rules, the learner and the world (placing the animat moves only the main
/// one), catching up with the main learner's step count as it runs.
#[derive(Debug, Clone)]
pub struct Session {
    sim: Simulation,
    flat: Option<Simulation>,
    /// Recent cells of the main animat, oldest first, at most [`PATH_LEN`].
    path: VecDeque<u32>,
}

impl Session {
    /// A fresh run of `config`, without a twin.
    pub fn new(config: &Config) -> Result<Session, ConfigError> {
        Ok(Session::from_parts(Simulation::new(config)?, None))
    }

    /// A fresh run of the experiment a share link (or its hash) describes.
    pub fn from_link(link: &str) -> Result<Session, ConfigError> {
        Session::new(&link::decode(link)?)
    }

    /// A run continued from a snapshot made by [`Session::snapshot`] (its twin too).
    pub fn from_snapshot(json: &str) -> Result<Session, ConfigError> {
        let snap = Snapshot::from_json(json)?;
        Ok(Session::from_parts(snap.simulation, snap.flat))
    }

    fn from_parts(sim: Simulation, flat: Option<Simulation>) -> Session {
        let mut session = Session { sim, flat, path: VecDeque::with_capacity(PATH_LEN) };
        session.restart_path();
        session
    }

    /// The main simulation.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// The flat twin, if on.
    pub fn flat(&self) -> Option<&Simulation> {
        self.flat.as_ref()
    }

    /// The experiment as it now stands (live edits included).
    pub fn config(&self) -> &Config {
        self.sim.config()
    }

    /// The run and its twin as a snapshot.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot::new(self.sim.clone(), self.flat.clone())
    }

    /// The share-link payload (what goes after `#`) of the experiment.
    pub fn link(&self) -> String {
        link::encode(self.sim.config())
    }

    /// Runs `steps` primitive steps; the twin, if on, then runs until it has
    /// caught up with the main step count, at most [`CATCH_UP_FACTOR`]·`steps`.
    pub fn run(&mut self, steps: u64) {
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
            let behind = self.sim.steps().saturating_sub(flat.steps()).min(CATCH_UP_FACTOR.saturating_mul(steps));
            flat.run(behind);
        }
    }

    /// Primitive steps of the main learner.
    pub fn steps(&self) -> u64 {
        self.sim.steps()
    }

    /// Σ r_EXT of the main learner.
    pub fn reward_sum(&self) -> f64 {
        self.sim.stats().reward_sum
    }

    /// Primitive steps of the twin, if on.
    pub fn flat_steps(&self) -> Option<u64> {
        self.flat.as_ref().map(|f| f.steps())
    }

    /// Σ r_EXT of the twin, if on.
    pub fn flat_reward_sum(&self) -> Option<f64> {
        self.flat.as_ref().map(|f| f.stats().reward_sum)
    }

    pub fn seed(&self) -> u64 {
        self.sim.config().seed
    }

    pub fn is_nested(&self) -> bool {
        self.sim.nested().is_some()
    }

    /// The animat's recent cells, oldest first, ending where it is.
    pub fn path(&self) -> Vec<u32> {
        self.path.iter().copied().collect()
    }

    /// Replaces the rules in force in both learners, keeping what was learned.
    pub fn set_rules(&mut self, rules: RuleSet) -> Result<(), ConfigError> {
        self.sim.set_rules(rules.clone())?;
        if let Some(f) = &mut self.flat {
            f.set_rules(rules)?;
        }
        Ok(())
    }

    /// Changes the learner's parameters live; the twin takes the same ones,
    /// flat.
    pub fn set_learner(&mut self, params: LearnerConfig) -> Result<(), ConfigError> {
        self.sim.set_learner_params(params.clone())?;
        if let Some(f) = &mut self.flat {
            f.set_learner_params(LearnerConfig { kind: LearnerKind::Flat, ..params })?;
        }
        Ok(())
    }

    /// Edits both worlds live (same grid size only); the path starts again.
    pub fn set_world(&mut self, world: WorldConfig) -> Result<(), ConfigError> {
        self.sim.set_world(world.clone())?;
        if let Some(f) = &mut self.flat {
            f.set_world(world)?;
        }
        self.restart_path();
        Ok(())
    }

    /// Puts the main animat at `cell` under configuration `configuration` and
    /// the `light_index`-th light; the path starts again there.
    pub fn place(&mut self, cell: u32, configuration: usize, light_index: usize) -> Result<(), ConfigError> {
        self.sim.place(cell, configuration, light_index)?;
        self.restart_path();
        Ok(())
    }

    /// Forgets everything both learners learned ([`Simulation::reset_learner`]).
    pub fn reset_learner(&mut self) {
        self.sim.reset_learner();
        if let Some(f) = &mut self.flat {
            f.reset_learner();
        }
    }

    /// Puts both worlds back as they start; the path starts again.
    pub fn reset_world(&mut self) {
        self.sim.reset_world();
        if let Some(f) = &mut self.flat {
            f.reset_world();
        }
        self.restart_path();
    }

    /// Starts (from step 0, on the same world stream, under the rules in
    /// force) or drops the flat twin.
    pub fn set_compare_flat(&mut self, on: bool) -> Result<(), ConfigError> {
        self.flat = if on { Some(self.flat_twin()?) } else { None };
        Ok(())
    }

    fn flat_twin(&self) -> Result<Simulation, ConfigError> {
        let mut config = self.sim.config().clone();
        config.learner.kind = LearnerKind::Flat;
        let mut flat = Simulation::new(&config)?;
        flat.set_rules(self.sim.rules().clone())?;
        Ok(flat)
    }

    /// The recent path starts again where the animat now is.
    fn restart_path(&mut self) {
        self.path.clear();
        self.path.push_back(self.sim.world().position());
    }

    fn nested(&self) -> Result<NestedRef<'_>, ConfigError> {
        self.sim.nested().ok_or_else(|| ConfigError::new("learner.kind", "this view needs the nested learner"))
    }

    /// The live call stack, outermost first, ending with the last primitive
    /// (the flat learner has only that).
    pub fn stack(&self) -> Vec<StackEntry> {
        let (frames, last) = match (self.sim.nested(), self.sim.learner()) {
            (Some(n), _) => (&n.runtime().stack[..], n.runtime().last_primitive),
            (None, Learner::Flat(f)) => (&[][..], f.last_action),
            (None, _) => unreachable!("a learner is nested or flat"),
        };
        let mut stack: Vec<StackEntry> =
            frames.iter().enumerate().map(|(i, f)| StackEntry::new(i + 1, f.skill, f.steps)).collect();
        stack.extend(last.map(|u| StackEntry::new(frames.len() + 1, u, 1)));
        stack
    }

    /// The grid, the animat, its recent path and the live call stack.
    pub fn world_view(&self) -> WorldView {
        let world = self.sim.world();
        let wc = world.config();
        let phase = self.sim.phase();
        WorldView {
            width: wc.width,
            height: wc.height,
            start: wc.start,
            position: world.position(),
            configuration: world.configuration(),
            configuration_name: wc.configurations[world.configuration()].name.clone(),
            light: world.light(),
            light_index: world.light_index(),
            floors: (0..wc.configurations.len())
                .map(|c| inspect::floors(world, c).into_iter().map(|f| f.name()).collect())
                .collect(),
            walls: {
                let mut walls = wc.walls.clone();
                walls.sort_unstable();
                walls
            },
            path: self.path(),
            stack: self.stack(),
            steps: self.sim.steps() as f64,
            completions: self.sim.completions() as f64,
            reward_sum: self.sim.stats().reward_sum,
            phase,
            phase_name: self.sim.config().phases[phase].name.clone(),
        }
    }

    /// Every choice: id, name ("Q9"), what it does, whether it is primitive.
    pub fn choices(&self) -> Vec<ChoiceInfo> {
        (0..self.sim.stats().invocations.len())
            .map(|u| ChoiceInfo {
                id: u,
                name: choices::name(u),
                description: choices::description(u),
                primitive: is_primitive(u),
                group: choices::group(u),
                feature: (!is_primitive(u)).then(|| choices::feature_label(u)),
                colour: choices::colour(u),
                cell: choices::cell(u),
            })
            .collect()
    }

    /// Figs. 5–6: mean performance per choice and time bucket, row-major
    /// `[choice][bucket]`, NaN where a choice returned nothing in a bucket.
    /// Buckets are [`Session::performance_width`] steps wide.
    pub fn performance(&self) -> Vec<f64> {
        let stats = self.sim.stats();
        let now = stats.steps.saturating_sub(1);
        (0..stats.history.choices())
            .flat_map(|u| stats.history.curve(u, now))
            .map(|p| p.mean.unwrap_or(f64::NAN))
            .collect()
    }

    /// Steps per bucket of [`Session::performance`].
    pub fn performance_width(&self) -> u64 {
        self.sim.stats().history.width()
    }

    /// Invocations per choice so far.
    pub fn invocations(&self) -> &[u64] {
        &self.sim.stats().invocations
    }

    /// Fig. 7: B^u(x) for every choice u in the state seen under light `light`
    /// (0 none, 1 blue, 2 green) on `cell` of configuration `configuration`.
    pub fn bottom_up(
        &self,
        light: u32,
        configuration: usize,
        cell: u32,
    ) -> Result<std::borrow::Cow<'_, [f64]>, ConfigError> {
        let x = inspect::state_at(self.sim.world(), light, configuration, cell)?;
        Ok(self.nested()?.b_row(x))
    }

    /// For each choice, whether the top level may choose it in that state
    /// (Eq. 8's availability: a skill whose feature already holds is not offered).
    pub fn available(&self, light: u32, configuration: usize, cell: u32) -> Result<Vec<bool>, ConfigError> {
        let x = inspect::state_at(self.sim.world(), light, configuration, cell)?;
        let mask = self.nested()?.model().available(x, 0, crate::mask::Mask::EMPTY);
        Ok((0..self.sim.stats().invocations.len()).map(|u| mask.has(u)).collect())
    }

    /// Figs. 8–10: who invokes whom in a greedy rollout of `steps` steps (at
    /// most [`MAX_ROLLOUT_STEPS`]).
    pub fn structure(&self, steps: u64) -> Result<Structure, ConfigError> {
        let n = self.nested()?;
        Ok(inspect::structure(n, self.sim.world(), self.sim.rules(), steps.min(MAX_ROLLOUT_STEPS)))
    }

    /// Tables 1–4: the greedy trace of `top` from `start` under configuration
    /// `configuration` and the `light_index`-th light, with its table.
    pub fn trace(
        &self,
        top: Choice,
        configuration: usize,
        start: u32,
        light_index: usize,
    ) -> Result<TraceView, ConfigError> {
        let n = self.nested()?;
        let world = self.sim.world();
        check_int("start", start as usize, 0, world.layout().cells - 1)?;
        let trace = inspect::trace(n, world, self.sim.rules(), top, configuration, start, light_index)?;
        Ok(TraceView { table: trace.table(), trace })
    }

    /// The default light index for tracing `top` (its task's light).
    pub fn default_trace_light(&self, top: Choice) -> usize {
        inspect::default_light_index(self.sim.world(), top)
    }

    /// Skill `skill`'s greedy choice and value in every cell under light
    /// `light` (0 none, 1 blue, 2 green) and configuration `configuration`.
    pub fn policy(&self, skill: Choice, light: u32, configuration: usize) -> Result<Vec<PolicyCell>, ConfigError> {
        check_int("light", light, 0, Light::ALL.len() as u32 - 1)?;
        inspect::policy(self.nested()?, self.sim.world(), skill, Light::ALL[light as usize], configuration)
    }

    /// Mean r_EXT per step of the greedy policy over `steps` steps (at most
    /// [`MAX_ROLLOUT_STEPS`]), learning frozen.
    pub fn greedy_reward_per_step(&self, steps: u64) -> f64 {
        self.sim.greedy_reward_per_step(steps.min(MAX_ROLLOUT_STEPS))
    }

    /// The best achievable reward per step under the rules in force, if the
    /// world is small enough to solve within the interactive budget.
    pub fn optimum_reward_per_step(&self) -> Option<f64> {
        let budget = optimum::Budget::INTERACTIVE;
        optimum::optimal_reward_per_step_within(&self.sim.config().world, self.sim.rules(), budget).ok()
    }

    /// The free cells reachable from the start, ascending: where the animat
    /// can be placed (every cell when there are no walls).
    pub fn free_cells(&self) -> Vec<u32> {
        self.sim.config().world.reachable()
    }

    /// The named setting the learner's version-2 fields match
    /// ([`LearnerConfig::setting`]), if either.
    pub fn setting(&self) -> Option<Setting> {
        self.sim.config().learner.setting()
    }

    /// γ in this world ([`crate::config::Gamma::in_world`]).
    pub fn gamma(&self) -> f64 {
        let c = self.sim.config();
        c.learner.gamma.in_world(&c.world)
    }

    /// Where `learner.initial_q` starts every Q value for this world and these
    /// rules ([`crate::config::InitialQ::value`]); the tables take it at the
    /// next reset of the learner.
    pub fn initial_q(&self) -> f64 {
        crate::sim::start_values(self.sim.config()).q
    }

    /// Where the position skills' primitive choices start
    /// (`learner.initial_q_position_moves`, `initial_q`'s value when null);
    /// taken at the next reset like [`Session::initial_q`].
    pub fn initial_q_position_moves(&self) -> f64 {
        crate::sim::start_values(self.sim.config()).position_moves
    }

    /// Every skill's exploration scale and the newest crystallisation events;
    /// `None` when crystallisation is off or the learner is flat.
    pub fn crystal(&self) -> Option<CrystalView> {
        let c = self.sim.nested()?.crystal()?;
        let skills = c
            .scale
            .iter()
            .zip(&c.reopened)
            .enumerate()
            .map(|(s, (&scale, &reopened))| SkillCrystal {
                choice: s + PRIMITIVES,
                name: choices::name(s + PRIMITIVES),
                scale,
                crystallised: c.crystallised(s),
                reopened: reopened as f64,
            })
            .collect();
        let log = c
            .log
            .iter()
            .map(|e| {
                let choice = e.skill as usize + PRIMITIVES;
                CrystalEvent { step: e.step as f64, choice, name: choices::name(choice), kind: e.kind }
            })
            .collect();
        Some(CrystalView { threshold: CRYSTALLISED, skills, log })
    }

    /// [`Simulation::checksum`] of the main simulation.
    pub fn checksum(&self) -> u64 {
        self.sim.checksum()
    }
}
