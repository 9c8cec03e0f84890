//! Shared experience (docs/DESIGN.md §8, intra-option learning): a choice
//! that returned to its chooser, a primitive step or a skill's run, updates
//! the other skills it is valid experience for, with the step's own Eqs. 7
//! and 10–13 (step.rs) and each skill's own terms.
//!
//! The row maximum that shared experience reads: for every skill f and state
//! x, which entry of Q^f(x, ·) is the largest over the choices f may make
//! there *alone on the stack* (its "standard" mask, [`Model::alone`]). Eq.
//! 11's max for an off-stack f is then one lookup instead of a 75-wide scan
//! per skill per step.
//!
//! The cache holds the index the direct scan ([`crate::select::max`]: the
//! first strictly larger entry, in index order) would find, so the value read
//! is the same f64 as the direct max, −0.0 and 0.0 included. It is derived
//! from the Q tables: never stored in a snapshot, built at the first learning
//! step with shared experience on, dropped whenever the mask it is for could
//! change (the caps, the stack masking) or the tables are replaced.

use super::step::{Returned, feature, learn_q, next_max, totals};
use super::{Frame, Model, Tables};
use crate::choices::{Choice, PRIMITIVES, is_primitive};
use crate::config::{AcrossCompletion, Discount};
use crate::mask::Mask;
use crate::select;
use crate::values::Value;
use crate::world::{StateId, Transition};

/// The runs still going have passed the arrival of `tr`: they note the
/// skills whose feature holds there and, where it limits sharing, a completion.
#[inline]
pub(super) fn arrived(m: &Model, stack: &mut [Frame], tr: &Transition) {
    let s = &m.policy.share;
    if !s.on {
        return;
    }
    let h = m.holding[tr.arrival as usize];
    let crossed = tr.completed && s.notes_completions;
    for f in stack {
        f.held |= h;
        f.crossed |= crossed;
    }
}

/// The choice `ret` returned to the top of `stack` (whose skills are
/// `stack_mask`) as experience for the other skills: a primitive step for
/// the skills primitive steps are shared with, a run that ended by its own
/// rule for those it is valid for.
#[inline]
pub(super) fn returned<V: Value>(
    m: &Model,
    t: &mut Tables<V>,
    stack: &[Frame],
    stack_mask: Mask,
    ret: &Returned,
    tr: &Transition,
    scores: &mut [f64],
) {
    let s = &m.policy.share;
    if is_primitive(ret.choice) {
        if !s.steps.is_empty() {
            let with = s.steps & shareable_with(m, ret, tr);
            if !with.is_empty() {
                share_primitive(m, t, stack, ret, tr, with, scores);
            }
        }
    } else if s.runs && ret.updates_b {
        let with = shareable_with(m, ret, tr);
        if !with.is_empty() {
            share_return(m, t, stack_mask, with, ret, tr);
        }
    }
}

/// The skills `ret`'s experience may be shared with
/// (`share_across_completion`, docs/DESIGN.md §8): every skill unless the
/// task was completed during the run or on its last arrival; then every
/// skill when `true`, none when `false`, and for `"terminal"`, when the
/// completion was the last arrival, the skills whose feature holds there
/// (Eq. 11's max is 0 for them: none looks past the completion's jump).
#[inline]
fn shareable_with(m: &Model, ret: &Returned, tr: &Transition) -> Mask {
    match m.policy.share.across {
        AcrossCompletion::Always => Mask::FULL,
        _ if !(ret.crossed || tr.completed) => Mask::FULL,
        AcrossCompletion::Terminal if !ret.crossed => m.holding[tr.arrival as usize],
        _ => Mask::EMPTY,
    }
}

/// A primitive step (x, a → x′): Q^f(x, a) of every skill f in `with` other
/// than the one that chose a, whose feature does not hold in x, is updated as
/// if f had chosen a. Eq. 11's max is over f's available set at x′: for a
/// skill on the stack, the one it will choose from (its depth and the skills
/// below it); for one off the stack, the set it would have alone on the
/// stack (the cached row maximum).
fn share_primitive<V: Value>(
    m: &Model,
    t: &mut Tables<V>,
    stack: &[Frame],
    ret: &Returned,
    tr: &Transition,
    with: Mask,
    scores: &mut [f64],
) {
    let chooser = stack.last().map_or(Mask::EMPTY, |f| Mask::bit(f.skill));
    let on_stack: Mask = stack.iter().map(|g| g.skill).collect();
    let learners = with & !chooser & !m.holding[ret.invoked as usize] & m.skills_mask;
    // Each learner reads and writes only its own rows, so the few on the
    // stack can go first and the rest after, in one tight loop.
    learn_on_stack(m, t, learners & on_stack, stack, ret, tr, scores);
    learn_alone(m, t, learners & !on_stack, ret, tr);
}

