//! The world and the reward rules (docs/DESIGN.md §1–§2), through the public API only.

use nestedq::presets::{self, PRESETS};
use nestedq::rules::{Completion, Rule, RuleSet};
use nestedq::world::{
    Action, Colour, Configuration, Floor, Light, Panel, Placement, Sensors, Switching, Transition, World, WorldConfig,
};

// ---------------------------------------------------------------- helpers

/// A rule set that never completes the task (no rule is marked), so moves can
/// be tested without completion events moving the animat.
fn never_completes() -> RuleSet {
    RuleSet { rules: vec![], default_reward: -1.0, completion: Completion::MarkedRules }
}

fn rule(light: Option<Light>, floor: Option<Floor>, position: Option<u32>, reward: f64) -> Rule {
    Rule { light, floor, position, reward, completes: false }
}

fn panel(cell: u32, colour: Colour) -> Panel {
    Panel { cell, colour }
}

fn paper_world(seed: u64) -> World {
    World::new(&WorldConfig::default(), seed).expect("the default world is valid")
}

fn sensed(world: &World, id: u32) -> Sensors {
    world.layout().sensors(id)
}

/// Small deterministic generator for random walks (keeps the tests free of
/// any RNG API).
struct XorShift(u64);
impl XorShift {
    fn next(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        self.0 = x;
        x
    }
    fn action(&mut self) -> Action {
        Action::from_index((self.next() % 5) as usize)
    }
}

/// Puts the animat on a cell whose floor has the light's colour in the current
/// configuration and light, and steps `Stay` there: one completion. Returns the
/// transition.
fn complete_once(world: &mut World, rules: &RuleSet) -> Transition {
    let wanted = match world.light() {
        Light::Blue => Floor::Blue,
        Light::Green => Floor::Green,
        Light::None => panic!("no light: the task cannot be completed"),
    };
    let (configuration, light_index) = (world.configuration(), world.light_index());
    let cell = (0..world.layout().cells as u32)
        .find(|&c| world.floor_at(configuration, c) == wanted)
        .expect("the configuration has a panel of the light's colour");
    world.place(cell, configuration, light_index).unwrap();
    let tr = world.step(Action::Stay, rules);
    assert!(tr.completed, "standing on a {wanted:?} panel under a {:?} light completes", world.light());
    tr
}

// ---------------------------------------------------------------- moves

#[test]
fn up_adds_a_row_down_removes_one_left_and_right_change_the_column_stay_stays() {
    let rules = never_completes();
    // Cell 7 = row 1, column 2 of the 5×3 grid: every move is possible.
    for (action, expected) in
        [(Action::Up, 12), (Action::Down, 2), (Action::Left, 6), (Action::Right, 8), (Action::Stay, 7)]
    {
        let mut world = paper_world(0);
        world.place(7, 0, 0).unwrap();
        let tr = world.step(action, &rules);
        assert_eq!(world.position(), expected, "{action:?} from 7");
        assert_eq!(sensed(&world, tr.arrival).position, expected, "{action:?} from 7: arrival");
        assert_eq!(sensed(&world, tr.next).position, expected, "{action:?} from 7: next");
    }
}

#[test]
fn every_move_from_every_cell_reaches_its_neighbour_or_stays_at_an_edge() {
    let rules = never_completes();
    let (w, h) = (5u32, 3u32);
    for cell in 0..w * h {
        let (col, row) = (cell % w, cell / w);
        for action in Action::ALL {
            let (c, r) = match action {
                Action::Up => (col, (row + 1).min(h - 1)),
                Action::Down => (col, row.saturating_sub(1)),
                Action::Left => (col.saturating_sub(1), row),
                Action::Right => ((col + 1).min(w - 1), row),
                Action::Stay => (col, row),
            };
            let mut world = paper_world(0);
            world.place(cell, 0, 0).unwrap();
            let tr = world.step(action, &rules);
            assert_eq!(world.position(), r * w + c, "{action:?} from {cell}");
            assert_eq!(sensed(&world, tr.arrival).position, r * w + c, "{action:?} from {cell}: arrival");
        }
    }
}

