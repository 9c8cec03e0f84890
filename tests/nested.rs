//! The nested learner (paper §2.3, docs/DESIGN.md §3) on a row of two or three cells,
//! through the public API: every expected value is computed by hand in the
//! comment beside it, with the paper's equation numbers.
//!
//! The world: one row, no panels, the light always off, so a state is just the
//! cell (light none, floor white) and the features that hold in cell p are
//! "no light", "white floor" and "position p". r_EXT is +0.5 in cell 1 and −1
//! elsewhere; no rule completes the task, so nothing moves but the animat.
//!
//! The parameters are short binary fractions (η_Q = η_B = γ = 0.5, C = R_FEAT
//! = 1), so every value below is exact in f64. κ = 0 and w_B = 0: a choice is
//! the argmax of the Q entries a test sets (never a tie, so the RNG is never
//! drawn), and the top-level choice is forced with `Runtime::forced_top`.
//!
//! Where the engine fills a gap in the paper (docs/DESIGN.md §3), the comments say so:
//! the default semi-Markov discounting, r_EXT counted once, a max of 0 when the
//! chooser's feature holds, a max over the available choices only, and r_EVT
//! as the reinforcement of the arrival step.

use crate::row_world;
use crate::row_world::{RIGHT, STAY, UP, assert_changes, go};

use nestedq::choices::{Choice, PRIMITIVES, description, skill_choice};
use nestedq::config::{Discount, Gamma, LearnerConfig};
use nestedq::mask::Mask;
use nestedq::nested::{Nested, StartValues};
use nestedq::rules::RuleSet;
use nestedq::world::{Floor, Light, Sensors, StateId, World};

/// The skill whose feature is "blue floor": never reachable here (no panels).
fn blue_floor() -> Choice {
    skill_choice(3 + Floor::Blue as usize)
}

fn params() -> LearnerConfig {
    LearnerConfig {
        eta_q: 0.5,
        eta_b: 0.5,
        gamma: Gamma::Value(0.5),
        cost: 1.0,
        r_feat: 1.0,
        kappa: 0.0,
        bottom_up_weight: 0.0,
        ..LearnerConfig::default()
    }
}

/// A learner and its world: a row of `width` cells, the animat in cell 0.
struct Tiny {
    world: World,
    rules: RuleSet,
    n: Nested,
}

fn tiny(width: u32, params: LearnerConfig) -> Tiny {
    params.validate().expect("valid parameters");
    let (world, rules) = row_world::row_world(width);
    let n: Nested = Nested::new(world.layout(), &params, StartValues::uniform(0.0), 7);
    let t = Tiny { world, rules, n };
    for p in 0..width {
        assert_eq!(t.x(p), p, "a state is its cell in this world");
    }
    t
}

impl Tiny {
    /// The state of cell `p` (light none, white floor).
    fn x(&self, p: u32) -> StateId {
        self.world.layout().state_id(Sensors { light: Light::None, floor: Floor::White, position: p })
    }
    /// Index of Q^skill(x, u) in `tables.q` (its documented layout).
    fn qi(&self, skill: Choice, x: StateId, u: Choice) -> usize {
        ((skill - PRIMITIVES) * self.world.layout().states() + x as usize) * self.n.model.choices + u
    }
    /// Index of B^u(x) in `tables.b`.
    fn bi(&self, x: StateId, u: Choice) -> usize {
        x as usize * self.n.model.choices + u
    }
    fn set_q(&mut self, skill: Choice, x: StateId, u: Choice, v: f64) {
        let i = self.qi(skill, x, u);
        self.n.tables.q[i] = v;
        assert_eq!(self.q(skill, x, u), v, "q_row reads what was set");
    }
    fn set_b(&mut self, x: StateId, u: Choice, v: f64) {
        let i = self.bi(x, u);
        self.n.tables.b[i] = v;
        assert_eq!(self.b(x, u), v, "b_row reads what was set");
    }
    fn q(&self, skill: Choice, x: StateId, u: Choice) -> f64 {
        self.n.q_row(skill, x)[u]
    }
    fn b(&self, x: StateId, u: Choice) -> f64 {
        self.n.b_row(x)[u]
    }
    /// One learning step; checks the animat went from `from` to `to`.
    fn step(&mut self, from: u32, to: u32) -> f64 {
        assert_eq!(self.world.position(), from);
        let tr = self.n.step(&mut self.world, &self.rules);
        assert_eq!((tr.arrival, tr.next), (self.x(to), self.x(to)), "moved {from} → {to}");
        tr.reward
    }
    /// The skills on the stack, outermost first, with their step counts.
    fn stack(&self) -> Vec<(Choice, u32)> {
        self.n.runtime.stack.iter().map(|f| (f.skill, f.steps)).collect()
    }
}

