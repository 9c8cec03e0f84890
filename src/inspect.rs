//! What the views show of a nested learner: greedy traces in the paper's
//! table format (Tables 1–4), the emergent structure graph (Figs. 8–10), each
//! skill's greedy policy over the grid, and the bottom-up responses (Fig. 7).
//! Everything here runs on copies with learning frozen.

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::Serialize;

use crate::choices::{self, Choice, PRIMITIVES, is_primitive};
use crate::error::{ConfigError, check_int};
use crate::nested::Observer;
use crate::rules::RuleSet;
use crate::sim::NestedRef;
use crate::world::{Floor, Light, Sensors, StateId, Transition, World};

/// One line of a trace table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Command {
    /// 1 for the top-level choice, as in the paper's "Level Down" column.
    pub depth: usize,
    pub choice: Choice,
    pub comment: String,
}

/// A greedy rollout of one top-level choice (Tables 1–4).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trace {
    pub top: Choice,
    /// The configuration's name ("World1").
    pub world: String,
    pub start: u32,
    pub light: Light,
    pub commands: Vec<Command>,
    /// The cells the animat visited, from `start` (Fig. 8b's route).
    pub cells: Vec<u32>,
    /// Primitive steps the top-level choice took.
    pub steps: u32,
    /// Whether it ended on its feature (false: aborted by the step cap).
    pub reached: bool,
}

impl Trace {
    /// The deepest level reached.
    pub fn depth(&self) -> usize {
        self.commands.iter().map(|c| c.depth).max().unwrap_or(0)
    }

    /// The choices made at depth 2, in order: the sub-skills (or primitives)
    /// the top-level skill delegated to.
    pub fn second_level(&self) -> Vec<Choice> {
        self.commands.iter().filter(|c| c.depth == 2).map(|c| c.choice).collect()
    }

    /// The table as the paper prints it ([`trace_table`]).
    pub fn table(&self) -> String {
        trace_table(self.commands.iter().map(|c| (c.depth, c.choice)), self.reached)
    }
}

/// The "Comments" column of a trace table: what the choice does, and "and at
/// goal" on the last line of a trace that reached its feature.
fn comment(choice: Choice, at_goal: bool) -> String {
    let mut s = choices::description(choice);
    if at_goal {
        s.push_str(" and at goal");
    }
    s
}

/// The paper's trace table (Tables 1–4) as tab-separated lines under a
/// header, one per command `(depth, choice)`: "2\t--> Q11\tSpatial location
/// 0"; when `reached`, the last line says "and at goal".
pub fn trace_table(commands: impl IntoIterator<Item = (usize, Choice)>, reached: bool) -> String {
    let mut s = String::from("Level Down\tCommand\tComments\n");
    let mut commands = commands.into_iter().peekable();
    while let Some((depth, choice)) = commands.next() {
        let at_goal = reached && commands.peek().is_none();
        s.push_str(&format!("{depth}\t{}> Q{choice}\t{}\n", "-".repeat(depth), comment(choice, at_goal)));
    }
    s
}

struct TraceRecorder {
    commands: Vec<Command>,
    cells: Vec<u32>,
    grid_cells: u32,
    top_reached: bool,
}

impl Observer for TraceRecorder {
    fn invoke(&mut self, depth: usize, _parent: Option<Choice>, choice: Choice) {
        self.commands.push(Command { depth, choice, comment: comment(choice, false) });
    }
    fn ended(&mut self, _choice: Choice, reached: bool) {
        self.top_reached = reached;
    }
    fn stepped(&mut self, tr: &Transition) {
        self.cells.push(tr.arrival % self.grid_cells);
    }
}

/// The light a trace of `top` runs under by default: for a floor-colour skill
/// the light of that colour (the task it serves), else the first light.
pub fn default_light_index(world: &World, top: Choice) -> usize {
    let wanted = match top {
        choices::FIND_BLUE => Some(Light::Blue),
        choices::FIND_GREEN => Some(Light::Green),
        _ => None,
    };
    wanted.and_then(|w| world.config().light_index(w)).unwrap_or(0)
}

/// The greedy trace of top-level choice `top` from cell `start` under
/// configuration `configuration` and light `lights[light_index]`.
pub fn trace(
    nested: NestedRef<'_>,
    world: &World,
    rules: &RuleSet,
    top: Choice,
    configuration: usize,
    start: u32,
    light_index: usize,
) -> Result<Trace, ConfigError> {
    crate::with_nested!(nested, |nested| {
        check_int("top", top, 0, nested.model.choices - 1)?;
        let mut w = world.clone();
        w.place(start, configuration, light_index)?;
        let light = w.light();
        let mut rt = nested.runtime.fresh_copy();
        rt.forced_top = Some(top);
        let cells = world.layout().cells as u32;
        let mut rec = TraceRecorder {
            commands: Vec::new(),
            cells: vec![start],
            grid_cells: cells,
            top_reached: is_primitive(top),
        };
        let mut steps = 0;
        // The top-level choice ends within max_skill_steps: the cap aborts it.
        loop {
            nested.greedy_step(&mut rt, &mut w, rules, &mut rec);
            steps += 1;
            if rt.stack.is_empty() {
                break;
            }
        }
        if rec.top_reached
            && let Some(last) = rec.commands.last_mut()
        {
            last.comment = comment(last.choice, true);
        }
        Ok(Trace {
            top,
            world: w.config().configurations[configuration].name.clone(),
            start,
            light,
            commands: rec.commands,
            cells: rec.cells,
            steps,
            reached: rec.top_reached,
        })
    })
}

