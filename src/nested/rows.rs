//! Which sensed states have a row in the tables (Q, B and the recency
//! counts). Every state of the layout — 3 lights × 3 floors × the cells —
//! in worlds of up to [`DENSE_CELLS`] cells, the form their runs have always
//! been stored and hashed in; in larger worlds only the states the world can
//! produce: its lights, each cell's floor under each of its configurations,
//! the cells reachable from the start. No step can reach another state, so
//! leaving it out changes nothing the learner computes; in four rooms it is
//! 212 rows of 1,089.

use crate::world::{Layout, StateId, WorldConfig};

/// The largest world (in cells) whose tables keep a row for every state:
/// every world an earlier build accepted, so their snapshots and checksums
/// are unchanged.
pub const DENSE_CELLS: usize = 64;

/// A state without a row.
const NO_ROW: u32 = u32::MAX;

/// The rows of the tables: per state its row, and per row its state.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Rows {
    of: Vec<u32>,
    list: Vec<StateId>,
}

impl Rows {
    /// A row for every state of `layout`, in state order.
    pub fn every(layout: Layout) -> Rows {
        let n = layout.states() as u32;
        Rows { of: (0..n).collect(), list: (0..n).collect() }
    }

    /// Rows for `states` (sorted and without repeats; states outside the
    /// layout are left out, for the learner's check to refuse).
    pub fn listed(layout: Layout, states: &[StateId]) -> Rows {
        let n = layout.states();
        let mut list: Vec<StateId> = states.iter().copied().filter(|&x| (x as usize) < n).collect();
        list.sort_unstable();
        list.dedup();
        let mut of = vec![NO_ROW; n];
        for (r, &x) in list.iter().enumerate() {
            of[x as usize] = r as u32;
        }
        Rows { of, list }
    }

    /// The rows a learner for `config` keeps: every state up to
    /// [`DENSE_CELLS`] cells, else the [`producible`] ones.
    pub fn for_world(config: &WorldConfig, layout: Layout) -> Rows {
        if layout.cells <= DENSE_CELLS {
            Rows::every(layout)
        } else {
            Rows::listed(layout, &producible(config, layout))
        }
    }

    /// The row of state `x`, which must have one (every state a world
    /// produces does).
    #[inline(always)]
    pub fn row(&self, x: StateId) -> usize {
        self.of[x as usize] as usize
    }

    /// The row of state `x`, if it has one.
    #[inline]
    pub fn get(&self, x: StateId) -> Option<usize> {
        self.of.get(x as usize).filter(|&&r| r != NO_ROW).map(|&r| r as usize)
    }

    /// The state of row `r`.
    #[inline]
    pub fn state(&self, r: usize) -> StateId {
        self.list[r]
    }

    pub fn len(&self) -> usize {
        self.list.len()
    }

    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    /// Whether every state has a row (the dense form).
    pub fn is_every(&self) -> bool {
        self.list.len() == self.of.len()
    }

    /// The states with rows, in row order.
    pub fn states(&self) -> &[StateId] {
        &self.list
    }

    /// Whether every state in `states` has a row.
    pub fn covers(&self, states: &[StateId]) -> bool {
        states.iter().all(|&x| self.get(x).is_some())
    }
}

/// Every state `config`'s world can produce, in state order: each light of
/// its sequence, on each reachable cell, with the floor the cell has under
/// each configuration. The animat only ever stands on a reachable cell (the
/// start, a move, a placement, an edit; docs/DESIGN.md §1).
pub fn producible(config: &WorldConfig, layout: Layout) -> Vec<StateId> {
    use crate::world::{Floor, Sensors};
    let cells = config.reachable();
    let mut states = Vec::new();
    for &light in &config.lights {
        for &cell in &cells {
            let mut floors = vec![Floor::White; config.configurations.len()];
            for (c, conf) in config.configurations.iter().enumerate() {
                if let Some(p) = conf.panels.iter().find(|p| p.cell == cell) {
                    floors[c] = p.colour.floor();
                }
            }
            for floor in floors {
                states.push(layout.state_id(Sensors { light, floor, position: cell }));
            }
        }
    }
    states.sort_unstable();
    states.dedup();
    states
}