#[test]
fn the_position_skills_are_numbered_after_the_lights_and_floors() {
    assert_eq!((go(0), go(1), go(2)), (11, 12, 13));
    assert_eq!(description(go(2)), "Spatial location 2");
    assert_eq!(description(blue_floor()), "Find blue panel");
}

#[test]
fn a_fresh_learner_starts_the_position_skills_moves_at_their_own_value_and_every_other_q_at_initial_q() {
    let (world, _) = row_world::row_world(3);
    let start = StartValues { q: -7.5, position_moves: 0.25 };
    let n: Nested = Nested::new(world.layout(), &params(), start, 7);
    let states = world.layout().states();
    for skill in skill_choice(0)..go(2) + 1 {
        // Lights and floors come first (3 + 3 features), then one skill per cell.
        let position = skill >= skill_choice(6);
        for x in 0..states as StateId {
            let row = n.q_row(skill, x);
            for (u, &q) in row.iter().enumerate() {
                let want = if position && u < PRIMITIVES { 0.25 } else { -7.5 };
                assert_eq!(q, want, "Q^{skill}({x}, {u})");
            }
        }
    }
    let uniform: Nested = Nested::new(world.layout(), &params(), StartValues::uniform(-7.5), 7);
    assert!(uniform.tables.q.iter().all(|&q| q == -7.5));
}

#[test]
fn a_primitive_choice_of_a_skill_is_learned_by_eqs_11_and_12() {
    for discount in [Discount::Smdp, Discount::PerDecision] {
        let mut t = tiny(3, LearnerConfig { discount, ..params() });
        let a = go(2);
        t.set_q(a, 0, RIGHT, 2.0); // a's choice in cell 0: Right (the other entries are 0)
        t.set_q(a, 1, UP, 0.75); // the largest available entry in cell 1
        t.set_q(a, 1, go(1), 5.0); // not available in cell 1: its feature holds there
        t.set_q(a, 1, a, 7.0); // not available: a is on the stack
        t.n.runtime.forced_top = Some(a);
        let (q0, b0) = (t.n.tables.q.clone(), t.n.tables.b.clone());

        let r_ext = t.step(0, 1);
        assert_eq!(r_ext, 0.5);
        assert_eq!(t.n.runtime.last_primitive, Some(RIGHT));
        assert_eq!(t.stack(), [(a, 1)], "{discount:?}: a has run one step and goes on");
        assert_eq!(t.n.runtime.stack[0].invoked, 0);
        // Eq. 7: r_FEAT = −R_FEAT = −1 (a's feature, cell 2, does not hold in 1).
        // Eq. 9: r_LOW = −C = −1 (a primitive).
        // Eq. 10: r_TOTAL = r_EXT + r_INT + r_FEAT + r_LOW = 0.5 + 0 − 1 − 1 = −1.5.
        // Eq. 11: e_Q = γ·max_u Q^a(1, u) − Q^a(0, Right) + r_TOTAL
        //             = 0.5·0.75 − 2 − 1.5 = −3.125
        //   (K = 1, so γ^K = γ and both discountings agree; the max is over the
        //   choices available in 1, so neither 5 nor 7 enters it).
        // Eq. 12: Q^a(0, Right) = 2 + η_Q·e_Q = 2 + 0.5·(−3.125) = 0.4375.
        // Eq. 13: no other Q entry changes.
        assert_changes(&format!("{discount:?} Q"), &q0, &t.n.tables.q, &[(t.qi(a, 0, RIGHT), 0.4375)]);
        // Eq. 15, primitive: B^Right(0) = 0 + η_B·(r_EVT − 0) = 0.5·0.5 = 0.25,
        // r_EVT being the step's r_EXT. B^a is not touched: a is still running.
        assert_changes(&format!("{discount:?} B"), &b0, &t.n.tables.b, &[(t.bi(0, RIGHT), 0.25)]);
    }
}

