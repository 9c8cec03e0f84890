//! Trace shapes over seeds, in any world: for each greedy trace of a run's
//! top-level skills (the `traces` of [`RunSummary`]: Q9 and Q10, the panel
//! finders, from the start under every configuration), the depth-2 sequence
//! of skills it called and whether it reached its feature, counted over
//! seeds. In the paper's own world (Tables 1–4) each shape also gets the
//! paper's name ([`PaperShape`]: exact, functional or other, as
//! [`shape`] defines them). `nestedq reproduce` counts its eq16 seeds
//! with [`count`] (through [`crate::experiments::aggregate::shape_counts`]),
//! and the page's Seeds panel counts its rows with it.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::choices::{Choice, FIND_BLUE, FIND_GREEN, POSITION_0, POSITION_14};
use crate::summary::{RunSummary, TraceSummary};
use crate::world::WorldConfig;

// ---------------------------------------------------------------------------
// The paper's shapes (Tables 1–4): in its world only, with its choice numbers.

/// How a trace of Q9/Q10 from cell 10 compares with Tables 1–4.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Shape {
    /// Searched optimally through sub-skills: 2 primitive steps when the
    /// target is at cell 0, 8 when it is at 14 (0 first, then 14), reaching
    /// the feature, with call depth ≥ 3.
    pub functional: bool,
    /// Functional, and the depth-2 commands are exactly the paper's: Q11
    /// when the target is at 0, Q11 then Q25 when it is at 14.
    pub exact: bool,
}

/// Whether the trace's target panel is at cell 0 (Q10 in World1, Q9 in World2).
pub fn target_at_zero(t: &TraceSummary) -> bool {
    matches!((t.top, t.world.as_str()), (FIND_GREEN, "World1") | (FIND_BLUE, "World2"))
}

/// The primitive steps an optimal search takes from cell 10: 2 to a target
/// at cell 0, 8 to one at 14 (through 0 first).
pub fn optimal_steps(t: &TraceSummary) -> u32 {
    if target_at_zero(t) { 2 } else { 8 }
}

/// The shape of one trace (Tables 1–4).
pub fn shape(t: &TraceSummary) -> Shape {
    let near = target_at_zero(t);
    let depth = t.commands.iter().map(|c| c.depth).max().unwrap_or(0);
    let functional = t.reached && t.steps == optimal_steps(t) && depth >= 3;
    let second: Vec<Choice> = t.commands.iter().filter(|c| c.depth == 2).map(|c| c.choice).collect();
    let paper: &[Choice] = if near { &[POSITION_0] } else { &[POSITION_0, POSITION_14] };
    Shape { functional, exact: functional && second == paper }
}

/// The depth-2 sequence of a trace as text, e.g. "Q11 Q25", for counting
/// which equivalent hierarchies occur.
pub fn second_level_text(t: &TraceSummary) -> String {
    let v: Vec<String> = t.commands.iter().filter(|c| c.depth == 2).map(|c| format!("Q{}", c.choice)).collect();
    v.join(" ")
}

/// The four traces of a run (Q9/Q10 × World1/World2), scored.
pub fn scored(s: &RunSummary) -> Vec<(String, Shape)> {
    s.traces
        .iter()
        .flatten()
        .filter(|t| (t.top == FIND_BLUE || t.top == FIND_GREEN) && (t.world == "World1" || t.world == "World2"))
        .map(|t| (format!("Q{} {}", t.top, t.world), shape(t)))
        .collect()
}

/// The traces [`scored`] scores per seed: the trace checks count out of this.
pub const TRACES_PER_SEED: usize = 4;

/// How many of the four traces have the functional shape.
pub fn functional_count(s: &RunSummary) -> usize {
    scored(s).iter().filter(|(_, sh)| sh.functional).count()
}

/// How many of the four traces are exactly the paper's tables.
pub fn exact_count(s: &RunSummary) -> usize {
    scored(s).iter().filter(|(_, sh)| sh.exact).count()
}

// ---------------------------------------------------------------------------
// Shapes in any world, counted over seeds.

/// The paper's name for a trace's shape (only in the paper's world).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PaperShape {
    /// Functional, with exactly the paper's depth-2 commands.
    Exact,
    /// An optimal search through sub-skills, with another hierarchy.
    Functional,
    /// Neither.
    Other,
}

impl PaperShape {
    pub fn name(self) -> &'static str {
        match self {
            PaperShape::Exact => "exact",
            PaperShape::Functional => "functional",
            PaperShape::Other => "other",
        }
    }
}

/// One greedy trace, reduced to its shape.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TraceShape {
    /// Which trace: the skill and the configuration, "Q9 World1".
    pub trace: String,
    /// The depth-2 commands, "Q11 Q25" (empty when there were none).
    pub sequence: String,
    /// Whether the trace reached its skill's feature (else the step cap ended it).
    pub reached: bool,
    /// Primitive steps it took.
    pub steps: u32,
    /// The paper's name for it, in the paper's world only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub paper: Option<PaperShape>,
}

/// Whether `world` is the paper's (the 5 × 3 grid, start 10, World1 and
/// World2's panels, no walls), where [`PaperShape`] means what Tables 1–4 show.
pub fn is_paper_world(world: &WorldConfig) -> bool {
    let paper = WorldConfig::default();
    world.width == paper.width
        && world.height == paper.height
        && world.start == paper.start
        && world.walls.is_empty()
        && world.configurations == paper.configurations
}

