//! The interactive experiment behind the page (`Session`): the flat twin, the
//! recent path, the stack view, snapshots, and the state lookup of the views.

use nestedq::choices::{PRIMITIVES, is_primitive};
use nestedq::config::{InitialQ, LearnerConfig, LearnerKind, Setting, Share};
use nestedq::inspect::state_at;
use nestedq::session::{PATH_LEN, Session};
use nestedq::sim::Learner;
use nestedq::world::{Light, Sensors};
use nestedq::{Config, Simulation, presets};

fn config(name: &str, seed: u64) -> Config {
    let mut c = presets::preset(name).unwrap();
    c.seed = seed;
    c
}

fn flat(mut c: Config) -> Config {
    c.learner.kind = LearnerKind::Flat;
    c
}

fn twin(s: &Session) -> &Simulation {
    s.flat().expect("the twin is on")
}

#[test]
fn the_twin_starts_at_step_zero_on_the_same_world_stream() {
    let c = config("eq16", 4);
    let mut s = Session::new(&c).unwrap();
    s.run(3_000);
    s.set_compare_flat(true).unwrap();
    assert_eq!(s.flat_steps(), Some(0));
    let mut fresh = Simulation::new(&flat(c)).unwrap();
    assert_eq!(twin(&s).checksum(), fresh.checksum(), "the twin is a fresh flat run of the same configuration");
    // Both run the same steps from there, so their worlds draw the same stream.
    s.run(1_000);
    fresh.run(4_000);
    assert_eq!(s.flat_steps(), Some(4_000));
    assert_eq!(twin(&s).world().position(), fresh.world().position());
    assert_eq!(twin(&s).checksum(), fresh.checksum());
    s.set_compare_flat(false).unwrap();
    assert!(s.flat().is_none() && s.flat_steps().is_none() && s.flat_reward_sum().is_none());
}

#[test]
fn the_twin_catches_up_at_most_four_steps_per_step_then_keeps_pace() {
    let mut s = Session::new(&config("eq16", 1)).unwrap();
    s.run(10_000);
    s.set_compare_flat(true).unwrap();
    let mut calls = 0;
    while s.flat_steps() != Some(s.steps()) {
        let before = s.flat_steps().unwrap();
        s.run(100);
        calls += 1;
        let gained = s.flat_steps().unwrap() - before;
        assert!(gained <= 400, "call {calls}: the twin ran {gained} steps for 100");
        assert!(s.flat_steps().unwrap() <= s.steps(), "it never runs ahead");
    }
    // 400 a call closes a 10,000-step gap growing by 100 a call in 34 calls.
    assert_eq!(calls, 34);
    for n in [1, 7, 250] {
        s.run(n);
        assert_eq!(s.flat_steps(), Some(s.steps()), "caught up, it runs as many steps as the main learner");
    }
}

#[test]
fn the_twin_sees_every_edit_of_rules_world_and_learner() {
    let mut s = Session::new(&config("eq16", 2)).unwrap();
    s.set_compare_flat(true).unwrap();
    s.run(2_000);

    let eq18 = config("eq18", 2).phases[0].rules.clone();
    assert_ne!(*s.simulation().rules(), eq18);
    s.set_rules(eq18.clone()).unwrap();
    assert_eq!(*s.simulation().rules(), eq18);
    assert_eq!(*twin(&s).rules(), eq18);

    let mut params = s.config().learner.clone();
    params.kappa = 0.05;
    s.set_learner(params.clone()).unwrap();
    assert_eq!(s.config().learner, params);
    assert_eq!(twin(&s).config().learner.kind, LearnerKind::Flat);
    assert_eq!(twin(&s).config().learner.kappa, 0.05);
    params.eta_q = 7.0;
    let e = s.set_learner(params).unwrap_err();
    assert_eq!(e.field, "learner.eta_q");
    assert_eq!(twin(&s).config().learner.kappa, 0.05, "a refused edit changes neither");

    let mut world = s.config().world.clone();
    world.configurations[0].panels[0].cell = 4;
    s.set_world(world.clone()).unwrap();
    assert_eq!(s.config().world, world);
    assert_eq!(*twin(&s).world().config(), world);

    s.run(500);
    s.reset_learner();
    assert_eq!((s.steps(), s.flat_steps()), (0, Some(0)), "both forget");
    s.run(500);
    s.reset_world();
    let start = world.start;
    assert_eq!((s.simulation().world().position(), twin(&s).world().position()), (start, start));
}

