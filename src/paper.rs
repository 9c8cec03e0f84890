//! The paper's claims about its own world (DESIGN §4), as checks on a run.
//! These know the paper's numbering (Q9 find blue panel, Q10 find green
//! panel, Q11 position 0, Q25 position 14) and only make sense in its world.

use serde::Serialize;

use crate::choices::Choice;
use crate::summary::{RunSummary, TraceSummary};

pub const FIND_BLUE: Choice = 9;
pub const FIND_GREEN: Choice = 10;
pub const POSITION_0: Choice = 11;
pub const POSITION_14: Choice = 25;
pub const NO_LIGHT: Choice = 5;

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

pub fn shape(t: &TraceSummary) -> Shape {
    let near = target_at_zero(t);
    let steps = if near { 2 } else { 8 };
    let depth = t.commands.iter().map(|c| c.depth).max().unwrap_or(0);
    let functional = t.reached && t.steps == steps && depth >= 3;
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
pub fn shapes(s: &RunSummary) -> Vec<(String, Shape)> {
    s.traces
        .iter()
        .flatten()
        .filter(|t| (t.top == FIND_BLUE || t.top == FIND_GREEN) && (t.world == "World1" || t.world == "World2"))
        .map(|t| (format!("Q{} {}", t.top, t.world), shape(t)))
        .collect()
}

/// How many of the four traces have the functional shape.
pub fn functional_count(s: &RunSummary) -> usize {
    shapes(s).iter().filter(|(_, sh)| sh.functional).count()
}

/// How many of the four traces are exactly the paper's tables.
pub fn exact_count(s: &RunSummary) -> usize {
    shapes(s).iter().filter(|(_, sh)| sh.exact).count()
}

pub const POSITION_4: Choice = 15;
pub const POSITION_9: Choice = 20;

/// §3.2 (Fig. 9): whether Q15 (from 14, under the blue light that cues it) or
/// Q25 (from 4, under green) calls Q20 — the cell between 4 and 14 — and then
/// needs a single further step of its own, in a `routes` run.
pub fn routes_built_on_9(sim: &crate::Simulation) -> bool {
    let Some(n) = sim.nested() else { return false };
    let w = sim.world();
    let light = |l| w.config().light_index(l).unwrap_or(0);
    [(POSITION_4, 14, light(crate::world::Light::Blue)), (POSITION_14, 4, light(crate::world::Light::Green))]
        .iter()
        .any(|&(skill, from, light)| {
            let Ok(t) = crate::inspect::trace(n, w, sim.rules(), skill, 0, from, light) else { return false };
            let calls = t.second_level();
            t.reached
                && calls.first() == Some(&POSITION_9)
                && calls.len() == 2
                && crate::choices::is_primitive(calls[1])
        })
}

/// When a choice was mastered, from its performance curve (Figs. 5–6): the
/// first step from which the mean performance over the next `WINDOW` buckets
/// has covered three quarters of the way from its first level (the first
/// `WINDOW` buckets) to its final level (the last tenth of the curve).
/// Scale-free, so skills of different path lengths compare fairly. `None` if
/// it never performed or never improved.
pub fn mastery_step(curve: &[crate::history::Point]) -> Option<u64> {
    const WINDOW: usize = 8;
    let mean = |ps: &[crate::history::Point]| {
        let (n, s) = ps.iter().fold((0u64, 0.0), |(n, s), p| (n + p.count, s + p.mean.unwrap_or(0.0) * p.count as f64));
        (n > 0).then(|| s / n as f64)
    };
    if curve.len() < 2 * WINDOW {
        return None;
    }
    let first = mean(&curve[..WINDOW])?;
    let fin = mean(&curve[curve.len() - curve.len() / 10..])?;
    if fin <= first {
        return None;
    }
    (0..curve.len() - WINDOW)
        .find(|&i| mean(&curve[i..i + WINDOW]).is_some_and(|m| (m - first) >= 0.75 * (fin - first)))
        .map(|i| curve[i].start)
}