#[test]
fn moves_use_the_grid_width_in_a_non_square_world() {
    // 4 columns × 6 rows; cell 9 = row 2, column 1.
    let config = WorldConfig {
        width: 4,
        height: 6,
        start: 0,
        configurations: vec![Configuration { name: "Empty".into(), panels: vec![] }],
        ..WorldConfig::default()
    };
    let rules = never_completes();
    for (action, expected) in
        [(Action::Up, 13), (Action::Down, 5), (Action::Left, 8), (Action::Right, 10), (Action::Stay, 9)]
    {
        let mut world = World::new(&config, 0).unwrap();
        world.place(9, 0, 0).unwrap();
        world.step(action, &rules);
        assert_eq!(world.position(), expected, "{action:?} from 9 in a 4×6 grid");
    }
}

#[test]
fn cells_are_numbered_row_major_from_the_bottom_left() {
    let rules = never_completes();
    let mut world = paper_world(0);
    assert_eq!(world.position(), 10, "the paper's start is cell 10, upper-left");
    let mut path = vec![];
    for a in [Action::Down, Action::Down] {
        world.step(a, &rules);
        path.push(world.position());
    }
    assert_eq!(path, [5, 0], "10 →down,down→ 0");
    path.clear();
    for a in [Action::Right, Action::Right, Action::Right, Action::Right, Action::Up, Action::Up] {
        world.step(a, &rules);
        path.push(world.position());
    }
    assert_eq!(path, [1, 2, 3, 4, 9, 14], "0 →right×4,up×2→ 14, through 9 between 4 and 14");
}

#[test]
fn move_off_the_edge_leaves_the_animat_in_place() {
    let rules = presets::eq16();
    let (w, h) = (5u32, 3u32);
    let mut bumps = 0;
    for cell in 0..w * h {
        let (col, row) = (cell % w, cell / w);
        for action in [Action::Up, Action::Down, Action::Left, Action::Right] {
            let off = match action {
                Action::Up => row == h - 1,
                Action::Down => row == 0,
                Action::Left => col == 0,
                Action::Right => col == w - 1,
                Action::Stay => unreachable!(),
            };
            if !off {
                continue;
            }
            bumps += 1;
            // Under a light that no panel cell matches in World1 at that cell's
            // floor, nothing completes: light none is never matched.
            let config = WorldConfig { lights: vec![Light::None], ..WorldConfig::default() };
            let mut world = World::new(&config, 0).unwrap();
            world.place(cell, 0, 0).unwrap();
            let tr = world.step(action, &rules);
            assert_eq!(world.position(), cell, "{action:?} off the edge from {cell}");
            assert_eq!(sensed(&world, tr.arrival).position, cell, "{action:?} from {cell}: arrival");
            assert!(!tr.completed);
            assert_eq!(tr.reward, -1.0, "a bump is an ordinary step: the default reward");
        }
    }
    // 5 top + 5 bottom + 3 left + 3 right edge moves.
    assert_eq!(bumps, 16);
}

#[test]
fn place_refuses_out_of_range_position_configuration_and_light() {
    let mut world = paper_world(0);
    let e = world.place(15, 0, 0).unwrap_err();
    assert_eq!(e.field, "position");
    let e = world.place(3, 2, 0).unwrap_err();
    assert_eq!(e.field, "configuration");
    let e = world.place(3, 0, 2).unwrap_err();
    assert_eq!(e.field, "light_index");
    // Nothing moved.
    assert_eq!((world.position(), world.configuration(), world.light_index()), (10, 0, 0));
    world.place(3, 1, 1).unwrap();
    assert_eq!((world.position(), world.configuration(), world.light_index()), (3, 1, 1));
    assert_eq!(world.light(), Light::Green);
}

// ---------------------------------------------------------------- step ordering

