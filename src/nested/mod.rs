//! Nested Q-learning (paper §2.3, docs/DESIGN.md §3): one Q table per skill, one
//! bottom-up function B per choice, and an explicit call stack of active
//! skills. Each call of [`Nested::step`] runs exactly one primitive step:
//! choices descend the stack until a primitive is chosen (Eq. 8), the world
//! moves, and the decisions that this step finished are credited from the
//! innermost outward (Eqs. 9–15).

pub mod crystal;
mod model;
mod policy;
pub mod rows;
mod runtime;
mod share;
mod step;
pub mod strata;

pub use model::Model;
pub use rows::Rows;
pub use runtime::{Frame, Runtime};
pub use share::RowBest;

use step::{advance, score_into};

use std::borrow::Cow;

use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use crate::choices::{Choice, PRIMITIVES};
use crate::config::LearnerConfig;
use crate::explore::Recency;
use crate::mask::Mask;
use crate::rules::RuleSet;
use crate::select;
use crate::stats::Stats;
use crate::values::Value;
use crate::world::{Layout, StateId, Transition, World, WorldConfig};
use crystal::Crystal;
use strata::Strata;

/// The bytes the tables of a world of `layout` take with `rows` rows: Q and
/// the recency counts per skill × row × choice, B per row × choice, the
/// visit counts per chooser × row, and shared experience's row maxima;
/// 8 bytes a value and a count up to 64 cells, 4 above ([`narrow`]).
pub fn table_bytes(layout: Layout, rows: usize) -> u64 {
    let (nc, ns) = (crate::choices::choice_count(layout) as u64, rows as u64);
    let skills = nc - PRIMITIVES as u64;
    let entries = skills * ns * nc;
    let width = if narrow(layout) { 4 } else { 8 };
    width * (2 * entries + (1 + skills) * ns) + 8 * ns * nc + skills * ns * (2 + 8)
}

/// Whether a learner in a world of `layout` stores its Q values as f32 and
/// its counts as u32 ([`crate::values`]): in worlds above
/// [`rows::DENSE_CELLS`] cells, those whose tables keep only producible rows.
pub fn narrow(layout: Layout) -> bool {
    layout.cells > rows::DENSE_CELLS
}

/// Learned values: Q^f(x, u) for every skill, B^u(x) for every choice, and the
/// exploration counts, one row per state that has one ([`Rows`]: r = the
/// model's `row(x)`, every state's own index in worlds up to 64 cells).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Tables<V: Value = f64> {
    /// `q[(f · rows + r) · choices + u]`.
    pub q: Vec<V>,
    /// `b[r · choices + u]`.
    pub b: Vec<f64>,
    pub recency: Recency<V::Count>,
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
    /// The states the rows are for, in order, when not every state has one
    /// (worlds above 64 cells); absent, and every state has a row, otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub states: Option<Vec<StateId>>,
    /// Where Q starts, for a row added when a live edit makes a new state
    /// producible; present exactly when `states` is.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<StartValues>,
}

impl<V: Value> Tables<V> {
    /// The skills stratification keeps from other skills (none when off).
    #[inline]
    pub fn locked(&self) -> Mask {
        self.strata.as_ref().map_or(Mask::EMPTY, |s| s.locked)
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

/// Where Q^skill(x, ·) starts, in every state: every choice at `start.q`
/// but a position skill's primitive choices, at `start.position_moves`
/// (each as `V` stores it).
fn start_row<V: Value>(model: &Model, start: StartValues, skill: Choice) -> Vec<V> {
    let mut row = vec![V::put(start.q); model.choices];
    if model.spatial_mask().has(skill) {
        row[..PRIMITIVES].fill(V::put(start.position_moves));
    }
    row
}

/// A fresh Q table for `model` with `rows` rows ([`start_row`] in each).
fn start_q<V: Value>(model: &Model, start: StartValues, rows: usize) -> Vec<V> {
    (PRIMITIVES..model.choices).flat_map(|f| start_row(model, start, f).repeat(rows)).collect()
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
trait Access<V: Value> {
    const LEARN: bool;
    fn tables(&self) -> &Tables<V>;
    fn learn(&mut self) -> (&mut Tables<V>, &mut Stats);
}

struct Learning<'a, V: Value>(&'a mut Tables<V>, &'a mut Stats);
struct Frozen<'a, V: Value>(&'a Tables<V>);

impl<V: Value> Access<V> for Learning<'_, V> {
    const LEARN: bool = true;
    fn tables(&self) -> &Tables<V> {
        self.0
    }
    fn learn(&mut self) -> (&mut Tables<V>, &mut Stats) {
        (self.0, self.1)
    }
}

impl<V: Value> Access<V> for Frozen<'_, V> {
    const LEARN: bool = false;
    fn tables(&self) -> &Tables<V> {
        self.0
    }
    fn learn(&mut self) -> (&mut Tables<V>, &mut Stats) {
        unreachable!("a frozen rollout never learns")
    }
}

