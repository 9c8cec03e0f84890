//! The gridworld of the paper's §3: a grid of floor cells, coloured panels that
//! move between configurations, a signal light, and the animat's position.
//!
//! One step (DESIGN §1): move, sense the *arrival* state, judge the reward on it,
//! and only then apply the completion events (light toggles, configuration is
//! re-drawn, the animat is placed back), giving the state of the next choice.

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use crate::error::{ConfigError, check_int};
use crate::rules::RuleSet;

/// Largest grid side accepted: 8 × 8 keeps the nested tables (skills × states ×
/// choices ≈ 3 M entries) small enough to run at interactive speed in a browser.
pub const MAX_SIDE: u32 = 8;
/// Longest light sequence accepted.
pub const MAX_LIGHTS: usize = 32;
/// Most panel configurations accepted.
pub const MAX_CONFIGURATIONS: usize = 16;
/// Longest configuration name accepted, in characters.
pub const MAX_NAME_CHARS: usize = 32;

/// The overhead signal light.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Light {
    None = 0,
    Blue = 1,
    Green = 2,
}

/// The colour of the floor under the animat.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Floor {
    White = 0,
    Blue = 1,
    Green = 2,
}

/// The colour of a panel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Colour {
    Blue,
    Green,
}

impl Colour {
    pub fn floor(self) -> Floor {
        match self {
            Colour::Blue => Floor::Blue,
            Colour::Green => Floor::Green,
        }
    }
}

impl Light {
    pub const ALL: [Light; 3] = [Light::None, Light::Blue, Light::Green];
    pub fn name(self) -> &'static str {
        match self {
            Light::None => "none",
            Light::Blue => "blue",
            Light::Green => "green",
        }
    }
}

impl Floor {
    pub const ALL: [Floor; 3] = [Floor::White, Floor::Blue, Floor::Green];
    pub fn name(self) -> &'static str {
        match self {
            Floor::White => "white",
            Floor::Blue => "blue",
            Floor::Green => "green",
        }
    }
}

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

/// How the panel configuration changes on task completion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Switching {
    /// Re-drawn uniformly at random (a fair coin for two configurations).
    #[default]
    Random,
    /// The next configuration in the list, cyclically.
    Alternate,
    /// Never changes.
    Fixed,
}

/// Where the animat goes after a task completion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Placement {
    /// Back to the start cell (default: the tables' search from cell 10 needs it).
    #[default]
    Start,
    /// Where it is.
    Stay,
    /// A uniformly random cell.
    Random,
}

/// A coloured panel on one cell.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Panel {
    pub cell: u32,
    pub colour: Colour,
}

/// One placement of the panels (the paper's World1, World2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Configuration {
    pub name: String,
    pub panels: Vec<Panel>,
}

/// Everything a user can edit about the world. The default is the paper's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WorldConfig {
    pub width: u32,
    pub height: u32,
    /// Start cell, numbered row-major from the bottom-left.
    pub start: u32,
    pub configurations: Vec<Configuration>,
    /// Index into `configurations` of the one active at the start.
    pub initial_configuration: u32,
    /// The light sequence, advanced on every task completion.
    pub lights: Vec<Light>,
    pub switching: Switching,
    pub after_completion: Placement,
}

impl Default for WorldConfig {
    fn default() -> Self {
        let panel = |cell, colour| Panel { cell, colour };
        WorldConfig {
            width: 5,
            height: 3,
            start: 10,
            configurations: vec![
                Configuration { name: "World1".into(), panels: vec![panel(0, Colour::Green), panel(14, Colour::Blue)] },
                Configuration { name: "World2".into(), panels: vec![panel(0, Colour::Blue), panel(14, Colour::Green)] },
            ],
            initial_configuration: 0,
            lights: vec![Light::Blue, Light::Green],
            switching: Switching::Random,
            after_completion: Placement::Start,
        }
    }
}

impl WorldConfig {
    pub fn cells(&self) -> usize {
        (self.width * self.height) as usize
    }

    /// Where `light` first appears in the light sequence.
    pub fn light_index(&self, light: Light) -> Option<usize> {
        self.lights.iter().position(|&l| l == light)
    }

    /// Index of the configuration with this name.
    pub fn configuration_index(&self, name: &str) -> Option<usize> {
        self.configurations.iter().position(|c| c.name == name)
    }