#[test]
fn reward_and_arrival_are_judged_before_completion_events_and_next_is_after_them() {
    let config = WorldConfig { switching: Switching::Fixed, ..WorldConfig::default() };
    let mut world = World::new(&config, 7).unwrap();
    // World1: blue panel at 14. Blue light. One step right from 13.
    world.place(13, 0, 0).unwrap();
    let tr = world.step(Action::Right, &presets::eq16());
    assert_eq!(sensed(&world, tr.arrival), Sensors { light: Light::Blue, floor: Floor::Blue, position: 14 });
    assert_eq!(tr.reward, 2.0, "Eq. 16 pays +2 for blue on blue, judged on arrival");
    assert!(tr.completed);
    // After the events: light advanced to green, animat back at the start (10, white).
    assert_eq!(sensed(&world, tr.next), Sensors { light: Light::Green, floor: Floor::White, position: 10 });
    assert_eq!(tr.next, world.state());
    assert_eq!(world.position(), 10);
    assert_eq!(world.light(), Light::Green);

    // And the green task: green panel at 0 in World1, +4 on arrival, then back to blue at 10.
    world.place(5, 0, 1).unwrap();
    let tr = world.step(Action::Down, &presets::eq16());
    assert_eq!(sensed(&world, tr.arrival), Sensors { light: Light::Green, floor: Floor::Green, position: 0 });
    assert_eq!(tr.reward, 4.0);
    assert!(tr.completed);
    assert_eq!(sensed(&world, tr.next), Sensors { light: Light::Blue, floor: Floor::White, position: 10 });
}

#[test]
fn a_step_that_does_not_complete_has_next_equal_to_arrival() {
    let mut world = paper_world(3);
    let rules = presets::eq16();
    let mut rng = XorShift(0x1234_5678);
    let mut ordinary = 0;
    for _ in 0..2000 {
        let before = (world.light_index(), world.configuration());
        let tr = world.step(rng.action(), &rules);
        if !tr.completed {
            ordinary += 1;
            assert_eq!(tr.next, tr.arrival);
            assert_eq!(tr.next, world.state());
            assert_eq!((world.light_index(), world.configuration()), before);
        }
    }
    assert!(ordinary > 1000);
}

#[test]
fn completed_exactly_when_floor_colour_equals_light_colour() {
    // Every light (none too) over every floor colour, with rules that pay the
    // same everywhere: completion does not depend on the rewards.
    let config = WorldConfig {
        configurations: vec![Configuration {
            name: "Both".into(),
            panels: vec![panel(0, Colour::Blue), panel(1, Colour::Green)],
        }],
        lights: vec![Light::None, Light::Blue, Light::Green],
        switching: Switching::Fixed,
        after_completion: Placement::Stay,
        ..WorldConfig::default()
    };
    let flat_rules = RuleSet { rules: vec![], default_reward: -1.0, completion: Completion::FloorMatchesLight };
    let mut seen = 0;
    for rules in [flat_rules, presets::eq16(), presets::eq17(), presets::eq18()] {
        for light_index in 0..3 {
            for cell in 0..15 {
                let mut world = World::new(&config, 0).unwrap();
                world.place(cell, 0, light_index).unwrap();
                let tr = world.step(Action::Stay, &rules);
                let s = sensed(&world, tr.arrival);
                let matches = matches!((s.light, s.floor), (Light::Blue, Floor::Blue) | (Light::Green, Floor::Green));
                assert_eq!(tr.completed, matches, "{s:?} under {rules:?}");
                seen += matches as usize;
            }
        }
    }
    assert_eq!(seen, 4 * 2, "blue/blue and green/green, once per rule set");
}

// ---------------------------------------------------------------- placement

#[test]
fn placement_start_puts_the_animat_back_on_the_configured_start_cell() {
    let rules = presets::eq16();
    // The paper's default: 10.
    let mut world = paper_world(1);
    for _ in 0..20 {
        let tr = complete_once(&mut world, &rules);
        assert_eq!(world.position(), 10);
        assert_eq!(sensed(&world, tr.next).position, 10);
    }
    // A different start cell is honoured, not a hard-wired 10.
    let config = WorldConfig { start: 7, ..WorldConfig::default() };
    let mut world = World::new(&config, 1).unwrap();
    assert_eq!(world.position(), 7);
    for _ in 0..20 {
        complete_once(&mut world, &rules);
        assert_eq!(world.position(), 7);
    }
}

#[test]
fn placement_stay_leaves_the_animat_on_the_cell_it_completed_on() {
    let config = WorldConfig { after_completion: Placement::Stay, ..WorldConfig::default() };
    let mut world = World::new(&config, 1).unwrap();
    let rules = presets::eq16();
    let mut cells = std::collections::BTreeSet::new();
    for _ in 0..40 {
        let tr = complete_once(&mut world, &rules);
        let arrived = sensed(&world, tr.arrival).position;
        assert_eq!(world.position(), arrived);
        assert_eq!(sensed(&world, tr.next).position, arrived);
        cells.insert(arrived);
    }
    assert_eq!(cells.into_iter().collect::<Vec<_>>(), [0, 14], "completions happen on the panels");
}