/// The shape of one trace; `paper` names it as the paper would.
pub fn of_trace(t: &TraceSummary, paper: bool) -> TraceShape {
    TraceShape {
        trace: format!("Q{} {}", t.top, t.world),
        sequence: second_level_text(t),
        reached: t.reached,
        steps: t.steps,
        paper: paper.then(|| {
            let sh = shape(t);
            if sh.exact {
                PaperShape::Exact
            } else if sh.functional {
                PaperShape::Functional
            } else {
                PaperShape::Other
            }
        }),
    }
}

/// The shapes of every trace of a run (none for the flat learner), named as
/// the paper would when `world` is the paper's.
pub fn of_run(s: &RunSummary, world: &WorldConfig) -> Vec<TraceShape> {
    let paper = is_paper_world(world);
    s.traces.iter().flatten().map(|t| of_trace(t, paper)).collect()
}

/// How often one shape of one trace occurred.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ShapeCount {
    pub sequence: String,
    pub reached: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub paper: Option<PaperShape>,
    /// Seeds whose trace had this shape.
    pub seeds: usize,
}

/// The shapes of each trace over seeds: one entry per trace ("Q9 World1",
/// in the order the traces first occur: Q9 before Q10, World1 before
/// World2), its shapes most common first (ties: by sequence, then
/// reached before not). `runs` gives each seed's shapes ([`of_run`]).
pub fn count<'a>(runs: impl IntoIterator<Item = &'a [TraceShape]>) -> Vec<(String, Vec<ShapeCount>)> {
    type Key = (String, bool, Option<PaperShape>);
    // Traces in the order they first occur (Q9 before Q10, World1 before World2).
    let mut by: Vec<(String, BTreeMap<Key, usize>)> = Vec::new();
    for shapes in runs {
        for t in shapes {
            let i = by.iter().position(|(name, _)| *name == t.trace).unwrap_or_else(|| {
                by.push((t.trace.clone(), BTreeMap::new()));
                by.len() - 1
            });
            *by[i].1.entry((t.sequence.clone(), t.reached, t.paper)).or_default() += 1;
        }
    }
    by.into_iter()
        .map(|(trace, m)| {
            let mut v: Vec<ShapeCount> = m
                .into_iter()
                .map(|((sequence, reached, paper), seeds)| ShapeCount { sequence, reached, paper, seeds })
                .collect();
            v.sort_by(|a, b| {
                b.seeds.cmp(&a.seeds).then_with(|| a.sequence.cmp(&b.sequence)).then_with(|| b.reached.cmp(&a.reached))
            });
            (trace, v)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::summary::TraceCommand;
    use crate::world::Light;

    fn trace(top: usize, world: &str, steps: u32, reached: bool, calls: &[usize]) -> TraceSummary {
        let mut commands = vec![TraceCommand { depth: 1, choice: top }];
        for &c in calls {
            commands.push(TraceCommand { depth: 2, choice: c });
            commands.push(TraceCommand { depth: 3, choice: 0 });
        }
        TraceSummary { top, world: world.into(), start: 10, light: Light::Blue, steps, reached, commands }
    }

    #[test]
    fn the_paper_names_its_shapes_and_other_worlds_get_none() {
        let t = trace(9, "World1", 8, true, &[11, 25]);
        let sh = of_trace(&t, true);
        assert_eq!((sh.trace.as_str(), sh.sequence.as_str(), sh.reached), ("Q9 World1", "Q11 Q25", true));
        assert_eq!(sh.paper, Some(PaperShape::Exact));
        assert_eq!(of_trace(&trace(9, "World1", 8, true, &[15, 25]), true).paper, Some(PaperShape::Functional));
        assert_eq!(of_trace(&trace(9, "World1", 30, false, &[15]), true).paper, Some(PaperShape::Other));
        assert_eq!(of_trace(&t, false).paper, None);
        assert!(is_paper_world(&WorldConfig::default()));
        assert!(!is_paper_world(&crate::presets::rooms_world()));
    }

    #[test]
    fn count_groups_by_trace_and_sorts_by_frequency() {
        let a = vec![of_trace(&trace(9, "World1", 8, true, &[11, 25]), false)];
        let b = [of_trace(&trace(9, "World1", 40, false, &[11]), false)];
        let c = a.clone();
        let t = count([&a[..], &b[..], &c[..]]);
        assert_eq!(t.len(), 1);
        assert_eq!(t[0].0, "Q9 World1");
        assert_eq!(
            t[0].1.iter().map(|c| (c.sequence.as_str(), c.reached, c.seeds)).collect::<Vec<_>>(),
            [("Q11 Q25", true, 2), ("Q11", false, 1)]
        );
        // Traces keep the order they occur in: Q9 before Q10, not by name.
        let run = [
            of_trace(&trace(9, "World1", 8, true, &[11, 25]), false),
            of_trace(&trace(10, "World1", 3, true, &[11]), false),
        ];
        let names: Vec<String> = count([&run[..]]).into_iter().map(|(name, _)| name).collect();
        assert_eq!(names, ["Q9 World1", "Q10 World1"]);
        // A shape round-trips through JSON (the page sends its rows' shapes back).
        let json = serde_json::to_string(&a).unwrap();
        assert_eq!(serde_json::from_str::<Vec<TraceShape>>(&json).unwrap(), a);
    }
}
