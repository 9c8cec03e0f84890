//! Shared experience (`learner.share`, docs/DESIGN.md §8) on a row of three
//! cells, through the public API: every expected value is computed by hand
//! in the comment beside it from Eqs. 7 and 9–12, as in tests/nested.rs.
//!
//! The world: one row, no panels, the light always off, so a state is just
//! the cell and the features that hold in cell p are "no light", "white
//! floor" and "position p". r_EXT is +0.5 in cell 1 and −1 elsewhere. η_Q =
//! γ = 0.5, C = R_FEAT = 1, κ = 0, w_B = 0, every Q starting at 0; the
//! top-level choice is forced. The skills are the 3 lights, the 3 floors and
//! the 3 cells; "no light" and "white floor" hold everywhere, so they never
//! run and nothing is shared with them.

use crate::row_world;
use crate::row_world::{RIGHT, STAY, UP, assert_changes, go};

use nestedq::choices::{Choice, PRIMITIVES, skill_choice};
use nestedq::config::{AcrossCompletion, Config, Gamma, LearnerConfig, Setting, Share, Stratify};
use nestedq::nested::{Nested, RowBest, StartValues};
use nestedq::rules::RuleSet;
use nestedq::select;
use nestedq::snapshot::Snapshot;
use nestedq::values::Value;
use nestedq::world::{Floor, Light, World};
use nestedq::{Simulation, presets};

fn light(l: Light) -> Choice {
    skill_choice(l as usize)
}
fn floor(f: Floor) -> Choice {
    skill_choice(3 + f as usize)
}
/// The skills whose feature never holds in this world: the other two
/// lights and floors.
fn never() -> [Choice; 4] {
    [light(Light::Blue), light(Light::Green), floor(Floor::Blue), floor(Floor::Green)]
}

fn params(share: Share) -> LearnerConfig {
    LearnerConfig {
        eta_q: 0.5,
        eta_b: 0.5,
        gamma: Gamma::Value(0.5),
        cost: 1.0,
        r_feat: 1.0,
        kappa: 0.0,
        bottom_up_weight: 0.0,
        share,
        ..LearnerConfig::default()
    }
}

struct Tiny {
    world: World,
    rules: RuleSet,
    n: Nested,
}

fn tiny(params: LearnerConfig) -> Tiny {
    params.validate().expect("valid parameters");
    let (world, rules) = row_world::row_world(3);
    let n: Nested = Nested::new(world.layout(), &params, StartValues::uniform(0.0), 7);
    assert_eq!(n.model.choices, PRIMITIVES + 9);
    Tiny { world, rules, n }
}

impl Tiny {
    /// Index of Q^skill(x, u); state x is cell x in this world.
    fn qi(&self, skill: Choice, x: u32, u: Choice) -> usize {
        ((skill - PRIMITIVES) * self.world.layout().states() + x as usize) * self.n.model.choices + u
    }
    fn set_q(&mut self, skill: Choice, x: u32, u: Choice, v: f64) {
        let i = self.qi(skill, x, u);
        self.n.tables.q[i] = v;
        self.n.q_changed();
    }
    fn q(&self, skill: Choice, x: u32, u: Choice) -> f64 {
        self.n.q_row(skill, x)[u]
    }
    fn step(&mut self, from: u32, to: u32) {
        assert_eq!(self.world.position(), from);
        self.n.step(&mut self.world, &self.rules);
        assert_eq!(self.world.position(), to, "moved {from} → {to}");
    }
    fn stack(&self) -> Vec<Choice> {
        self.n.runtime.stack.iter().map(|f| f.skill).collect()
    }
}

