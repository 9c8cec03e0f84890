//! Nested Q-learning (paper §2.3, docs/DESIGN.md §3): one Q table per skill, one
//! bottom-up function B per choice, and an explicit call stack of active
//! skills. Each call of [`Nested::step`] runs exactly one primitive step:
//! choices descend the stack until a primitive is chosen (Eq. 8), the world
//! moves, and the decisions that this step finished are credited from the
//! innermost outward (Eqs. 9–15).

pub mod crystal;
mod model;
mod policy;
mod runtime;
mod share;
mod step;
pub mod strata;

pub use model::Model;
pub use runtime::{Frame, Runtime};
pub use share::RowBest;

use step::{advance, score_into};

use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use crate::choices::{Choice, PRIMITIVES};
use crate::config::LearnerConfig;
use crate::explore::Recency;
use crate::rules::RuleSet;
use crate::select;
use crate::stats::Stats;
use crate::world::{Layout, StateId, Transition, World};
use crystal::Crystal;
use strata::Strata;

/// Learned values: Q^f(x, u) for every skill, B^u(x) for every choice, and the
/// exploration counts.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Tables {
    /// `q[(f · states + x) · choices + u]`.
    pub q: Vec<f64>,
    /// `b[x · choices + u]`.
    pub b: Vec<f64>,
    pub recency: Recency,
    /// Per-skill exploration scales (crystallisation); `None` when off.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crystal: Option<Crystal>,
    /// Which skills stratification has not judged mastered yet; `None` when off.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strata: Option<Strata>,
    /// Shared experience's cached row maxima, derived from `q` (never in a
    /// snapshot; built at the first learning step that needs it). Whoever
    /// writes `q` directly drops it ([`Nested::q_changed`]).
    #[serde(skip)]
    pub row_best: Option<RowBest>,
}

impl Tables {
    /// The skills stratification keeps from other skills (0 when off).
    #[inline]
    pub fn locked(&self) -> u128 {
        self.strata.as_ref().map_or(0, |s| s.locked)
    }

    /// Skill choice `skill`'s run ended by its own rule (its feature,
    /// `reached`, or its step cap), returning `r` (Eq. 9) at step `step`:
    /// crystallisation and stratification judge it (paper §4).
    #[inline]
    fn ended(&mut self, m: &Model, skill: Choice, r: f64, reached: bool, step: u64) {
        let s = skill - PRIMITIVES;
        if let (Some(c), Some(rule)) = (&mut self.crystal, &m.params.crystallise)
            && c.record(s, r, step, rule)
        {
            self.recency.restart(1 + s);
        }
        if let (Some(st), Some(rule)) = (&mut self.strata, &m.params.stratify)
            && st.record(s, reached, rule)
            && self.row_best.is_some()
        {
            // The standard mask changed: the cached maxima are rebuilt.
            self.row_best = Some(RowBest::build(m, &self.q, st.locked));
        }
    }
}

/// Hooks a caller can watch a step through (traces, the structure graph).
pub trait Observer {
    /// `choice` was invoked at `depth` (1 = by the top level).
    fn invoke(&mut self, _depth: usize, _parent: Option<Choice>, _choice: Choice) {}
    /// The skill `choice` ended; `reached` when its feature held.
    fn ended(&mut self, _choice: Choice, _reached: bool) {}
    /// The primitive step happened.
    fn stepped(&mut self, _transition: &Transition) {}
}

impl Observer for () {}

/// Read access to the tables, and write access when learning. Monomorphised,
/// so a greedy rollout costs nothing for the learning it does not do.
trait Access {
    const LEARN: bool;
    fn tables(&self) -> &Tables;
    fn learn(&mut self) -> (&mut Tables, &mut Stats);
}

struct Learning<'a>(&'a mut Tables, &'a mut Stats);
struct Frozen<'a>(&'a Tables);

impl Access for Learning<'_> {
    const LEARN: bool = true;
    fn tables(&self) -> &Tables {
        self.0
    }
    fn learn(&mut self) -> (&mut Tables, &mut Stats) {
        (self.0, self.1)
    }
}