/// 1×3, animat in 0. The top level calls A = "position 2", which calls
/// B = "position 1"; B stays once, then steps Right into cell 1 and ends
/// there after K = 2 steps, returning to A.
fn child_call(discount: Discount) -> (Tiny, Choice, Choice) {
    let mut t = tiny(3, LearnerConfig { discount, ..params() });
    let (a, b) = (go(2), go(1));
    t.set_q(a, 0, b, 2.0); // A in 0 calls B
    t.set_q(b, 0, STAY, 1.0); // B in 0 stays first ...
    t.set_q(b, 0, RIGHT, 0.5); // ... then, Stay having dropped below 0.5, goes Right
    t.set_q(a, 1, RIGHT, 0.75); // the largest entry A may choose next, in 1
    t.set_q(a, 1, b, 5.0); // not available in 1: B's feature holds there
    t.set_q(b, 1, UP, 3.0); // never used: cell 1 is terminal for B
    t.n.runtime.forced_top = Some(a);
    (t, a, b)
}

/// Steps [`child_call`] through both steps, checking everything but A's
/// update, and returns Q^A(0, B) after them.
fn run_child_call(discount: Discount) -> f64 {
    let (mut t, a, b) = child_call(discount);
    let q0 = t.n.tables.q.clone();

    // Step 1: A calls B, B stays in 0 (r_EXT = −1).
    assert_eq!(t.step(0, 0), -1.0);
    assert_eq!(t.stack(), [(a, 1), (b, 1)]);
    // B's decision (a primitive):
    // Eq. 10: r_TOTAL = r_EXT + r_FEAT + r_LOW = −1 − 1 − 1 = −3 (B's cell 1 not reached).
    // Eq. 11: e_Q = γ·max_u Q^B(0, u) − Q^B(0, Stay) + r_TOTAL = 0.5·1 − 1 − 3 = −3.5
    //   (the max is Q^B(0, Stay) = 1 itself).
    // Eq. 12: Q^B(0, Stay) = 1 + 0.5·(−3.5) = −0.75.
    // A's decision is still waiting on B: Q^A(0, B) stays 2.
    assert_changes("step 1", &q0, &t.n.tables.q, &[(t.qi(b, 0, STAY), -0.75)]);
    let q1 = t.n.tables.q.clone();

    // Step 2: B goes Right (0.5 > 0 > −0.75) into cell 1, its feature (r_EXT = 0.5).
    assert_eq!(t.step(0, 1), 0.5);
    assert_eq!(t.stack(), [(a, 2)], "B ended in its feature; A goes on");
    // B's decision:
    // Eq. 10: r_TOTAL = 0.5 + 0 − 1 = −0.5 (Eq. 7: r_FEAT = 0, B's feature holds).
    // Eq. 11: e_Q = γ·0 − 0.5 − 0.5 = −1: the max is taken as 0 because
    //   arrival in B's feature is terminal for B (docs/DESIGN.md §3).
    // Eq. 12: Q^B(0, Right) = 0.5 + 0.5·(−1) = 0.
    // A's decision (B, K = 2 steps):
    // Eq. 9: r_LOW = Σ of B's r_TOTAL = −3 + (−0.5) = −3.5.
    // Eq. 7: r_FEAT = −1 (A's cell 2 not reached in 1).
    // Eq. 10: r_TOTAL = r_FEAT + r_LOW = −4.5; r_EXT is not added again at A's
    //   level: it was counted once, where the primitive was issued (docs/DESIGN.md §3;
    //   the literal reading, +0.5 here, is the `every_level` variant).
    let q_ab = t.q(a, 0, b);
    assert_changes("step 2", &q1, &t.n.tables.q, &[(t.qi(b, 0, RIGHT), 0.0), (t.qi(a, 0, b), q_ab)]);
    q_ab
}

