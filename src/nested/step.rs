//! One primitive step of Nested Q-learning (paper §2.3): the descent, where
//! each chooser on the stack picks its choice until a primitive is chosen
//! (Eq. 8), the world's move, the cut of the stack (docs/DESIGN.md §3 rules 5–6), and
//! the crediting of every decision the step finished, from the innermost
//! chooser outward (Eqs. 7, 9–15). Every equation of the learner is here,
//! each written once; shared experience (share.rs) applies the same Eqs. 7
//! and 10–13 to the other skills. The options beyond the paper are asked of
//! the model's resolved [`super::policy::Policy`], not branched on here.

use super::{Access, Frame, Model, Observer, Runtime, Tables, share};
use crate::choices::{Choice, PRIMITIVES, is_primitive};
use crate::config::Discount;
use crate::mask::Mask;
use crate::rules::RuleSet;
use crate::select;
use crate::values::Value;
use crate::world::{Action, StateId, Transition, World};

/// What a finished choice hands back to its chooser.
pub(super) struct Returned {
    pub(super) choice: Choice,
    /// K: primitive steps it took.
    pub(super) steps: u32,
    /// r_LOW (Eq. 9): −C for a primitive, the child's Σ r_TOTAL for a skill.
    sum: f64,
    /// r_LOW discounted inside the call (SMDP).
    disc: f64,
    /// Where it was chosen.
    pub(super) invoked: StateId,
    /// Whether it updates B: a primitive, a skill that reached its feature, or
    /// one aborted by the step cap (not one cut off because an outer skill ended).
    pub(super) updates_b: bool,
    reached: bool,
    /// Shared experience: the skills whose feature held at an arrival of the
    /// run before its last, and the skills pushed above it (zero for a primitive).
    pub(super) held: Mask,
    pub(super) above: Mask,
    /// Shared experience that stops at a completion: the task was completed
    /// at an arrival of the run before its last.
    pub(super) crossed: bool,
}

impl Returned {
    /// Primitive `a` chosen in `x`: one step, r_LOW = −C (Eq. 9).
    fn primitive(a: Choice, x: StateId, cost: f64) -> Returned {
        Returned {
            choice: a,
            steps: 1,
            sum: -cost, // Eq. 9, primitive: r_LOW = −C
            disc: -cost,
            invoked: x,
            updates_b: true,
            reached: true,
            held: Mask::EMPTY,
            above: Mask::EMPTY,
            crossed: false,
        }
    }

    /// The invocation `f` that just ended: r_LOW is its Σ r_TOTAL (Eq. 9).
    fn skill(f: &Frame, updates_b: bool, reached: bool) -> Returned {
        Returned {
            choice: f.skill,
            steps: f.steps,
            sum: f.sum,
            disc: f.disc,
            invoked: f.invoked,
            updates_b,
            reached,
            held: f.held,
            above: f.above,
            crossed: f.crossed,
        }
    }
}

/// Eq. 8's argument for each choice: B^u(x) at the top level; Q^f(x, u) +
/// w_u·B^u(x) for skill f, w_u weighted by c + (1 − c)·s_f when f
/// crystallises (c = `bottom_up_weight_crystallised`, docs/DESIGN.md §8);
/// plus the exploration bonus E when exploring.
#[inline]
pub(super) fn score_into<V: Value>(
    m: &Model,
    t: &Tables<V>,
    chooser: usize,
    x: StateId,
    explore: bool,
    scores: &mut [f64],
) {
    let (nc, row) = (m.choices, m.row(x));
    let b = &t.b[row * nc..][..nc];
    if chooser == 0 {
        scores.copy_from_slice(b);
    } else {
        let q = &t.q[m.q_index(PRIMITIVES + chooser - 1, x)..][..nc];
        // A crystallising skill chooses more by its own values: 1 (exactly,
        // so w·B is unchanged) when c = 1 or the skill is still exploring.
        let settle = m.policy.b_factor(t.crystal.as_ref(), chooser - 1);
        for (((s, &q), &b), &w) in scores.iter_mut().zip(q).zip(b).zip(&m.bottom_up_weight) {
            *s = q.get() + settle * w * b; // Eq. 8
        }
    }
    if explore {
        // A crystallising skill's κ is scaled down (paper §4).
        let scale = match &t.crystal {
            Some(c) if chooser > 0 => c.scale[chooser - 1],
            _ => 1.0,
        };
        t.recency.add_bonus(chooser, row, m.params.kappa * scale, scores);
    }
}

/// The chooser index of the stack's top: 0 for the top level, 1 + skill number.
fn chooser_of(stack: &[Frame]) -> usize {
    stack.last().map_or(0, |f| 1 + f.skill - PRIMITIVES)
}

