//! Worlds beyond 8 × 8 (more than 128 choices): the `four-rooms` preset, the
//! widened choice masks, the limit on the nested tables' memory.

use nestedq::config::{LearnerConfig, LearnerKind, MAX_TABLE_BYTES};
use nestedq::presets;
use nestedq::sim::Simulation;
use nestedq::snapshot::Snapshot;
use nestedq::world::World;

/// Cell numbers of an ASCII grid drawn top row first, cells numbered from the
/// bottom-left: the `#`s.
fn walls_of(drawing: &str) -> Vec<u32> {
    let rows: Vec<Vec<char>> =
        drawing.lines().map(|l| l.split_whitespace().map(|c| c.chars().next().unwrap()).collect()).collect();
    let h = rows.len();
    let mut walls = vec![];
    for (i, row) in rows.iter().enumerate() {
        for (col, &c) in row.iter().enumerate() {
            if c == '#' {
                walls.push(((h - 1 - i) * row.len() + col) as u32);
            }
        }
    }
    walls.sort();
    walls
}

#[test]
fn four_rooms_is_the_fields_layout_with_104_free_cells_all_reachable() {
    let c = presets::preset("four-rooms").unwrap();
    let drawing = "\
. . . . . # . . . . .
. . . . . # . . . . .
. . . . . . . . . . .
. . . . . # . . . . .
. . . . . # . . . . .
# . # # # # . . . . .
. . . . . # # # . # #
. . . . . # . . . . .
. . . . . # . . . . .
. . . . . . . . . . .
. . . . . # . . . . .";
    let mut walls = c.world.walls.clone();
    walls.sort();
    assert_eq!(walls, walls_of(drawing));
    assert_eq!(walls, [5, 27, 38, 49, 50, 51, 53, 54, 55, 57, 58, 59, 60, 71, 82, 104, 115]);
    assert_eq!((c.world.width, c.world.height), (11, 11));
    let reachable = c.world.reachable();
    assert_eq!(reachable.len(), 104, "every free cell is reachable");
    // Each hallway joins two rooms: walls on two opposite sides.
    let world = World::new(&c.world, 1).unwrap();
    for h in [16u32, 52, 56, 93] {
        assert!(!c.world.is_wall(h), "hallway {h}");
        let (col, row) = (h % 11, h / 11);
        let wall = |dc: i32, dr: i32| c.world.is_wall(((row as i32 + dr) * 11 + col as i32 + dc) as u32);
        assert!((wall(-1, 0) && wall(1, 0)) || (wall(0, -1) && wall(0, 1)), "hallway {h} is one cell wide");
    }
    // The start and the two panels are in three different rooms.
    // Left of the wall down column 5, the rooms split above row 5; right of
    // it, above row 4.
    let room = |cell: u32| {
        let (col, row) = (cell % 11, cell / 11);
        if col < 5 { ("left", row > 5) } else { ("right", row > 4) }
    };
    let panels: Vec<u32> = c.world.configurations[0].panels.iter().map(|p| p.cell).collect();
    let rooms: std::collections::BTreeSet<_> = [c.world.start].iter().chain(&panels).map(|&x| room(x)).collect();
    assert_eq!(rooms.len(), 3, "start {} and panels {panels:?} in three rooms", c.world.start);
    assert_eq!(world.layout().cells, 121);
}

#[test]
fn a_world_with_more_than_128_choices_runs_and_a_snapshot_continues_it_exactly() {
    let mut c = presets::preset("four-rooms").unwrap();
    c.seed = 3;
    let mut a = Simulation::new(&c).unwrap();
    a.run(20_000);
    let text = Snapshot::new(a.clone(), None).to_json();
    let mut b = Snapshot::from_json(&text).unwrap().simulation;
    a.run(10_000);
    b.run(10_000);
    assert_eq!(a.checksum(), b.checksum());
    let n = a.nested().expect("the nested learner");
    assert_eq!(n.model.choices, 5 + 6 + 121);
    // Choices above 128 were chosen (position skills of the top rows).
    let stats = a.stats();
    assert!(stats.invocations[128..].iter().any(|&k| k > 0), "no choice above 128 was ever invoked");
}

