//! Nested Q-learning (paper §2.3, DESIGN §3): one Q table per skill, one
//! bottom-up function B per choice, and an explicit call stack of active
//! skills. Each call of [`Nested::step`] runs exactly one primitive step:
//! choices descend the stack until a primitive is chosen (Eq. 8), the world
//! moves, and the decisions that this step finished are credited from the
//! innermost outward (Eqs. 9–15).

use rand::SeedableRng;
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use crate::choices::{Choice, PRIMITIVES, choice_count, is_primitive};
use crate::config::{BottomUpIn, Discount, ExternalReward, LearnerConfig};
use crate::explore::Recency;
use crate::rules::RuleSet;
use crate::select::{self, low_bits};
use crate::stats::Stats;
use crate::world::{Action, Layout, StateId, Transition, World};

/// Learned values: Q^f(x, u) for every skill, B^u(x) for every choice, and the
/// exploration counts.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Tables {
    /// `q[(f · states + x) · choices + u]`.
    pub q: Vec<f64>,
    /// `b[x · choices + u]`.
    pub b: Vec<f64>,
    pub recency: Recency,
}

/// One active skill invocation on the call stack.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Frame {
    /// The skill's choice index (≥ PRIMITIVES).
    pub skill: Choice,
    /// x_invoked (Eq. 14): where its chooser invoked it.
    pub invoked: StateId,
    /// Primitive steps this invocation has run (its K so far).
    pub steps: u32,
    /// Σ r_TOTAL of its decisions: the performance it will return (Eq. 9).
    sum: f64,
    /// The same, discounted from the invocation's start (SMDP return).
    disc: f64,
    /// The decision it is waiting on: made in `dec_state`, choosing
    /// `dec_choice`, after `dec_start` of its steps.
    dec_state: StateId,
    dec_choice: Choice,
    dec_start: u32,
}

/// The executing part of a learner: the call stack and the tie-breaking RNG.
/// Greedy rollouts run on a copy of it against frozen tables.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Runtime {
    pub stack: Vec<Frame>,
    /// Bit u set when skill choice u is on the stack.
    stack_mask: u128,
    #[serde(with = "crate::rng_text")]
    rng: Pcg64Mcg,
    /// Makes the next top-level choice this one (traces).
    pub forced_top: Option<Choice>,
    /// The primitive executed by the last step.
    pub last_primitive: Option<Choice>,
}

impl Runtime {
    pub fn new(seed: u64) -> Runtime {
        Runtime {
            stack: Vec::new(),
            stack_mask: 0,
            rng: Pcg64Mcg::seed_from_u64(seed),
            forced_top: None,
            last_primitive: None,
        }
    }

    /// Drops every invocation in progress, uncredited (caps changed live).
    pub fn abandon_stack(&mut self) {
        self.stack.clear();
        self.stack_mask = 0;
    }

    /// Checks a stack loaded from a snapshot: every index in range, every
    /// invocation under its step cap, the mask matching the frames, each frame
    /// waiting on the one above it.
    fn check(&self, m: &Model) -> Result<(), crate::ConfigError> {
        use crate::error::{ConfigError, check_finite, check_int};
        let (nc, ns) = (m.choices, m.layout.states() as StateId);
        let p = &m.params;
        check_int("learner.runtime.stack", self.stack.len(), 0, p.max_depth as usize)?;
        let mut mask = 0u128;
        for (i, f) in self.stack.iter().enumerate() {
            let at = format!("learner.runtime.stack[{i}]");
            check_int(&format!("{at}.skill"), f.skill, PRIMITIVES, nc - 1)?;
            check_int(&format!("{at}.invoked"), f.invoked, 0, ns - 1)?;
            check_int(&format!("{at}.dec_state"), f.dec_state, 0, ns - 1)?;
            check_int(&format!("{at}.dec_choice"), f.dec_choice, 0, nc - 1)?;
            check_int(&format!("{at}.steps"), f.steps, 0, p.max_skill_steps - 1)?;
            check_int(&format!("{at}.dec_start"), f.dec_start, 0, f.steps)?;
            check_finite(&format!("{at}.sum"), &[f.sum, f.disc])?;
            if p.mask_stack && mask >> f.skill & 1 == 1 {
                return Err(ConfigError::new(format!("{at}.skill"), "is already on the stack"));
            }
            if let Some(next) = self.stack.get(i + 1) {
                if f.dec_choice != next.skill {
                    return Err(ConfigError::new(format!("{at}.dec_choice"), "must be the skill invoked above it"));
                }
            }
            mask |= 1 << f.skill;
        }
        if mask != self.stack_mask {
            return Err(ConfigError::new("learner.runtime.stack_mask", "does not match the stack"));
        }
        if self.forced_top.is_some() {
            return Err(ConfigError::new("learner.runtime.forced_top", "must be null"));
        }
        if let Some(u) = self.last_primitive {
            check_int("learner.runtime.last_primitive", u, 0, PRIMITIVES - 1)?;
        }
        Ok(())
    }

