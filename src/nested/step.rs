//! One primitive step of Nested Q-learning (paper §2.3): the descent, where
//! each chooser on the stack picks its choice until a primitive is chosen
//! (Eq. 8), the world's move, the cut of the stack (docs/DESIGN.md §3 rules 5–6), and
//! the crediting of every decision the step finished, from the innermost
//! chooser outward (Eqs. 7, 9–15). Every equation of the learner is here.

use super::{Access, Frame, Model, Observer, RowBest, Runtime, Tables};
use crate::choices::{Choice, PRIMITIVES, is_primitive};
use crate::config::{AcrossCompletion, Discount, ExternalReward, Share};
use crate::rules::RuleSet;
use crate::select;
use crate::world::{Action, StateId, Transition, World};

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
    /// Shared experience: the skills whose feature held at an arrival of the
    /// run before its last, and the skills pushed above it (zero for a primitive).
    held: u128,
    above: u128,
    /// Shared experience that stops at a completion: the task was completed
    /// at an arrival of the run before its last.
    crossed: bool,
}

impl Returned {
    /// The skills this choice's experience may be shared with
    /// (`share_across_completion`, docs/DESIGN.md §8): every skill unless the
    /// task was completed during the run or on its last arrival; then every
    /// skill when `true`, none when `false`, and for `"terminal"`, when the
    /// completion was the last arrival, the skills whose feature holds there
    /// (Eq. 11's max is 0 for them: none looks past the completion's jump).
    #[inline]
    fn shareable_with(&self, m: &Model, tr: &Transition) -> u128 {
        match m.params.share_across_completion {
            AcrossCompletion::Always => u128::MAX,
            _ if !(self.crossed || tr.completed) => u128::MAX,
            AcrossCompletion::Terminal if !self.crossed => m.holding[tr.arrival as usize],
            _ => 0,
        }
    }
}

/// Eq. 8's argument for each choice: B^u(x) at the top level; Q^f(x, u) +
/// w_u·B^u(x) for skill f, w_u weighted by c + (1 − c)·s_f when f
/// crystallises (c = `bottom_up_weight_crystallised`, docs/DESIGN.md §8);
/// plus the exploration bonus E when exploring.
#[inline]
pub(super) fn score_into(m: &Model, t: &Tables, chooser: usize, x: StateId, explore: bool, scores: &mut [f64]) {
    let nc = m.choices;
    let b = &t.b[x as usize * nc..][..nc];
    if chooser == 0 {
        scores.copy_from_slice(b);
    } else {
        let q = &t.q[((chooser - 1) * m.layout.states() + x as usize) * nc..][..nc];
        // A crystallising skill chooses more by its own values: 1 (exactly,
        // so w·B is unchanged) when c = 1 or the skill is still exploring.
        let settle =
            t.crystal.as_ref().map_or(1.0, |cr| cr.settled(chooser - 1, m.params.bottom_up_weight_crystallised));
        for (((s, &q), &b), &w) in scores.iter_mut().zip(q).zip(b).zip(&m.bottom_up_weight) {
            *s = q + settle * w * b; // Eq. 8
        }
    }
    if explore {
        // A crystallising skill's κ is scaled down (paper §4).
        let scale = match &t.crystal {
            Some(c) if chooser > 0 => c.scale[chooser - 1],
            _ => 1.0,
        };
        t.recency.add_bonus(chooser, x as usize, m.params.kappa * scale, scores);
    }
}

/// The chooser index of the stack's top: 0 for the top level, 1 + skill number.
fn chooser_of(stack: &[Frame]) -> usize {
    stack.last().map_or(0, |f| 1 + f.skill - PRIMITIVES)
}

/// One primitive step: descend (Eq. 8), move, cut the stack, credit (Eqs. 9–15).
pub(super) fn advance<A: Access, O: Observer>(
    m: &Model,
    acc: &mut A,
    rt: &mut Runtime,
    world: &mut World,
    rules: &RuleSet,
    obs: &mut O,
) -> Transition {
    let x = world.state();
    // One buffer of choice scores for the whole step: Eq. 8's arguments in
    // the descent, scratch for Eq. 11's masked max in the crediting.
    let mut scores = [0.0; select::MAX_CHOICES];
    let scores = &mut scores[..m.choices];

    let primitive = descend(m, acc, rt, x, obs, scores);
    let tr = world.step(Action::from_index(primitive), rules);
    rt.last_primitive = Some(primitive);
    obs.stepped(&tr);
    for f in &mut rt.stack {
        f.steps += 1;
    }
    let cut = cut_at(m, &rt.stack, tr.arrival);
    credit(m, acc, rt, x, primitive, &tr, cut, obs, scores);
    if A::LEARN && m.params.share != Share::Off {
        // The runs still going have passed this arrival (shared experience).
        let h = m.holding[tr.arrival as usize];
        let crossed = tr.completed && m.params.share_across_completion != AcrossCompletion::Always;
        for f in &mut rt.stack {
            f.held |= h;
            f.crossed |= crossed;
        }
    }
    if A::LEARN {
        acc.learn().1.tick(tr.reward);
    }
    tr
}