#[test]
fn placement_random_stays_inside_the_grid_and_visits_several_cells() {
    let config = WorldConfig { after_completion: Placement::Random, ..WorldConfig::default() };
    let mut world = World::new(&config, 5).unwrap();
    let rules = presets::eq16();
    let mut visits = [0u32; 15];
    for _ in 0..600 {
        let tr = complete_once(&mut world, &rules);
        let p = world.position();
        assert!(p < 15, "random placement {p} outside the 15-cell grid");
        assert_eq!(sensed(&world, tr.next).position, p);
        visits[p as usize] += 1;
    }
    let distinct = visits.iter().filter(|&&v| v > 0).count();
    assert!(distinct >= 12, "600 random placements hit only {distinct} of 15 cells: {visits:?}");
}

// ---------------------------------------------------------------- switching

fn three_configurations() -> Vec<Configuration> {
    (0..3)
        .map(|i| Configuration {
            name: format!("C{i}"),
            panels: vec![panel(i, Colour::Blue), panel(10 + i, Colour::Green)],
        })
        .collect()
}

#[test]
fn fixed_switching_never_changes_the_configuration() {
    for initial in 0..3 {
        let config = WorldConfig {
            configurations: three_configurations(),
            initial_configuration: initial,
            switching: Switching::Fixed,
            ..WorldConfig::default()
        };
        let mut world = World::new(&config, 9).unwrap();
        for _ in 0..200 {
            complete_once(&mut world, &presets::eq18());
            assert_eq!(world.configuration(), initial as usize);
        }
    }
}

#[test]
fn alternate_switching_cycles_through_the_configurations() {
    let config = WorldConfig {
        configurations: three_configurations(),
        initial_configuration: 1,
        switching: Switching::Alternate,
        ..WorldConfig::default()
    };
    let mut world = World::new(&config, 9).unwrap();
    let mut seen = vec![world.configuration()];
    for _ in 0..7 {
        complete_once(&mut world, &presets::eq18());
        seen.push(world.configuration());
    }
    assert_eq!(seen, [1, 2, 0, 1, 2, 0, 1, 2]);
}

#[test]
fn random_switching_draws_both_configurations_about_half_the_time_each() {
    let mut world = paper_world(11);
    let rules = presets::eq16();
    let n = 2000;
    let mut counts = [0u32; 2];
    let mut changes = 0;
    let mut previous = world.configuration();
    for _ in 0..n {
        complete_once(&mut world, &rules);
        let c = world.configuration();
        counts[c] += 1;
        changes += (c != previous) as u32;
        previous = c;
    }
    // Binomial(2000, 1/2): sd ≈ 22, so ±200 is a very generous band.
    assert!((800..=1200).contains(&counts[0]), "World1 drawn {} of {n}", counts[0]);
    assert!((800..=1200).contains(&counts[1]), "World2 drawn {} of {n}", counts[1]);
    // A fair coin redraws, so about half the completions change it (not alternation).
    assert!((800..=1200).contains(&changes), "{changes} of {n} completions changed the configuration");
}

#[test]
fn the_configuration_never_switches_without_a_completion() {
    let mut world = paper_world(2);
    let rules = never_completes();
    let mut rng = XorShift(99);
    for _ in 0..5000 {
        world.step(rng.action(), &rules);
        assert_eq!(world.configuration(), 0);
    }
}

// ---------------------------------------------------------------- lights

#[test]
fn the_light_sequence_advances_cyclically_on_completion_and_never_on_other_steps() {
    let config = WorldConfig {
        lights: vec![Light::Blue, Light::Green, Light::Green, Light::Blue, Light::Green],
        ..WorldConfig::default()
    };
    let mut world = World::new(&config, 4).unwrap();
    let rules = presets::eq16();
    let mut rng = XorShift(0xDEAD_BEEF);
    let mut expected_index = 0;
    let mut completions = 0;
    for _ in 0..20_000 {
        let tr = world.step(rng.action(), &rules);
        if tr.completed {
            completions += 1;
            expected_index = (expected_index + 1) % 5;
        }
        assert_eq!(world.light_index(), expected_index);
        assert_eq!(world.light(), config.lights[expected_index]);
        assert_eq!(sensed(&world, tr.next).light, config.lights[expected_index]);
    }
    assert!(completions > 10, "the random walk completed only {completions} times");
}

