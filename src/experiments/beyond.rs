//! Beyond the paper: how long each learner setting trains before its greedy
//! policy is near the optimum, in the paper's world and in larger ones, and
//! whether the policy it ends with loops (docs/DESIGN.md §8). Pure: the
//! caller supplies the clock that times training and owns the threads.
//!
//! One seed is a [`run_seed`] (its [`SeedOutcome`]): train [`Schedule::every`] steps, evaluate the
//! greedy policy for [`Schedule::eval`] steps on a copy of the world, and
//! stop after two consecutive evaluations near the optimum
//! ([`optimum::near_optimal`]) or at [`Schedule::budget`]. The steps to threshold are those at
//! the first of the two passes; a seed that never gets there counts as the
//! budget.

use serde::Serialize;

use crate::config::{Config, Setting};
use crate::error::ConfigError;
use crate::optimum;
use crate::presets;
use crate::rules::RuleSet;
use crate::sim::Simulation;
use crate::world::Sensors;

/// A rollout that takes more than this many times the shortest path to
/// completion loops.
pub const LOOP_FACTOR: u64 = 10;

/// When to evaluate and when to give up, in primitive steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Schedule {
    pub budget: u64,
    pub every: u64,
    pub eval: u64,
}

impl Schedule {
    /// 30 M steps, an evaluation of 10,000 greedy steps every 50,000.
    pub const FULL: Schedule = Schedule { budget: 30_000_000, every: 50_000, eval: 10_000 };

    /// Every count scaled by `scale` (at least one step each).
    pub fn scaled(scale: f64) -> Schedule {
        let s = |n: u64| ((n as f64 * scale).round() as u64).max(1);
        Schedule { budget: s(Self::FULL.budget), every: s(Self::FULL.every), eval: s(Self::FULL.eval) }
    }
}

/// The worlds measured: the paper's, one corner layout of each larger grid
/// from `examples/worlds/` (start and panels in opposite corners), `rooms`,
/// `four-rooms` and the 12 × 12 and 16 × 16 four-room worlds of `examples/worlds/`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum World {
    Paper,
    Grid6x4,
    Grid8x5,
    Grid8x8,
    Rooms,
    FourRooms,
    Rooms12x12,
    Rooms16x16,
}

/// The paper-literal learner's budget in the worlds above 64 cells, as a
/// share of the schedule's: it has not reached the optimum of `four-rooms`
/// by 2 M steps, and 30 M would double the report's time.
pub const LARGE_PAPER_LITERAL_BUDGET: f64 = 1.0 / 6.0;

impl World {
    pub const ALL: [World; 8] = [
        World::Paper,
        World::Grid6x4,
        World::Grid8x5,
        World::Grid8x8,
        World::Rooms,
        World::FourRooms,
        World::Rooms12x12,
        World::Rooms16x16,
    ];

    /// Whether it has more than 64 cells.
    pub fn large(self) -> bool {
        matches!(self, World::FourRooms | World::Rooms12x12 | World::Rooms16x16)
    }

    /// The steps a seed may train under `setting` before it counts as
    /// never reaching the optimum: the schedule's, but
    /// [`LARGE_PAPER_LITERAL_BUDGET`] of it for the paper-literal learner in
    /// a large world.
    pub fn budget(self, setting: Setting, schedule: Schedule) -> u64 {
        if self.large() && setting == Setting::PAPER_LITERAL {
            ((schedule.budget as f64 * LARGE_PAPER_LITERAL_BUDGET).round() as u64).max(schedule.every)
        } else {
            schedule.budget
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            World::Paper => "paper (5×3, eq16)",
            World::Grid6x4 => "6×4",
            World::Grid8x5 => "8×5",
            World::Grid8x8 => "8×8",
            World::Rooms => "rooms (8×8, walls)",
            World::FourRooms => "four-rooms (11×11)",
            World::Rooms12x12 => "four rooms, 12×12",
            World::Rooms16x16 => "four rooms, 16×16",
        }
    }

