//! The `--beyond` measurement (src/experiments/beyond.rs): the shortest path
//! a loop is judged against, the loop check itself, a trial's stopping rule
//! and timing, and the quartiles the report prints.

use std::cell::Cell;

use nestedq::Simulation;
use nestedq::config::Setting;
use nestedq::experiments::beyond::{self, Clock, Schedule, SeedOutcome, Target, World};
use nestedq::optimum;

/// A clock that advances one second each time it is read: a training chunk
/// (read before and after) then lasts exactly one second.
struct Ticks(Cell<f64>);

impl Clock for Ticks {
    fn seconds(&self) -> f64 {
        self.0.set(self.0.get() + 1.0);
        self.0.get()
    }
}

fn sim(world: World, setting: Setting, seed: u64) -> (Simulation, nestedq::rules::RuleSet) {
    let c = world.config(setting, seed);
    let rules = c.phases.last().unwrap().rules.clone();
    (Simulation::new(&c).unwrap(), rules)
}

/// The panel cell whose colour is the light's in (configuration, light).
fn panel_for(s: &Simulation, configuration: usize, light: usize) -> u32 {
    let w = s.world().config();
    let colour = format!("{:?}", w.lights[light]).to_lowercase();
    w.configurations[configuration]
        .panels
        .iter()
        .find(|p| format!("{:?}", p.colour).to_lowercase() == colour)
        .expect("a panel of each light's colour")
        .cell
}

#[test]
fn shortest_completion_in_the_paper_world_is_the_walk_from_the_start_to_the_panel_of_the_lights_colour() {
    // 5×3, start 10 (top-left); panels at 0 (two steps down) and 14 (four right).
    let (s, rules) = sim(World::Paper, Setting::PAPER_LITERAL, 1);
    for c in 0..2 {
        for l in 0..2 {
            let want = match panel_for(&s, c, l) {
                0 => 2,
                14 => 4,
                p => panic!("unexpected panel {p}"),
            };
            assert_eq!(beyond::shortest_completion(&s, &rules, c, l), Some(want), "configuration {c}, light {l}");
        }
    }
}

#[test]
fn shortest_completion_in_rooms_goes_round_the_wall_through_the_doorway() {
    // 8×8, start 56 (top-left), wall down column 4 with the doorway at 28
    // (column 4, row 3): to 7 (bottom-right) 8 + 6 = 14 steps, to 63
    // (top-right) 8 + 7 = 15; without the wall they would be 14 and 7.
    let (s, rules) = sim(World::Rooms, Setting::RECOMMENDED, 1);
    for c in 0..2 {
        for l in 0..2 {
            let want = match panel_for(&s, c, l) {
                7 => 14,
                63 => 15,
                p => panic!("unexpected panel {p}"),
            };
            assert_eq!(beyond::shortest_completion(&s, &rules, c, l), Some(want), "configuration {c}, light {l}");
        }
    }
}

#[test]
fn a_greedy_policy_that_always_stays_loops_from_the_first_configuration_and_light() {
    // The top level chooses by B alone (Eq. 8); make Stay (Q4) its best choice
    // everywhere, so the animat never leaves the start cell.
    let (s, rules) = sim(World::Paper, Setting::PAPER_LITERAL, 1);
    let mut doc = serde_json::to_value(&s).unwrap();
    let nc = s.wide().unwrap().model.choices;
    let b = doc.pointer_mut("/learner/Nested/tables/b").expect("the snapshot holds B").as_array_mut().unwrap();
    for (i, v) in b.iter_mut().enumerate() {
        *v = serde_json::json!(if i % nc == 4 { 1.0 } else { 0.0 });
    }
    let stays: Simulation = serde_json::from_value(doc).unwrap();
    assert_eq!(beyond::loops_in(&stays, &rules), Some((0, 0)));
}

#[test]
fn trials_stop_after_two_consecutive_passes_and_time_only_training() {
    let schedule = Schedule { budget: 400_000, every: 20_000, eval: 2_000 };
    let paper = Target::new(World::Paper).unwrap();
    let mut reached = 0;
    for seed in 1..=4 {
        let o = beyond::run_seed(&paper, Setting::RECOMMENDED, seed, schedule, &Ticks(Cell::new(0.0))).unwrap();
        // One tick-second per training chunk, none for the evaluations.
        assert_eq!(o.seconds_trained, (o.steps_trained / schedule.every) as f64, "seed {seed}");
        match o.reached_at {
            Some(at) => {
                reached += 1;
                assert_eq!(at % schedule.every, 0, "judged only at evaluations");
                assert_eq!(o.steps_trained, at + schedule.every, "stopped at the second pass");
                assert_eq!(o.seconds_to_threshold, (at / schedule.every) as f64);
                assert!(optimum::near_optimal(o.final_greedy, o.optimum), "seed {seed}: {}", o.final_greedy);
            }
            None => {
                assert_eq!(o.steps_trained, schedule.budget);
                assert_eq!(o.steps_to_threshold(), schedule.budget, "never reached counts as the budget");
            }
        }
    }
    // The paper's world under the recommended setting passes well within
    // 400 k steps on most seeds (medians near 100 k in the report).
    assert!(reached >= 3, "{reached} of 4 seeds reached the threshold");
}