#[test]
fn the_paper_light_alternates_blue_green_on_each_completion() {
    let mut world = paper_world(8);
    let mut lights = vec![world.light()];
    for _ in 0..5 {
        complete_once(&mut world, &presets::eq16());
        lights.push(world.light());
    }
    use Light::{Blue, Green};
    assert_eq!(lights, [Blue, Green, Blue, Green, Blue, Green]);
}

// ---------------------------------------------------------------- reward rules

/// The reward of standing still on `cell` under light `light_index` of a world
/// with a blue panel on 0 and a green one on 1.
fn reward_at(rules: &RuleSet, cell: u32, light_index: usize) -> (f64, bool) {
    let config = WorldConfig {
        configurations: vec![Configuration {
            name: "Both".into(),
            panels: vec![panel(0, Colour::Blue), panel(1, Colour::Green)],
        }],
        lights: vec![Light::None, Light::Blue, Light::Green],
        ..WorldConfig::default()
    };
    let mut world = World::new(&config, 0).unwrap();
    world.place(cell, 0, light_index).unwrap();
    let tr = world.step(Action::Stay, rules);
    (tr.reward, tr.completed)
}

#[test]
fn the_first_matching_rule_wins() {
    let general = rule(Some(Light::Blue), None, None, 5.0);
    let specific = rule(Some(Light::Blue), Some(Floor::Blue), None, 7.0);
    let general_first = RuleSet { rules: vec![general.clone(), specific.clone()], ..never_completes() };
    let specific_first = RuleSet { rules: vec![specific, general], ..never_completes() };
    // Blue light on the blue panel (cell 0): both rules match.
    assert_eq!(reward_at(&general_first, 0, 1).0, 5.0);
    assert_eq!(reward_at(&specific_first, 0, 1).0, 7.0);
    // Blue light on white (cell 5): only the general rule matches, in either order.
    assert_eq!(reward_at(&general_first, 5, 1).0, 5.0);
    assert_eq!(reward_at(&specific_first, 5, 1).0, 5.0);
}

#[test]
fn the_default_reward_applies_when_no_rule_matches() {
    let rules = RuleSet {
        rules: vec![rule(Some(Light::Green), Some(Floor::Green), None, 3.0)],
        default_reward: -2.5,
        completion: Completion::FloorMatchesLight,
    };
    for light_index in 0..3 {
        for cell in 0..15 {
            let (reward, _) = reward_at(&rules, cell, light_index);
            let expected = if light_index == 2 && cell == 1 { 3.0 } else { -2.5 };
            assert_eq!(reward, expected, "cell {cell}, light {light_index}");
        }
    }
    // An empty list: the default everywhere.
    let empty = RuleSet { rules: vec![], default_reward: 0.75, completion: Completion::FloorMatchesLight };
    for cell in 0..15 {
        assert_eq!(reward_at(&empty, cell, 1).0, 0.75);
    }
}

#[test]
fn null_conditions_match_anything() {
    let anything = RuleSet { rules: vec![rule(None, None, None, 9.0)], default_reward: -1.0, ..never_completes() };
    let light_only = RuleSet { rules: vec![rule(Some(Light::Green), None, None, 6.0)], ..never_completes() };
    let floor_only = RuleSet { rules: vec![rule(None, Some(Floor::Blue), None, 8.0)], ..never_completes() };
    for light_index in 0..3 {
        for cell in 0..15 {
            assert_eq!(reward_at(&anything, cell, light_index).0, 9.0);
            let l = reward_at(&light_only, cell, light_index).0;
            assert_eq!(l, if light_index == 2 { 6.0 } else { -1.0 }, "light-only rule, cell {cell}");
            let f = reward_at(&floor_only, cell, light_index).0;
            assert_eq!(f, if cell == 0 { 8.0 } else { -1.0 }, "floor-only rule, cell {cell}");
        }
    }
}

