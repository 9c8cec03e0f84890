//! The flat baseline: plain Q-learning over the five primitives on the same
//! state x and r_EXT, with the same recency exploration. A memoryless policy
//! cannot search one corner and then the other (the paper's "moving target"
//! argument, end of §3.1), so in the paper's world it should fail.

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use crate::choices::PRIMITIVES;
use crate::config::LearnerConfig;
use crate::explore::Recency;
use crate::mask::Mask;
use crate::rules::RuleSet;
use crate::select;
use crate::stats::Stats;
use crate::world::{Action, Layout, Transition, World};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Flat {
    pub params: LearnerConfig,
    /// `q[x · 5 + a]`.
    pub q: Vec<f64>,
    pub recency: Recency,
    #[serde(with = "crate::rng_text")]
    pub rng: Pcg64Mcg,
    pub stats: Stats,
    /// The primitive of the last learning step (the page's stack view).
    #[serde(default)]
    pub last_action: Option<usize>,
}

impl Flat {
    pub fn new(layout: Layout, params: &LearnerConfig, seed: u64) -> Flat {
        let ns = layout.states();
        Flat {
            params: params.clone(),
            q: vec![0.0; ns * PRIMITIVES],
            recency: Recency::new(1, ns, PRIMITIVES),
            rng: Pcg64Mcg::seed_from_u64(seed),
            stats: Stats::new(PRIMITIVES),
            last_action: None,
        }
    }

    /// Checks a flat learner loaded from a snapshot against `layout`.
    pub(crate) fn check(&self, layout: Layout) -> Result<(), crate::ConfigError> {
        use crate::error::{check_finite, check_len};
        self.params.validate()?;
        let ns = layout.states();
        check_len("learner.q", self.q.len(), ns * PRIMITIVES)?;
        check_finite("learner.q", &self.q)?;
        self.recency.check("learner.recency", 1, ns, PRIMITIVES)?;
        self.stats.check("learner.stats", PRIMITIVES)?;
        if let Some(a) = self.last_action {
            crate::error::check_int("learner.last_action", a, 0, PRIMITIVES - 1)?;
        }
        Ok(())
    }

    /// argmax_a Q(x, a) (+ E when `explore` is given).
    fn choose(q: &[f64], explore: Option<(&Recency, f64)>, x: usize, rng: &mut Pcg64Mcg) -> usize {
        let mut scores = [0.0; PRIMITIVES];
        scores.copy_from_slice(&q[x * PRIMITIVES..][..PRIMITIVES]);
        if let Some((recency, kappa)) = explore {
            recency.add_bonus(0, x, kappa, &mut scores);
        }
        select::argmax(&mut scores, Mask::low(PRIMITIVES), rng)
    }

    /// One learning step: Q(x, a) += η_Q (r_EXT + γ max_a' Q(x', a') − Q(x, a)).
    pub fn step(&mut self, world: &mut World, rules: &RuleSet) -> Transition {
        let x = world.state() as usize;
        let a = Self::choose(&self.q, Some((&self.recency, self.params.kappa)), x, &mut self.rng);
        self.recency.note(0, x, a);
        self.last_action = Some(a);
        let tr = world.step(Action::from_index(a), rules);
        let next = select::max(&self.q[tr.next as usize * PRIMITIVES..][..PRIMITIVES], Mask::low(PRIMITIVES));
        let q = &mut self.q[x * PRIMITIVES + a];
        *q += self.params.eta_q * (tr.reward + self.params.gamma.number() * next - *q);
        self.stats.record(a, -self.params.cost, true);
        self.stats.tick(tr.reward);
        tr
    }

    /// One greedy step with frozen values, on a caller's RNG and world.
    pub fn greedy_step(&self, rng: &mut Pcg64Mcg, world: &mut World, rules: &RuleSet) -> Transition {
        let a = Self::choose(&self.q, None, world.state() as usize, rng);
        world.step(Action::from_index(a), rules)
    }
}
