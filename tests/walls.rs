//! Walls (configuration version 2): movement, validation, links, random
//! placement and the optimum solver.

use nestedq::config::Config;
use nestedq::optimum::optimal_reward_per_step;
use nestedq::presets;
use nestedq::rules::{Completion, Rule, RuleSet};
use nestedq::world::{Action, Colour, Configuration, Light, Panel, Placement, Switching, World, WorldConfig};
use nestedq::{ConfigError, Simulation, link};

/// A 3 × 3 world (cells 0–8 from the bottom-left) with a wall in the middle.
fn ring() -> WorldConfig {
    WorldConfig {
        width: 3,
        height: 3,
        start: 0,
        configurations: vec![Configuration { name: "W".into(), panels: vec![Panel { cell: 8, colour: Colour::Blue }] }],
        lights: vec![Light::Blue],
        switching: Switching::Fixed,
        walls: vec![4],
        ..WorldConfig::default()
    }
}

fn blue_pays() -> RuleSet {
    RuleSet {
        rules: vec![Rule {
            light: Some(Light::Blue),
            floor: Some(nestedq::world::Floor::Blue),
            position: None,
            reward: 4.0,
            completes: false,
        }],
        default_reward: -1.0,
        completion: Completion::FloorMatchesLight,
    }
}

fn config_with(world: WorldConfig) -> Config {
    let mut c = presets::preset("eq16").unwrap();
    c.world = world;
    c.phases[0].rules = blue_pays();
    c
}

fn refused(world: WorldConfig, field: &str, mentions: &str) {
    let e: ConfigError = config_with(world).validate().expect_err("a bad wall was accepted");
    assert_eq!(e.field, field, "{e:?}");
    assert!(e.message.contains(mentions), "{e:?} does not mention {mentions:?}");
}

#[test]
fn a_move_into_a_wall_leaves_the_animat_where_it_was() {
    let w = World::new(&ring(), 1).unwrap();
    // From 1 (bottom middle) Up leads into the wall at 4; from 3 Right too.
    assert_eq!(w.target(1, Action::Up), 1);
    assert_eq!(w.target(3, Action::Right), 3);
    assert_eq!(w.target(5, Action::Left), 5);
    assert_eq!(w.target(7, Action::Down), 7);
    // Every other move is as without walls.
    assert_eq!(w.target(1, Action::Right), 2);
    assert_eq!(w.target(0, Action::Up), 3);
}

#[test]
fn walls_outside_the_grid_twice_on_the_start_on_a_panel_or_on_a_rule_are_refused_naming_the_field() {
    refused(WorldConfig { walls: vec![9], ..ring() }, "world.walls[0]", "[0, 8]");
    refused(WorldConfig { walls: vec![4, 4], ..ring() }, "world.walls[1]", "twice");
    refused(WorldConfig { walls: vec![0], ..ring() }, "world.walls[0]", "start");
    refused(WorldConfig { walls: vec![8], ..ring() }, "world.configurations[0].panels[0].cell", "wall");
    let mut c = config_with(ring());
    c.phases[0].rules.rules[0].position = Some(4);
    let e = c.validate().expect_err("a rule on a wall was accepted");
    assert_eq!(e.field, "phases[0].rules.rules[0].position", "{e:?}");
}

#[test]
fn a_panel_cut_off_from_the_start_is_refused() {
    // Walls at 5 and 7 close the corner 8 off.
    refused(WorldConfig { walls: vec![5, 7], ..ring() }, "world.configurations[0].panels[0].cell", "cannot be reached");
}

#[test]
fn walls_need_version_2() {
    let mut c = config_with(ring());
    c.version = 1;
    c.learner = nestedq::config::LearnerConfig::paper_literal();
    let e = c.validate().expect_err("walls in a version-1 configuration were accepted");
    assert_eq!(e.field, "world.walls");
    assert!(e.message.contains("version 2"), "{e:?}");
}

#[test]
fn walls_travel_in_links_and_config_files() {
    let c = config_with(ring());
    let back = link::decode(&link::encode(&c)).unwrap();
    assert_eq!(back.world.walls, vec![4]);
    assert_eq!(back, c);
    assert_eq!(Config::from_json(&c.to_json()).unwrap(), c);
}