    /// The file or preset it comes from.
    pub fn source(self) -> &'static str {
        match self {
            World::Paper => "preset eq16",
            World::Grid6x4 => "examples/worlds/6x4-opposite-free.json",
            World::Grid8x5 => "examples/worlds/8x5-opposite-free.json",
            World::Grid8x8 => "examples/worlds/8x8-opposite-free.json",
            World::Rooms => "preset rooms",
            World::FourRooms => "preset four-rooms",
            World::Rooms12x12 => "examples/worlds/12x12-rooms.json",
            World::Rooms16x16 => "examples/worlds/16x16-rooms.json",
        }
    }

    /// The world's experiment under `setting`, with `seed`.
    pub fn config(self, setting: Setting, seed: u64) -> Config {
        let doc = match self {
            World::Grid6x4 => Some(include_str!("../../examples/worlds/6x4-opposite-free.json")),
            World::Grid8x5 => Some(include_str!("../../examples/worlds/8x5-opposite-free.json")),
            World::Grid8x8 => Some(include_str!("../../examples/worlds/8x8-opposite-free.json")),
            World::Rooms12x12 => Some(include_str!("../../examples/worlds/12x12-rooms.json")),
            World::Rooms16x16 => Some(include_str!("../../examples/worlds/16x16-rooms.json")),
            World::Paper | World::Rooms | World::FourRooms => None,
        };
        let preset = match self {
            World::Paper => "eq16",
            World::FourRooms => "four-rooms",
            _ => "rooms",
        };
        let mut c = match doc {
            Some(d) => Config::from_json(d).expect("the example worlds are valid"),
            None => presets::preset(preset).expect("the presets exist"),
        };
        c.seed = seed;
        c.under(setting)
    }
}

/// Where a trial's training time comes from: the CLI's wall clock, a test's
/// counter.
pub trait Clock {
    /// Seconds since some fixed moment.
    fn seconds(&self) -> f64;
}

/// One seed of one world under one setting.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SeedOutcome {
    pub world: World,
    pub setting: Setting,
    pub seed: u64,
    /// Steps to the first of two consecutive passes; `None` when the budget ran out.
    pub reached_at: Option<u64>,
    /// Training seconds up to `reached_at` (the whole budget's when never reached).
    pub seconds_to_threshold: f64,
    pub steps_trained: u64,
    pub seconds_trained: f64,
    pub optimum: f64,
    /// The last evaluation's greedy reward per step.
    pub final_greedy: f64,
    /// A (configuration, light index) from whose start the final greedy
    /// policy does not complete within [`LOOP_FACTOR`] × the shortest path.
    pub loops_in: Option<(usize, usize)>,
    /// The steps it could train ([`World::budget`]).
    pub budget: u64,
}

impl SeedOutcome {
    /// Steps to threshold, the budget for a seed that never got there.
    pub fn steps_to_threshold(&self) -> u64 {
        self.reached_at.unwrap_or(self.budget)
    }
}

/// A world with its optimum reward per step, solved once for every seed and
/// setting (they change neither the world nor the rules).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    pub world: World,
    pub optimum: f64,
}

impl Target {
    pub fn new(world: World) -> Result<Target, ConfigError> {
        let config = world.config(Setting::PAPER_LITERAL, 1);
        let rules = &config.phases.last().expect("a configuration has a phase").rules;
        Ok(Target { world, optimum: optimum::optimal_reward_per_step(&config.world, rules)? })
    }
}

/// Trains one seed as the module documentation says, timing only training.
pub fn run_seed(
    target: &Target,
    setting: Setting,
    seed: u64,
    schedule: Schedule,
    clock: &dyn Clock,
) -> Result<SeedOutcome, ConfigError> {
    let Target { world, optimum } = *target;
    let config = world.config(setting, seed);
    let rules = config.phases.last().expect("a configuration has a phase").rules.clone();
    let mut sim = Simulation::new(&config)?;
    let mut trained = 0.0;
    let mut streak: Option<(u64, f64)> = None;
    let mut reached = None;
    let mut final_greedy = f64::NAN;
    let budget = world.budget(setting, schedule);
    while sim.steps() < budget {
        let n = schedule.every.min(budget - sim.steps());
        let t0 = clock.seconds();
        sim.run(n);
        trained += clock.seconds() - t0;
        final_greedy = sim.greedy_reward_per_step(schedule.eval);
        if optimum::near_optimal(final_greedy, optimum) {
            match streak {
                Some(first) => {
                    reached = Some(first);
                    break;
                }
                None => streak = Some((sim.steps(), trained)),
            }
        } else {
            streak = None;
        }
    }
    Ok(SeedOutcome {
        world,
        setting,
        seed,
        reached_at: reached.map(|(s, _)| s),
        seconds_to_threshold: reached.map_or(trained, |(_, t)| t),
        steps_trained: sim.steps(),
        seconds_trained: trained,
        optimum,
        final_greedy,
        loops_in: loops_in(&sim, &rules),
        budget,
    })
}

