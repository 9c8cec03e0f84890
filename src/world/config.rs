//! What a user can edit about the world (the configuration's `world` object):
//! the grid, the panel configurations, the light sequence, how the panels
//! switch and where the animat goes after a completion, with their limits.

use serde::{Deserialize, Serialize};

use super::sensors::{Floor, Light};
use crate::error::{ConfigError, check_count, check_int};

/// Largest grid side accepted. The nested learner's tables grow as the cube
/// of the cells, and [`crate::config::MAX_TABLE_BYTES`] limits them to 12 × 12
/// for now; the flat learner takes every size.
pub const MAX_SIDE: u32 = 16;
/// Longest light sequence accepted.
pub const MAX_LIGHTS: usize = 32;
/// Most panel configurations accepted.
pub const MAX_CONFIGURATIONS: usize = 16;
/// Longest configuration name accepted, in characters.
pub const MAX_NAME_CHARS: usize = 32;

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
    /// Cells that block movement (configuration version 2): a move into a
    /// wall leaves the animat where it was. A wall keeps its position
    /// feature, a skill that can never be achieved, so choice numbers stay
    /// tied to cells.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub walls: Vec<u32>,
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
            walls: vec![],
        }
    }
}

impl WorldConfig {
    pub fn cells(&self) -> usize {
        (self.width * self.height) as usize
    }

    /// Whether `cell` is a wall.
    pub fn is_wall(&self, cell: u32) -> bool {
        self.walls.contains(&cell)
    }

    /// The free cells reachable from the start through free cells, in
    /// ascending order (every cell when there are no walls).
    pub fn reachable(&self) -> Vec<u32> {
        let seen = self.distances_from(self.start);
        (0..self.width * self.height).filter(|&c| seen[c as usize].is_some()).collect()
    }

    /// Moves from `from` to every cell through free cells (breadth first);
    /// `None` for walls and cells that cannot be reached.
    pub fn distances_from(&self, from: u32) -> Vec<Option<u32>> {
        let (w, h) = (self.width, self.height);
        let mut dist = vec![None; (w * h) as usize];
        if self.is_wall(from) {
            return dist;
        }
        dist[from as usize] = Some(0);
        let mut queue = std::collections::VecDeque::from([from]);
        while let Some(c) = queue.pop_front() {
            let d = dist[c as usize].unwrap_or(0);
            let (col, row) = (c % w, c / w);
            let next = [
                (row + 1 < h).then(|| c + w),
                (row > 0).then(|| c - w),
                (col > 0).then(|| c - 1),
                (col + 1 < w).then(|| c + 1),
            ];
            for n in next.into_iter().flatten() {
                if dist[n as usize].is_none() && !self.is_wall(n) {
                    dist[n as usize] = Some(d + 1);
                    queue.push_back(n);
                }
            }
        }
        dist
    }

    /// The longest shortest path, in moves, between two cells reachable from
    /// the start (w + h − 2 without walls).
    pub fn diameter(&self) -> u32 {
        self.reachable()
            .iter()
            .map(|&c| self.distances_from(c).into_iter().flatten().max().unwrap_or(0))
            .max()
            .unwrap_or(0)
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
        if self.walls.len() >= cells as usize {
            return Err(ConfigError::new("world.walls", format!("at most {} walls fit in {cells} cells", cells - 1)));
        }
        for (i, &c) in self.walls.iter().enumerate() {
            let field = format!("world.walls[{i}]");
            check_int(&field, c, 0, cells - 1)?;
            if self.walls[..i].contains(&c) {
                return Err(ConfigError::new(field, format!("cell {c} is listed twice")));
            }
            if c == self.start {
                return Err(ConfigError::new(field, format!("cell {c} is the start cell; a wall cannot be there")));
            }
        }
        check_count("world.configurations", self.configurations.len(), 1, MAX_CONFIGURATIONS, "configurations")?;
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
                if self.is_wall(p.cell) {
                    return Err(ConfigError::new(
                        format!("{field}.panels[{j}].cell"),
                        format!("cell {} is a wall; a panel cannot be there", p.cell),
                    ));
                }
                if c.panels[..j].iter().any(|o| o.cell == p.cell) {
                    return Err(ConfigError::new(
                        format!("{field}.panels[{j}].cell"),
                        format!("cell {} already has a panel", p.cell),
                    ));
                }
            }
        }
        if !self.walls.is_empty() {
            let reach = self.distances_from(self.start);
            for (i, c) in self.configurations.iter().enumerate() {
                for (j, p) in c.panels.iter().enumerate() {
                    if reach[p.cell as usize].is_none() {
                        return Err(ConfigError::new(
                            format!("world.configurations[{i}].panels[{j}].cell"),
                            format!(
                                "cell {} cannot be reached from the start cell {} past the walls",
                                p.cell, self.start
                            ),
                        ));
                    }
                }
            }
        }
        check_int(
            "world.initial_configuration",
            self.initial_configuration as usize,
            0,
            self.configurations.len() - 1,
        )?;
        check_count("world.lights", self.lights.len(), 1, MAX_LIGHTS, "lights")?;
        Ok(())
    }
}