#[test]
fn placing_the_animat_moves_only_the_main_one() {
    let mut s = Session::new(&config("eq16", 3)).unwrap();
    s.set_compare_flat(true).unwrap();
    s.run(1_000);
    let twin_before = twin(&s).checksum();
    let cell = (s.simulation().world().position() + 1) % 15;
    s.place(cell, 1, 1).unwrap();
    assert_eq!(s.simulation().world().position(), cell);
    assert_eq!(twin(&s).checksum(), twin_before);
    assert_eq!(s.place(15, 0, 0).unwrap_err().field, "position");
}

#[test]
fn the_recent_path_is_bounded_and_restarts_on_place_and_world_edits() {
    let mut s = Session::new(&config("eq16", 5)).unwrap();
    assert_eq!(s.path(), vec![s.config().world.start]);
    s.run(5_000);
    let path = s.path();
    assert_eq!(path.len(), PATH_LEN);
    assert_eq!(*path.last().unwrap(), s.simulation().world().position());
    assert!(path.windows(2).all(|w| w[0] != w[1]), "a step in place adds nothing");
    for _ in 0..200 {
        s.run(1);
        assert!(s.path().len() <= PATH_LEN);
    }

    s.place(7, 0, 0).unwrap();
    assert_eq!(s.path(), vec![7]);
    s.run(50);
    s.reset_world();
    assert_eq!(s.path(), vec![s.config().world.start]);
    s.run(50);
    let here = s.simulation().world().position();
    let world = s.config().world.clone();
    s.set_world(world).unwrap();
    assert_eq!(s.path(), vec![here]);
    assert_eq!(s.world_view().path, vec![here]);
}

#[test]
fn the_stack_lists_the_frames_outermost_first_and_ends_with_the_last_primitive() {
    let mut s = Session::new(&config("eq16", 6)).unwrap();
    assert!(s.stack().is_empty(), "nothing has run yet");
    s.run(20_000);
    let mut seen_deep = false;
    for _ in 0..5_000 {
        s.run(1);
        let Learner::Nested(n) = s.simulation().learner() else { unreachable!() };
        let frames = &n.runtime.stack;
        let stack = s.stack();
        assert_eq!(stack.len(), frames.len() + 1);
        for (i, (entry, frame)) in stack.iter().zip(frames).enumerate() {
            assert_eq!((entry.depth, entry.choice, entry.steps), (i + 1, frame.skill, frame.steps));
            assert_eq!(entry.name, format!("Q{}", frame.skill));
        }
        let last = stack.last().unwrap();
        assert_eq!(Some(last.choice), n.runtime.last_primitive);
        assert!(is_primitive(last.choice));
        assert_eq!((last.depth, last.steps), (stack.len(), 1));
        assert_eq!(s.world_view().stack, stack);
        seen_deep |= frames.len() >= 2;
    }
    assert!(seen_deep, "the walk saw a skill invoked by a skill");

    let mut f = Session::new(&flat(config("eq16", 6))).unwrap();
    f.run(10);
    let stack = f.stack();
    assert_eq!(stack.len(), 1, "the flat learner has only its last action");
    assert!(is_primitive(stack[0].choice) && stack[0].depth == 1);
}

#[test]
fn a_snapshot_with_its_twin_continues_exactly() {
    let mut a = Session::new(&config("transfer", 8)).unwrap();
    a.run(4_000);
    a.set_compare_flat(true).unwrap();
    a.run(1_000);
    assert!(a.flat_steps().unwrap() < a.steps(), "the twin is still catching up");
    let mut b = Session::from_snapshot(&a.snapshot().to_json()).unwrap();
    assert_eq!((b.steps(), b.flat_steps()), (a.steps(), a.flat_steps()));
    assert_eq!(b.path(), vec![a.simulation().world().position()]);
    for _ in 0..5 {
        a.run(3_000);
        b.run(3_000);
    }
    assert_eq!(a.checksum(), b.checksum());
    assert_eq!(twin(&a).checksum(), twin(&b).checksum());
    assert_eq!(a.flat_steps(), Some(a.steps()));
}

#[test]
fn state_at_refuses_an_index_out_of_range_by_name() {
    let s = Session::new(&config("eq16", 1)).unwrap();
    let world = s.simulation().world();
    let (configurations, cells) = (world.config().configurations.len(), world.layout().cells as u32);
    for (light, configuration, cell, field) in
        [(3, 0, 0, "light"), (0, configurations, 0, "configuration"), (0, 0, cells, "cell")]
    {
        let e = state_at(world, light, configuration, cell).unwrap_err();
        assert_eq!(e.field, field);
        assert_eq!(s.bottom_up(light, configuration, cell).unwrap_err().field, field);
        assert_eq!(s.available(light, configuration, cell).unwrap_err().field, field);
    }
    let x = state_at(world, 1, 1, 4).unwrap();
    let sensed = Sensors { light: Light::Blue, floor: world.floor_at(1, 4), position: 4 };
    assert_eq!(x, world.layout().state_id(sensed));
}