/// An edge of the structure graph: `parent` (None = the top level) invoked `child`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Edge {
    pub parent: Option<Choice>,
    pub child: Choice,
    pub count: u64,
}

/// The emergent hierarchy seen in a greedy rollout (Figs. 8–10).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Structure {
    /// Edges by use, most used first.
    pub edges: Vec<Edge>,
    /// Per choice: the shallowest depth it was invoked at (1 = top level).
    pub depth: Vec<Option<usize>>,
    /// Mean r_EXT per step of the rollout.
    pub reward_per_step: f64,
    pub steps: u64,
}

struct StructureRecorder {
    choices: usize,
    /// `counts[(parent + 1) · choices + child]`, parent −1 = top level.
    counts: Vec<u64>,
    depth: Vec<Option<usize>>,
    reward: f64,
}

impl Observer for StructureRecorder {
    fn invoke(&mut self, depth: usize, parent: Option<Choice>, child: Choice) {
        let p = parent.map_or(0, |p| p + 1);
        self.counts[p * self.choices + child] += 1;
        let d = &mut self.depth[child];
        *d = Some(d.map_or(depth, |d| d.min(depth)));
    }
    fn stepped(&mut self, tr: &Transition) {
        self.reward += tr.reward;
    }
}

/// Runs the greedy policy for `steps` steps on a copy of `world` and records
/// which choice invoked which.
pub fn structure(nested: NestedRef<'_>, world: &World, rules: &RuleSet, steps: u64) -> Structure {
    crate::with_nested!(nested, |nested| {
        let nc = nested.model.choices;
        let mut rec =
            StructureRecorder { choices: nc, counts: vec![0; (nc + 1) * nc], depth: vec![None; nc], reward: 0.0 };
        let mut w = world.clone();
        let mut rt = nested.runtime.fresh_copy();
        for _ in 0..steps {
            nested.greedy_step(&mut rt, &mut w, rules, &mut rec);
        }
        let mut edges: Vec<Edge> = rec
            .counts
            .iter()
            .enumerate()
            .filter(|(_, c)| **c > 0)
            .map(|(i, &count)| Edge { parent: (i / nc).checked_sub(1), child: i % nc, count })
            .collect();
        edges.sort_by(|a, b| b.count.cmp(&a.count).then((a.parent, a.child).cmp(&(b.parent, b.child))));
        Structure {
            edges,
            depth: rec.depth,
            reward_per_step: if steps == 0 { 0.0 } else { rec.reward / steps as f64 },
            steps,
        }
    })
}

/// A skill's greedy choice in one cell.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PolicyCell {
    pub cell: u32,
    /// `None` where the skill's feature already holds (it would be done).
    pub choice: Option<Choice>,
    /// max_u Q^f(x, u) over the choices available there.
    pub value: f64,
}

/// Skill `skill`'s greedy choice and value in every cell, under light `light`
/// with the floors of configuration `configuration`.
pub fn policy(
    nested: NestedRef<'_>,
    world: &World,
    skill: Choice,
    light: Light,
    configuration: usize,
) -> Result<Vec<PolicyCell>, ConfigError> {
    crate::with_nested!(nested, |nested| {
        check_int("skill", skill, PRIMITIVES, nested.model.choices - 1)?;
        let mut rng = Pcg64Mcg::seed_from_u64(0);
        (0..world.layout().cells as u32)
            .map(|cell| {
                let x = state_at(world, light as u32, configuration, cell)?;
                Ok(if nested.model.holds(skill, x) {
                    PolicyCell { cell, choice: None, value: 0.0 }
                } else {
                    let (choice, value) = nested.greedy_choice(skill, x, &mut rng);
                    PolicyCell { cell, choice: Some(choice), value }
                })
            })
            .collect()
    })
}

/// The start state under light `light` in configuration `configuration`
/// (one of the world's: a caller's invariant).
pub fn start_state(world: &World, light: Light, configuration: usize) -> StateId {
    state_at(world, light as u32, configuration, world.config().start).expect("configuration is one of the world's")
}

/// The state sensed on `cell` of configuration `configuration` under light
/// `light` (0 none, 1 blue, 2 green); an index out of range is refused by name.
pub fn state_at(world: &World, light: u32, configuration: usize, cell: u32) -> Result<StateId, ConfigError> {
    check_int("light", light, 0, Light::ALL.len() as u32 - 1)?;
    check_int("configuration", configuration, 0, world.config().configurations.len() - 1)?;
    check_int("cell", cell as usize, 0, world.layout().cells - 1)?;
    let light = Light::ALL[light as usize];
    Ok(world.layout().state_id(Sensors { light, floor: world.floor_at(configuration, cell), position: cell }))
}

/// The floor of `cell` under each configuration, for views.
pub fn floors(world: &World, configuration: usize) -> Vec<Floor> {
    (0..world.layout().cells as u32).map(|c| world.floor_at(configuration, c)).collect()
}