#[test]
fn a_child_skill_returning_after_k_steps_is_learned_with_smdp_discounting() {
    // Eq. 11 as semi-Markov (the default, docs/DESIGN.md §3): R = Σ_k γ^k r_k over the
    // call, with A's own r_FEAT on its last step, and γ^K on the max:
    //   R = γ^0·(−3) + γ^1·(−0.5) + γ^1·(−1) = −3 − 0.25 − 0.5 = −3.75
    //   e_Q = γ^2·max_u Q^A(1, u) − Q^A(0, B) + R = 0.25·0.75 − 2 − 3.75 = −5.5625
    // Eq. 12: Q^A(0, B) = 2 + 0.5·(−5.5625) = −0.78125.
    // (The paper's literal Eq. 11 gives −1.0625, the next test.)
    assert_eq!(run_child_call(Discount::Smdp), -0.78125);
}

#[test]
fn a_child_skill_returning_after_k_steps_is_learned_with_per_decision_discounting() {
    // Eq. 11 as the paper writes it: one γ per decision, r_TOTAL undiscounted:
    //   e_Q = γ·max_u Q^A(1, u) − Q^A(0, B) + r_TOTAL = 0.5·0.75 − 2 − 4.5 = −6.125
    // Eq. 12: Q^A(0, B) = 2 + 0.5·(−6.125) = −1.0625.
    assert_eq!(run_child_call(Discount::PerDecision), -1.0625);
}

#[test]
fn eq_15_moves_b_to_the_arrival_reinforcement_for_a_primitive_and_a_skill_that_reached_its_feature() {
    let (mut t, a, b) = child_call(Discount::Smdp);
    for (u, v) in [(STAY, 1.0), (RIGHT, -1.0), (b, -2.0), (a, 3.0)] {
        t.set_b(0, u, v); // w_B = 0 and the top choice is forced: no effect on choices
    }
    let b0 = t.n.tables.b.clone();

    assert_eq!(t.step(0, 0), -1.0);
    // Eqs. 14–15, primitive Stay from 0: r_EVT = its step's r_EXT = −1,
    //   B^Stay(0) = 1 + η_B·(−1 − 1) = 1 + 0.5·(−2) = 0.
    assert_changes("step 1", &b0, &t.n.tables.b, &[(t.bi(0, STAY), 0.0)]);
    let b1 = t.n.tables.b.clone();

    assert_eq!(t.step(0, 1), 0.5);
    // Primitive Right from 0, r_EVT = 0.5: B^Right(0) = −1 + 0.5·(0.5 + 1) = −0.25.
    // Skill B, invoked in 0, reached its feature: r_EVT is the reinforcement of
    // the arrival step, 0.5 (docs/DESIGN.md §3: not B's return −3.5, nor the r_EXT
    // summed over its path, −0.5; B must not depend on distance):
    //   B^B(0) = −2 + 0.5·(0.5 + 2) = −0.75.
    // A is still running: B^A(0) stays 3.
    assert_changes("step 2", &b1, &t.n.tables.b, &[(t.bi(0, RIGHT), -0.25), (t.bi(0, b), -0.75)]);
}

