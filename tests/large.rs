//! Worlds beyond 8 × 8 (more than 128 choices): the `four-rooms` preset, the
//! widened choice masks, the limit on the nested tables' memory.

use nestedq::config::{LearnerConfig, LearnerKind, MAX_TABLE_BYTES};
use nestedq::optimum;
use nestedq::presets;
use nestedq::sim::Simulation;
use nestedq::snapshot::Snapshot;
use nestedq::world::{Colour, Panel, World, WorldConfig};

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

/// Saves `a` as a snapshot, loads it, runs both `steps` further and asserts
/// the two went the same way; returns the snapshot's length in bytes.
fn continues_through_a_snapshot(a: &mut Simulation, steps: u64) -> usize {
    let text = Snapshot::new(a.clone(), None).to_json();
    let mut b = Snapshot::from_json(&text).unwrap().simulation;
    a.run(steps);
    b.run(steps);
    assert_eq!(a.checksum(), b.checksum(), "the loaded snapshot continues as the run");
    text.len()
}

#[test]
fn a_world_with_more_than_128_choices_runs_and_a_snapshot_continues_it_exactly() {
    let mut c = presets::preset("four-rooms").unwrap();
    c.seed = 3;
    let mut a = Simulation::new(&c).unwrap();
    a.run(20_000);
    let bytes = continues_through_a_snapshot(&mut a, 10_000);
    // The page exports and imports it as one JavaScript string: at most
    // 2^29 − 24 characters in Chromium's V8.
    eprintln!("four-rooms snapshot after 20 k steps: {bytes} bytes");
    assert!(bytes < (1 << 29) - 24, "a four-rooms snapshot is {bytes} bytes");
    let n = a.narrow().expect("the nested learner, with f32 tables above 64 cells");
    assert_eq!(n.model.choices, 5 + 6 + 121);
    // Choices above 128 were chosen (position skills of the top rows).
    let stats = a.stats();
    assert!(stats.invocations[128..].iter().any(|&k| k > 0), "no choice above 128 was ever invoked");
}

#[test]
fn the_nested_tables_memory_limit_refuses_a_16_by_16_world_with_many_panel_states_by_name_and_not_the_flat_learner() {
    use nestedq::world::{Colour, Configuration, Light, Panel};
    let mut c = presets::preset("eq16").unwrap();
    c.learner = LearnerConfig::recommended();
    c.world.start = 0;
    for side in [12, 16] {
        (c.world.width, c.world.height) = (side, side);
        c.validate().unwrap_or_else(|e| panic!("{side} × {side} fits: {e}"));
    }
    // A third light fits too with f32 values and u32 counts: 3 × (254 + 2 × 2) rows.
    c.world.lights.push(Light::None);
    c.validate().expect("an open 16 × 16 world with three lights fits");
    // A third configuration with 150 panels: about 3 × (256 + 150) rows, 661 MiB.
    let panels = (1..=150).map(|cell| Panel { cell, colour: if cell % 2 == 0 { Colour::Blue } else { Colour::Green } });
    c.world.configurations.push(Configuration { name: "Many".into(), panels: panels.collect() });
    let e = c.validate().unwrap_err();
    assert_eq!(e.field, "world.width");
    assert!(e.message.contains("16 × 16 world needs 661 MiB"), "{e}");
    assert!(e.message.contains(&format!("{} MiB", MAX_TABLE_BYTES >> 20)), "{e}");
    c.learner.kind = LearnerKind::Flat;
    c.validate().expect("the flat learner's table is small at 16 × 16");
}