/// One primitive step: descend (Eq. 8), move, cut the stack, credit (Eqs. 7, 9–15).
pub(super) fn advance<V: Value, A: Access<V>, O: Observer>(
    m: &Model,
    acc: &mut A,
    rt: &mut Runtime,
    world: &mut World,
    rules: &RuleSet,
    obs: &mut O,
) -> Transition {
    let x = world.state();
    // One buffer of choice scores for the whole step: Eq. 8's arguments in
    // the descent, scratch for Eq. 11's masked max in the crediting. Every
    // use writes it before reading it.
    let mut buffer = std::mem::take(&mut rt.scores);
    buffer.resize(m.choices, 0.0);
    let scores = &mut buffer[..];

    let primitive = descend(m, acc, rt, x, obs, scores);
    let tr = world.step(Action::from_index(primitive), rules);
    rt.last_primitive = Some(primitive);
    obs.stepped(&tr);
    for f in &mut rt.stack {
        f.steps += 1;
    }
    let cut = cut_at(m, &rt.stack, tr.arrival);
    credit(m, acc, rt, x, primitive, &tr, cut, obs, scores);
    rt.scores = buffer;
    if A::LEARN {
        share::arrived(m, &mut rt.stack, &tr);
        acc.learn().1.tick(tr.reward);
    }
    tr
}

/// The descent: each chooser, from the top of the stack down, picks u* (Eq. 8)
/// among the choices open to it, pushing every skill it picks, until a
/// primitive is chosen, which is returned. The depth cap makes only primitives
/// available at the bottom, so this loop runs at most max_depth + 1 times.
#[inline]
fn descend<V: Value, A: Access<V>, O: Observer>(
    m: &Model,
    acc: &mut A,
    rt: &mut Runtime,
    x: StateId,
    obs: &mut O,
    scores: &mut [f64],
) -> Choice {
    loop {
        let depth = rt.stack.len();
        let chooser = chooser_of(&rt.stack);
        let avail = m.available_locked(x, depth, rt.stack_mask, acc.tables().locked()) & m.policy.open(chooser);
        let u = match rt.forced_top.take() {
            Some(u) if depth == 0 => u,
            forced => {
                rt.forced_top = forced;
                score_into(m, acc.tables(), chooser, x, A::LEARN, scores);
                select::argmax(scores, avail, &mut rt.rng) // Eq. 8
            }
        };
        if A::LEARN {
            acc.learn().0.recency.note(chooser, m.row(x), u);
        }
        obs.invoke(depth + 1, rt.stack.last().map(|f| f.skill), u);
        if let Some(f) = rt.stack.last_mut() {
            f.dec_state = x;
            f.dec_choice = u;
            f.dec_start = f.steps;
        }
        if is_primitive(u) {
            return u;
        }
        rt.push(u, x, A::LEARN && m.policy.share.on);
    }
}

/// Where the stack is cut after a move (docs/DESIGN.md §3 rules 5–6): at the outermost
/// skill whose feature holds on arrival, or that has used up its steps; it
/// ends, and so does everything it invoked. `stack.len()` when none ends.
#[inline]
fn cut_at(m: &Model, stack: &[Frame], arrival: StateId) -> usize {
    stack.iter().position(|f| m.holds(f.skill, arrival) || f.steps >= m.params.max_skill_steps).unwrap_or(stack.len())
}