#[test]
fn a_skill_stopped_by_its_step_cap_updates_b_and_one_cut_off_because_its_caller_ended_does_not() {
    // 1×3, animat in 0, max_skill_steps = 3. The top level calls A = "position 2";
    // A stays once, then calls B = "position 1", which stays twice. After step 3
    // A has run 3 steps and is aborted (docs/DESIGN.md §3 rule 6), and B (2 steps, under
    // its cap) ends with it.
    let mut t = tiny(3, LearnerConfig { max_skill_steps: 3, ..params() });
    let (a, b) = (go(2), go(1));
    t.set_q(a, 0, STAY, 10.0); // A stays first ...
    t.set_q(a, 0, b, 8.0); // ... then, Stay having dropped to 6, calls B
    t.set_q(b, 0, STAY, 10.0); // B stays
    t.set_b(0, a, 1.0);
    t.set_b(0, b, 1.0);
    t.n.runtime.forced_top = Some(a);
    // Every step stays in 0: r_EXT = −1, r_FEAT = −1 for both skills (Eq. 7),
    // so a primitive decision's r_TOTAL = −1 − 1 − 1 = −3 (Eqs. 9–10).

    t.step(0, 0);
    assert_eq!(t.stack(), [(a, 1)]);
    // A's Stay: e_Q = γ·max_u Q^A(0, u) − 10 − 3 = 0.5·10 − 13 = −8 (Eq. 11),
    //   Q^A(0, Stay) = 10 + 0.5·(−8) = 6 (Eq. 12).
    assert_eq!(t.q(a, 0, STAY), 6.0);

    t.step(0, 0);
    assert_eq!(t.stack(), [(a, 2), (b, 1)], "A called B (8 > 6)");
    // B's Stay: e_Q = 0.5·10 − 10 − 3 = −8, Q^B(0, Stay) = 6.
    assert_eq!(t.q(b, 0, STAY), 6.0);
    let (q2, b2) = (t.n.tables.q.clone(), t.n.tables.b.clone());

    t.step(0, 0);
    assert_eq!(t.stack(), [], "A hit its cap of 3 steps, and B ended with it");
    // B's Stay: its feature does not hold, so it bootstraps (a truncation):
    //   e_Q = 0.5·6 − 6 − 3 = −6, Q^B(0, Stay) = 6 + 0.5·(−6) = 3.
    // A's call of B (K = 2, made after A's first step), SMDP:
    //   R = γ^0·(−3) + γ^1·(−3) + γ^1·(A's r_FEAT −1) = −3 − 1.5 − 0.5 = −5;
    //   the max is over what A may choose in 0 with only A on the stack, so
    //   B's 8 counts: e_Q = γ^2·8 − 8 − 5 = 2 − 13 = −11 (Eq. 11),
    //   Q^A(0, B) = 8 + 0.5·(−11) = 2.5 (Eq. 12).
    assert_changes("step 3 Q", &q2, &t.n.tables.q, &[(t.qi(b, 0, STAY), 3.0), (t.qi(a, 0, b), 2.5)]);
    // Eq. 15: B^Stay(0) = −0.75 + 0.5·(−1 + 0.75) = −0.875 (primitive);
    // A was aborted by its cap, so it updates B with the reinforcement of its
    // last step (docs/DESIGN.md §3): B^A(0) = 1 + 0.5·(−1 − 1) = 0;
    // B was cut off because A ended: B^B(0) stays 1.
    assert_changes("step 3 B", &b2, &t.n.tables.b, &[(t.bi(0, STAY), -0.875), (t.bi(0, a), 0.0)]);
    assert_eq!(t.b(0, b), 1.0);
}