impl Access for Frozen<'_> {
    const LEARN: bool = false;
    fn tables(&self) -> &Tables {
        self.0
    }
    fn learn(&mut self) -> (&mut Tables, &mut Stats) {
        unreachable!("a frozen rollout never learns")
    }
}

/// Where a fresh learner's Q values start: `learner.initial_q` and
/// `learner.initial_q_position_moves` resolved for one experiment
/// ([`crate::config::InitialQ::value`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartValues {
    /// Every Q^f(x, u) but the position skills' primitive choices.
    pub q: f64,
    /// Q^f(x, a) for a position skill f and a primitive a.
    pub position_moves: f64,
}

impl StartValues {
    /// Every entry at `q` (the learner of versions 1–6).
    pub fn uniform(q: f64) -> StartValues {
        StartValues { q, position_moves: q }
    }
}

/// The nested learner: model, tables, stack and statistics.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Nested {
    pub model: Model,
    pub tables: Tables,
    pub runtime: Runtime,
    pub stats: Stats,
}

impl Nested {
    /// A learner that knows nothing yet: every Q^f(x, u) at `start.q` but a
    /// position skill's primitive choices, at `start.position_moves`; every
    /// B^u(x) 0.
    pub fn new(layout: Layout, params: &LearnerConfig, start: StartValues, seed: u64) -> Nested {
        let model = Model::new(layout, params);
        let (nc, ns) = (model.choices, layout.states());
        let mut q = vec![start.q; model.skills() * ns * nc];
        if start.position_moves != start.q {
            let spatial = model.spatial_mask();
            for (k, row) in q.chunks_exact_mut(nc).enumerate() {
                if spatial >> (PRIMITIVES + k / ns) & 1 == 1 {
                    row[..PRIMITIVES].fill(start.position_moves);
                }
            }
        }
        let tables = Tables {
            q,
            b: vec![0.0; ns * nc],
            recency: Recency::new(1 + model.skills(), ns, nc),
            crystal: params.crystallise.as_ref().map(|_| Crystal::new(model.skills())),
            strata: params.stratify.as_ref().map(|_| Strata::new(model.skills())),
            row_best: None,
        };
        Nested { stats: Stats::new(nc), model, tables, runtime: Runtime::new(seed) }
    }

    /// Changes the parameters live. When a cap or the stack masking changes,
    /// the invocations in progress are dropped, since they may already break
    /// the new caps. Turning crystallisation on starts every skill at full
    /// exploration; changing its rule keeps the scales and starts new
    /// windows. A new `initial_q` applies from the next reset.
    pub fn set_params(&mut self, params: &LearnerConfig) {
        let old = &self.model.params;
        let caps = |p: &LearnerConfig| (p.max_skill_steps, p.max_depth, p.mask_stack);
        if caps(old) != caps(params) {
            self.runtime.abandon_stack();
            // The standard mask the row maxima are for may have changed.
            self.tables.row_best = None;
        }
        if old.share != params.share {
            // Runs in progress have not tracked what shared experience needs.
            self.runtime.abandon_stack();
            self.tables.row_best = None;
        }
        match (&params.crystallise, &mut self.tables.crystal) {
            (None, c) => *c = None,
            (Some(_), c @ None) => *c = Some(Crystal::new(self.model.skills())),
            (Some(new), Some(c)) if old.crystallise.as_ref() != Some(new) => c.new_windows(),
            _ => {}
        }
        match (&params.stratify, &mut self.tables.strata) {
            (None, s) if s.is_some() => {
                *s = None;
                self.tables.row_best = None;
            }
            (Some(_), s @ None) => {
                *s = Some(Strata::new(self.model.skills()));
                self.tables.row_best = None;
            }
            (Some(new), Some(s)) if old.stratify.as_ref() != Some(new) => s.new_windows(),
            _ => {}
        }
        self.model.set_params(params);
    }

