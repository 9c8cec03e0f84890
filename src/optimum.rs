//! The best achievable long-run average external reward per primitive step in a
//! world (docs/DESIGN.md §1 "Reference optima"), the yardstick a learner's figure is
//! quoted against.
//!
//! The agent senses (light, floor under it, position) and may remember what it
//! has seen, so it plans over *beliefs*: a decision state is (position, light
//! index, set of configurations consistent with every floor seen since the
//! configuration was last re-drawn), a bitmask of at most 16 configurations.
//! The prior is uniform, so the belief is just the set. The agent starts at the
//! start cell under the first light knowing `initial_configuration` (a learner
//! trained long on a fixed or alternating schedule effectively knows it; under
//! random switching it only changes the transient). One step is exactly
//! [`World::step`]: move (off the edge = stay), observe the arrival floor (which
//! splits the set, with probability |part|/|set|), take `rules.judge` of the
//! arrival sensors, then if completed advance the light, re-draw the set
//! (random: every configuration; alternate: each member's successor; fixed:
//! unchanged), place the animat (start / stay / uniform cell) and observe the
//! floor it lands on. Only belief states reachable from the start are built.
//!
//! The average-reward optimality equation is solved by relative value
//! iteration with the aperiodicity transform h ← h + τ(Th − h), τ = ½. For any
//! h, min(Th − h) ≤ gain ≤ max(Th − h) when the gain is the same from every
//! state; iteration stops once that span is below 1e-10 and returns its
//! midpoint. If it is not (the world has closed classes of different gain, e.g.
//! a light that can never be completed), Th − h still converges state by state
//! and the start state's value is returned once it stops moving.
//!
//! Worlds with more than [`MAX_BELIEF_STATES`] reachable belief states are
//! refused (a `world` error) before any solving: 64 cells × 32 lights × 2^16
//! sets would be 134 M. The paper's world has at most 15 × 2 × 3 = 90.

use std::collections::HashMap;

use crate::error::ConfigError;
use crate::rules::RuleSet;
use crate::world::{Action, Floor, Placement, Sensors, Switching, World, WorldConfig};

/// How far below the optimum a greedy reward per step may be and still be
/// near-optimal ([`near_optimal`]), where that is the stricter test.
pub const NEAR_WITHIN: f64 = 0.05;
/// The share of the way from −1 (never completing under eq16-like rules)
/// to the optimum that a near-optimal policy covers, where that is stricter.
pub const NEAR_SHARE: f64 = 0.8;

/// The least greedy reward per step that counts as near-optimal beside
/// `optimum`: `optimum − 0.05`, or 80 % of the way from −1 to the optimum
/// where that is higher. In a large world the optimum lies near −1 (−0.81
/// in `four-rooms`), where a fixed 0.05 would pass a policy that completes
/// the task a third less often than it could.
pub fn near_optimal_threshold(optimum: f64) -> f64 {
    (optimum - NEAR_WITHIN).max(-1.0 + NEAR_SHARE * (optimum + 1.0))
}

/// Whether a greedy reward per step is near-optimal: the one definition
/// `reproduce --beyond`, the claims and the page's Seeds panel use.
pub fn near_optimal(greedy: f64, optimum: f64) -> bool {
    greedy >= near_optimal_threshold(optimum)
}

/// Most reachable belief states solved (about 210 bytes each while solving).
pub const MAX_BELIEF_STATES: usize = 1_000_000;
/// Most sweeps of value iteration before giving up.
pub const MAX_SWEEPS: usize = 100_000;
/// Most outcome evaluations (sweeps × outcomes) spent solving: a few seconds
/// natively, so no world, however large, makes a caller wait for long.
pub const MAX_WORK: u64 = 4_000_000_000;

/// How much a caller lets the solver spend; the page uses a smaller one
/// ([`Budget::INTERACTIVE`]) so it never stalls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Budget {
    pub states: usize,
    pub work: u64,
}