#[test]
fn a_primitive_step_updates_every_other_skill_with_its_own_reward_terminal_rule_and_available_set() {
    let mut t = tiny(params(Share::Primitives));
    let (a, c) = (go(2), floor(Floor::Blue));
    t.set_q(a, 0, RIGHT, 2.0); // A = "position 2" goes Right from 0
    t.set_q(a, 1, UP, 0.75);
    t.set_q(c, 0, RIGHT, 1.0); // C = "blue floor": its entry for the step taken
    t.set_q(c, 1, UP, 0.75); // the largest entry C may choose in 1 ...
    t.set_q(c, 1, c, 9.0); // ... not C itself (alone on the stack, masked)
    t.set_q(c, 1, go(1), 5.0); // ... nor "position 1", whose feature holds in 1
    t.n.runtime.forced_top = Some(a);
    let q0 = t.n.tables.q.clone();

    t.step(0, 1); // r_EXT = 0.5
    assert_eq!(t.stack(), [a]);
    let mut want = vec![
        // A's own decision, exactly as without sharing (tests/nested.rs):
        // r_TOTAL = 0.5 − 1 − 1 = −1.5, e_Q = 0.5·0.75 − 2 − 1.5, Q = 0.4375.
        (t.qi(a, 0, RIGHT), 0.4375),
        // C: Eq. 7 r_FEAT = −1 (no blue floor in 1), r_TOTAL = 0.5 − 1 − 1 = −1.5;
        //   Eq. 11 max over C's own available set in 1 = 0.75 (not 9, not 5):
        //   e_Q = 0.5·0.75 − 1 − 1.5 = −2.125, Q^C(0, Right) = 1 − 1.0625 = −0.0625.
        (t.qi(c, 0, RIGHT), -0.0625),
        // "position 1": its feature holds on arrival, so r_FEAT = 0 and the
        //   next value is 0 (terminal): e_Q = 0 − 0 + (0.5 + 0 − 1) = −0.5, Q = −0.25.
        (t.qi(go(1), 0, RIGHT), -0.25),
    ];
    // The other never-holding skills: r_TOTAL = −1.5, max 0: Q = 0.5·(−1.5) = −0.75.
    for f in never().into_iter().filter(|&f| f != c) {
        want.push((t.qi(f, 0, RIGHT), -0.75));
    }
    // Not updated: "position 0", "no light", "white floor" (their features
    // hold in 0, where the step started); A by sharing (it chose the step).
    assert_changes("one step", &q0, &t.n.tables.q, &want);
}

#[test]
fn spatial_sharing_gives_primitive_steps_to_the_position_skills_only() {
    let mut t = tiny(params(Share::Spatial));
    let a = go(2);
    t.set_q(a, 0, RIGHT, 2.0);
    t.set_q(a, 1, UP, 0.75);
    t.n.runtime.forced_top = Some(a);
    let q0 = t.n.tables.q.clone();
    t.step(0, 1);
    // A's own decision (0.4375) and "position 1" (−0.25, as above); the light
    // and floor skills learn nothing from the step.
    assert_changes("one step", &q0, &t.n.tables.q, &[(t.qi(a, 0, RIGHT), 0.4375), (t.qi(go(1), 0, RIGHT), -0.25)]);
}

#[test]
fn a_skill_on_the_stack_learns_a_primitive_step_with_the_choices_it_will_have() {
    // The top level calls A = "position 2", A calls B = "blue floor", B calls
    // C = "green floor", C goes Right: 0 → 1, nothing ends.
    let mut t = tiny(params(Share::Primitives));
    let (a, b, c) = (go(2), floor(Floor::Blue), floor(Floor::Green));
    t.set_q(a, 0, b, 2.0);
    t.set_q(b, 0, c, 2.0);
    t.set_q(c, 0, RIGHT, 2.0);
    t.set_q(a, 1, b, 3.0); // available to A at depth 1 (only A below it)
    t.set_q(b, 1, UP, 0.75);
    t.set_q(b, 1, a, 9.0); // not available to B: A is below it on the stack
    t.n.runtime.forced_top = Some(a);
    let q0 = t.n.tables.q.clone();

    t.step(0, 1);
    assert_eq!(t.stack(), [a, b, c]);
    // C's own decision: r_TOTAL −1.5, max 0 → Q^C(0, Right) = 2 + 0.5·(−1.5 − 2) = 0.25.
    // B (on the stack at depth 2): max over the choices B has with A below it:
    //   0.75, not 9 (alone on the stack it would be 9):
    //   e_Q = 0.5·0.75 − 0 − 1.5 = −1.125, Q^B(0, Right) = −0.5625.
    // A (depth 1): its max in 1 is 3 (B): e_Q = 0.5·3 − 0 − 1.5 = 0, Q^A(0, Right) = 0.
    //   (it stays 0: not a change).
    let mut want = vec![(t.qi(c, 0, RIGHT), 0.25), (t.qi(b, 0, RIGHT), -0.5625), (t.qi(go(1), 0, RIGHT), -0.25)];
    for f in never().into_iter().filter(|&f| f != b && f != c) {
        want.push((t.qi(f, 0, RIGHT), -0.75));
    }
    assert_changes("one step", &q0, &t.n.tables.q, &want);
    assert_eq!(t.q(a, 0, RIGHT), 0.0);
}

