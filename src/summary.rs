//! One finished run as the JSON object scripts read (`nestedq run --json`).

use serde::Serialize;

use crate::choices::{self, Choice};
use crate::config::{Config, LearnerKind};
use crate::inspect::{self, default_light_index};
use crate::sim::Simulation;
use crate::stats::Stats;
use crate::world::Light;

/// Steps of the frozen greedy rollout behind `greedy_reward_per_step`.
pub const GREEDY_STEPS: u64 = 10_000;

#[derive(Debug, Clone, Serialize)]
pub struct ChoiceSummary {
    pub id: Choice,
    pub name: String,
    pub description: String,
    /// Over the whole run.
    pub invocations: u64,
    pub successes: u64,
    /// Mean performance over the last 10% of training (`null`: not invoked then).
    pub mean_performance: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct BottomUp {
    /// B^u in the start state, every choice.
    pub values: Vec<f64>,
    /// The choice with the largest B among those the top level may choose there.
    pub argmax: Choice,
}

#[derive(Debug, Clone, Serialize)]
pub struct BottomUpPair {
    pub blue: BottomUp,
    pub green: BottomUp,
}

#[derive(Debug, Clone, Serialize)]
pub struct TraceCommand {
    pub depth: usize,
    pub choice: Choice,
}

#[derive(Debug, Clone, Serialize)]
pub struct TraceSummary {
    pub top: Choice,
    pub world: String,
    pub start: u32,
    pub light: Light,
    pub steps: u32,
    pub reached: bool,
    pub commands: Vec<TraceCommand>,
}

impl TraceSummary {
    /// The table as the paper prints it ([`inspect::trace_table`]).
    pub fn table(&self) -> String {
        inspect::trace_table(self.commands.iter().map(|c| (c.depth, c.choice)), self.reached)
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct RunSummary {
    pub seed: u64,
    pub steps: u64,
    pub preset: Option<String>,
    pub learner: LearnerKind,
    /// Mean r_EXT per primitive step over the last 10% of training.
    pub reward_per_step: f64,
    /// Mean r_EXT per step over 10,000 greedy steps, learning frozen.
    pub greedy_reward_per_step: f64,
    /// The best achievable reward per step under the final rules
    /// ([`crate::optimum`]); `null` when the world is too large to solve.
    pub optimum_reward_per_step: Option<f64>,
    pub completions: u64,
    /// [`Simulation::checksum`] at the end of training, 16 hex digits: the
    /// page shows the same value after the same steps of the same link.
    pub checksum: String,
    pub choices: Vec<ChoiceSummary>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bottom_up: Option<BottomUpPair>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub traces: Option<Vec<TraceSummary>>,
}

/// Runs `config` for all its phases and summarises it.
pub fn run(config: &Config) -> Result<(Simulation, RunSummary), crate::ConfigError> {
    run_reporting(config, |_| {})
}

/// Steps between two calls of a [`run_reporting`] callback.
pub const REPORT_EVERY: u64 = 100_000;

/// [`run`], calling `progress` with the number of steps just taken after every
/// [`REPORT_EVERY`] steps or fewer (the CLI's progress bars). Running in
/// chunks does not change the run.
pub fn run_reporting(
    config: &Config,
    mut progress: impl FnMut(u64),
) -> Result<(Simulation, RunSummary), crate::ConfigError> {
    let mut sim = Simulation::new(config)?;
    let total = config.total_steps();
    let mut run = |sim: &mut Simulation, mut steps: u64| {
        while steps > 0 {
            let n = steps.min(REPORT_EVERY);
            sim.run(n);
            progress(n);
            steps -= n;
        }
    };
    run(&mut sim, total - total / 10);
    let window = sim.stats().clone();
    run(&mut sim, total / 10);
    let summary = summarize(&sim, &window);
    Ok((sim, summary))
}

/// Summarises `sim`, taking "the last 10%" to be everything since `window`.
pub fn summarize(sim: &Simulation, window: &Stats) -> RunSummary {
    let stats = sim.stats();
    let config = sim.config();
    let choices = (0..stats.invocations.len())
        .map(|u| ChoiceSummary {
            id: u,
            name: choices::name(u),
            description: choices::description(u),
            invocations: stats.invocations[u],
            successes: stats.successes[u],
            mean_performance: stats.window(window, u).mean_performance,
        })
        .collect();
    let (bottom_up, traces) = match sim.nested() {
        Some(n) => {
            let world = sim.world();
            let bu = |light| {
                let x = inspect::start_state(world, light, world.configuration());
                let values = n.b_row(x).to_vec();
                let avail = n.model().available(x, 0, crate::mask::Mask::EMPTY);
                let argmax = (0..values.len())
                    .filter(|&u| avail.has(u))
                    .fold(None, |best: Option<Choice>, u| match best {
                        Some(b) if values[b] >= values[u] => Some(b),
                        _ => Some(u),
                    })
                    .unwrap_or(0);
                BottomUp { values, argmax }
            };
            let mut traces = Vec::new();
            for top in [choices::FIND_BLUE, choices::FIND_GREEN].into_iter().filter(|&t| t < n.model().choices) {
                for c in 0..world.config().configurations.len() {
                    let light = default_light_index(world, top);
                    let t = inspect::trace(n, world, sim.rules(), top, c, world.config().start, light)
                        .expect("the start cell and configurations are valid");
                    traces.push(TraceSummary {
                        top,
                        world: t.world,
                        start: t.start,
                        light: t.light,
                        steps: t.steps,
                        reached: t.reached,
                        commands: t
                            .commands
                            .iter()
                            .map(|c| TraceCommand { depth: c.depth, choice: c.choice })
                            .collect(),
                    });
                }
            }
            (Some(BottomUpPair { blue: bu(Light::Blue), green: bu(Light::Green) }), Some(traces))
        }
        None => (None, None),
    };
    RunSummary {
        seed: config.seed,
        steps: stats.steps,
        preset: config.preset.clone(),
        learner: config.learner.kind,
        reward_per_step: stats.reward_per_step_since(window),
        greedy_reward_per_step: sim.greedy_reward_per_step(GREEDY_STEPS),
        optimum_reward_per_step: crate::optimum::optimal_reward_per_step(&config.world, sim.rules()).ok(),
        completions: sim.completions(),
        checksum: format!("{:016x}", sim.checksum()),
        choices,
        bottom_up,
        traces,
    }
}