#[test]
fn position_conditions_match_only_their_cell() {
    let rules = RuleSet {
        rules: vec![rule(None, None, Some(7), 3.0), rule(Some(Light::Blue), None, Some(12), 1.5)],
        ..never_completes()
    };
    for light_index in 0..3 {
        for cell in 0..15 {
            let expected = match (cell, light_index) {
                (7, _) => 3.0,
                (12, 1) => 1.5,
                _ => -1.0,
            };
            assert_eq!(reward_at(&rules, cell, light_index).0, expected, "cell {cell}, light {light_index}");
        }
    }
}

#[test]
fn reward_rules_are_judged_on_the_arrival_cell_not_the_departure_cell() {
    let rules = RuleSet { rules: vec![rule(None, None, Some(8), 3.0)], ..never_completes() };
    let mut world = paper_world(0);
    world.place(7, 0, 0).unwrap();
    assert_eq!(world.step(Action::Right, &rules).reward, 3.0, "7 → 8 arrives on 8");
    assert_eq!(world.step(Action::Left, &rules).reward, -1.0, "8 → 7 leaves 8");
}

#[test]
fn marked_rules_complete_only_through_rules_marked_completes() {
    let marked = Rule { completes: true, ..rule(None, None, Some(7), 1.0) };
    let unmarked = rule(Some(Light::Blue), Some(Floor::Blue), None, 4.0);
    let rules = RuleSet {
        rules: vec![unmarked.clone(), marked.clone()],
        default_reward: -1.0,
        completion: Completion::MarkedRules,
    };
    // Blue light on the blue panel matches an unmarked rule: no completion,
    // although the floor matches the light.
    assert_eq!(reward_at(&rules, 0, 1), (4.0, false));
    // The marked rule's cell completes, whatever the light.
    for light_index in 0..3 {
        assert_eq!(reward_at(&rules, 7, light_index), (1.0, true));
    }
    // No rule: no completion.
    assert_eq!(reward_at(&rules, 1, 2), (-1.0, false));
    // Only the first matching rule counts: an unmarked rule shadowing a marked one
    // prevents completion.
    let shadow = rule(None, None, Some(7), 0.5);
    let shadowed = RuleSet { rules: vec![shadow, marked], default_reward: -1.0, completion: Completion::MarkedRules };
    assert_eq!(reward_at(&shadowed, 7, 1), (0.5, false));
}

#[test]
fn routes_preset_completes_at_cell_4_under_blue_but_not_at_cell_14() {
    let config = presets::preset("routes").unwrap();
    let rules = &config.phases[0].rules;
    assert_eq!(*rules, presets::routes());
    let blue = config.world.lights.iter().position(|&l| l == Light::Blue).unwrap();
    let green = config.world.lights.iter().position(|&l| l == Light::Green).unwrap();

    let mut world = World::new(&config.world, 1).unwrap();
    world.place(3, 0, blue).unwrap();
    let tr = world.step(Action::Right, rules);
    assert_eq!(sensed(&world, tr.arrival).position, 4);
    assert_eq!((tr.reward, tr.completed), (4.0, true), "cell 4 under blue completes");
    // The completion events ran: the light advanced and the animat was placed
    // as the preset's world says.
    assert_eq!(world.light(), Light::Green);
    let placed = match config.world.after_completion {
        Placement::Start => config.world.start,
        Placement::Stay => 4,
        Placement::Random => world.position(),
    };
    assert_eq!(world.position(), placed);

    let mut world = World::new(&config.world, 1).unwrap();
    world.place(13, 0, blue).unwrap();
    let tr = world.step(Action::Right, rules);
    assert_eq!(sensed(&world, tr.arrival).position, 14);
    assert_eq!((tr.reward, tr.completed), (-1.0, false), "cell 14 under blue does not");
    assert_eq!((world.position(), world.light()), (14, Light::Blue));

    let mut world = World::new(&config.world, 1).unwrap();
    world.place(13, 0, green).unwrap();
    let tr = world.step(Action::Right, rules);
    assert_eq!((tr.reward, tr.completed), (4.0, true), "cell 14 under green completes");

    let mut world = World::new(&config.world, 1).unwrap();
    world.place(3, 0, green).unwrap();
    let tr = world.step(Action::Right, rules);
    assert_eq!((tr.reward, tr.completed), (-1.0, false), "cell 4 under green does not");
}

// ---------------------------------------------------------------- presets