#[test]
fn the_nested_tables_memory_limit_refuses_an_open_16_by_16_world_by_name_and_not_the_flat_learner() {
    let mut c = presets::preset("eq16").unwrap();
    c.learner = LearnerConfig::recommended();
    c.world.start = 0;
    for side in [12, 15] {
        (c.world.width, c.world.height) = (side, side);
        c.validate().unwrap_or_else(|e| panic!("{side} × {side} fits: {e}"));
    }
    (c.world.width, c.world.height) = (16, 16);
    let e = c.validate().unwrap_err();
    assert_eq!(e.field, "world.width");
    assert!(e.message.contains("16 × 16 world needs 555 MiB"), "{e}");
    assert!(e.message.contains(&format!("{} MiB", MAX_TABLE_BYTES >> 20)), "{e}");
    c.learner.kind = LearnerKind::Flat;
    c.validate().expect("the flat learner's table is small at 16 × 16");
}

#[test]
fn a_world_above_64_cells_keeps_rows_only_for_the_states_it_can_produce() {
    let c = presets::preset("four-rooms").unwrap();
    let sim = Simulation::new(&c).unwrap();
    let n = sim.nested().unwrap();
    // 2 lights × (102 white free cells + 2 panel cells × 2 colours).
    assert_eq!(n.model.rows.len(), 2 * (102 + 2 * 2));
    assert_eq!(n.tables.q.len(), (5 + 6 + 121 - 5) * 212 * (5 + 6 + 121));
    assert_eq!(n.tables.states.as_deref(), Some(n.model.rows.states()));
    // A 64-cell world keeps every state's row: its runs serialise as before.
    let rooms = Simulation::new(&presets::preset("rooms").unwrap()).unwrap();
    assert_eq!(rooms.nested().unwrap().model.rows.len(), 9 * 64);
    assert!(rooms.nested().unwrap().tables.states.is_none());
}

#[test]
fn a_live_edit_that_makes_a_new_state_producible_gives_it_a_row_and_keeps_what_was_learned() {
    let mut c = presets::preset("four-rooms").unwrap();
    c.seed = 2;
    let mut a = Simulation::new(&c).unwrap();
    a.run(5_000);
    let before = a.nested().unwrap().clone();
    // Open the wall at cell 5 and add the light "none": new producible states.
    let mut w = c.world.clone();
    w.walls.retain(|&x| x != 5);
    w.lights.push(nestedq::world::Light::None);
    a.set_world(w.clone()).unwrap();
    let n = a.nested().unwrap();
    assert_eq!(n.model.rows.len(), 3 * (103 + 2 * 2));
    // Every state that had a row keeps its values, and a new one starts fresh.
    for &x in before.model.rows.states() {
        for skill in [11, 60, 131] {
            assert_eq!(n.q_row(skill, x), before.q_row(skill, x), "state {x}, skill {skill}");
        }
        assert_eq!(n.b_row(x), before.b_row(x));
    }
    let fresh = nestedq::world::Layout { cells: 121 }.state_id(nestedq::world::Sensors {
        light: nestedq::world::Light::None,
        floor: nestedq::world::Floor::White,
        position: 5,
    });
    assert!(before.model.rows.get(fresh).is_none() && n.model.rows.get(fresh).is_some());
    assert_eq!(n.q_row(11, fresh), before.q_row(11, fresh), "a new row starts where a fresh learner's does");
    a.run(5_000);
    // It still continues exactly through a snapshot.
    let text = Snapshot::new(a.clone(), None).to_json();
    let mut b = Snapshot::from_json(&text).unwrap().simulation;
    a.run(2_000);
    b.run(2_000);
    assert_eq!(a.checksum(), b.checksum());
}

#[test]
fn rows_for_the_producible_states_learn_exactly_what_a_row_for_every_state_learns() {
    use nestedq::nested::Nested;
    use nestedq::sim::start_values;
    let c = presets::preset("four-rooms").unwrap();
    let rules = c.phases[0].rules.clone();
    let start = start_values(&c);
    let mut wa = World::new(&c.world, 9).unwrap();
    let mut wb = wa.clone();
    let mut every = Nested::new(wa.layout(), &c.learner, start, 4);
    let mut listed = Nested::for_world(&wb, &c.learner, start, 4);
    assert_eq!(every.model.rows.len(), 9 * 121);
    assert_eq!(listed.model.rows.len(), 212);
    for step in 0..30_000 {
        let (ta, tb) = (every.step(&mut wa, &rules), listed.step(&mut wb, &rules));
        assert_eq!(ta, tb, "step {step}");
    }
    for &x in listed.model.rows.states() {
        for skill in 5..every.model.choices {
            assert_eq!(every.q_row(skill, x), listed.q_row(skill, x), "Q^{skill}(x = {x})");
        }
        assert_eq!(every.b_row(x), listed.b_row(x), "B(x = {x})");
    }
    assert!(every.tables.q.len() > 5 * listed.tables.q.len());
}