/// 1×3, animat in 0. The top level calls A = "position 2", which calls
/// B = "position 1"; B stays once, then steps Right into cell 1 and ends
/// there after K = 2 steps, returning to A (tests/nested.rs `child_call`).
/// Returns A, B, C = "blue floor" (whose largest entry in 1 is 0.75) and
/// the tables before B's last step.
fn child_call(t: &mut Tiny) -> (Choice, Choice, Choice, Vec<f64>) {
    let (a, b, c) = (go(2), go(1), floor(Floor::Blue));
    t.set_q(a, 0, b, 2.0);
    t.set_q(b, 0, STAY, 1.0);
    t.set_q(b, 0, RIGHT, 0.5);
    t.set_q(a, 1, RIGHT, 0.75);
    t.set_q(a, 1, b, 5.0);
    t.set_q(c, 1, UP, 0.75);
    t.n.runtime.forced_top = Some(a);
    t.step(0, 0);
    let before = t.n.tables.q.clone();
    t.step(0, 1);
    assert_eq!(t.stack(), [a], "B ended in its feature");
    (a, b, c, before)
}

/// The top level calls B = "position 2", which goes Right twice, 0 → 1 → 2
/// (passing cell 1, the feature of "position 1"), and ends there.
fn right_twice(t: &mut Tiny) -> Choice {
    let b = go(2);
    t.set_q(b, 0, RIGHT, 1.0);
    t.set_q(b, 1, RIGHT, 1.0);
    t.n.runtime.forced_top = Some(b);
    t.step(0, 1);
    t.step(1, 2);
    assert!(t.stack().is_empty());
    b
}

#[test]
fn a_returning_child_updates_the_skills_off_the_stack_and_not_its_chooser_twice() {
    for share in [Share::Returns, Share::All] {
        let mut t = tiny(params(share));
        let (a, b, c, q1) = child_call(&mut t);
        // B's run (tests/nested.rs): Σ r_TOTAL = −3.5, discounted −3 + 0.5·(−0.5) = −3.25.
        // A, B's chooser, learns it once, exactly as without sharing: −0.78125.
        assert_eq!(t.q(a, 0, b), -0.78125, "{share:?}");
        // C = "blue floor", off the stack, its feature held nowhere on the run:
        //   R = −3.25 + γ^1·(C's r_FEAT −1) = −3.75, max_u Q^C(1, u) = 0.75 alone,
        //   e_Q = γ^2·0.75 − 0 − 3.75 = −3.5625, Q^C(0, B) = −1.78125.
        assert_eq!(t.q(c, 0, b), -1.78125, "{share:?}");
        // The other two lights and green floor, max 0: e_Q = −3.75, Q = −1.875.
        for f in never().into_iter().filter(|&f| f != c) {
            assert_eq!(t.q(f, 0, b), -1.875, "{share:?} {f}");
        }
        // "position 0" held where B was invoked: not updated; nor B by itself.
        assert_eq!((t.q(go(0), 0, b), t.q(b, 0, b)), (0.0, 0.0), "{share:?}");
        if share == Share::Returns {
            let mut want = vec![(t.qi(b, 0, RIGHT), 0.0), (t.qi(a, 0, b), -0.78125), (t.qi(c, 0, b), -1.78125)];
            for f in never().into_iter().filter(|&f| f != c) {
                want.push((t.qi(f, 0, b), -1.875));
            }
            assert_changes("returns only: no primitive sharing", &q1, &t.n.tables.q, &want);
        }
    }
}

#[test]
fn a_run_that_passed_another_skills_feature_is_not_experience_for_it() {
    let mut t = tiny(params(Share::Returns));
    let b = right_twice(&mut t);
    // B's decisions: Right into 1: 0.5 − 1 − 1 = −1.5; Right into 2: −1 + 0 − 1 = −2
    //   (its feature): discounted −1.5 + 0.5·(−2) = −2.5, K = 2.
    // "blue floor" (and the other never-holding skills): R = −2.5 + 0.5·(−1) = −3,
    //   max in 2 = 0: Q^f(0, B) = 0.5·(−3) = −1.5.
    for f in never() {
        assert_eq!(t.q(f, 0, b), -1.5, "{f}");
    }
    // "position 1" would have ended in cell 1: not updated. "position 0" held
    // where B was invoked: not updated.
    assert_eq!(t.q(go(1), 0, b), 0.0);
    assert_eq!(t.q(go(0), 0, b), 0.0);
}