    /// Checks a learner loaded from a snapshot against `layout`: the model is
    /// what its parameters build, tables have their shapes and finite values,
    /// and the stack is one [`advance`] could have left.
    pub(crate) fn check(&self, layout: Layout) -> Result<(), crate::ConfigError> {
        use crate::error::{ConfigError, check_finite, check_len};
        self.model.params.validate()?;
        if self.model != Model::new(layout, &self.model.params) {
            return Err(ConfigError::new("learner.model", "does not match the world and the parameters"));
        }
        let (nc, ns, sk) = (self.model.choices, layout.states(), self.model.skills());
        check_len("learner.tables.q", self.tables.q.len(), sk * ns * nc)?;
        check_len("learner.tables.b", self.tables.b.len(), ns * nc)?;
        check_finite("learner.tables.q", &self.tables.q)?;
        check_finite("learner.tables.b", &self.tables.b)?;
        self.tables.recency.check("learner.tables.recency", 1 + sk, ns, nc)?;
        match (&self.model.params.crystallise, &self.tables.crystal) {
            (Some(rule), Some(c)) => c.check("learner.tables.crystal", sk, rule, self.stats.steps)?,
            (None, None) => {}
            _ => {
                return Err(ConfigError::new(
                    "learner.tables.crystal",
                    "must be present exactly when learner.crystallise is set",
                ));
            }
        }
        match (&self.model.params.stratify, &self.tables.strata) {
            (Some(rule), Some(s)) => s.check("learner.tables.strata", self.model.skills_mask, sk, rule)?,
            (None, None) => {}
            _ => {
                return Err(ConfigError::new(
                    "learner.tables.strata",
                    "must be present exactly when learner.stratify is set",
                ));
            }
        }
        self.stats.check("learner.stats", nc)?;
        self.runtime.check(&self.model)
    }

    /// One primitive step, learning.
    pub fn step(&mut self, world: &mut World, rules: &RuleSet) -> Transition {
        if self.model.policy.share.on && self.tables.row_best.is_none() {
            self.tables.row_best = Some(RowBest::build(&self.model, &self.tables.q, self.tables.locked()));
        }
        let mut access = Learning(&mut self.tables, &mut self.stats);
        advance(&self.model, &mut access, &mut self.runtime, world, rules, &mut ())
    }

    /// One primitive step of the greedy policy (exploration off, tables
    /// frozen) on a caller's runtime and world.
    pub fn greedy_step<O: Observer>(
        &self,
        rt: &mut Runtime,
        world: &mut World,
        rules: &RuleSet,
        obs: &mut O,
    ) -> Transition {
        advance(&self.model, &mut Frozen(&self.tables), rt, world, rules, obs)
    }

    /// Drops what is derived from the Q tables (shared experience's row
    /// maxima), after `tables.q` was written directly; rebuilt when needed.
    pub fn q_changed(&mut self) {
        self.tables.row_best = None;
    }

    /// The choices open to skill `skill` alone on the stack in `x`
    /// (stratification included).
    pub fn alone(&self, x: StateId, skill: Choice) -> u128 {
        self.model.alone(x, skill, self.tables.locked())
    }

    /// Q^f(x, ·) for skill choice `skill`.
    pub fn q_row(&self, skill: Choice, x: StateId) -> &[f64] {
        &self.tables.q[self.model.q_index(skill, x)..][..self.model.choices]
    }

    /// B^u(x) for every choice u (Fig. 7).
    pub fn b_row(&self, x: StateId) -> &[f64] {
        &self.tables.b[x as usize * self.model.choices..][..self.model.choices]
    }

    /// The greedy choice of skill `skill` in `x` when it is the only skill on
    /// the stack, and its value max_u Q^f(x, u) over the available choices.
    pub fn greedy_choice(&self, skill: Choice, x: StateId, rng: &mut Pcg64Mcg) -> (Choice, f64) {
        let m = &self.model;
        let avail = self.alone(x, skill);
        let mut scores = [0.0; select::MAX_CHOICES];
        let scores = &mut scores[..m.choices];
        score_into(m, &self.tables, 1 + skill - PRIMITIVES, x, false, scores);
        (select::argmax(scores, avail, rng), select::max(self.q_row(skill, x), avail))
    }
}