/// [`learn_on_stack`] for skills off the stack, which choose next from their
/// cached row maxima: the bulk of shared experience (every position skill
/// learns from every primitive step) and every shared run. The same Eqs. 7
/// and 10–13 with the same operations in the same order, the terms every
/// learner shares worked out once, and the learners' entries found by stride.
fn learn_alone<V: Value>(m: &Model, t: &mut Tables<V>, learners: Mask, ret: &Returned, tr: &Transition) {
    let p = &m.params;
    let r_ext = m.policy.r_ext(ret.choice, tr.reward); // Eq. 10
    // Eq. 7: r_FEAT = 0 where a learner's feature holds on arrival, −R_FEAT elsewhere.
    let (reached, missed) = (totals(m, ret, r_ext, 0.0), totals(m, ret, r_ext, -p.r_feat)); // Eq. 10
    let k = ret.steps as usize;
    // Eq. 11's reward term and γ^K, as learn_q takes them.
    let (g, r_reached, r_missed) = match m.policy.discount {
        Discount::Smdp => (m.gamma_pow[k], reached.1, missed.1),
        Discount::PerDecision => (p.gamma.number(), reached.0, missed.0),
    };
    let (x, u, holding) = (ret.invoked, ret.choice, m.holding[tr.arrival as usize]);
    let (first, stride) = (m.q_index(PRIMITIVES, x) + u, m.skill_stride());
    let cache = t.row_best.as_mut().expect("built when shared experience is on");
    let (at, next_at) = (RowBest::key(m, PRIMITIVES, x), RowBest::key(m, PRIMITIVES, tr.next));
    for f in learners.ones() {
        let s = f - PRIMITIVES;
        let holds = holding.has(f);
        let next = if holds { 0.0 } else { cache.value[next_at + s] }; // Eq. 11's max
        let r = if holds { r_reached } else { r_missed };
        let eta = m.policy.eta(p.eta_q, t.crystal.as_ref(), s);
        let i = first + s * stride;
        let old = t.q[i].get();
        let e_q = g * next - old + r; // Eq. 11
        let new = V::put(old + eta * e_q); // Eq. 12 (Eq. 13: every other entry is unchanged)
        t.q[i] = new;
        cache.wrote_at(m, &t.q, f, x, at + s, u, old, new.get());
    }
}

/// A skill c's run that ended by c's own rule (its feature or its step cap),
/// invoked in x₀: Q^f(x₀, c) of every other skill f in `with` for which the
/// run is valid experience — f was not on the stack during the run (not
/// below c, the chooser included, nor pushed above it), f's feature held
/// neither in x₀ nor at any arrival of the run but the last, and c was
/// available to f alone in x₀. Eq. 11's max is over f's available set alone
/// on the stack at x_w.
fn share_return<V: Value>(m: &Model, t: &mut Tables<V>, below: Mask, with: Mask, ret: &Returned, tr: &Transition) {
    let (c, x0) = (ret.choice, ret.invoked);
    // c available to a skill alone in x₀ (c ≠ f is excluded below).
    if !m.available_locked(x0, 1, Mask::EMPTY, t.locked()).has(c) {
        return;
    }
    let skip = below | !with | ret.above | ret.held | m.holding[x0 as usize] | Mask::bit(c);
    learn_alone(m, t, !skip & m.policy.chosen_by(c), ret, tr);
}

/// Eqs. 7 and 10–13 for every skill f in `learners`, each on `stack`:
/// Q^f(x, u) learns from `ret` (choice u, invoked in x, K steps) as if f had
/// chosen it, with f's own r_FEAT on arrival and Eq. 11's max over the set
/// f will choose from (its depth and the skills below it).
fn learn_on_stack<V: Value>(
    m: &Model,
    t: &mut Tables<V>,
    learners: Mask,
    stack: &[Frame],
    ret: &Returned,
    tr: &Transition,
    scores: &mut [f64],
) {
    let r_ext = m.policy.r_ext(ret.choice, tr.reward); // Eq. 10
    for f in learners.ones() {
        let i = stack.iter().rposition(|g| g.skill == f).expect("a learner on the stack");
        let below: Mask = stack[..=i].iter().map(|g| g.skill).collect();
        let (holds, r_feat) = feature(m, f, tr.arrival); // Eq. 7
        let next = next_max(m, t, f, holds, tr.next, i + 1, below, scores); // Eq. 11
        let (total, disc) = totals(m, ret, r_ext, r_feat); // Eq. 10
        learn_q(m, t, f, ret.invoked, ret.choice, total, disc, ret.steps as usize, next); // Eqs. 11–13
    }
}