#[test]
fn a_skill_cut_off_because_its_caller_reached_its_feature_bootstraps_and_leaves_b_alone() {
    // 1×3, animat in 0. The top level calls A = "position 1", A calls
    // B = "position 2", B steps Right into cell 1: A's feature. A ends there,
    // and so does B, which it invoked (docs/DESIGN.md §3 rule 5).
    for discount in [Discount::Smdp, Discount::PerDecision] {
        let mut t = tiny(3, LearnerConfig { discount, ..params() });
        let (a, b) = (go(1), go(2));
        t.set_q(a, 0, b, 2.0);
        t.set_q(b, 0, RIGHT, 2.0);
        t.set_q(b, 1, RIGHT, 0.75); // the largest entry B could choose next, in 1
        t.set_q(b, 1, a, 9.0); // not available to B in 1 (A's feature holds, A on the stack)
        t.set_q(a, 1, RIGHT, 9.0); // never used: cell 1 is terminal for A
        t.set_b(0, a, 1.0);
        t.set_b(0, b, 1.0);
        t.n.runtime.forced_top = Some(a);
        let (q0, b0) = (t.n.tables.q.clone(), t.n.tables.b.clone());

        assert_eq!(t.step(0, 1), 0.5);
        assert_eq!(t.stack(), [], "{discount:?}");
        // B's Right: r_TOTAL = 0.5 − 1 − 1 = −1.5 (Eqs. 7, 9, 10: cell 2 not reached).
        //   Cut off, not ended in its feature: it bootstraps (docs/DESIGN.md §3 rule 5),
        //   e_Q = γ·0.75 − 2 − 1.5 = −3.125 (Eq. 11), Q^B(0, Right) = 2 − 1.5625 = 0.4375.
        // A's call of B (K = 1): r_FEAT = 0, r_LOW = −1.5, r_TOTAL = −1.5; A's
        //   feature holds, so the max is 0, not 9: e_Q = 0 − 2 − 1.5 = −3.5,
        //   Q^A(0, B) = 2 − 1.75 = 0.25 (K = 1: both discountings agree).
        assert_changes(
            &format!("{discount:?} Q"),
            &q0,
            &t.n.tables.q,
            &[(t.qi(b, 0, RIGHT), 0.4375), (t.qi(a, 0, b), 0.25)],
        );
        // Eq. 15: B^Right(0) = 0 + 0.5·0.5 = 0.25; A reached its feature:
        //   B^A(0) = 1 + 0.5·(0.5 − 1) = 0.75; B was cut off: B^B(0) stays 1.
        assert_changes(&format!("{discount:?} B"), &b0, &t.n.tables.b, &[(t.bi(0, RIGHT), 0.25), (t.bi(0, a), 0.75)]);
    }
}

#[test]
fn a_skill_on_the_stack_is_not_available_unless_the_stack_mask_is_off() {
    // 1×2, animat in 0. A = "position 1" rates calling itself (4) above Stay (1).
    let a = go(1);
    let setup = |mask_stack| {
        let mut t = tiny(2, LearnerConfig { mask_stack, max_depth: 2, ..params() });
        t.set_q(a, 0, a, 4.0);
        t.set_q(a, 0, STAY, 1.0);
        t.n.runtime.forced_top = Some(a);
        t
    };

    let mut t = setup(true);
    assert!(!t.n.model.available(0, 1, Mask::bit(a)).has(a), "masked: A is on the stack");
    assert!(t.n.model.available(0, 1, Mask::EMPTY).has(a), "A is available when not on the stack");
    t.step(0, 0);
    assert_eq!(t.stack(), [(a, 1)], "A could not call itself");
    assert_eq!(t.n.runtime.last_primitive, Some(STAY));
    // The mask also bounds Eq. 11's max: max_u Q^A(0, u) = 1 (Stay), not 4.
    //   r_TOTAL = −1 − 1 − 1 = −3, e_Q = 0.5·1 − 1 − 3 = −3.5,
    //   Q^A(0, Stay) = 1 + 0.5·(−3.5) = −0.75 (with the 4: 1 + 0.5·(2 − 4) = 0).
    assert_eq!(t.q(a, 0, STAY), -0.75);

    let mut t = setup(false);
    assert!(t.n.model.available(0, 1, Mask::bit(a)).has(a), "unmasked: A may call itself");
    t.step(0, 0);
    assert_eq!(t.stack(), [(a, 1), (a, 1)], "A called itself, up to the depth cap of 2");
    assert_eq!(t.n.runtime.last_primitive, Some(STAY));
}