    /// An empty stack with the same RNG state.
    pub fn fresh_copy(&self) -> Runtime {
        Runtime { stack: Vec::new(), stack_mask: 0, rng: self.rng.clone(), forced_top: None, last_primitive: None }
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

/// What the world and the parameters fix for the whole run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Model {
    pub layout: Layout,
    pub choices: usize,
    pub params: LearnerConfig,
    /// γ^k for k = 0..=max_skill_steps, by repeated multiplication (portable).
    gamma_pow: Vec<f64>,
    /// Per state: the skill choices whose feature holds there.
    holding: Vec<u128>,
    skills_mask: u128,
    /// Per choice: the weight of B^u in a skill's choice (w_B or 0).
    bottom_up_weight: Vec<f64>,
}

impl Model {
    pub fn new(layout: Layout, params: &LearnerConfig) -> Model {
        let choices = choice_count(layout);
        let holding = (0..layout.states() as StateId)
            .map(|x| layout.features_of(x).iter().fold(0u128, |m, &f| m | 1 << (PRIMITIVES + f)))
            .collect();
        let mut m = Model {
            layout,
            choices,
            params: params.clone(),
            gamma_pow: Vec::new(),
            holding,
            skills_mask: low_bits(choices) & !low_bits(PRIMITIVES),
            bottom_up_weight: Vec::new(),
        };
        m.set_params(params);
        m
    }

    pub fn set_params(&mut self, params: &LearnerConfig) {
        self.params = params.clone();
        let mut g = Vec::with_capacity(params.max_skill_steps as usize + 1);
        let mut p = 1.0;
        for _ in 0..=params.max_skill_steps {
            g.push(p);
            p *= params.gamma;
        }
        self.gamma_pow = g;
        self.bottom_up_weight = (0..self.choices)
            .map(|u| match params.bottom_up_in {
                BottomUpIn::Skills if is_primitive(u) => 0.0,
                _ => params.bottom_up_weight,
            })
            .collect();
    }

    pub fn skills(&self) -> usize {
        self.choices - PRIMITIVES
    }

    /// Whether skill choice `u`'s feature holds in `x`.
    #[inline]
    pub fn holds(&self, u: Choice, x: StateId) -> bool {
        self.holding[x as usize] >> u & 1 == 1
    }

    /// The choices open to a chooser with `depth` skills on the stack
    /// (DESIGN §3 rule 4): primitives always; skills below the depth cap whose
    /// feature does not already hold, and (by default) not already on the stack.
    #[inline]
    pub fn available(&self, x: StateId, depth: usize, stack_mask: u128) -> u128 {
        let mut skills = 0;
        if depth < self.params.max_depth as usize {
            skills = self.skills_mask & !self.holding[x as usize];
            if self.params.mask_stack {
                skills &= !stack_mask;
            }
        }
        low_bits(PRIMITIVES) | skills
    }