#[test]
fn the_nested_views_refuse_a_flat_learner_by_name() {
    let s = Session::new(&flat(config("eq16", 1))).unwrap();
    assert_eq!(s.bottom_up(0, 0, 0).unwrap_err().field, "learner.kind");
    assert_eq!(s.structure(10).unwrap_err().field, "learner.kind");
    assert_eq!(s.trace(9, 0, 0, 0).unwrap_err().field, "learner.kind");
    assert_eq!(s.policy(9, 0, 0).unwrap_err().field, "learner.kind");
    assert!(s.greedy_reward_per_step(100).is_finite());
}

#[test]
fn every_view_reads_and_serialises() {
    let mut s = Session::new(&config("eq16", 2)).unwrap();
    s.run(30_000);
    let nc = s.choices().len();
    assert_eq!(nc, 26);
    assert_eq!(s.performance().len() % nc, 0);
    assert_eq!(s.invocations().len(), nc);
    assert_eq!(s.bottom_up(1, 0, 0).unwrap().len(), nc);
    assert_eq!(s.available(1, 0, 0).unwrap().len(), nc);
    assert!(!s.structure(2_000).unwrap().edges.is_empty());
    let t = s.trace(9, 0, 0, s.default_trace_light(9)).unwrap();
    assert!(t.table.starts_with("Level Down"));
    assert_eq!(t.table, t.trace.table());
    let json: serde_json::Value = serde_json::to_value(&t).unwrap();
    assert!(json["cells"].is_array() && json["table"].is_string(), "the trace's fields sit beside its table");
    assert_eq!(s.trace(0, 0, 15, 0).unwrap_err().field, "start");
    assert_eq!(s.policy(9, 1, 0).unwrap().len(), 15);
    assert_eq!(s.policy(9, 3, 0).unwrap_err().field, "light");
    assert!((s.optimum_reward_per_step().unwrap() + 0.2).abs() < 1e-6);
    let view = serde_json::to_value(s.world_view()).unwrap();
    assert_eq!(view["width"], 5);
    assert_eq!(view["light"], s.simulation().world().light().name(), "a light by its name");
    assert_eq!(view["steps"], 30_000.0);
    assert_eq!(Session::from_link(&s.link()).unwrap().config(), s.config());
}

/// `config` as a version-1 document would give it: the paper-literal learner, no walls.
fn version_1(mut c: Config) -> Config {
    c.version = 1;
    c.learner = Setting::PAPER_LITERAL.apply(&c.learner);
    c
}

#[test]
fn the_world_view_lists_the_walls_and_free_cells_leave_them_out() {
    let s = Session::new(&config("rooms", 1)).unwrap();
    let mut walls = s.config().world.walls.clone();
    walls.sort_unstable();
    assert_eq!(walls, [4, 12, 20, 36, 44, 52, 60], "the rooms wall: column 4 but the doorway at 28");
    assert_eq!(s.world_view().walls, walls);
    let free = s.free_cells();
    assert_eq!(free.len(), 64 - walls.len());
    assert!(free.windows(2).all(|p| p[0] < p[1]), "ascending");
    assert!(free.contains(&s.config().world.start) && free.contains(&28));
    assert!(walls.iter().all(|w| !free.contains(w)));

    let mut s = Session::new(&config("eq16", 1)).unwrap();
    assert!(s.world_view().walls.is_empty());
    assert_eq!(s.free_cells(), (0..15).collect::<Vec<u32>>(), "without walls every cell is free");
    // Walls around cell 4 cut it off: it is no longer free, though not a wall.
    let mut world = s.config().world.clone();
    world.walls = vec![9, 3];
    s.set_world(world).unwrap();
    assert_eq!(s.world_view().walls, [3, 9]);
    assert!(!s.free_cells().contains(&4));
    assert_eq!(s.free_cells().len(), 12);
}

#[test]
fn the_setting_and_the_initial_value_are_read_from_the_learner() {
    let eq16 = Session::new(&config("eq16", 1)).unwrap();
    assert_eq!(eq16.setting(), Some(Setting::PAPER_LITERAL));
    assert_eq!(eq16.initial_q(), 0.0);

    let mut rooms = Session::new(&config("rooms", 1)).unwrap();
    assert_eq!(rooms.setting(), Some(Setting::RECOMMENDED));
    let c = rooms.config().clone();
    let q = rooms.initial_q();
    assert_eq!(q, InitialQ::Diameter.value(&c));
    assert!(q < -1.0, "a pessimistic start, got {q}");
    // The setting looks at the version-2 fields only.
    let mut l = c.learner.clone();
    l.kappa = 0.05;
    rooms.set_learner(l.clone()).unwrap();
    assert_eq!(rooms.setting(), Some(Setting::RECOMMENDED));
    l.crystallise.as_mut().unwrap().window = 20;
    rooms.set_learner(l.clone()).unwrap();
    assert_eq!(rooms.setting(), None, "custom");
    l.initial_q = InitialQ::Value(-3.5);
    rooms.set_learner(l).unwrap();
    assert_eq!(rooms.initial_q(), -3.5);
}