/// Where a fresh learner's Q values start: `learner.initial_q` and
/// `learner.initial_q_position_moves` resolved for one experiment
/// ([`crate::config::InitialQ::value`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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

/// The nested learner: model, tables, stack and statistics; its Q values
/// stored as `V` ([`crate::values`], [`narrow`]).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(from = "StoredNested<V>", bound = "")]
pub struct Nested<V: Value = f64> {
    pub model: Model,
    pub tables: Tables<V>,
    pub runtime: Runtime,
    pub stats: Stats,
}

/// A learner as a snapshot holds it: the model's rows are the tables' list.
#[derive(Deserialize)]
#[serde(bound = "")]
struct StoredNested<V: Value> {
    model: Model,
    tables: Tables<V>,
    runtime: Runtime,
    stats: Stats,
}

impl<V: Value> From<StoredNested<V>> for Nested<V> {
    fn from(s: StoredNested<V>) -> Nested<V> {
        let StoredNested { mut model, tables, runtime, stats } = s;
        if let Some(states) = &tables.states {
            model.rows = Rows::listed(model.layout, states);
        }
        Nested { model, tables, runtime, stats }
    }
}

impl<V: Value> Nested<V> {
    /// A learner that knows nothing yet: every Q^f(x, u) at `start.q` but a
    /// position skill's primitive choices, at `start.position_moves`; every
    /// B^u(x) 0. `params.gamma` should be a number: without the world, a
    /// `"diameter"` γ reads as the paper's ([`Nested::for_world`] resolves it).
    pub fn new(layout: Layout, params: &LearnerConfig, start: StartValues, seed: u64) -> Nested<V> {
        Nested::with_rows(layout, params, start, seed, Rows::every(layout))
    }

    /// The learner for `world`: [`Nested::new`] with the rows it keeps
    /// ([`Rows::for_world`]) and γ resolved there ([`LearnerConfig::for_world`]).
    pub fn for_world(world: &World, params: &LearnerConfig, start: StartValues, seed: u64) -> Nested<V> {
        let layout = world.layout();
        let params = params.for_world(world.config());
        Nested::with_rows(layout, &params, start, seed, Rows::for_world(world.config(), layout))
    }

    fn with_rows(layout: Layout, params: &LearnerConfig, start: StartValues, seed: u64, rows: Rows) -> Nested<V> {
        let model = Model::with_rows(layout, params, rows);
        let (nc, ns) = (model.choices, model.rows.len());
        let q = start_q(&model, start, ns);
        let listed = !model.rows.is_every();
        let tables = Tables {
            q,
            b: vec![0.0; ns * nc],
            recency: Recency::new(1 + model.skills(), ns, nc),
            crystal: params.crystallise.as_ref().map(|_| Crystal::new(model.skills())),
            strata: params.stratify.as_ref().map(|_| Strata::new(model.skills())),
            row_best: None,
            states: listed.then(|| model.rows.states().to_vec()),
            start: listed.then_some(start),
        };
        Nested { stats: Stats::new(nc), model, tables, runtime: Runtime::new(seed) }
    }