    pub fn validate(&self) -> Result<(), ConfigError> {
        check_int("world.width", self.width, 1, MAX_SIDE)?;
        check_int("world.height", self.height, 1, MAX_SIDE)?;
        let cells = self.width * self.height;
        check_int("world.start", self.start, 0, cells - 1)?;
        if self.configurations.is_empty() || self.configurations.len() > MAX_CONFIGURATIONS {
            return Err(ConfigError::new(
                "world.configurations",
                format!("must list 1 to {MAX_CONFIGURATIONS} configurations, got {}", self.configurations.len()),
            ));
        }
        for (i, c) in self.configurations.iter().enumerate() {
            let field = format!("world.configurations[{i}]");
            let chars = c.name.chars().count();
            if chars == 0 || chars > MAX_NAME_CHARS {
                return Err(ConfigError::new(
                    format!("{field}.name"),
                    format!("must be 1 to {MAX_NAME_CHARS} characters, got {chars}"),
                ));
            }
            if self.configurations[..i].iter().any(|o| o.name == c.name) {
                return Err(ConfigError::new(format!("{field}.name"), format!("\"{}\" is used twice", c.name)));
            }
            if c.panels.len() > cells as usize {
                return Err(ConfigError::new(format!("{field}.panels"), format!("at most {cells} panels fit")));
            }
            for (j, p) in c.panels.iter().enumerate() {
                check_int(&format!("{field}.panels[{j}].cell"), p.cell, 0, cells - 1)?;
                if c.panels[..j].iter().any(|o| o.cell == p.cell) {
                    return Err(ConfigError::new(
                        format!("{field}.panels[{j}].cell"),
                        format!("cell {} already has a panel", p.cell),
                    ));
                }
            }
        }
        check_int(
            "world.initial_configuration",
            self.initial_configuration as usize,
            0,
            self.configurations.len() - 1,
        )?;
        if self.lights.is_empty() || self.lights.len() > MAX_LIGHTS {
            return Err(ConfigError::new(
                "world.lights",
                format!("must list 1 to {MAX_LIGHTS} lights, got {}", self.lights.len()),
            ));
        }
        Ok(())
    }
}

/// The size of the sensed state space: light × floor × position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Layout {
    pub cells: usize,
}

/// What the animat senses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sensors {
    pub light: Light,
    pub floor: Floor,
    pub position: u32,
}

/// A sensed state as a dense index: `(light · 3 + floor) · cells + position`.
pub type StateId = u32;

impl Layout {
    pub fn states(&self) -> usize {
        9 * self.cells
    }
    /// Features = every sensor value (Eq. 2): 3 lights, 3 floors, one per cell.
    pub fn features(&self) -> usize {
        6 + self.cells
    }
    pub fn state_id(&self, s: Sensors) -> StateId {
        (((s.light as usize) * 3 + s.floor as usize) * self.cells + s.position as usize) as StateId
    }
    pub fn sensors(&self, id: StateId) -> Sensors {
        let id = id as usize;
        let pos = id % self.cells;
        let lf = id / self.cells;
        Sensors { light: Light::ALL[lf / 3], floor: Floor::ALL[lf % 3], position: pos as u32 }
    }
    /// The three features that hold in a state: its light, its floor, its position.
    pub fn features_of(&self, id: StateId) -> [usize; 3] {
        let s = self.sensors(id);
        [s.light as usize, 3 + s.floor as usize, 6 + s.position as usize]
    }
}

/// Up is row + 1, Down row − 1 (rows count from the bottom); off the edge stays.
fn grid_target(config: &WorldConfig, from: u32, action: Action) -> u32 {
    let (w, h) = (config.width, config.height);
    let (col, row) = (from % w, from / w);
    match action {
        Action::Up if row + 1 < h => from + w,
        Action::Down if row > 0 => from - w,
        Action::Left if col > 0 => from - 1,
        Action::Right if col + 1 < w => from + 1,
        _ => from,
    }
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
    /// learner's tables are sized by it). The animat stays where it is; the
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
        self.position = position;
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

    /// One primitive step under `rules` (DESIGN §1 ordering).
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
            Placement::Random => self.rng.random_range(0..self.layout.cells as u32),
        };
    }
}