/// Per (state, skill), the index of the standard-mask maximum of Q^f(x, ·):
/// one state's entries for every skill side by side, since shared experience
/// reads and writes them for all skills at once.
#[derive(Debug, Clone)]
pub struct RowBest {
    best: Vec<u16>,
    /// The value at `best` (the same f64): read without touching the Q table.
    value: Vec<f64>,
    /// The skills stratification locked when it was built (part of the mask).
    locked: Mask,
    /// A row's worth of scratch for a rescan.
    scratch: Vec<f64>,
}

/// Equal when they cache the same maxima for the same mask (the scratch
/// is not part of it).
impl PartialEq for RowBest {
    fn eq(&self, o: &RowBest) -> bool {
        (&self.best, &self.value, self.locked) == (&o.best, &o.value, o.locked)
    }
}

impl RowBest {
    /// The cache for tables `q` (the model's layout: skill, then state, then choice).
    pub fn build<V: Value>(m: &Model, q: &[V], locked: Mask) -> RowBest {
        let ns = m.rows.len();
        let mut best = vec![0u16; m.skills() * ns];
        let mut value = vec![0.0; m.skills() * ns];
        let mut scratch = vec![0.0; m.choices];
        for r in 0..ns {
            for s in 0..m.skills() {
                let (k, x) = (r * m.skills() + s, m.rows.state(r));
                best[k] = scan(m, q, PRIMITIVES + s, x, locked, &mut scratch);
                value[k] = q[m.q_index(PRIMITIVES + s, x) + best[k] as usize].get();
            }
        }
        RowBest { best, value, locked, scratch }
    }

    /// Where (x, skill)'s entry is: a state's skills side by side.
    #[inline(always)]
    fn key(m: &Model, skill: Choice, x: StateId) -> usize {
        m.row(x) * m.skills() + (skill - PRIMITIVES)
    }

    /// max_u Q^skill(x, u) over the standard mask: the same value as
    /// `select::max(row, m.alone(x, skill, locked))`.
    #[inline]
    pub fn max(&self, m: &Model, skill: Choice, x: StateId) -> f64 {
        self.value[Self::key(m, skill, x)]
    }

    /// Q^skill(x, u) has just changed from `old` to its value in `q`. An
    /// increase, or a change off the argmax, is O(1); the argmax entry
    /// decreasing rescans the row.
    #[inline]
    pub fn wrote<V: Value>(&mut self, m: &Model, q: &[V], skill: Choice, x: StateId, u: Choice, old: f64) {
        let new = q[m.q_index(skill, x) + u].get();
        self.wrote_at(m, q, skill, x, Self::key(m, skill, x), u, old, new);
    }

    /// [`RowBest::wrote`] with (x, skill)'s key `k` and the entry's new value known.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn wrote_at<V: Value>(
        &mut self,
        m: &Model,
        q: &[V],
        skill: Choice,
        x: StateId,
        k: usize,
        u: Choice,
        old: f64,
        new: f64,
    ) {
        let b = self.best[k] as usize;
        if u == b {
            // Every earlier available entry is below `old`, every later one
            // at most `old`: it stays the first maximum unless it fell.
            if new < old {
                self.best[k] = scan(m, q, skill, x, self.locked, &mut self.scratch);
                self.value[k] = q[m.q_index(skill, x) + self.best[k] as usize].get();
            } else {
                self.value[k] = new;
            }
        } else if (new > self.value[k] || (new == self.value[k] && u < b)) && m.alone(x, skill, self.locked).has(u) {
            self.best[k] = u as u16;
            self.value[k] = new;
        }
    }

    /// Whether every entry is what a scan of `q` finds (tests, checks).
    pub fn matches<V: Value>(&self, m: &Model, q: &[V], locked: Mask) -> bool {
        *self == RowBest::build(m, q, locked)
    }

    /// The locked skills it was built for.
    pub fn locked(&self) -> Mask {
        self.locked
    }
}

/// The index the direct scan finds: the first available entry larger than
/// every one before it.
fn scan<V: Value>(m: &Model, q: &[V], skill: Choice, x: StateId, locked: Mask, scratch: &mut [f64]) -> u16 {
    let row = &q[m.q_index(skill, x)..][..m.choices];
    let avail = m.alone(x, skill, locked);
    let u = select::first_max_index_fast(row, avail, scratch);
    debug_assert_eq!(row[u].get().to_bits(), select::max(row, avail).to_bits());
    u as u16
}