#[test]
fn at_the_depth_cap_only_primitives_are_available() {
    // 1×2, animat in 0. A = "position 1" rates calling "blue floor" (4, a
    // feature no cell has) above Stay (1).
    let (a, c) = (go(1), blue_floor());
    let setup = |max_depth| {
        let mut t = tiny(2, LearnerConfig { max_depth, ..params() });
        t.set_q(a, 0, c, 4.0);
        t.set_q(a, 0, STAY, 1.0);
        t.set_q(c, 0, STAY, 1.0);
        t
    };
    let primitives = Mask::low(PRIMITIVES);

    // max_depth = 1: A, at depth 1, may only choose primitives.
    let mut t = setup(1);
    assert_eq!(t.n.model.available(0, 1, Mask::bit(a)), primitives);
    assert_ne!(t.n.model.available(0, 0, Mask::EMPTY), primitives, "the top level may still call skills");
    t.n.runtime.forced_top = Some(a);
    t.step(0, 0);
    assert_eq!(t.stack(), [(a, 1)], "A chose a primitive");
    assert_eq!(t.n.runtime.last_primitive, Some(STAY));
    // Eq. 11's max is over the same primitives: 1 (Stay), not 4.
    //   e_Q = 0.5·1 − 1 − 3 = −3.5, Q^A(0, Stay) = 1 + 0.5·(−3.5) = −0.75.
    assert_eq!(t.q(a, 0, STAY), -0.75);

    // max_depth = 2: A calls "blue floor", which, at depth 2, stays.
    let mut t = setup(2);
    t.n.runtime.forced_top = Some(a);
    t.step(0, 0);
    assert_eq!(t.stack(), [(a, 1), (c, 1)]);
    assert_eq!(t.n.runtime.last_primitive, Some(STAY));

    // max_depth = 0: the top level (choosing by B^u(x), docs/DESIGN.md §3 rule 1) may
    // only choose primitives, even though B^A(0) = 4 > B^Stay(0) = 1.
    for (max_depth, stack) in [(0, vec![]), (1, vec![(a, 1)])] {
        let mut t = setup(max_depth);
        t.set_b(0, a, 4.0);
        t.set_b(0, STAY, 1.0);
        t.step(0, 0);
        assert_eq!(t.stack(), stack, "max_depth {max_depth}");
        assert_eq!(t.n.runtime.last_primitive, Some(STAY), "max_depth {max_depth}");
    }
}

/// The learner of worlds above 64 cells stores Q as f32 (src/values.rs):
/// Eqs. 11–12 are computed in f64 from the stored values, widened exactly,
/// and only the result is rounded to the nearest f32 (ties to even).
#[test]
fn a_narrow_learner_computes_eq_12_in_f64_and_stores_the_nearest_f32() {
    let (mut world, rules) = row_world::row_world(3);
    let (a, layout) = (go(2), world.layout());
    let mut n: Nested<f32> = Nested::new(layout, &params(), StartValues::uniform(0.0), 7);
    let qi = |skill: Choice, x: StateId, u: Choice| {
        ((skill - PRIMITIVES) * layout.states() + x as usize) * n.model.choices + u
    };
    let (right, up) = (qi(a, 0, RIGHT), qi(a, 1, UP));
    n.tables.q[right] = 2.0;
    n.tables.q[up] = 0.7; // stored as 0.699999988079071044921875 = 11744051 / 2^24
    n.q_changed();
    n.runtime.forced_top = Some(a);
    let q0 = n.tables.q.clone();
    let tr = n.step(&mut world, &rules);
    assert_eq!((tr.arrival, tr.reward), (1, 0.5), "a steps Right into cell 1");
    // As in a_primitive_choice_of_a_skill_is_learned_by_eqs_11_and_12, with the max
    // Q^a(1, Up) = 11744051 / 2^24 read exactly:
    // Eq. 11: e_Q = 0.5 · 11744051 / 2^24 − 2 − 1.5 = −3.1500000059604644775390625 (exact in f64).
    // Eq. 12: Q^a(0, Right) = 2 + 0.5 · e_Q = 28521267 / 2^26 = 0.42499999701976776…,
    //   halfway between the f32 values 14260633 / 2^25 and 14260634 / 2^25: ties to
    //   even give 14260634 / 2^25 = 0.42500001192092896.
    let exact = 28_521_267.0 / (1u64 << 26) as f64;
    assert_eq!(n.tables.q[right], 14_260_634.0 / (1u64 << 25) as f32);
    assert_ne!(f64::from(n.tables.q[right]), exact, "the stored value is rounded");
    assert_eq!(n.q_values(a, 0)[RIGHT], f64::from(n.tables.q[right]), "the views read the stored value widened");
    // Eq. 13: no other entry changes.
    let changed: Vec<usize> = (0..q0.len()).filter(|&i| q0[i] != n.tables.q[i]).collect();
    assert_eq!(changed, [right]);
    // The wide learner, from the same stored numbers, computes the unrounded value.
    let mut world = row_world::row_world(3).0;
    let mut w: Nested = Nested::new(layout, &params(), StartValues::uniform(0.0), 7);
    w.tables.q[right] = 2.0;
    w.tables.q[up] = f64::from(0.7f32);
    w.q_changed();
    w.runtime.forced_top = Some(a);
    w.step(&mut world, &rules);
    assert_eq!(w.tables.q[right], exact);
}