impl Budget {
    pub const DEFAULT: Budget = Budget { states: MAX_BELIEF_STATES, work: MAX_WORK };
    /// Well under a second in a browser.
    pub const INTERACTIVE: Budget = Budget { states: 50_000, work: 100_000_000 };
}
const TAU: f64 = 0.5;
const TOLERANCE: f64 = 1e-10;
/// Marks an outcome that leads to a post-completion node, not a decision state.
const NODE: u32 = 1 << 31;

/// The belief MDP: decision states, and post-completion nodes (light, re-drawn
/// set, placement) shared by every completion that leads to them.
#[derive(Default)]
struct Model {
    states: Vec<(u32, usize, u32)>,
    index: HashMap<(u32, usize, u32), u32>,
    nodes: HashMap<(u32, usize, u32), u32>,
    /// Outcomes (probability, reward, target) of state s, action a: the range
    /// `out_start[5s + a] .. out_start[5s + a + 1]`.
    out_start: Vec<usize>,
    outcomes: Vec<(f64, f64, u32)>,
    /// Node k leads to decision states (probability, state) in
    /// `node_start[k] .. node_start[k + 1]`.
    node_start: Vec<usize>,
    node_out: Vec<(f64, u32)>,
    max_states: usize,
}

impl Model {
    fn state(&mut self, pos: u32, light: usize, set: u32) -> Result<u32, ConfigError> {
        if let Some(&i) = self.index.get(&(pos, light, set)) {
            return Ok(i);
        }
        if self.states.len() >= self.max_states {
            let message = format!("more than {} belief states are reachable; too many to solve", self.max_states);
            return Err(ConfigError::new("world", message));
        }
        self.states.push((pos, light, set));
        self.index.insert((pos, light, set), self.states.len() as u32 - 1);
        Ok(self.states.len() as u32 - 1)
    }

    /// The node for landing on `places` under `light` with configurations
    /// `drawn` possible, then seeing the floor; `key` tells nodes apart.
    fn node(&mut self, key: (u32, usize, u32), places: &[(f64, u32)], masks: &[[u32; 3]]) -> Result<u32, ConfigError> {
        let (_, light, drawn) = key;
        if let Some(&k) = self.nodes.get(&key) {
            return Ok(k | NODE);
        }
        for &(pq, q) in places {
            for g in Floor::ALL {
                let seen = drawn & masks[q as usize][g as usize];
                if seen != 0 {
                    let s = self.state(q, light, seen)?;
                    self.node_out.push((pq * seen.count_ones() as f64 / drawn.count_ones() as f64, s));
                }
            }
        }
        self.nodes.insert(key, self.nodes.len() as u32);
        self.node_start.push(self.node_out.len());
        Ok((self.nodes.len() as u32 - 1) | NODE)
    }
}

fn build(config: &WorldConfig, rules: &RuleSet, max_states: usize) -> Result<Model, ConfigError> {
    let world = World::new(config, 0)?;
    let (cells, n, lights) = (config.cells(), config.configurations.len(), config.lights.len());
    // masks[cell][floor]: the configurations with that floor at that cell.
    let mut masks = vec![[0u32; 3]; cells];
    for (q, m) in masks.iter_mut().enumerate() {
        (0..n).for_each(|c| m[world.floor_at(c, q as u32) as usize] |= 1 << c);
    }
    // A random placement draws among the free cells reachable from the start.
    let free = config.reachable();
    let anywhere: Vec<(f64, u32)> = free.iter().map(|&q| (1.0 / free.len() as f64, q)).collect();
    let mut m = Model { out_start: vec![0], node_start: vec![0], max_states, ..Model::default() };
    m.state(config.start, 0, 1 << config.initial_configuration)?;
    let mut i = 0;
    while i < m.states.len() {
        let (pos, li, set) = m.states[i];
        for a in Action::ALL {
            let to = world.target(pos, a);
            for f in Floor::ALL {
                let part = set & masks[to as usize][f as usize];
                if part == 0 {
                    continue;
                }
                let p = part.count_ones() as f64 / set.count_ones() as f64;
                let (r, done) = rules.judge(Sensors { light: config.lights[li], floor: f, position: to });
                let target = if !done {
                    m.state(to, li, part)?
                } else {
                    let drawn = match config.switching {
                        Switching::Random => (1u32 << n) - 1,
                        Switching::Alternate => {
                            (0..n).filter(|c| part >> c & 1 == 1).fold(0, |s, c| s | 1 << ((c + 1) % n))
                        }
                        Switching::Fixed => part,
                    };
                    let light = (li + 1) % lights;
                    match config.after_completion {
                        Placement::Start => m.node((0, light, drawn), &[(1.0, config.start)], &masks)?,
                        Placement::Stay => m.node((to, light, drawn), &[(1.0, to)], &masks)?,
                        Placement::Random => m.node((0, light, drawn), &anywhere, &masks)?,
                    }
                };
                m.outcomes.push((p, r, target));
            }
            m.out_start.push(m.outcomes.len());
        }
        i += 1;
    }
    Ok(m)
}

