//! A whole experiment in motion: world, current rules (by phase), learner.
//! This is the API the CLI, the report and the browser drive.

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use crate::config::{Config, LearnerConfig, LearnerKind};
use crate::error::ConfigError;
use crate::flat::Flat;
use crate::nested::crystal::Crystal;
use crate::nested::{Model, Nested, Runtime, StartValues};
use crate::rules::RuleSet;
use crate::stats::Stats;
use crate::world::{Transition, World, WorldConfig};

/// The learner behind a simulation: the nested learner stores its Q
/// values as f64 in worlds of up to 64 cells and as f32 above
/// ([`crate::nested::narrow`]).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum Learner {
    Nested(Box<Nested>),
    #[serde(rename = "NestedF32")]
    Narrow(Box<Nested<f32>>),
    Flat(Box<Flat>),
}

impl Learner {
    /// Changes the parameters live ([`Nested::set_params`]); `params` as a
    /// learner holds them ([`LearnerConfig::for_world`]).
    fn set_params(&mut self, params: &LearnerConfig) {
        match self {
            Learner::Nested(n) => n.set_params(params),
            Learner::Narrow(n) => n.set_params(params),
            Learner::Flat(f) => f.params = params.clone(),
        }
    }

    /// The parameters it was built with ([`LearnerConfig::for_world`]).
    fn params(&self) -> &LearnerConfig {
        match self {
            Learner::Nested(n) => &n.model.params,
            Learner::Narrow(n) => &n.model.params,
            Learner::Flat(f) => &f.params,
        }
    }

    pub fn stats(&self) -> &Stats {
        match self {
            Learner::Nested(n) => &n.stats,
            Learner::Narrow(n) => &n.stats,
            Learner::Flat(f) => &f.stats,
        }
    }
    pub fn as_nested(&self) -> Option<NestedRef<'_>> {
        match self {
            Learner::Nested(n) => Some(NestedRef::Wide(n)),
            Learner::Narrow(n) => Some(NestedRef::Narrow(n)),
            Learner::Flat(_) => None,
        }
    }
}

/// The nested learner of a simulation, whichever way it stores its values.
/// [`with_nested!`](crate::with_nested) runs code generic over the two.
#[derive(Debug, Clone, Copy)]
pub enum NestedRef<'a> {
    Wide(&'a Nested),
    Narrow(&'a Nested<f32>),
}

/// Evaluates `$body` with `$n` bound to the `&Nested<V>` behind a
/// [`NestedRef`], for either `V`.
#[macro_export]
macro_rules! with_nested {
    ($r:expr, |$n:ident| $body:expr) => {
        match $r {
            $crate::sim::NestedRef::Wide($n) => $body,
            $crate::sim::NestedRef::Narrow($n) => $body,
        }
    };
}

impl<'a> NestedRef<'a> {
    pub fn model(self) -> &'a Model {
        with_nested!(self, |n| &n.model)
    }
    pub fn runtime(self) -> &'a Runtime {
        with_nested!(self, |n| &n.runtime)
    }
    /// Per-skill exploration scales, when crystallisation is on.
    pub fn crystal(self) -> Option<&'a Crystal> {
        with_nested!(self, |n| n.tables.crystal.as_ref())
    }
    /// B^u(x) for every choice u ([`Nested::b_row`]).
    pub fn b_row(self, x: crate::world::StateId) -> std::borrow::Cow<'a, [f64]> {
        with_nested!(self, |n| n.b_row(x))
    }
}