#[test]
fn a_run_cut_off_because_an_outer_skill_ended_updates_no_other_skill() {
    // The top level calls A = "position 1", A calls B = "position 2", B steps
    // Right into cell 1: A's feature. A ends by its own rule, B is cut off.
    let mut t = tiny(params(Share::Returns));
    let (a, b) = (go(1), go(2));
    t.set_q(a, 0, b, 2.0);
    t.set_q(b, 0, RIGHT, 2.0);
    t.n.runtime.forced_top = Some(a);
    let q0 = t.n.tables.q.clone();
    t.step(0, 1);
    assert!(t.stack().is_empty());
    // Own decisions: Q^B(0, Right) = 2 + 0.5·(0.5·0 − 2 − 1.5) = 0.25 (B bootstraps
    // on its max in 1, 0); Q^A(0, B) = 2 + 0.5·(0 − 2 − 1.5) = 0.25 (A's feature holds).
    // B's run is not shared: no Q^f(0, B) changes but A's.
    // A's run (K = 1, r_LOW = B's −1.5) ended by its own feature, so it is shared
    // with the never-holding skills: R = −1.5 + (−1) = −2.5, max in 1 = 0,
    // Q^f(0, A) = −1.25 — but not with B, which ran above A, nor with
    // "position 0", which held in 0.
    let mut want = vec![(t.qi(b, 0, RIGHT), 0.25), (t.qi(a, 0, b), 0.25)];
    for f in never() {
        want.push((t.qi(f, 0, a), -1.25));
    }
    assert_changes("one step", &q0, &t.n.tables.q, &want);
}

/// The tiny world with arriving in cell 1 completing the task (the animat
/// stays there: `after_completion` is `stay`), and sharing across a
/// completion as `across` says.
fn completing(share: Share, across: AcrossCompletion) -> Tiny {
    completing_with(LearnerConfig { share_across_completion: across, ..params(share) })
}

fn completing_with(params: LearnerConfig) -> Tiny {
    let mut t = tiny(params);
    t.rules.rules[0].completes = true;
    t.rules.validate("rules", 3).expect("valid rules");
    t
}

const ACROSS: [AcrossCompletion; 3] = [AcrossCompletion::Always, AcrossCompletion::Never, AcrossCompletion::Terminal];

#[test]
fn a_step_that_completes_the_task_is_shared_when_sharing_crosses_completions_and_when_terminal_with_the_skills_it_ends()
{
    for across in ACROSS {
        let mut t = completing(Share::Primitives, across);
        let a = go(2);
        t.set_q(a, 0, RIGHT, 2.0);
        t.set_q(a, 1, UP, 0.75);
        t.n.runtime.forced_top = Some(a);
        let q0 = t.n.tables.q.clone();
        t.step(0, 1); // r_EXT = 0.5, and the task is completed on arrival
        assert_eq!(t.stack(), [a], "A's feature does not hold in 1: it goes on");
        // A's own decision as in the first test: Q^A(0, Right) = 0.4375.
        let mut want = vec![(t.qi(a, 0, RIGHT), 0.4375)];
        if across != AcrossCompletion::Never {
            // "position 1", whose feature holds on the completing arrival
            // (terminal for it: the max is 0): −0.25, as any other step.
            want.push((t.qi(go(1), 0, RIGHT), -0.25));
        }
        if across == AcrossCompletion::Always {
            // The never-holding skills, which would look past the completion: −0.75.
            for f in never() {
                want.push((t.qi(f, 0, RIGHT), -0.75));
            }
        }
        assert_changes(&format!("across {across:?}"), &q0, &t.n.tables.q, &want);
    }
}