#[test]
fn a_position_skill_under_moves_chooses_and_bootstraps_over_the_five_moves_only() {
    use nestedq::config::PositionChoices;
    let mut t = tiny(3, LearnerConfig { position_choices: PositionChoices::Moves, ..params() });
    let a = go(2);
    // Open to A alone in cell 0: the five moves, no skill; a panel skill keeps its skills.
    let alone = t.n.alone(0, a);
    assert!((0..PRIMITIVES).all(|u| alone.has(u)) && (PRIMITIVES..t.n.model.choices).all(|u| !alone.has(u)));
    assert!(t.n.alone(0, blue_floor()).has(go(1)), "a skill that is not a position skill still chooses skills");
    t.set_q(a, 0, go(1), 9.0); // the largest entry, but a skill: not open to A
    t.set_q(a, 0, RIGHT, 2.0);
    t.set_q(a, 1, go(0), 7.0); // not open to A in cell 1 either
    t.set_q(a, 1, UP, 0.75); // the largest open entry in cell 1
    t.n.runtime.forced_top = Some(a);
    let q0 = t.n.tables.q.clone();
    t.step(0, 1);
    assert_eq!(t.stack(), [(a, 1)], "A chose Right itself (under \"all\" it would call position 1)");
    // Eqs. 10–12 as in a_primitive_choice_of_a_skill_is_learned_by_eqs_11_and_12:
    // r_TOTAL = 0.5 − 1 − 1 = −1.5; e_Q = γ·max over A's open choices in 1
    // (0.75, not the 7 of position 0) − 2 − 1.5 = −3.125; Q^A(0, Right) = 2 − 1.5625.
    assert_changes("Q", &q0, &t.n.tables.q, &[(t.qi(a, 0, RIGHT), 0.4375)]);

    let mut all = tiny(3, params());
    all.set_q(a, 0, go(1), 9.0);
    all.set_q(a, 0, RIGHT, 2.0);
    all.set_q(go(1), 0, STAY, 1.0);
    all.n.runtime.forced_top = Some(a);
    all.step(0, 0); // the top level's forced A calls position 1, which stays
    assert_eq!(all.stack()[..2], [(a, 1), (go(1), 1)], "under \"all\" A calls position 1");
}

#[test]
fn under_moves_no_position_skill_learns_a_value_for_a_skill_choice_and_under_all_some_do() {
    use nestedq::config::{PositionChoices, Share};
    let trained = |position_choices| {
        let p = LearnerConfig { kappa: 0.1, share: Share::All, position_choices, ..params() };
        let mut t = tiny(3, p);
        for _ in 0..20_000 {
            t.n.step(&mut t.world, &t.rules);
        }
        // Q^f(x, u) for every position skill f, cell x and skill choice u.
        let (cells, nc) = (0..3u32, t.n.model.choices);
        cells
            .flat_map(|p| (0..3).flat_map(move |c| (PRIMITIVES..nc).map(move |u| (go(c), p, u))))
            .map(|(f, p, u)| t.q(f, t.x(p), u))
            .collect::<Vec<f64>>()
    };
    // Never chosen, never bootstrapped over, no run shared with them: at the start value.
    assert!(trained(PositionChoices::Moves).iter().all(|&q| q == 0.0));
    assert!(trained(PositionChoices::All).iter().any(|&q| q != 0.0), "the test can fail: under \"all\" they learn");
}