    /// Gives every state in `states` a row (a live edit of the world made
    /// them producible): a new row starts where a fresh learner's does, the
    /// others keep what they learned. Nothing to do when every state has one.
    pub fn cover(&mut self, states: &[StateId]) {
        if self.model.rows.covers(states) {
            return;
        }
        let start = self.tables.start.expect("listed rows keep their start values");
        let old = self.model.rows.clone();
        let all: Vec<StateId> = old.states().iter().chain(states).copied().collect();
        let rows = Rows::listed(self.model.layout, &all);
        let mut model = self.model.clone();
        model.rows = rows.clone();
        let (nc, ns, sk) = (model.choices, rows.len(), model.skills());
        let from: Vec<Option<usize>> = (0..ns).map(|r| old.get(rows.state(r))).collect();
        let mut q = start_q(&model, start, ns);
        let mut b = vec![0.0; ns * nc];
        for (r, o) in from.iter().enumerate() {
            if let Some(o) = *o {
                for f in 0..sk {
                    q[(f * ns + r) * nc..][..nc].copy_from_slice(&self.tables.q[(f * old.len() + o) * nc..][..nc]);
                }
                b[r * nc..][..nc].copy_from_slice(&self.tables.b[o * nc..][..nc]);
            }
        }
        self.tables.q = q;
        self.tables.b = b;
        self.tables.recency = self.tables.recency.remapped(&from);
        self.tables.states = Some(rows.states().to_vec());
        self.tables.row_best = None;
        self.model = model;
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
    pub(crate) fn check(&self, world: &WorldConfig, layout: Layout) -> Result<(), crate::ConfigError> {
        use crate::error::{ConfigError, check_finite, check_len};
        self.model.params.validate()?;
        if self.model != Model::with_rows(layout, &self.model.params, self.model.rows.clone()) {
            return Err(ConfigError::new("learner.model", "does not match the world and the parameters"));
        }
        if let Some(states) = &self.tables.states {
            if states.is_empty()
                || states.windows(2).any(|w| w[0] >= w[1])
                || states.iter().any(|&x| x as usize >= layout.states())
            {
                return Err(ConfigError::new(
                    "learner.tables.states",
                    format!("must be increasing state indices below {}", layout.states()),
                ));
            }
            match self.tables.start {
                Some(s) => check_finite("learner.tables.start", &[s.q, s.position_moves])?,
                None => {
                    return Err(ConfigError::new("learner.tables.start", "must be present with learner.tables.states"));
                }
            }
        } else if self.tables.start.is_some() {
            return Err(ConfigError::new("learner.tables.start", "must be absent without learner.tables.states"));
        }
        if !self.model.rows.covers(&rows::producible(world, layout)) {
            return Err(ConfigError::new("learner.tables.states", "leaves out a state the world can produce"));
        }
        let (nc, ns, sk) = (self.model.choices, self.model.rows.len(), self.model.skills());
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
    pub fn alone(&self, x: StateId, skill: Choice) -> Mask {
        self.model.alone(x, skill, self.tables.locked())
    }

    /// Q^f(x, ·) for skill choice `skill`: where it starts for a state the
    /// world cannot produce (no row; the views may ask).
    pub fn q_row(&self, skill: Choice, x: StateId) -> Cow<'_, [V]> {
        match self.model.rows.get(x) {
            Some(_) => Cow::Borrowed(&self.tables.q[self.model.q_index(skill, x)..][..self.model.choices]),
            None => Cow::Owned(self.fresh_row(skill)),
        }
    }

    /// [`Nested::q_row`] as f64 values (exactly what is stored).
    pub fn q_values(&self, skill: Choice, x: StateId) -> Vec<f64> {
        self.q_row(skill, x).iter().map(|v| v.get()).collect()
    }

    /// B^u(x) for every choice u (Fig. 7): 0 for a state without a row.
    pub fn b_row(&self, x: StateId) -> Cow<'_, [f64]> {
        let nc = self.model.choices;
        match self.model.rows.get(x) {
            Some(r) => Cow::Borrowed(&self.tables.b[r * nc..][..nc]),
            None => Cow::Owned(vec![0.0; nc]),
        }
    }

    /// Where Q^skill(x, ·) starts in a state without a row (only listed
    /// rows leave states out, and they keep their start values).
    fn fresh_row(&self, skill: Choice) -> Vec<V> {
        start_row(&self.model, self.tables.start.unwrap_or(StartValues::uniform(0.0)), skill)
    }

    /// The greedy choice of skill `skill` in `x` when it is the only skill on
    /// the stack, and its value max_u Q^f(x, u) over the available choices.
    pub fn greedy_choice(&self, skill: Choice, x: StateId, rng: &mut Pcg64Mcg) -> (Choice, f64) {
        let m = &self.model;
        let avail = self.alone(x, skill);
        let mut scores = vec![0.0; m.choices];
        match m.rows.get(x) {
            Some(_) => score_into(m, &self.tables, 1 + skill - PRIMITIVES, x, false, &mut scores),
            None => V::widen(&self.fresh_row(skill), &mut scores),
        }
        (select::argmax(&mut scores, avail, rng), select::max(&self.q_row(skill, x), avail))
    }
}