/// Independent streams from one seed (SplitMix64 finaliser), so the world's
/// draws do not depend on how many draws the learner made.
pub fn derive_seed(seed: u64, stream: u64) -> u64 {
    let mut z = seed ^ stream.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

const WORLD_STREAM: u64 = 1;
const LEARNER_STREAM: u64 = 2;
const GREEDY_STREAM: u64 = 3;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Simulation {
    config: Config,
    world: World,
    learner: Learner,
    /// The phase in force and the step it began at.
    phase: usize,
    phase_start: u64,
    rules: RuleSet,
    completions: u64,
}

impl Simulation {
    pub fn new(config: &Config) -> Result<Simulation, ConfigError> {
        config.validate()?;
        let world = new_world(config)?;
        let learner = new_learner(&world, config);
        Ok(Simulation {
            rules: config.phases[0].rules.clone(),
            config: config.clone(),
            world,
            learner,
            phase: 0,
            phase_start: 0,
            completions: 0,
        })
    }

    pub fn config(&self) -> &Config {
        &self.config
    }
    pub fn world(&self) -> &World {
        &self.world
    }
    pub fn learner(&self) -> &Learner {
        &self.learner
    }
    /// The nested learner, whichever way it stores its values.
    pub fn nested(&self) -> Option<NestedRef<'_>> {
        self.learner.as_nested()
    }
    /// The nested learner with f64 tables (worlds of up to 64 cells).
    pub fn wide(&self) -> Option<&Nested> {
        match &self.learner {
            Learner::Nested(n) => Some(n),
            _ => None,
        }
    }
    /// The nested learner with f32 tables (worlds above 64 cells).
    pub fn narrow(&self) -> Option<&Nested<f32>> {
        match &self.learner {
            Learner::Narrow(n) => Some(n),
            _ => None,
        }
    }
    pub fn stats(&self) -> &Stats {
        self.learner.stats()
    }
    /// Primitive steps taken.
    pub fn steps(&self) -> u64 {
        self.stats().steps
    }
    pub fn completions(&self) -> u64 {
        self.completions
    }
    pub fn rules(&self) -> &RuleSet {
        &self.rules
    }
    /// Index of the phase in force.
    pub fn phase(&self) -> usize {
        self.phase
    }

    /// One primitive step; moves to the next phase when this one is used up
    /// (the last phase goes on for ever).
    pub fn step(&mut self) -> Transition {
        while self.phase + 1 < self.config.phases.len()
            && self.steps() - self.phase_start >= self.config.phases[self.phase].steps
        {
            self.phase_start += self.config.phases[self.phase].steps;
            self.phase += 1;
            self.rules = self.config.phases[self.phase].rules.clone();
        }
        let tr = match &mut self.learner {
            Learner::Nested(n) => n.step(&mut self.world, &self.rules),
            Learner::Narrow(n) => n.step(&mut self.world, &self.rules),
            Learner::Flat(f) => f.step(&mut self.world, &self.rules),
        };
        self.completions += tr.completed as u64;
        tr
    }

    pub fn run(&mut self, steps: u64) {
        for _ in 0..steps {
            self.step();
        }
    }

    /// Replaces the rules in force, keeping everything learned (docs/DESIGN.md §2).
    pub fn set_rules(&mut self, rules: RuleSet) -> Result<(), ConfigError> {
        rules.validate("rules", self.world.layout().cells)?;
        self.config.phases[self.phase].rules = rules.clone();
        self.rules = rules;
        Ok(())
    }

    /// Changes learner parameters live. Switching between nested and flat
    /// needs a new simulation, so it is refused here. A version-2 field
    /// (`initial_q` other than zero, `crystallise` on) makes a version-1
    /// experiment version 2, as walls do in [`Simulation::set_world`]
    /// (lossless: every other field keeps its meaning).
    pub fn set_learner_params(&mut self, params: LearnerConfig) -> Result<(), ConfigError> {
        params.validate()?;
        if params.kind != self.config.learner.kind {
            return Err(ConfigError::new("learner.kind", "cannot change while running; start a new run"));
        }
        self.learner.set_params(&params.for_world(self.world.config()));
        self.config = Config { learner: params, ..self.config.clone() }.upgraded_if_needed();
        Ok(())
    }

    /// Moves the animat (the page's "place here"); learning is kept.
    pub fn place(&mut self, cell: u32, configuration: usize, light_index: usize) -> Result<(), ConfigError> {
        self.world.place(cell, configuration, light_index)
    }

    /// Checks a simulation loaded from a snapshot, so that continuing it can
    /// neither panic nor compute with values no run could have produced.
    pub fn check(&self) -> Result<(), ConfigError> {
        self.config.validate()?;
        self.world.check()?;
        if *self.world.config() != self.config.world {
            return Err(ConfigError::new("world", "does not match config.world"));
        }
        let kind = match &self.learner {
            Learner::Nested(n) => {
                n.check(self.world.config(), self.world.layout())?;
                LearnerKind::Nested
            }
            Learner::Narrow(n) => {
                n.check(self.world.config(), self.world.layout())?;
                LearnerKind::Nested
            }
            Learner::Flat(f) => {
                f.check(self.world.layout())?;
                LearnerKind::Flat
            }
        };
        if kind != self.config.learner.kind
            || *self.learner.params() != self.config.learner.for_world(self.world.config())
        {
            return Err(ConfigError::new("learner", "does not match config.learner"));
        }
        crate::error::check_int("phase", self.phase, 0, self.config.phases.len() - 1)?;
        crate::error::check_int("phase_start", self.phase_start, 0, self.steps())?;
        self.rules.validate("rules", self.world.layout().cells)?;
        Ok(())
    }

    /// Edits the world live, keeping everything learned; the grid size cannot
    /// change ([`World::reconfigure`]).
    /// Walls make a version-1 experiment version 2 (lossless: every other
    /// field keeps its meaning); a rule on a cell that became a wall is refused.
    pub fn set_world(&mut self, world: WorldConfig) -> Result<(), ConfigError> {
        let config = Config { world, ..self.config.clone() }.upgraded_if_needed();
        let mut next = self.world.clone();
        next.reconfigure(&config.world)?;
        config.validate()?;
        // A state the edited world can produce gets a row if it had none.
        let producible = || crate::nested::rows::producible(next.config(), next.layout());
        match &mut self.learner {
            Learner::Nested(n) => n.cover(&producible()),
            Learner::Narrow(n) => n.cover(&producible()),
            Learner::Flat(_) => {}
        }
        // A "diameter" γ follows the world's width.
        let params = config.learner.for_world(next.config());
        if params != *self.learner.params() {
            self.learner.set_params(&params);
        }
        self.world = next;
        self.config = config;
        Ok(())
    }

    /// Forgets everything learned: fresh tables and statistics, step 0, the
    /// first phase. The world goes on from where it is.
    pub fn reset_learner(&mut self) {
        self.learner = new_learner(&self.world, &self.config);
        self.phase = 0;
        self.phase_start = 0;
        self.rules = self.config.phases[0].rules.clone();
        self.completions = 0;
    }

    /// Puts the world back as it starts (animat at the start cell, initial
    /// configuration, first light, its RNG reseeded); learning is kept.
    pub fn reset_world(&mut self) {
        self.world = new_world(&self.config).expect("the world configuration was validated");
    }

    /// A 64-bit FNV-1a digest of the whole simulation (world and its RNG,
    /// tables, statistics, the learner's RNG and stack): two runs with equal
    /// checksums went the same way. The text hashed is serde_json's, whose
    /// float formatting is exact and the same on every platform. The text is
    /// hashed as it is written, never held (for an 8 × 8 world it is ~74 MB).
    pub fn checksum(&self) -> u64 {
        /// FNV-1a over the bytes written to it.
        struct Fnv(u64);
        impl std::io::Write for Fnv {
            fn write(&mut self, bytes: &[u8]) -> std::io::Result<usize> {
                self.0 = bytes.iter().fold(self.0, |h, &b| (h ^ b as u64).wrapping_mul(0x0100_0000_01b3));
                Ok(bytes.len())
            }
            fn flush(&mut self) -> std::io::Result<()> {
                Ok(())
            }
        }
        let mut h = Fnv(0xcbf2_9ce4_8422_2325);
        serde_json::to_writer(&mut h, self).expect("a Simulation always serialises");
        h.0
    }

    /// Mean r_EXT per step of the greedy policy over `steps` steps, on a copy
    /// of the world as training left it (the animat's cell, light and
    /// configuration; an empty stack) with learning frozen and exploration off.
    pub fn greedy_reward_per_step(&self, steps: u64) -> f64 {
        let mut world = self.world.clone();
        let mut sum = 0.0;
        match &self.learner {
            Learner::Flat(f) => {
                let mut rng = Pcg64Mcg::seed_from_u64(derive_seed(self.config.seed, GREEDY_STREAM));
                for _ in 0..steps {
                    sum += f.greedy_step(&mut rng, &mut world, &self.rules).reward;
                }
            }
            nested => with_nested!(nested.as_nested().expect("not flat"), |n| {
                let mut rt = n.runtime.fresh_copy();
                for _ in 0..steps {
                    sum += n.greedy_step(&mut rt, &mut world, &self.rules, &mut ()).reward;
                }
            }),
        }
        if steps == 0 { 0.0 } else { sum / steps as f64 }
    }
}