/// The shortest number of steps from the start to completing the task in
/// `configuration` under light `light_index` (at least one: completion is
/// judged on arrival), or `None` when no reachable cell completes it.
pub fn shortest_completion(sim: &Simulation, rules: &RuleSet, configuration: usize, light_index: usize) -> Option<u64> {
    let w = sim.world();
    let light = w.config().lights[light_index];
    let dist = w.config().distances_from(w.config().start);
    dist.iter()
        .enumerate()
        .filter_map(|(cell, d)| d.map(|d| (cell as u32, d)))
        .filter(|&(cell, _)| rules.judge(Sensors { light, floor: w.floor_at(configuration, cell), position: cell }).1)
        .map(|(_, d)| u64::from(d.max(1)))
        .min()
}

/// The first (configuration, light index) from whose start the greedy policy
/// does not complete within [`LOOP_FACTOR`] × the shortest path; `None` when
/// it completes from every one (or the learner is not nested).
pub fn loops_in(sim: &Simulation, rules: &RuleSet) -> Option<(usize, usize)> {
    let n = sim.nested()?;
    let start = sim.world().config().start;
    for configuration in 0..sim.world().config().configurations.len() {
        for light in 0..sim.world().config().lights.len() {
            let Some(shortest) = shortest_completion(sim, rules, configuration, light) else { continue };
            let mut world = sim.world().clone();
            world.place(start, configuration, light).expect("the start is a free cell");
            let done = crate::with_nested!(n, |n| {
                let mut rt = n.runtime.fresh_copy();
                (0..LOOP_FACTOR * shortest).any(|_| n.greedy_step(&mut rt, &mut world, rules, &mut ()).completed)
            });
            if !done {
                return Some((configuration, light));
            }
        }
    }
    None
}

/// What the report shows for one world under one setting.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Row {
    pub world: World,
    pub setting: Setting,
    pub seeds: usize,
    pub reached: usize,
    /// Quartiles of the steps to threshold (budget for seeds never there).
    pub steps: [f64; 3],
    /// Quartiles of the training seconds to threshold.
    pub seconds: [f64; 3],
    pub loops: usize,
}

/// The 25th, 50th and 75th percentiles (linear interpolation between order
/// statistics); NaN for no values.
pub fn quartiles(values: &[f64]) -> [f64; 3] {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_by(f64::total_cmp);
    let at = |q: f64| {
        if v.is_empty() {
            return f64::NAN;
        }
        let pos = q * (v.len() - 1) as f64;
        let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
        v[lo] + (v[hi] - v[lo]) * (pos - lo as f64)
    };
    [at(0.25), at(0.5), at(0.75)]
}

/// One row per (world, setting) present in `outcomes`, in [`World::ALL`] ×
/// [`Setting::ALL`] order.
pub fn rows(outcomes: &[SeedOutcome]) -> Vec<Row> {
    let mut rows = Vec::new();
    for world in World::ALL {
        for setting in Setting::ALL {
            let o: Vec<&SeedOutcome> = outcomes.iter().filter(|o| o.world == world && o.setting == setting).collect();
            if o.is_empty() {
                continue;
            }
            let steps: Vec<f64> = o.iter().map(|o| o.steps_to_threshold() as f64).collect();
            let seconds: Vec<f64> = o.iter().map(|o| o.seconds_to_threshold).collect();
            rows.push(Row {
                world,
                setting,
                seeds: o.len(),
                reached: o.iter().filter(|o| o.reached_at.is_some()).count(),
                steps: quartiles(&steps),
                seconds: quartiles(&seconds),
                loops: o.iter().filter(|o| o.loops_in.is_some()).count(),
            });
        }
    }
    rows
}

/// For `world`: the paper-literal median over the recommended one, of the
/// steps and of the training seconds to threshold.
pub fn speedup(rows: &[Row], world: World) -> Option<(f64, f64)> {
    let get = |s: Setting| rows.iter().find(|r| r.world == world && r.setting == s);
    let (p, r) = (get(Setting::PAPER_LITERAL)?, get(Setting::RECOMMENDED)?);
    Some((p.steps[1] / r.steps[1], p.seconds[1] / r.seconds[1]))
}