#[test]
fn a_world_above_64_cells_keeps_rows_only_for_the_states_it_can_produce() {
    let c = presets::preset("four-rooms").unwrap();
    let sim = Simulation::new(&c).unwrap();
    let n = sim.narrow().unwrap();
    // 2 lights × (102 white free cells + 2 panel cells × 2 colours).
    assert_eq!(n.model.rows.len(), 2 * (102 + 2 * 2));
    assert_eq!(n.tables.q.len(), (5 + 6 + 121 - 5) * 212 * (5 + 6 + 121));
    assert_eq!(n.tables.states.as_deref(), Some(n.model.rows.states()));
    // A 64-cell world keeps every state's row: its runs serialise as before.
    let rooms = Simulation::new(&presets::preset("rooms").unwrap()).unwrap();
    assert_eq!(rooms.wide().unwrap().model.rows.len(), 9 * 64);
    assert!(rooms.wide().unwrap().tables.states.is_none());
}

#[test]
fn a_live_edit_that_makes_a_new_state_producible_gives_it_a_row_and_keeps_what_was_learned() {
    let mut c = presets::preset("four-rooms").unwrap();
    c.seed = 2;
    let mut a = Simulation::new(&c).unwrap();
    a.run(5_000);
    let before = a.narrow().unwrap().clone();
    // Open the wall at cell 5 and add the light "none": new producible states.
    let mut w = c.world.clone();
    w.walls.retain(|&x| x != 5);
    w.lights.push(nestedq::world::Light::None);
    a.set_world(w.clone()).unwrap();
    let n = a.narrow().unwrap();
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
    continues_through_a_snapshot(&mut a, 2_000);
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
    let mut every: Nested = Nested::new(wa.layout(), &c.learner.for_world(&c.world), start, 4);
    let mut listed: Nested = Nested::for_world(&wb, &c.learner, start, 4);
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

/// A second solver, written apart from `src/optimum.rs`, for eq16 in a world
/// of two configurations that swap two panels' colours, drawn at random after
/// each completion, with the animat back at the start and the lights
/// alternating blue and green. An episode ends on the panel of the light's
/// colour; which panel that is stays unknown until one is stood on, each
/// equally likely. Every step earns −1 but the completing one (+2 blue, +4
/// green), so over a cycle of the two lights the average reward is
/// (2 + 4 + 2 − 2m) / 2m for m the least expected episode length: go to one
/// panel, and on to the other if it was the wrong one.
fn two_panel_optimum(world: &WorldConfig) -> f64 {
    let (w, h) = (world.width as i64, world.height as i64);
    let wall: std::collections::HashSet<u32> = world.walls.iter().copied().collect();
    let bfs = |from: u32| {
        let mut d = vec![u64::MAX; (w * h) as usize];
        d[from as usize] = 0;
        let mut q = std::collections::VecDeque::from([from]);
        while let Some(c) = q.pop_front() {
            let (col, row) = (c as i64 % w, c as i64 / w);
            for (dc, dr) in [(0, 1), (0, -1), (-1, 0), (1, 0)] {
                let (nc, nr) = (col + dc, row + dr);
                if nc < 0 || nr < 0 || nc >= w || nr >= h {
                    continue;
                }
                let n = (nr * w + nc) as u32;
                if !wall.contains(&n) && d[n as usize] == u64::MAX {
                    d[n as usize] = d[c as usize] + 1;
                    q.push_back(n);
                }
            }
        }
        d
    };
    let panels: Vec<u32> = world.configurations[0].panels.iter().map(|p| p.cell).collect();
    let (a, b) = (panels[0], panels[1]);
    let (from_start, from_a) = (bfs(world.start), bfs(a));
    let ab = from_a[b as usize] as f64;
    let m = (from_start[a as usize] as f64 + ab / 2.0).min(from_start[b as usize] as f64 + ab / 2.0);
    (8.0 - 2.0 * m) / (2.0 * m)
}

/// The four-rooms layout scaled to `side` (walls down the middle column and
/// across each half, one hallway in each), start top-left, panels top-right
/// and bottom-right.
fn scaled_four_rooms(side: u32) -> WorldConfig {
    let mut c = presets::four_rooms_world();
    let (mid, left, right) = (side / 2, side / 2 - 1, side / 2);
    let mut walls = vec![];
    for r in 0..side {
        if r != side / 4 && r != side - 1 - side / 4 {
            walls.push(r * side + mid);
        }
    }
    for col in 0..mid {
        if col != mid / 3 {
            walls.push(left * side + col);
        }
    }
    for col in mid + 1..side {
        if col != mid + 1 + (side - mid) / 2 {
            walls.push(right * side + col);
        }
    }
    walls.sort();
    walls.dedup();
    c.width = side;
    c.height = side;
    c.start = (side - 1) * side;
    c.walls = walls;
    let (tr, br) = (side * side - 1, side - 1);
    for (conf, (x, y)) in
        c.configurations.iter_mut().zip([(Colour::Green, Colour::Blue), (Colour::Blue, Colour::Green)])
    {
        conf.panels = vec![Panel { cell: tr, colour: x }, Panel { cell: br, colour: y }];
    }
    c.validate().unwrap();
    assert_eq!(c.reachable().len() as u32, side * side - c.walls.len() as u32, "{side}: every free cell reachable");
    c
}

#[test]
fn the_optimum_of_four_rooms_and_of_a_16_by_16_four_room_world_agrees_with_a_second_solver() {
    let rules = presets::eq16();
    let four = presets::preset("four-rooms").unwrap().world;
    let want = two_panel_optimum(&four);
    // By hand: 110 → 120 is 14 moves (through hallway 93), 110 → 10 is 20,
    // 120 → 10 is 14 (through 52): m = min(14 + 7, 20 + 7) = 21.
    assert!((want - (8.0 - 42.0) / 42.0).abs() < 1e-12, "{want}");
    let got = optimum::optimal_reward_per_step(&four, &rules).unwrap();
    assert!((got - want).abs() < 1e-6, "four-rooms: {got} against {want}");
    for side in [12, 16] {
        let world = scaled_four_rooms(side);
        let (got, want) = (optimum::optimal_reward_per_step(&world, &rules).unwrap(), two_panel_optimum(&world));
        assert!((got - want).abs() < 1e-6, "{side} × {side}: {got} against {want}");
    }
}

#[test]
fn a_72_cell_world_keeps_148_rows_and_a_snapshot_that_drops_one_is_refused_by_name() {
    // 9 × 8, the paper's panels at cells 0 and 14, lights blue and green:
    // 2 lights × (70 white cells + 2 panel cells × 2 colours) = 148 rows.
    let mut c = presets::preset("eq16").unwrap();
    (c.world.width, c.world.height) = (9, 8);
    c.learner = LearnerConfig::recommended();
    let mut sim = Simulation::new(&c).unwrap();
    assert_eq!(sim.narrow().unwrap().model.rows.len(), 148);
    sim.run(3_000);
    let text = Snapshot::new(sim, None).to_json();
    // Edited as text: serde_json::Value would turn the masks above 2^64 into floats.
    let at = text.find("\"states\":[").expect("the row list") + "\"states\":[".len();
    let (x0, x1) = {
        let mut it = text[at..].split([',', ']']);
        (it.next().unwrap().to_string(), it.next().unwrap().to_string())
    };
    let refused = |from: &str, to: &str| {
        let edited = format!("{}{}", &text[..at], text[at..].replacen(from, to, 1));
        Snapshot::from_json(&edited).unwrap_err()
    };
    let e = refused(&format!("{x0},"), "");
    assert_eq!(
        (e.field.as_str(), e.message.as_str()),
        ("snapshot.simulation.learner.tables.states", "leaves out a state the world can produce")
    );
    let e = refused(&format!("{x0},{x1}"), &format!("{x1},{x0}"));
    assert_eq!(e.field, "snapshot.simulation.learner.tables.states");
    assert!(e.message.contains("increasing"), "{e}");
    let start = text.find("\"start\":{").expect("the start values");
    let end = start + text[start..].find('}').unwrap() + 1;
    let e = Snapshot::from_json(&format!("{}\"start\":null{}", &text[..start], &text[end..])).unwrap_err();
    assert_eq!(e.field, "snapshot.simulation.learner.tables.start");
    assert!(Snapshot::from_json(&text).is_ok(), "the snapshot as written loads");
}