/// The descent: each chooser, from the top of the stack down, picks u* (Eq. 8)
/// among the choices open to it, pushing every skill it picks, until a
/// primitive is chosen, which is returned. The depth cap makes only primitives
/// available at the bottom, so this loop runs at most max_depth + 1 times.
#[inline]
fn descend<A: Access, O: Observer>(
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
        let avail = m.available_locked(x, depth, rt.stack_mask, acc.tables().locked());
        let u = match rt.forced_top.take() {
            Some(u) if depth == 0 => u,
            forced => {
                rt.forced_top = forced;
                score_into(m, acc.tables(), chooser, x, A::LEARN, scores);
                select::argmax(scores, avail, &mut rt.rng) // Eq. 8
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
            return u;
        }
        if A::LEARN && m.params.share != Share::Off {
            for f in &mut rt.stack {
                f.above |= 1 << u;
            }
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
            held: 0,
            above: 0,
            crossed: false,
        });
        rt.stack_mask |= 1 << u;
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
/// its B (Eqs. 14–15), update the chooser's Q (Eqs. 7, 10–12), add the step to
/// the chooser's return (Eq. 9), and pop the chooser if the cut reaches it.
#[allow(clippy::too_many_arguments)]
#[inline]
fn credit<A: Access, O: Observer>(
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
    let mut ret = Returned {
        choice: primitive,
        steps: 1,
        sum: -p.cost, // Eq. 9, primitive: r_LOW = −C
        disc: -p.cost,
        invoked: x,
        updates_b: true,
        reached: true,
        held: 0,
        above: 0,
        crossed: false,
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
            // Shared experience (docs/DESIGN.md §8): the returned choice as
            // experience for the skills other than its chooser.
            let primitive = is_primitive(ret.choice);
            let with = if p.share == Share::Off { 0 } else { ret.shareable_with(m, tr) };
            match p.share {
                _ if with == 0 => {}
                Share::Primitives | Share::All if primitive => {
                    share_primitive(m, t, &rt.stack, &ret, tr, m.skills_mask & with, scores)
                }
                Share::Spatial if primitive => {
                    share_primitive(m, t, &rt.stack, &ret, tr, m.spatial_mask() & with, scores)
                }
                Share::Returns | Share::Spatial | Share::All if !primitive && ret.updates_b => {
                    share_return(m, t, rt.stack_mask, with, &ret, tr)
                }
                _ => {}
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
        let (total, disc) = totals(m, &ret, r_ext, r_feat);
        if A::LEARN {
            let (t, _) = acc.learn();
            // Eq. 11: the max is over the choices f may make next, and 0 when
            // f's feature holds on arrival (arrival is terminal for f).
            let next = if holds {
                0.0
            } else {
                let qi = m.q_index(f.skill, tr.next);
                let avail = m.available_locked(tr.next, level, rt.stack_mask, t.locked());
                select::max_with(&t.q[qi..][..m.choices], avail, scores)
            };
            learn_q(m, t, f.skill, f.dec_state, f.dec_choice, total, disc, k, next);
        }
        f.sum += total; // Eq. 9: the skill's r_LOW to its own chooser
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
        // It ended by its own rule (feature or step cap), not cut off because
        // an outer skill ended.
        let own_end = holds || level - 1 == cut;
        if A::LEARN && own_end {
            let (t, stats) = acc.learn();
            let skill = f.skill - PRIMITIVES;
            if let (Some(c), Some(rule)) = (&mut t.crystal, &p.crystallise)
                && c.record(skill, f.sum, stats.steps + 1, rule)
            {
                t.recency.restart(1 + skill);
            }
            if let (Some(s), Some(rule)) = (&mut t.strata, &p.stratify)
                && s.record(skill, holds, rule)
                && t.row_best.is_some()
            {
                // The standard mask changed: the cached maxima are rebuilt.
                t.row_best = Some(RowBest::build(m, &t.q, s.locked));
            }
        }
        ret = Returned {
            choice: f.skill,
            steps: f.steps,
            sum: f.sum,
            disc: f.disc,
            invoked: f.invoked,
            updates_b: own_end,
            reached: holds,
            held: f.held,
            above: f.above,
            crossed: f.crossed,
        };
    }
}

/// Eq. 10's r_TOTAL of a returned choice for a chooser whose own r_EXT and
/// r_FEAT on arrival are given, and the same discounted inside the call
/// (SMDP: the chooser's rewards come at step K − 1).
#[inline]
fn totals(m: &Model, ret: &Returned, r_ext: f64, r_feat: f64) -> (f64, f64) {
    let total = r_ext + r_feat + ret.sum; // Eq. 10, r_INT = 0
    let disc = ret.disc + m.gamma_pow[ret.steps as usize - 1] * (r_ext + r_feat);
    (total, disc)
}

/// Eqs. 11–13 for Q^skill(x_v, u), a choice that took `k` steps, returned
/// `total` (`disc` discounted) and leaves a max of `next` in x_w. Keeps the
/// cached row maxima, if any, up to date.
#[allow(clippy::too_many_arguments)]
#[inline]
fn learn_q(
    m: &Model,
    t: &mut Tables,
    skill: Choice,
    x_v: StateId,
    u: Choice,
    total: f64,
    disc: f64,
    k: usize,
    next: f64,
) {
    let p = &m.params;
    let (r, g) = match p.discount {
        Discount::Smdp => (disc, m.gamma_pow[k]),
        Discount::PerDecision => (total, p.gamma),
    };
    // A crystallising skill settles its values (docs/DESIGN.md §8):
    // η_Q·(c + (1 − c)·scale), c = eta_q_crystallised.
    let eta = t.crystal.as_ref().map_or(p.eta_q, |cr| p.eta_q * cr.settled(skill - PRIMITIVES, p.eta_q_crystallised));
    let i = m.q_index(skill, x_v) + u;
    let old = t.q[i];
    let e_q = g * next - old + r; // Eq. 11
    t.q[i] = old + eta * e_q; // Eq. 12 (Eq. 13: every other entry is unchanged)
    if let Some(c) = &mut t.row_best {
        c.wrote(m, &t.q, skill, x_v, u, old);
    }
}

/// Eq. 7 for `skill` on arrival: whether its feature holds, and r_FEAT.
#[inline]
fn feature(m: &Model, skill: Choice, arrival: StateId) -> (bool, f64) {
    let holds = m.holds(skill, arrival);
    (holds, if holds { 0.0 } else { -m.params.r_feat })
}

/// Shared experience, a primitive step (x, a → x′): Q^f(x, a) of every skill
/// f in `with` other than the one that chose a, whose feature does not hold in x, is
/// updated as if f had chosen a — f's own r_FEAT at x′ (Eq. 7), 0 for the max
/// when f's feature holds at x′, else Eq. 11's max over f's available set at
/// x′: for a skill on the stack, the one it will choose from (its depth and
/// the skills below it); for one off the stack, the set it would have alone
/// on the stack (the cached row maximum).
fn share_primitive(
    m: &Model,
    t: &mut Tables,
    stack: &[Frame],
    ret: &Returned,
    tr: &Transition,
    with: u128,
    scores: &mut [f64],
) {
    let chooser = stack.last().map_or(0, |f| 1u128 << f.skill);
    let on_stack = stack.iter().fold(0u128, |mk, g| mk | 1 << g.skill);
    let x = ret.invoked;
    let r_ext = tr.reward;
    let learners = with & !chooser & !m.holding[x as usize];
    for f in PRIMITIVES..m.choices {
        if learners >> f & 1 == 0 {
            continue;
        }
        let (holds, r_feat) = feature(m, f, tr.arrival);
        let next = if holds {
            0.0
        } else if on_stack >> f & 1 == 1
            && let Some(i) = stack.iter().rposition(|g| g.skill == f)
        {
            let below = stack[..=i].iter().fold(0u128, |mk, g| mk | 1 << g.skill);
            let qi = m.q_index(f, tr.next);
            select::max_with(&t.q[qi..][..m.choices], m.available_locked(tr.next, i + 1, below, t.locked()), scores)
        } else {
            t.row_best.as_ref().expect("built when shared experience is on").max(m, f, tr.next)
        };
        let (total, disc) = totals(m, ret, r_ext, r_feat);
        learn_q(m, t, f, x, ret.choice, total, disc, 1, next);
    }
}

/// Shared experience, a skill c's run that ended by c's own rule (its
/// feature or its step cap), invoked in x₀, K steps, returning r_LOW: Q^f(x₀,
/// c) of every other skill f for which the run is valid experience — f was
/// not on the stack during the run (not below c, the chooser included, nor
/// pushed above it), f's feature held neither in x₀ nor at any arrival of the
/// run but the last, and c was available to f alone in x₀. Eq. 11's max is
/// over f's available set alone on the stack at x_w, 0 when f's feature
/// holds on arrival. Only skills in `with` learn.
fn share_return(m: &Model, t: &mut Tables, below: u128, with: u128, ret: &Returned, tr: &Transition) {
    let c = ret.choice;
    let x0 = ret.invoked;
    // c available to a skill alone in x₀ (c ≠ f is excluded below).
    if m.available_locked(x0, 1, 0, t.locked()) >> c & 1 == 0 {
        return;
    }
    let skip = below | !with | ret.above | ret.held | m.holding[x0 as usize] | 1 << c;
    let r_ext = if m.params.external_reward == ExternalReward::EveryLevel { tr.reward } else { 0.0 };
    let k = ret.steps as usize;
    for f in PRIMITIVES..m.choices {
        if skip >> f & 1 == 1 {
            continue;
        }
        let (holds, r_feat) = feature(m, f, tr.arrival);
        let next = if holds {
            0.0
        } else {
            t.row_best.as_ref().expect("built when shared experience is on").max(m, f, tr.next)
        };
        let (total, disc) = totals(m, ret, r_ext, r_feat);
        learn_q(m, t, f, x0, c, total, disc, k, next);
    }
}