/// The crediting: the decision each chooser was waiting on is finished by this
/// step for the innermost chooser, and for each outer one whose child ended.
/// From the innermost outward: record the returned choice's performance, update
/// its B (Eqs. 14–15), share it with the other skills (docs/DESIGN.md §8),
/// update the chooser's Q (Eqs. 7, 10–13), add the step to the chooser's
/// return (Eq. 9), and pop the chooser if the cut reaches it.
#[allow(clippy::too_many_arguments)]
#[inline]
fn credit<V: Value, A: Access<V>, O: Observer>(
    m: &Model,
    acc: &mut A,
    rt: &mut Runtime,
    x: StateId,
    primitive: Choice,
    tr: &Transition,
    cut: usize,
    obs: &mut O,
    scores: &mut [f64],
) {
    let p = &m.params;
    let mut ret = Returned::primitive(primitive, x, p.cost);
    loop {
        if A::LEARN {
            let (t, stats) = acc.learn();
            stats.record(ret.choice, ret.sum, ret.reached);
            if ret.updates_b {
                // Eqs. 14–15: r_EVT is the reinforcement of the arrival step,
                // not a sum over the path, so B does not depend on distance.
                let b = &mut t.b[m.row(ret.invoked) * m.choices + ret.choice];
                *b += p.eta_b * (tr.reward - *b);
            }
            share::returned(m, t, &rt.stack, rt.stack_mask, &ret, tr, scores);
        }
        let level = rt.stack.len();
        let Some(f) = rt.stack.last_mut() else { break };
        let (holds, r_feat) = feature(m, f.skill, tr.arrival); // Eq. 7
        let (total, disc) = totals(m, &ret, m.policy.r_ext(ret.choice, tr.reward), r_feat); // Eq. 10
        if A::LEARN {
            let (t, _) = acc.learn();
            let next = next_max(m, t, f.skill, holds, tr.next, level, rt.stack_mask, scores); // Eq. 11
            learn_q(m, t, f.skill, f.dec_state, f.dec_choice, total, disc, ret.steps as usize, next); // Eqs. 11–13
        }
        f.sum += total; // Eq. 9: the skill's r_LOW to its own chooser
        f.disc += m.gamma_pow[f.dec_start as usize] * disc;
        if level - 1 < cut {
            break;
        }
        // This invocation ends and returns to its chooser.
        let f = rt.pop(p.mask_stack);
        obs.ended(f.skill, holds);
        // It ended by its own rule (feature or step cap), not cut off because
        // an outer skill ended.
        let own_end = holds || level - 1 == cut;
        if A::LEARN && own_end {
            let (t, stats) = acc.learn();
            t.ended(m, f.skill, f.sum, holds, stats.steps + 1); // paper §4
        }
        ret = Returned::skill(&f, own_end, holds); // Eq. 9: its r_LOW is f.sum
    }
}

/// Eq. 7 for `skill` on arrival: whether its feature holds, and r_FEAT = 0
/// if it does, else −R_FEAT.
#[inline]
pub(super) fn feature(m: &Model, skill: Choice, arrival: StateId) -> (bool, f64) {
    let holds = m.holds(skill, arrival);
    (holds, if holds { 0.0 } else { -m.params.r_feat })
}

/// Eq. 10's r_TOTAL of a returned choice for a chooser whose own r_EXT and
/// r_FEAT on arrival are given, and the same discounted inside the call
/// (SMDP: the chooser's rewards come at step K − 1).
#[inline]
pub(super) fn totals(m: &Model, ret: &Returned, r_ext: f64, r_feat: f64) -> (f64, f64) {
    let total = r_ext + r_feat + ret.sum; // Eq. 10, r_INT = 0
    let disc = ret.disc + m.gamma_pow[ret.steps as usize - 1] * (r_ext + r_feat);
    (total, disc)
}

/// Eq. 11's max_u Q^skill(x_w, u) over the choices `skill` will make next
/// on a stack of `depth` skills, those in `mask` (itself included;
/// docs/DESIGN.md §3 rules 4 and 8), 0 when its feature holds on arrival
/// (`holds`: the arrival is terminal for it). A skill off the stack reads
/// its cached row maximum instead ([`super::RowBest`], share.rs).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(super) fn next_max<V: Value>(
    m: &Model,
    t: &Tables<V>,
    skill: Choice,
    holds: bool,
    x_w: StateId,
    depth: usize,
    mask: Mask,
    scores: &mut [f64],
) -> f64 {
    if holds {
        return 0.0;
    }
    let qi = m.q_index(skill, x_w);
    let avail = m.available_locked(x_w, depth, mask, t.locked()) & m.policy.open_to(skill);
    select::max_with(&t.q[qi..][..m.choices], avail, scores)
}

/// Eqs. 11–13 for Q^skill(x_v, u), a choice that took `k` steps, returned
/// `total` (`disc` discounted) and leaves a max of `next` in x_w. Keeps the
/// cached row maxima, if any, up to date.
#[allow(clippy::too_many_arguments)]
#[inline]
pub(super) fn learn_q<V: Value>(
    m: &Model,
    t: &mut Tables<V>,
    skill: Choice,
    x_v: StateId,
    u: Choice,
    total: f64,
    disc: f64,
    k: usize,
    next: f64,
) {
    let p = &m.params;
    let (r, g) = match m.policy.discount {
        Discount::Smdp => (disc, m.gamma_pow[k]),
        Discount::PerDecision => (total, p.gamma.number()),
    };
    // A crystallising skill settles its values (docs/DESIGN.md §8):
    // η_Q·(c + (1 − c)·scale), c = eta_q_crystallised.
    let eta = m.policy.eta(p.eta_q, t.crystal.as_ref(), skill - PRIMITIVES);
    let i = m.q_index(skill, x_v) + u;
    let old = t.q[i].get();
    let e_q = g * next - old + r; // Eq. 11
    t.q[i] = V::put(old + eta * e_q); // Eq. 12 (Eq. 13: every other entry is unchanged)
    if let Some(c) = &mut t.row_best {
        c.wrote(m, &t.q, skill, x_v, u, old);
    }
}