/// The best long-run average r_EXT per primitive step achievable in `world`
/// under `rules` by an agent that remembers what it has seen (see the module
/// documentation). Errors name the offending field, or `world` if the belief
/// space is too large or value iteration does not settle.
pub fn optimal_reward_per_step(world: &WorldConfig, rules: &RuleSet) -> Result<f64, ConfigError> {
    optimal_reward_per_step_within(world, rules, Budget::DEFAULT)
}

/// [`optimal_reward_per_step`] spending at most `budget`.
pub fn optimal_reward_per_step_within(
    world: &WorldConfig,
    rules: &RuleSet,
    budget: Budget,
) -> Result<f64, ConfigError> {
    world.validate()?;
    rules.validate("rules", world.cells())?;
    let m = build(world, rules, budget.states.min(MAX_BELIEF_STATES))?;
    let n = m.states.len();
    let (mut h, mut next, mut last) = (vec![0.0; n], vec![0.0; n], vec![f64::INFINITY; n]);
    let mut u = vec![0.0; m.nodes.len()];
    let per_sweep = (m.outcomes.len() + m.node_out.len()).max(1) as u64;
    let sweeps = (budget.work / per_sweep).min(MAX_SWEEPS as u64);
    for _ in 0..sweeps {
        for (k, uk) in u.iter_mut().enumerate() {
            *uk = m.node_out[m.node_start[k]..m.node_start[k + 1]].iter().map(|&(p, s)| p * h[s as usize]).sum();
        }
        let value = |t: u32| if t & NODE != 0 { u[(t & !NODE) as usize] } else { h[t as usize] };
        let (mut lo, mut hi, mut moved) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
        for s in 0..n {
            let best = (0..Action::COUNT)
                .map(|a| {
                    let range = m.out_start[5 * s + a]..m.out_start[5 * s + a + 1];
                    m.outcomes[range].iter().map(|&(p, r, t)| p * (r + value(t))).sum::<f64>()
                })
                .fold(f64::NEG_INFINITY, f64::max);
            let d = best - h[s];
            (lo, hi, moved) = (lo.min(d), hi.max(d), moved.max((d - last[s]).abs()));
            last[s] = d;
            next[s] = h[s] + TAU * d;
        }
        if hi - lo < TOLERANCE {
            return Ok(0.5 * (lo + hi));
        }
        if moved < TOLERANCE * 1e-3 {
            return Ok(last[0]); // several gains: the start state's
        }
        let base = next[0];
        next.iter_mut().for_each(|x| *x -= base);
        std::mem::swap(&mut h, &mut next);
    }
    Err(ConfigError::new("world", format!("value iteration did not settle within {sweeps} sweeps (the work budget)")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;
    use crate::rules::{Completion, Rule};
    use crate::world::{Colour, Configuration, Light, Panel};

    fn close(got: f64, want: f64) {
        assert!((got - want).abs() < 1e-6, "got {got}, want {want}");
    }

    #[test]
    fn eq16_with_reset_to_start_has_optimum_minus_one_fifth() {
        close(optimal_reward_per_step(&WorldConfig::default(), &presets::eq16()).unwrap(), -0.2);
    }

    #[test]
    fn eq16_without_reset_has_optimum_one_seventh() {
        let world = WorldConfig { after_completion: Placement::Stay, ..WorldConfig::default() };
        close(optimal_reward_per_step(&world, &presets::eq16()).unwrap(), 1.0 / 7.0);
    }

    #[test]
    fn eq18_with_reset_has_optimum_zero() {
        close(optimal_reward_per_step(&WorldConfig::default(), &presets::eq18()).unwrap(), 0.0);
    }

    /// 3 × 1 corridor, start in the middle, a blue panel at cell 0 (A) or 2 (B),
    /// fair coin per task, blue light always, +4 on blue else −1. Best: look
    /// left (1 step, +4) and, if white, walk right twice (3 steps, −1 −1 +4):
    /// (½·4 + ½·2) / (½·1 + ½·3) = 3 / 2. It needs memory: at cell 1 on white
    /// a reactive agent cannot tell whether it has already looked left.
    fn corridor(switching: Switching) -> (WorldConfig, RuleSet) {
        let blue_at =
            |name: &str, cell| Configuration { name: name.into(), panels: vec![Panel { cell, colour: Colour::Blue }] };
        let world = WorldConfig {
            width: 3,
            height: 1,
            start: 1,
            configurations: vec![blue_at("A", 0), blue_at("B", 2)],
            lights: vec![Light::Blue],
            switching,
            ..WorldConfig::default()
        };
        let rule = Rule { light: None, floor: Some(Floor::Blue), position: None, reward: 4.0, completes: false };
        (world, RuleSet { rules: vec![rule], default_reward: -1.0, completion: Completion::FloorMatchesLight })
    }

    #[test]
    fn corridor_search_earns_three_halves_and_four_once_the_panel_stays_put() {
        let (world, rules) = corridor(Switching::Random);
        close(optimal_reward_per_step(&world, &rules).unwrap(), 1.5);
        let (world, rules) = corridor(Switching::Fixed);
        close(optimal_reward_per_step(&world, &rules).unwrap(), 4.0);
    }

    /// Under blue, standing on cell 1 pays +5 forever; completing at cell 0
    /// turns the light green for good, and there is no green panel (−1).
    #[test]
    fn world_with_unequal_closed_classes_reports_the_start_gain() {
        let (mut world, mut rules) = corridor(Switching::Fixed);
        world.lights = vec![Light::Blue, Light::Green];
        rules.rules.insert(
            0,
            Rule { light: Some(Light::Blue), floor: None, position: Some(1), reward: 5.0, completes: false },
        );
        close(optimal_reward_per_step(&world, &rules).unwrap(), 5.0);
    }

    #[test]
    fn world_with_too_many_belief_states_is_refused() {
        let world = WorldConfig {
            width: 8,
            height: 8,
            start: 63,
            configurations: (0..16)
                .map(|c| Configuration {
                    name: format!("C{c}"),
                    panels: vec![Panel { cell: c * 4, colour: Colour::Blue }],
                })
                .collect(),
            lights: vec![Light::Blue],
            ..WorldConfig::default()
        };
        let err = optimal_reward_per_step(&world, &presets::eq16()).unwrap_err();
        assert_eq!(err.field, "world");
    }

    #[test]
    fn the_interactive_budget_refuses_what_it_cannot_finish() {
        let (world, rules) = corridor(Switching::Random);
        let tiny = Budget { states: 3, work: u64::MAX };
        assert!(optimal_reward_per_step_within(&world, &rules, tiny).unwrap_err().message.contains("more than 3"));
        let broke = Budget { states: MAX_BELIEF_STATES, work: 10 };
        assert!(optimal_reward_per_step_within(&world, &rules, broke).unwrap_err().message.contains("work budget"));
        let eq16 = optimal_reward_per_step_within(&WorldConfig::default(), &presets::eq16(), Budget::INTERACTIVE);
        close(eq16.unwrap(), -0.2);
    }
}