#[test]
fn a_trial_is_a_pure_function_of_its_seed() {
    let schedule = Schedule { budget: 100_000, every: 25_000, eval: 1_000 };
    let grid = Target::new(World::Grid6x4).unwrap();
    let run = || beyond::run_seed(&grid, Setting::RECOMMENDED, 3, schedule, &Ticks(Cell::new(0.0))).unwrap();
    assert_eq!(run(), run());
}

#[test]
fn quartiles_interpolate_between_order_statistics() {
    assert_eq!(beyond::quartiles(&[5.0, 1.0, 3.0, 2.0, 4.0]), [2.0, 3.0, 4.0]);
    assert_eq!(beyond::quartiles(&[4.0, 1.0, 3.0, 2.0]), [1.75, 2.5, 3.25]);
    assert!(beyond::quartiles(&[]).iter().all(|q| q.is_nan()));
}

#[test]
fn rows_count_seeds_that_never_reach_as_the_budget_and_speedup_divides_the_medians() {
    let schedule = Schedule { budget: 1_000, every: 100, eval: 10 };
    let o = |setting, seed, reached_at: Option<u64>, secs, loops| SeedOutcome {
        world: World::Grid8x8,
        setting,
        seed,
        reached_at,
        seconds_to_threshold: secs,
        steps_trained: reached_at.map_or(1_000, |r| r + 100),
        seconds_trained: secs,
        optimum: -0.7,
        final_greedy: -0.7,
        loops_in: loops,
        budget: schedule.budget,
    };
    let outcomes = [
        o(Setting::PAPER_LITERAL, 1, None, 40.0, Some((0, 1))),
        o(Setting::PAPER_LITERAL, 2, Some(600), 20.0, None),
        o(Setting::PAPER_LITERAL, 3, None, 40.0, Some((1, 0))),
        o(Setting::RECOMMENDED, 1, Some(100), 2.0, None),
        o(Setting::RECOMMENDED, 2, Some(100), 1.0, None),
        o(Setting::RECOMMENDED, 3, Some(200), 4.0, None),
    ];
    let rows = beyond::rows(&outcomes);
    assert_eq!(rows.len(), 2);
    let (p, r) = (&rows[0], &rows[1]);
    assert_eq!((p.setting, p.seeds, p.reached, p.loops), (Setting::PAPER_LITERAL, 3, 1, 2));
    assert_eq!(p.steps, [800.0, 1_000.0, 1_000.0]);
    assert_eq!(r.steps, [100.0, 100.0, 150.0]);
    assert_eq!(beyond::speedup(&rows, World::Grid8x8), Some((10.0, 20.0)));
    assert_eq!(beyond::speedup(&rows, World::Rooms), None);
}

#[test]
fn the_full_schedule_is_the_issues_and_scaling_keeps_every_count_positive() {
    assert_eq!(Schedule::FULL, Schedule { budget: 30_000_000, every: 50_000, eval: 10_000 });
    assert_eq!(Schedule::scaled(0.02), Schedule { budget: 600_000, every: 1_000, eval: 200 });
    assert_eq!(Schedule::scaled(1e-9), Schedule { budget: 1, every: 1, eval: 1 });
}

#[test]
fn near_optimal_is_within_0_05_of_the_optimum_or_80_percent_of_the_way_from_minus_1_where_stricter() {
    // eq16's optimum −0.2: 0.05 is stricter (−0.25 against −0.36).
    assert_eq!(optimum::near_optimal_threshold(-0.2), -0.25);
    assert!(optimum::near_optimal(-0.25, -0.2) && !optimum::near_optimal(-0.2501, -0.2));
    // four-rooms' optimum −0.81: 80 % of the way, −1 + 0.8 · 0.19 = −0.848, is stricter than −0.86.
    assert!((optimum::near_optimal_threshold(-0.81) - -0.848).abs() < 1e-12);
    assert!(!optimum::near_optimal(-0.85, -0.81) && optimum::near_optimal(-0.847, -0.81));
    // The two tests agree where 0.05 is a fifth of the way: optimum −0.75.
    assert!((optimum::near_optimal_threshold(-0.75) - -0.8).abs() < 1e-12);
    // A positive optimum: 0.05 below it.
    assert_eq!(optimum::near_optimal_threshold(1.0), 0.95);
}

#[test]
fn the_paper_literal_learner_trains_a_sixth_of_the_budget_in_the_worlds_above_64_cells_only() {
    let schedule = Schedule::FULL;
    for w in World::ALL {
        let cells = w.config(Setting::RECOMMENDED, 1).world.cells();
        assert_eq!(w.large(), cells > 64, "{}", w.name());
        assert_eq!(w.budget(Setting::RECOMMENDED, schedule), 30_000_000);
        let want = if cells > 64 { 5_000_000 } else { 30_000_000 };
        assert_eq!(w.budget(Setting::PAPER_LITERAL, schedule), want, "{}", w.name());
    }
}
