//! The gridworld of the paper's §3: a grid of floor cells, coloured panels that
//! move between configurations, a signal light, and the animat's position.
//!
//! One step (docs/DESIGN.md §1): move, sense the *arrival* state, judge the reward on it,
//! and only then apply the completion events (light toggles, configuration is
//! re-drawn, the animat is placed back), giving the state of the next choice.

mod config;
pub mod sensors;

pub use config::{
    Colour, Configuration, MAX_CONFIGURATIONS, MAX_LIGHTS, MAX_NAME_CHARS, MAX_SIDE, Panel, Placement, Switching,
    WorldConfig,
};
pub use sensors::{Floor, Layout, Light, Sensors, StateId};

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use crate::error::{ConfigError, check_int};
use crate::rules::RuleSet;

/// The five primitive actions Q0..Q4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Action {
    Up = 0,
    Down = 1,
    Left = 2,
    Right = 3,
    Stay = 4,
}

impl Action {
    pub const ALL: [Action; 5] = [Action::Up, Action::Down, Action::Left, Action::Right, Action::Stay];
    pub const COUNT: usize = 5;
    pub fn from_index(i: usize) -> Action {
        Action::ALL[i]
    }
    pub fn name(self) -> &'static str {
        match self {
            Action::Up => "Up",
            Action::Down => "Down",
            Action::Left => "Left",
            Action::Right => "Right",
            Action::Stay => "Stay",
        }
    }
}

/// Up is row + 1, Down row − 1 (rows count from the bottom); a move off the
/// edge or into a wall stays.
fn grid_target(config: &WorldConfig, from: u32, action: Action) -> u32 {
    let (w, h) = (config.width, config.height);
    let (col, row) = (from % w, from / w);
    let to = match action {
        Action::Up if row + 1 < h => from + w,
        Action::Down if row > 0 => from - w,
        Action::Left if col > 0 => from - 1,
        Action::Right if col + 1 < w => from + 1,
        _ => from,
    };
    if config.is_wall(to) { from } else { to }
}

/// The result of one primitive step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// The state sensed on arrival, before completion events: reward and
    /// features are judged on it.
    pub arrival: StateId,
    /// r_EXT of the arrival state.
    pub reward: f64,
    /// Whether the task was completed on arrival.
    pub completed: bool,
    /// The state after completion events: the next choice is made in it.
    pub next: StateId,
}

/// The running world. Owns its seeded RNG, so the sequence of configurations
/// drawn at the k-th completion is the same whichever learner drives it.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct World {
    config: WorldConfig,
    layout: Layout,
    /// `floors[c][cell]` under configuration `c`.
    floors: Vec<Vec<Floor>>,
    /// `moves[cell][action]`: where each action leads (no division per step).
    moves: Vec<[u32; Action::COUNT]>,
    position: u32,
    configuration: usize,
    light_index: usize,
    #[serde(with = "crate::rng_text")]
    rng: Pcg64Mcg,
}

impl World {
    pub fn new(config: &WorldConfig, seed: u64) -> Result<World, ConfigError> {
        config.validate()?;
        let cells = config.cells();
        let floors = config
            .configurations
            .iter()
            .map(|c| {
                let mut f = vec![Floor::White; cells];
                for p in &c.panels {
                    f[p.cell as usize] = p.colour.floor();
                }
                f
            })
            .collect();
        let moves = (0..cells as u32).map(|c| Action::ALL.map(|a| grid_target(config, c, a))).collect();
        Ok(World {
            moves,
            config: config.clone(),
            layout: Layout { cells },
            floors,
            position: config.start,
            configuration: config.initial_configuration as usize,
            light_index: 0,
            rng: Pcg64Mcg::seed_from_u64(seed),
        })
    }

    pub fn config(&self) -> &WorldConfig {
        &self.config
    }