    fn q_index(&self, skill: Choice, x: StateId) -> usize {
        ((skill - PRIMITIVES) * self.layout.states() + x as usize) * self.choices
    }
}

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

/// What a finished choice hands back to its chooser.
struct Returned {
    choice: Choice,
    /// K: primitive steps it took.
    steps: u32,
    /// r_LOW (Eq. 9): −C for a primitive, the child's Σ r_TOTAL for a skill.
    sum: f64,
    /// r_LOW discounted inside the call (SMDP).
    disc: f64,
    /// Where it was chosen.
    invoked: StateId,
    /// Whether it updates B: a primitive, a skill that reached its feature, or
    /// one aborted by the step cap (not one cut off because an outer skill ended).
    updates_b: bool,
    reached: bool,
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
    pub fn new(layout: Layout, params: &LearnerConfig, seed: u64) -> Nested {
        let model = Model::new(layout, params);
        let (nc, ns) = (model.choices, layout.states());
        let tables = Tables {
            q: vec![0.0; model.skills() * ns * nc],
            b: vec![0.0; ns * nc],
            recency: Recency::new(1 + model.skills(), ns, nc),
        };
        Nested { stats: Stats::new(nc), model, tables, runtime: Runtime::new(seed) }
    }

    /// Changes the parameters live. When a cap or the stack masking changes,
    /// the invocations in progress are dropped, since they may already break
    /// the new caps.
    pub fn set_params(&mut self, params: &LearnerConfig) {
        let old = &self.model.params;
        let caps = |p: &LearnerConfig| (p.max_skill_steps, p.max_depth, p.mask_stack);
        if caps(old) != caps(params) {
            self.runtime.abandon_stack();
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
        self.stats.check("learner.stats", nc)?;
        self.runtime.check(&self.model)
    }

    /// One primitive step, learning.
    pub fn step(&mut self, world: &mut World, rules: &RuleSet) -> Transition {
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
        let avail = m.available(x, 1, 1 << skill);
        let mut scores = [0.0; select::MAX_CHOICES];
        let scores = &mut scores[..m.choices];
        score_into(m, &self.tables, 1 + skill - PRIMITIVES, x, false, scores);
        (select::argmax(scores, avail, rng), select::max(self.q_row(skill, x), avail))
    }
}

/// Eq. 8's argument for each choice: B^u(x) at the top level; Q^f(x, u) +
/// w_B·B^u(x) for skill f; plus the exploration bonus E when exploring.
#[inline]
fn score_into(m: &Model, t: &Tables, chooser: usize, x: StateId, explore: bool, scores: &mut [f64]) {
    let nc = m.choices;
    let b = &t.b[x as usize * nc..][..nc];
    if chooser == 0 {
        scores.copy_from_slice(b);
    } else {
        let q = &t.q[((chooser - 1) * m.layout.states() + x as usize) * nc..][..nc];
        for (((s, &q), &b), &w) in scores.iter_mut().zip(q).zip(b).zip(&m.bottom_up_weight) {
            *s = q + w * b;
        }
    }
    if explore {
        t.recency.add_bonus(chooser, x as usize, m.params.kappa, scores);
    }
}

/// The chooser index of the stack's top: 0 for the top level, 1 + skill number.
fn chooser_of(stack: &[Frame]) -> usize {
    stack.last().map_or(0, |f| 1 + f.skill - PRIMITIVES)
}

fn advance<A: Access, O: Observer>(
    m: &Model,
    acc: &mut A,
    rt: &mut Runtime,
    world: &mut World,
    rules: &RuleSet,
    obs: &mut O,
) -> Transition {
    let p = &m.params;
    let x = world.state();

    // Descend: each chooser picks u* (Eq. 8) until a primitive is chosen. The
    // depth cap makes only primitives available at the bottom, so this loop
    // runs at most max_depth + 1 times.
    let mut scores = [0.0; select::MAX_CHOICES];
    let scores = &mut scores[..m.choices];
    let primitive = loop {
        let depth = rt.stack.len();
        let chooser = chooser_of(&rt.stack);
        let avail = m.available(x, depth, rt.stack_mask);
        let u = match rt.forced_top.take() {
            Some(u) if depth == 0 => u,
            forced => {
                rt.forced_top = forced;
                score_into(m, acc.tables(), chooser, x, A::LEARN, scores);
                select::argmax(scores, avail, &mut rt.rng)
            }
        };
        if A::LEARN {
            acc.learn().0.recency.note(chooser, x as usize, u);
        }
        obs.invoke(depth + 1, rt.stack.last().map(|f| f.skill), u);
        if let Some(f) = rt.stack.last_mut() {
            f.dec_state = x;
            f.dec_choice = u;
            f.dec_start = f.steps;
        }
        if is_primitive(u) {
            break u;
        }
        rt.stack.push(Frame {
            skill: u,
            invoked: x,
            steps: 0,
            sum: 0.0,
            disc: 0.0,
            dec_state: x,
            dec_choice: u,
            dec_start: 0,
        });
        rt.stack_mask |= 1 << u;
    };

    let tr = world.step(Action::from_index(primitive), rules);
    rt.last_primitive = Some(primitive);
    obs.stepped(&tr);
    for f in &mut rt.stack {
        f.steps += 1;
    }
    // Where the stack is cut (DESIGN §3 rules 5–6): the outermost skill whose
    // feature holds on arrival, or that has used up its steps, ends, and so
    // does everything it invoked.
    let cut = rt
        .stack
        .iter()
        .position(|f| m.holds(f.skill, tr.arrival) || f.steps >= p.max_skill_steps)
        .unwrap_or(rt.stack.len());

    // Credit the finished decisions from the innermost chooser outward.
    let mut ret = Returned {
        choice: primitive,
        steps: 1,
        sum: -p.cost, // Eq. 9, primitive: r_LOW = −C
        disc: -p.cost,
        invoked: x,
        updates_b: true,
        reached: true,
    };
    loop {
        if A::LEARN {
            let (t, stats) = acc.learn();
            stats.record(ret.choice, ret.sum, ret.reached);
            if ret.updates_b {
                // Eqs. 14–15: r_EVT is the reinforcement of the arrival step,
                // not a sum over the path, so B does not depend on distance.
                let b = &mut t.b[ret.invoked as usize * m.choices + ret.choice];
                *b += p.eta_b * (tr.reward - *b);
            }
        }
        let level = rt.stack.len();
        let Some(f) = rt.stack.last_mut() else { break };
        let holds = m.holds(f.skill, tr.arrival);
        let r_feat = if holds { 0.0 } else { -p.r_feat }; // Eq. 7
        // r_EXT is counted once, where the primitive was issued (variant: at every level).
        let r_ext =
            if is_primitive(ret.choice) || p.external_reward == ExternalReward::EveryLevel { tr.reward } else { 0.0 };
        let k = ret.steps as usize;
        let total = r_ext + r_feat + ret.sum; // Eq. 10, r_INT = 0
        let disc = ret.disc + m.gamma_pow[k - 1] * (r_ext + r_feat);
        if A::LEARN {
            let (t, _) = acc.learn();
            // Eq. 11: the max is over the choices f may make next, and 0 when
            // f's feature holds on arrival (arrival is terminal for f).
            let next = if holds {
                0.0
            } else {
                let qi = m.q_index(f.skill, tr.next);
                select::max_with(&t.q[qi..][..m.choices], m.available(tr.next, level, rt.stack_mask), scores)
            };
            let (r, g) = match p.discount {
                Discount::Smdp => (disc, m.gamma_pow[k]),
                Discount::PerDecision => (total, p.gamma),
            };
            let q = &mut t.q[m.q_index(f.skill, f.dec_state) + f.dec_choice];
            let e_q = g * next - *q + r; // Eq. 11
            *q += p.eta_q * e_q; // Eq. 12 (Eq. 13: every other entry is unchanged)
        }
        f.sum += total;
        f.disc += m.gamma_pow[f.dec_start as usize] * disc;
        if level - 1 < cut {
            break;
        }
        // This invocation ends and returns to its chooser.
        let f = rt.stack.pop().expect("the frame just credited");
        if p.mask_stack {
            rt.stack_mask &= !(1 << f.skill);
        } else {
            rt.stack_mask = rt.stack.iter().fold(0, |mk, g| mk | 1 << g.skill);
        }
        obs.ended(f.skill, holds);
        ret = Returned {
            choice: f.skill,
            steps: f.steps,
            sum: f.sum,
            disc: f.disc,
            invoked: f.invoked,
            updates_b: holds || level - 1 == cut,
            reached: holds,
        };
    }
    if A::LEARN {
        acc.learn().1.tick(tr.reward);
    }
    tr
}