#[test]
fn random_placement_chooses_only_free_cells_reachable_from_the_start() {
    // Walls at 3, 4 and 7 (rows from the bottom: 6 7 8 / 3 4 5 / 0 1 2)
    // shut cell 6 in: 0, 1, 2, 5 and 8 are free and reachable.
    let world = WorldConfig { walls: vec![3, 4, 7], after_completion: Placement::Random, ..ring() };
    assert_eq!(world.reachable(), vec![0, 1, 2, 5, 8]);
    let c = config_with(world);
    let mut sim = Simulation::new(&c).unwrap();
    let mut landed = std::collections::BTreeSet::new();
    for _ in 0..20_000 {
        if sim.step().completed {
            landed.insert(sim.world().position());
        }
    }
    assert!(landed.iter().all(|p| c.world.reachable().contains(p)), "placed on {landed:?}");
    assert_eq!(landed.len(), 5, "random placement used only {landed:?}");
}

#[test]
fn placing_the_animat_on_a_wall_is_refused() {
    let mut sim = Simulation::new(&config_with(ring())).unwrap();
    let e = sim.place(4, 0, 0).expect_err("placed on a wall");
    assert_eq!(e.field, "position");
    assert!(e.message.contains("wall"), "{e:?}");
    sim.place(5, 0, 0).unwrap();
}

#[test]
fn the_optimum_goes_round_the_wall() {
    // 3 × 1 corridor 0 1 2 with the panel at 2 — and then the same with
    // height 2 and a wall at 1, so the path 0 → 3 → 4 → 5 → 2 takes 4 moves
    // instead of 2: the reward per step over a cycle (reset to the start) is
    // (−1·(k − 1) + 4) / k for a path of k moves.
    let straight = WorldConfig {
        width: 3,
        height: 1,
        walls: vec![],
        configurations: vec![Configuration { name: "W".into(), panels: vec![Panel { cell: 2, colour: Colour::Blue }] }],
        ..ring()
    };
    let around = WorldConfig { width: 3, height: 2, walls: vec![1], ..straight.clone() };
    let close = |got: f64, want: f64| assert!((got - want).abs() < 1e-6, "got {got}, want {want}");
    close(optimal_reward_per_step(&straight, &blue_pays()).unwrap(), (-1.0 + 4.0) / 2.0);
    close(optimal_reward_per_step(&around, &blue_pays()).unwrap(), (-3.0 + 4.0) / 4.0);
}

#[test]
fn a_wall_added_live_upgrades_a_version_1_experiment_and_moves_a_walled_in_animat_to_the_start() {
    let mut c = config_with(WorldConfig { walls: vec![], ..ring() });
    c.version = 1;
    c.learner = nestedq::config::LearnerConfig::paper_literal();
    let mut sim = Simulation::new(&c).unwrap();
    sim.place(4, 0, 0).unwrap();
    sim.set_world(ring()).unwrap();
    assert_eq!(sim.config().version, 2);
    assert_eq!(sim.world().position(), 0, "the animat stood where the wall now is");
    assert!(sim.config().learner.setting() == Some(nestedq::config::Setting::PAPER_LITERAL));
}

#[test]
fn the_rooms_preset_has_one_doorway_and_its_panels_past_it() {
    let c = presets::preset("rooms").unwrap();
    let w = &c.world;
    assert_eq!((w.width, w.height, w.walls.len()), (8, 8, 7));
    for (row, cell) in (0..8).map(|r| (r, r * 8 + 4)) {
        assert_eq!(w.is_wall(cell), row != 3, "column 4, row {row}");
    }
    let d = w.distances_from(w.start);
    for conf in &w.configurations {
        for p in &conf.panels {
            assert!(p.cell % 8 > 4, "panel at {} is in the start's room", p.cell);
            assert!(d[p.cell as usize].is_some());
        }
    }
    assert!(optimal_reward_per_step(w, &c.phases[0].rules).is_ok());
}