#[test]
fn a_run_that_ends_on_or_passes_a_completion_is_shared_only_when_sharing_crosses_completions() {
    for across in ACROSS {
        let shared = across == AcrossCompletion::Always;
        // Ends on it: the top level calls A = "position 2", A calls B =
        // "position 1"; B stays once, then steps Right into cell 1, its
        // feature, completing the task (the run of the returns test above).
        let mut t = completing(Share::Returns, across);
        let (a, b, c, _) = child_call(&mut t);
        // A learns B's run as its own decision either way: −0.78125.
        assert_eq!(t.q(a, 0, b), -0.78125, "across {across:?}");
        // "blue floor" off the stack: −1.78125 when shared (the returns test),
        // else untouched — also when terminal: its feature does not hold in 1.
        assert_eq!(t.q(c, 0, b), if shared { -1.78125 } else { 0.0 }, "across {across:?}");

        // Passes it: the top level calls B = "position 2", which goes Right
        // twice, 0 → 1 (completing the task) → 2, its feature.
        let mut t = completing(Share::Returns, across);
        let b = right_twice(&mut t);
        // Shared, the never-holding skills get −1.5 (the run-past-a-feature
        // test above); a run during which the task was completed, not at all
        // (when terminal neither: the completion was not its last arrival).
        for f in never() {
            assert_eq!(t.q(f, 0, b), if shared { -1.5 } else { 0.0 }, "across {across:?}: {f}");
        }
    }
}

#[test]
fn a_run_that_ends_on_a_completion_is_shared_when_terminal_with_the_skills_whose_feature_holds_there() {
    for across in ACROSS {
        // The top level calls C = "blue floor", which may take one step
        // (max_skill_steps 1): Right, 0 → 1, completing the task; C ends by its
        // cap, its own rule, so its run is shared.
        let mut t = completing_with(LearnerConfig {
            max_skill_steps: 1,
            share_across_completion: across,
            ..params(Share::Returns)
        });
        let c = floor(Floor::Blue);
        t.set_q(c, 0, RIGHT, 1.0);
        t.n.runtime.forced_top = Some(c);
        let q0 = t.n.tables.q.clone();
        t.step(0, 1);
        assert!(t.stack().is_empty());
        // C's own decision: r_TOTAL = 0.5 − 1 − 1 = −1.5, max_u Q^C(1, u) = 0:
        //   e_Q = −1.5 − 1, Q^C(0, Right) = 1 − 1.25 = −0.25.
        let mut want = vec![(t.qi(c, 0, RIGHT), -0.25)];
        if across != AcrossCompletion::Never {
            // "position 1" holds on the completing arrival: R = r_LOW −1.5 and
            //   r_FEAT 0, terminal: Q^{pos 1}(0, C) = 0.5·(−1.5) = −0.75.
            want.push((t.qi(go(1), 0, c), -0.75));
        }
        if across == AcrossCompletion::Always {
            // "position 2" and the other never-holding skills look past it:
            //   R = −1.5 − 1 = −2.5, max 0: Q = −1.25.
            want.push((t.qi(go(2), 0, c), -1.25));
            for f in never().into_iter().filter(|&f| f != c) {
                want.push((t.qi(f, 0, c), -1.25));
            }
        }
        assert_changes(&format!("across {across:?}"), &q0, &t.n.tables.q, &want);
    }
}

fn check_cache<V: Value>(n: &Nested<V>, what: &str) {
    let cache = n.tables.row_best.as_ref().expect("built at the first step");
    assert!(cache.matches(&n.model, &n.tables.q, n.tables.locked()), "{what}: the cache is what a fresh scan finds");
    for f in PRIMITIVES..n.model.choices {
        for &x in n.model.rows.states() {
            let direct = select::max(&n.q_row(f, x), n.alone(x, f));
            let cached = cache.max(&n.model, f, x);
            assert_eq!(cached.to_bits(), direct.to_bits(), "{what}: Q{f} in {x}");
        }
    }
}

#[test]
fn the_cached_row_maxima_equal_the_direct_max_after_random_steps() {
    let worlds = ["eq16", "rooms"];
    for (i, preset) in worlds.iter().enumerate() {
        for (j, learner) in [
            LearnerConfig { share: Share::All, ..LearnerConfig::paper_literal() },
            LearnerConfig { share: Share::All, ..LearnerConfig::recommended() },
            LearnerConfig { share: Share::Primitives, mask_stack: false, ..LearnerConfig::recommended() },
            LearnerConfig { share: Share::Returns, max_depth: 2, ..LearnerConfig::paper_literal() },
            LearnerConfig { share: Share::All, stratify: Some(Stratify::default()), ..LearnerConfig::recommended() },
        ]
        .into_iter()
        .enumerate()
        {
            let mut c = presets::preset(preset).unwrap().upgraded();
            c.learner = learner;
            c.seed = 1 + (i * 4 + j) as u64;
            let mut sim = Simulation::new(&c).unwrap();
            for k in 0..4 {
                sim.run(if preset == &"rooms" { 3_000 } else { 10_000 });
                check_cache(sim.wide().unwrap(), &format!("{preset} learner {j} after part {k}"));
            }
        }
    }
}