fn expected_eq16(light: Light, floor: Floor) -> f64 {
    match (light, floor) {
        (Light::Blue, Floor::Blue) => 2.0,
        (Light::Green, Floor::Green) => 4.0,
        _ => -1.0,
    }
}
fn expected_eq17(light: Light, floor: Floor) -> f64 {
    match (light, floor) {
        (Light::Blue, Floor::Blue) => 4.0,
        _ => -1.0,
    }
}
fn expected_eq18(light: Light, floor: Floor) -> f64 {
    match (light, floor) {
        (Light::Blue, Floor::Blue) | (Light::Green, Floor::Green) => 4.0,
        _ => -1.0,
    }
}

/// Checks `rules` against `expected` for every light × floor on every cell,
/// both by judging sensed states directly and by stepping a world onto them.
fn check_table(name: &str, rules: &RuleSet, expected: fn(Light, Floor) -> f64) {
    for light in Light::ALL {
        for floor in Floor::ALL {
            for position in 0..15 {
                let (reward, completed) = rules.judge(Sensors { light, floor, position });
                assert_eq!(reward, expected(light, floor), "{name}: {light:?} light, {floor:?} floor, cell {position}");
                let matching = matches!((light, floor), (Light::Blue, Floor::Blue) | (Light::Green, Floor::Green));
                assert_eq!(completed, matching, "{name} completes when the floor matches the light");
            }
        }
    }
    // Through the world: cell 0 is blue, 1 green, 2 white; lights none, blue, green.
    for (light_index, light) in [Light::None, Light::Blue, Light::Green].into_iter().enumerate() {
        for (cell, floor) in [(0, Floor::Blue), (1, Floor::Green), (2, Floor::White)] {
            assert_eq!(
                reward_at(rules, cell, light_index).0,
                expected(light, floor),
                "{name} in a world: {light:?} on {floor:?}"
            );
        }
    }
}

#[test]
fn eq16_pays_2_for_blue_on_blue_4_for_green_on_green_and_minus_1_otherwise() {
    check_table("eq16", &presets::eq16(), expected_eq16);
}

#[test]
fn eq17_pays_4_for_blue_on_blue_and_minus_1_otherwise() {
    check_table("eq17", &presets::eq17(), expected_eq17);
}

#[test]
fn eq18_pays_4_for_either_matching_colour_and_minus_1_otherwise() {
    check_table("eq18", &presets::eq18(), expected_eq18);
}

#[test]
fn named_presets_use_the_equation_rules_on_the_paper_world() {
    for (name, rules, expected) in [
        ("eq16", presets::eq16(), expected_eq16 as fn(Light, Floor) -> f64),
        ("eq17", presets::eq17(), expected_eq17),
        ("eq18", presets::eq18(), expected_eq18),
    ] {
        let config = presets::preset(name).unwrap();
        assert_eq!(config.world, WorldConfig::default(), "{name} runs in the paper's world");
        assert_eq!(config.phases.len(), 1);
        assert_eq!(config.phases[0].rules, rules, "{name}");
        check_table(name, &config.phases[0].rules, expected);
    }
    let transfer = presets::preset("transfer").unwrap();
    let phases: Vec<_> = transfer.phases.iter().map(|p| p.rules.clone()).collect();
    assert_eq!(phases, [presets::eq17(), presets::eq18()], "transfer is eq17 then eq18");
    assert_eq!(PRESETS, ["eq16", "eq17", "eq18", "routes", "transfer", "rooms", "four-rooms"]);
    let e = presets::preset("eq19").unwrap_err();
    assert_eq!(e.field, "preset");
}

#[test]
fn the_paper_world_has_green_at_0_blue_at_14_in_world1_and_the_reverse_in_world2() {
    let world = paper_world(0);
    let names: Vec<_> = world.config().configurations.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["World1", "World2"]);
    for cell in 0..15 {
        let (w1, w2) = match cell {
            0 => (Floor::Green, Floor::Blue),
            14 => (Floor::Blue, Floor::Green),
            _ => (Floor::White, Floor::White),
        };
        assert_eq!(world.floor_at(0, cell), w1, "World1 cell {cell}");
        assert_eq!(world.floor_at(1, cell), w2, "World2 cell {cell}");
    }
    assert_eq!(world.config().lights, [Light::Blue, Light::Green]);
    assert_eq!(world.config().switching, Switching::Random);
    assert_eq!(world.config().after_completion, Placement::Start);
}
