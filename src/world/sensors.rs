//! The sensor vocabulary (paper §2.1, Eqs. 1, 2 and 4): what the animat senses — the
//! signal light, the floor colour under it, its cell — and the dense numbering
//! of sensed states and features that the learner's tables are indexed by.

use serde::{Deserialize, Serialize};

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

/// A sensed state x_l (Eq. 4) as a dense index: `(light · 3 + floor) · cells + position`.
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