fn new_world(config: &Config) -> Result<World, ConfigError> {
    World::new(&config.world, derive_seed(config.seed, WORLD_STREAM))
}

/// Where the nested learner's Q values start for this world and these rules:
/// `learner.initial_q`, and `learner.initial_q_position_moves` for the
/// position skills' primitive choices (`initial_q` when null).
pub fn start_values(config: &Config) -> StartValues {
    let l = &config.learner;
    let q = l.initial_q.value(config);
    StartValues { q, position_moves: l.initial_q_position_moves.map_or(q, |m| m.value(config)) }
}

/// A fresh learner for `config`; the nested learner's Q values start at
/// [`start_values`] (the flat learner's at 0).
fn new_learner(world: &World, config: &Config) -> Learner {
    let (params, seed) = (&config.learner, derive_seed(config.seed, LEARNER_STREAM));
    match params.kind {
        LearnerKind::Nested if crate::nested::narrow(world.layout()) => {
            Learner::Narrow(Box::new(Nested::for_world(world, params, start_values(config), seed)))
        }
        LearnerKind::Nested => Learner::Nested(Box::new(Nested::for_world(world, params, start_values(config), seed))),
        LearnerKind::Flat => {
            Learner::Flat(Box::new(Flat::new(world.layout(), &params.for_world(world.config()), seed)))
        }
    }
}