#[test]
fn the_cached_row_maxima_of_f32_tables_equal_the_direct_max_after_random_steps() {
    // four-rooms (above 64 cells): f32 values, rows only for producible states.
    for (j, learner) in
        [LearnerConfig::recommended(), LearnerConfig { share: Share::All, ..LearnerConfig::paper_literal() }]
            .into_iter()
            .enumerate()
    {
        let mut c = presets::preset("four-rooms").unwrap();
        c.learner = learner;
        c.seed = 30 + j as u64;
        let mut sim = Simulation::new(&c).unwrap();
        for k in 0..3 {
            sim.run(4_000);
            check_cache(
                sim.narrow().expect("f32 tables above 64 cells"),
                &format!("four-rooms learner {j} after part {k}"),
            );
        }
    }
}

#[test]
fn a_snapshot_with_sharing_on_continues_exactly_and_leaves_the_cache_out() {
    let mut c = presets::preset("eq16").unwrap().upgraded();
    c.learner = LearnerConfig {
        share: Share::All,
        stratify: Some(Stratify::default()),
        ..Setting::RECOMMENDED.apply(&c.learner)
    };
    let mut a = Simulation::new(&c).unwrap();
    a.run(20_000);
    // Stop in the middle of a skill, so the frames carry what sharing tracks.
    while a.wide().unwrap().runtime.stack.len() < 2 {
        a.step();
    }
    let text = Snapshot::new(a.clone(), None).to_json();
    assert!(text.contains(r#""share":"all""#));
    assert!(!text.contains("row_best"));
    assert!(text.contains(r#""strata":"#));
    let mut b = Snapshot::from_json(&text).unwrap().simulation;
    assert!(b.wide().unwrap().tables.row_best.is_none(), "derived on load, not stored");
    a.run(5_000);
    b.run(5_000);
    assert_eq!(a.checksum(), b.checksum());
    check_cache(b.wide().unwrap(), "after loading");
}

#[test]
fn a_snapshot_whose_frames_break_what_sharing_tracks_is_refused_naming_the_field() {
    let mut c = presets::preset("eq16").unwrap().upgraded();
    c.learner.share = Share::All;
    let mut sim = Simulation::new(&c).unwrap();
    sim.run(5_000);
    while sim.wide().unwrap().runtime.stack.len() < 2 {
        sim.step();
    }
    let text = Snapshot::new(sim, None).to_json();
    let edit = |change: &dyn Fn(&mut serde_json::Value)| {
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        change(&mut v["simulation"]["learner"]["Nested"]["runtime"]["stack"]);
        Snapshot::from_json(&v.to_string()).expect_err("refused").to_string()
    };
    // A primitive among the skills that held.
    let e = edit(&|s| s[0]["held"] = 1.into());
    assert!(e.contains("runtime.stack[0].held") && e.contains("not a skill"), "{e}");
    // The outer frame forgets the skill pushed above it.
    let e = edit(&|s| s[0]["above"] = 0.into());
    assert!(e.contains("runtime.stack[0].above"), "{e}");
}

#[test]
fn sharing_is_a_version_2_option_spatial_when_absent_and_settable_with_set() {
    let phases = r#""phases": [{"name": "p", "steps": 10, "rules": {"rules": []}}]"#;
    // Absent from a version-2 document: the recommended `spatial`; a
    // document written with it off names it (left out it would be on).
    let c = Config::from_json(&format!(r#"{{"version": 2, {phases}}}"#)).unwrap();
    assert_eq!(c.learner.share, Share::Spatial);
    let off = Config { learner: LearnerConfig { share: Share::Off, ..c.learner.clone() }, ..c };
    assert!(off.to_json().contains(r#""share": "off""#), "{}", off.to_json());
    for (text, share) in
        [("off", Share::Off), ("primitives", Share::Primitives), ("returns", Share::Returns), ("all", Share::All)]
    {
        let c = Config::from_json(&format!(r#"{{"version": 2, "learner": {{"share": "{text}"}}, {phases}}}"#)).unwrap();
        assert_eq!(c.learner.share, share);
        assert_eq!(Config::from_json(&c.to_json()).unwrap(), c, "round trip");
    }
    let e = Config::from_json(&format!(r#"{{"version": 2, "learner": {{"share": "some"}}, {phases}}}"#)).unwrap_err();
    assert!(e.to_string().contains("learner.share"), "{e}");
    let e = Config::from_json(&format!(r#"{{"version": 1, "learner": {{"share": "all"}}, {phases}}}"#)).unwrap_err();
    assert!(e.to_string().contains("learner.share") && e.to_string().contains("version 2"), "{e}");
    // `--set learner.share=all` (sweep) goes through with_setting.
    let base = presets::preset("rooms").unwrap();
    assert_eq!(base.learner.share, Share::Spatial, "rooms runs the recommended learner");
    assert_eq!(base.with_setting("learner.share", r#""all""#).unwrap().learner.share, Share::All);
    assert!(base.with_setting("learner.share", r#""some""#).is_err());
    // The named settings set it: off for the paper's algorithm, `spatial`
    // for the recommended learner; stratification they leave alone.
    let on = LearnerConfig { share: Share::All, stratify: Some(Stratify::default()), ..LearnerConfig::recommended() };
    assert_eq!(Setting::RECOMMENDED.apply(&on).share, Share::Spatial);
    assert_eq!(Setting::PAPER_LITERAL.apply(&on).share, Share::Off);
    assert_eq!(Setting::PAPER_LITERAL.apply(&on).stratify, Some(Stratify::default()));
}

#[test]
fn sharing_across_completions_is_terminal_when_absent_and_its_other_values_are_version_2_fields() {
    let phases = r#""phases": [{"name": "p", "steps": 10, "rules": {"rules": []}}]"#;
    // Absent: the recommended "terminal"; true (the paper's, sharing as
    // first built) is written out, since left out it would read as "terminal".
    let c = Config::from_json(&format!(r#"{{"version": 2, "learner": {{"share": "spatial"}}, {phases}}}"#)).unwrap();
    assert_eq!(c.learner.share_across_completion, AcrossCompletion::Terminal);
    let always = format!(r#"{{"version": 2, "learner": {{"share_across_completion": true}}, {phases}}}"#);
    let c = Config::from_json(&always).unwrap();
    assert_eq!(c.learner.share_across_completion, AcrossCompletion::Always);
    assert!(c.to_json().contains(r#""share_across_completion": true"#), "{}", c.to_json());
    assert_eq!(Config::from_json(&c.to_json()).unwrap(), c, "round trip");
    let off =
        format!(r#"{{"version": 2, "learner": {{"share": "spatial", "share_across_completion": false}}, {phases}}}"#);
    let c = Config::from_json(&off).unwrap();
    assert_eq!(c.learner.share_across_completion, AcrossCompletion::Never);
    assert_eq!(Config::from_json(&c.to_json()).unwrap(), c, "round trip");
    let e =
        Config::from_json(&off.replace(r#""version": 2"#, r#""version": 1"#).replace(r#""share": "spatial", "#, ""))
            .unwrap_err();
    assert!(e.to_string().contains("learner.share_across_completion") && e.to_string().contains("version 2"), "{e}");
    let e = Config::from_json(&off.replace("false", "0")).unwrap_err();
    assert!(e.to_string().contains("learner.share_across_completion"), "{e}");
    // `--set` and the named settings.
    let base = presets::preset("rooms").unwrap();
    let set =
        |v: &str| base.with_setting("learner.share_across_completion", v).unwrap().learner.share_across_completion;
    assert_eq!(set("false"), AcrossCompletion::Never);
    assert_eq!(set(r#""terminal""#), AcrossCompletion::Terminal);
    let across = |s: Setting| s.apply(&LearnerConfig::paper_literal()).share_across_completion;
    assert_eq!(
        across(Setting::RECOMMENDED),
        AcrossCompletion::Terminal,
        "the recommended learner's: the skills it ends"
    );
    assert_eq!(across(Setting::PAPER_LITERAL), AcrossCompletion::Always);
    // A version-2 document leaving both out gets them from the recommended learner.
    let c = Config::from_json(&format!(r#"{{"version": 2, {phases}}}"#)).unwrap();
    assert_eq!((c.learner.share, c.learner.share_across_completion), (Share::Spatial, AcrossCompletion::Terminal));
}

#[test]
fn a_cache_built_for_one_mask_is_dropped_when_the_mask_changes() {
    let mut c = presets::preset("eq16").unwrap().upgraded();
    c.learner.share = Share::All;
    let mut sim = Simulation::new(&c).unwrap();
    sim.run(2_000);
    assert!(sim.wide().unwrap().tables.row_best.is_some());
    let unmasked = LearnerConfig { mask_stack: false, ..c.learner.clone() };
    sim.set_learner_params(unmasked).unwrap();
    assert!(sim.wide().unwrap().tables.row_best.is_none(), "the standard mask changed");
    sim.run(2_000);
    check_cache(sim.wide().unwrap(), "rebuilt for the new mask");
    let _ = RowBest::build::<f64>; // the cache type is public for checks like these
}

#[test]
fn a_skill_not_mastered_yet_is_open_to_the_top_level_only() {
    let (a, b) = (go(2), floor(Floor::Blue));
    for stratify in [None, Some(Stratify::default())] {
        let mut t = tiny(LearnerConfig { stratify: stratify.clone(), ..params(Share::Off) });
        t.set_q(a, 0, b, 4.0); // A = "position 2" rates calling "blue floor" above Stay
        t.set_q(a, 0, STAY, 1.0);
        t.n.runtime.forced_top = Some(a);
        let top = t.n.model.available_locked(0, 0, nestedq::mask::Mask::EMPTY, t.n.tables.locked());
        assert!(top.has(b), "the top level may always choose it");
        t.step(0, 0);
        if stratify.is_some() {
            assert_eq!(t.stack(), [a], "blue floor is not mastered: A stays");
            // Eq. 11's max is over the same set: Q^A(0, Stay) = 1 + 0.5·(0.5·1 − 1 − 3) = −0.75.
            assert_eq!(t.q(a, 0, STAY), -0.75);
            assert!(!t.n.alone(0, a).has(b));
        } else {
            assert_eq!(t.stack()[..2], [a, b], "without stratification A calls it");
        }
    }
}

#[test]
fn skills_are_mastered_from_their_own_returns_and_locked_ones_keep_running_from_the_top() {
    let mut c = presets::preset("eq16").unwrap().upgraded();
    c.learner = LearnerConfig { stratify: Some(Stratify::default()), ..Setting::RECOMMENDED.apply(&c.learner) };
    let mut sim = Simulation::new(&c).unwrap();
    sim.run(100_000);
    let n = sim.wide().unwrap();
    let strata = n.tables.strata.as_ref().unwrap();
    let skills = n.model.skills();
    let mastered: Vec<usize> = (0..skills).filter(|&s| strata.mastered(s)).collect();
    // Q5 ("no light" off is never its own goal here) aside, the spatial skills
    // reach their cells: several are mastered, and the never-reachable ones are not.
    assert!(mastered.len() >= 5, "mastered {mastered:?}");
    assert!(mastered.len() < skills, "some skill is still locked");
    // A locked skill was still invoked (by the top level).
    let locked_runs: u64 =
        (0..skills).filter(|&s| !strata.mastered(s)).map(|s| n.stats.invocations[PRIMITIVES + s]).sum();
    assert!(locked_runs > 0);
    // The config names it; a version-1 document cannot.
    let phases = r#""phases": [{"name": "p", "steps": 10, "rules": {"rules": []}}]"#;
    let e = Config::from_json(&format!(r#"{{"version": 1, "learner": {{"stratify": {{}}}}, {phases}}}"#)).unwrap_err();
    assert!(e.to_string().contains("learner.stratify"), "{e}");
    let v2 = Config::from_json(&format!(r#"{{"version": 2, {phases}}}"#)).unwrap();
    assert_eq!(v2.learner.stratify, None);
    assert_eq!(v2.with_setting("learner.stratify", "{}").unwrap().learner.stratify, Some(Stratify::default()));
    let e = v2.with_setting("learner.stratify", r#"{"reach": 0.5, "keep": 0.8}"#).unwrap_err();
    assert!(e.to_string().contains("learner.stratify.keep"), "{e}");
}