    /// Edits the world while it runs (the page's editor): panels, start,
    /// lights, switching and placement may change, the grid size may not (the
    /// learner's tables are sized by it). The animat stays where it is (back
    /// at the start if a wall now covers its cell or cuts it off); the
    /// configuration and light indices are kept when they still exist, else 0.
    /// The RNG goes on where it was.
    pub fn reconfigure(&mut self, config: &WorldConfig) -> Result<(), ConfigError> {
        for (field, new, old) in
            [("world.width", config.width, self.config.width), ("world.height", config.height, self.config.height)]
        {
            if new != old {
                return Err(ConfigError::new(
                    field,
                    format!(
                        "cannot change from {old} to {new} while learning (the tables are sized by the grid); start a new run"
                    ),
                ));
            }
        }
        config.validate()?;
        let rng = self.rng.clone();
        let (position, configuration, light_index) = (self.position, self.configuration, self.light_index);
        *self = World::new(config, 0)?;
        self.rng = rng;
        let walled_off = !config.walls.is_empty() && !config.reachable().contains(&position);
        self.position = if walled_off { config.start } else { position };
        self.configuration = if configuration < self.floors.len() { configuration } else { 0 };
        self.light_index = if light_index < config.lights.len() { light_index } else { 0 };
        Ok(())
    }

    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// Checks a world loaded from a snapshot: what it derives from its
    /// configuration must be what the configuration builds, and the animat,
    /// configuration and light must exist.
    pub(crate) fn check(&self) -> Result<(), ConfigError> {
        let fresh = World::new(&self.config, 0)?;
        if self.layout != fresh.layout || self.floors != fresh.floors || self.moves != fresh.moves {
            return Err(ConfigError::new("world", "its floors or moves do not match its configuration"));
        }
        check_int("world.position", self.position as usize, 0, self.layout.cells - 1)?;
        if self.config.is_wall(self.position) {
            return Err(ConfigError::new("world.position", format!("cell {} is a wall", self.position)));
        }
        check_int("world.configuration", self.configuration, 0, self.floors.len() - 1)?;
        check_int("world.light_index", self.light_index, 0, self.config.lights.len() - 1)?;
        Ok(())
    }
    pub fn position(&self) -> u32 {
        self.position
    }
    pub fn configuration(&self) -> usize {
        self.configuration
    }
    pub fn light(&self) -> Light {
        self.config.lights[self.light_index]
    }
    pub fn light_index(&self) -> usize {
        self.light_index
    }
    pub fn floor_at(&self, configuration: usize, cell: u32) -> Floor {
        self.floors[configuration][cell as usize]
    }
    pub fn sensors(&self) -> Sensors {
        Sensors {
            light: self.light(),
            floor: self.floor_at(self.configuration, self.position),
            position: self.position,
        }
    }
    pub fn state(&self) -> StateId {
        self.layout().state_id(self.sensors())
    }

    /// Puts the animat, the configuration and the light where a caller wants
    /// them (traces, the page's editor). Out-of-range values are refused.
    pub fn place(&mut self, position: u32, configuration: usize, light_index: usize) -> Result<(), ConfigError> {
        check_int("position", position as usize, 0, self.layout.cells - 1)?;
        if !self.config.walls.is_empty() && !self.config.reachable().contains(&position) {
            let why = if self.config.is_wall(position) { "is a wall" } else { "cannot be reached from the start" };
            return Err(ConfigError::new("position", format!("cell {position} {why}; the animat cannot stand there")));
        }
        check_int("configuration", configuration, 0, self.floors.len() - 1)?;
        check_int("light_index", light_index, 0, self.config.lights.len() - 1)?;
        self.position = position;
        self.configuration = configuration;
        self.light_index = light_index;
        Ok(())
    }

    /// The cell a move leads to; a move off the edge leaves the animat in place.
    #[inline]
    pub fn target(&self, from: u32, action: Action) -> u32 {
        self.moves[from as usize][action as usize]
    }

    /// One primitive step under `rules` (docs/DESIGN.md §1 ordering).
    pub fn step(&mut self, action: Action, rules: &RuleSet) -> Transition {
        self.position = self.target(self.position, action);
        let sensed = self.sensors();
        let arrival = self.layout().state_id(sensed);
        let (reward, completed) = rules.judge(sensed);
        // Without a completion nothing else moved: the next state is the arrival.
        let next = if completed {
            self.complete();
            self.state()
        } else {
            arrival
        };
        Transition { arrival, reward, completed, next }
    }

    /// Completion events: the light advances, the configuration switches, the
    /// animat is placed.
    fn complete(&mut self) {
        self.light_index = (self.light_index + 1) % self.config.lights.len();
        let n = self.floors.len();
        self.configuration = match self.config.switching {
            Switching::Random => self.rng.random_range(0..n as u32) as usize,
            Switching::Alternate => (self.configuration + 1) % n,
            Switching::Fixed => self.configuration,
        };
        self.position = match self.config.after_completion {
            Placement::Start => self.config.start,
            Placement::Stay => self.position,
            // Without walls every cell (the draw of version 1); with walls a
            // free cell reachable from the start.
            Placement::Random if self.config.walls.is_empty() => self.rng.random_range(0..self.layout.cells as u32),
            Placement::Random => {
                let free = self.config.reachable();
                free[self.rng.random_range(0..free.len() as u32) as usize]
            }
        };
    }
}