#[test]
fn fields_beyond_the_paper_make_a_version_1_experiment_version_2() {
    let v1 = version_1(config("eq16", 3));
    let mut s = Session::new(&v1).unwrap();
    s.set_compare_flat(true).unwrap();
    s.run(1_000);
    // The paper's fields keep it version 1.
    s.set_learner(Setting::PAPER_LITERAL.apply(&s.config().learner)).unwrap();
    assert_eq!(s.config().version, 1);
    assert_eq!(*s.config(), v1);
    // Each field beyond the paper alone needs version 2: the experiment
    // (and its twin) becomes version 2, live, and its link carries it.
    for learner in [
        LearnerConfig { share: Share::Spatial, ..v1.learner.clone() },
        LearnerConfig { eta_q_crystallised: 0.1, ..v1.learner.clone() },
        LearnerConfig { bottom_up_weight_crystallised: 0.25, ..v1.learner.clone() },
    ] {
        let mut s = Session::new(&v1).unwrap();
        s.set_compare_flat(true).unwrap();
        s.set_learner(learner.clone()).unwrap();
        assert_eq!((s.config().version, twin(&s).config().version), (2, 2), "{learner:?}");
        assert_eq!(s.setting(), None, "custom");
        assert_eq!(Session::from_link(&s.link()).unwrap().config(), s.config());
    }
    s.set_learner(Setting::RECOMMENDED.apply(&s.config().learner)).unwrap();
    assert_eq!((s.config().version, twin(&s).config().version), (2, 2));
    assert_eq!(s.setting(), Some(Setting::RECOMMENDED));
    assert_eq!(s.steps(), 1_000, "live");
    s.config().validate().unwrap();
    let back = Session::from_link(&s.link()).unwrap();
    assert_eq!(back.config().learner, s.config().learner, "the link carries the new learner");
    assert_eq!(back.config(), s.config());
    // Back to the paper's fields: still version 2, and still a valid link.
    s.set_learner(Setting::PAPER_LITERAL.apply(&s.config().learner)).unwrap();
    assert_eq!(s.config().version, 2);
    assert_eq!(Session::from_link(&s.link()).unwrap().config(), s.config());
}

#[test]
fn the_crystal_view_is_the_learners_state() {
    assert!(Session::new(&config("eq16", 1)).unwrap().crystal().is_none(), "off: none");
    let mut c = config("rooms", 2);
    assert!(Session::new(&flat(c.clone())).unwrap().crystal().is_none(), "flat: none");
    // A short window and a quick fade, so skills crystallise within 250 k steps.
    let rule = c.learner.crystallise.as_mut().unwrap();
    (rule.window, rule.fade) = (20, 0.3);
    let mut s = Session::new(&c).unwrap();
    s.run(250_000);
    let view = s.crystal().unwrap();
    let crystal = s.simulation().wide().unwrap().tables.crystal.as_ref().unwrap();
    assert_eq!(view.threshold, nestedq::nested::crystal::CRYSTALLISED);
    assert_eq!(view.skills.len(), s.choices().len() - PRIMITIVES);
    for (k, skill) in view.skills.iter().enumerate() {
        assert_eq!(skill.choice, k + PRIMITIVES, "in choice order, from the first skill");
        assert_eq!(skill.name, format!("Q{}", skill.choice));
        assert_eq!(skill.scale, crystal.scale[k]);
        assert_eq!(skill.crystallised, crystal.scale[k] <= view.threshold);
        assert_eq!(skill.reopened, crystal.reopened[k] as f64);
    }
    assert!(view.skills.iter().any(|k| k.crystallised), "some skills crystallised by 250 k steps");
    assert_eq!(view.log.len(), crystal.log.len());
    for (e, f) in view.log.iter().zip(&crystal.log) {
        assert_eq!((e.step, e.choice, e.kind), (f.step as f64, f.skill as usize + PRIMITIVES, f.kind));
    }
    let json = serde_json::to_value(&view).unwrap();
    assert!(matches!(json["log"][0]["kind"].as_str(), Some("crystallised" | "reopened")));
}
