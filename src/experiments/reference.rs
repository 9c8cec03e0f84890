//! The optimum reward per step of each task: the reference the report reads
//! the greedy rewards against.

use crate::presets;
use crate::world::Placement;

/// The optimum reward per step of each task (relative value iteration over
/// the belief, [`crate::optimum`]), for the report's reference table.
pub fn optimum_table() -> Vec<(String, Option<f64>)> {
    let mut out = Vec::new();
    let mut add = |label: &str, preset: &str, placement: Option<Placement>| {
        let mut c = presets::preset(preset).expect("the presets exist");
        if let Some(p) = placement {
            c.world.after_completion = p;
        }
        let rules = &c.phases.last().expect("presets have phases").rules;
        out.push((label.to_string(), crate::optimum::optimal_reward_per_step(&c.world, rules).ok()));
    };
    add("eq16 (Eq. 16), reset to start after completion (the default)", "eq16", None);
    add("eq16, no reset (`stay`)", "eq16", Some(Placement::Stay));
    add("eq16, reset to a random cell", "eq16", Some(Placement::Random));
    add("eq17 (Eq. 17)", "eq17", None);
    add("eq18 (Eq. 18), also the second phase of transfer", "eq18", None);
    add("routes (§3.2)", "routes", None);
    out
}
