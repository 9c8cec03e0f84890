//! Running counts of what each choice did: invocations, successes and the
//! performance it returned (Figs. 5–6), plus the external reward so far.

use serde::{Deserialize, Serialize};

use crate::history::History;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Stats {
    /// Primitive steps taken.
    pub steps: u64,
    /// Σ r_EXT over those steps.
    pub reward_sum: f64,
    /// Per choice: how often it was invoked (at any level).
    pub invocations: Vec<u64>,
    /// Per choice: invocations that reached the feature (primitives always do).
    pub successes: Vec<u64>,
    /// Per choice: Σ of the performance (r_LOW) it returned.
    pub performance_sum: Vec<f64>,
    pub history: History,
}

/// What a choice did between two snapshots of [`Stats`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ChoiceWindow {
    pub invocations: u64,
    pub successes: u64,
    /// Mean performance, `None` if it was never invoked.
    pub mean_performance: Option<f64>,
}

impl Stats {
    pub fn new(choices: usize) -> Stats {
        Stats {
            steps: 0,
            reward_sum: 0.0,
            invocations: vec![0; choices],
            successes: vec![0; choices],
            performance_sum: vec![0.0; choices],
            history: History::new(choices),
        }
    }

    /// Checks statistics loaded from a snapshot.
    pub(crate) fn check(&self, field: &str, choices: usize) -> Result<(), crate::ConfigError> {
        use crate::error::{check_finite, check_len};
        check_len(&format!("{field}.invocations"), self.invocations.len(), choices)?;
        check_len(&format!("{field}.successes"), self.successes.len(), choices)?;
        check_len(&format!("{field}.performance_sum"), self.performance_sum.len(), choices)?;
        check_finite(&format!("{field}.performance_sum"), &self.performance_sum)?;
        check_finite(&format!("{field}.reward_sum"), &[self.reward_sum])?;
        self.history.check(&format!("{field}.history"), choices)
    }

    /// Choice `u` returned `performance`.
    #[inline]
    pub fn record(&mut self, u: usize, performance: f64, reached: bool) {
        self.invocations[u] += 1;
        self.successes[u] += reached as u64;
        self.performance_sum[u] += performance;
        self.history.record(u, self.steps, performance);
    }

    /// One primitive step with external reward `reward` has ended.
    #[inline]
    pub fn tick(&mut self, reward: f64) {
        self.steps += 1;
        self.reward_sum += reward;
    }

    /// What choice `u` did since `earlier` (a clone taken before).
    pub fn window(&self, earlier: &Stats, u: usize) -> ChoiceWindow {
        let n = self.invocations[u] - earlier.invocations[u];
        let sum = self.performance_sum[u] - earlier.performance_sum[u];
        ChoiceWindow {
            invocations: n,
            successes: self.successes[u] - earlier.successes[u],
            mean_performance: (n > 0).then(|| sum / n as f64),
        }
    }

    /// Mean r_EXT per step since `earlier`.
    pub fn reward_per_step_since(&self, earlier: &Stats) -> f64 {
        let n = self.steps - earlier.steps;
        if n == 0 { 0.0 } else { (self.reward_sum - earlier.reward_sum) / n as f64 }
    }
}
