//! Invariants under any valid input (issue "hostile input"): over random valid
//! configurations — grids of 1 to 64 cells, any panels, lights, switching,
//! placement, rules with rewards up to ±1000, every learner parameter from its
//! whole range — a run terminates step by step, no table ever holds NaN or
//! infinity, a snapshot continues exactly as the uninterrupted run, and the
//! share link decodes to the configuration it encodes.

use nestedq::config::{
    AcrossCompletion, BottomUpIn, CONFIG_VERSION, Crystallise, Discount, ExternalReward, Gamma, InitialQ,
    LearnerConfig, LearnerKind, MAX_INITIAL_Q, Phase, PositionChoices, Share, Stratify,
};
use nestedq::rules::{Completion, MAX_REWARD, Rule, RuleSet};
use nestedq::sim::Learner;
use nestedq::snapshot::Snapshot;
use nestedq::world::{Colour, Configuration, Floor, Light, Panel, Placement, Switching, WorldConfig};
use nestedq::{Config, Simulation, link};
use proptest::prelude::*;

fn light() -> impl Strategy<Value = Light> {
    prop_oneof![Just(Light::None), Just(Light::Blue), Just(Light::Green)]
}

fn floor() -> impl Strategy<Value = Floor> {
    prop_oneof![Just(Floor::White), Just(Floor::Blue), Just(Floor::Green)]
}

fn world() -> impl Strategy<Value = WorldConfig> {
    (1u32..=8, 1u32..=8).prop_flat_map(|(width, height)| {
        let cells = width * height;
        let configuration = (
            "[A-Za-z0-9 <>&\"'é✓]{1,12}",
            proptest::collection::btree_map(
                0..cells,
                prop_oneof![Just(Colour::Blue), Just(Colour::Green)],
                0..=cells.min(6) as usize,
            ),
        )
            .prop_map(|(name, panels)| Configuration {
                name,
                panels: panels.into_iter().map(|(cell, colour)| Panel { cell, colour }).collect(),
            });
        (
            0..cells,
            proptest::collection::vec(configuration, 1..=4),
            proptest::collection::vec(light(), 1..=5),
            prop_oneof![Just(Switching::Random), Just(Switching::Alternate), Just(Switching::Fixed)],
            prop_oneof![Just(Placement::Start), Just(Placement::Stay), Just(Placement::Random)],
            any::<u32>(),
            proptest::collection::vec(0..cells, 0..=cells.min(12) as usize),
        )
            .prop_map(
                move |(start, mut configurations, lights, switching, after_completion, initial, walls)| {
                    // Names must be unique: keep the generated text, add the index.
                    for (i, c) in configurations.iter_mut().enumerate() {
                        c.name.push_str(&i.to_string());
                    }
                    // Walls: never on the start or a panel, each once; none at
                    // all if they would cut a panel off from the start.
                    let mut walls: Vec<u32> = walls
                        .into_iter()
                        .filter(|&c| c != start && !configurations.iter().any(|k| k.panels.iter().any(|p| p.cell == c)))
                        .collect();
                    walls.sort_unstable();
                    walls.dedup();
                    let mut world = WorldConfig {
                        width,
                        height,
                        start,
                        initial_configuration: initial % configurations.len() as u32,
                        configurations,
                        lights,
                        switching,
                        after_completion,
                        walls,
                    };
                    if world.validate().is_err() {
                        world.walls.clear();
                    }
                    world
                },
            )
    })
}

fn rules(cells: u32) -> impl Strategy<Value = RuleSet> {
    let rule = (
        proptest::option::of(light()),
        proptest::option::of(floor()),
        proptest::option::of(0..cells),
        -MAX_REWARD..=MAX_REWARD,
        any::<bool>(),
    )
        .prop_map(|(light, floor, position, reward, completes)| Rule { light, floor, position, reward, completes });
    (
        proptest::collection::vec(rule, 0..6),
        -MAX_REWARD..=MAX_REWARD,
        prop_oneof![Just(Completion::FloorMatchesLight), Just(Completion::MarkedRules)],
    )
        .prop_map(|(rules, default_reward, completion)| RuleSet { rules, default_reward, completion })
}

fn initial_q() -> impl Strategy<Value = InitialQ> {
    prop_oneof![
        Just(InitialQ::Zero),
        Just(InitialQ::Diameter),
        (-MAX_INITIAL_Q..=MAX_INITIAL_Q).prop_map(InitialQ::Value)
    ]
}

fn learner() -> impl Strategy<Value = LearnerConfig> {
    (
        (
            prop_oneof![Just(LearnerKind::Nested), Just(LearnerKind::Flat)],
            0.0..=1.0,
            0.0..=1.0,
            prop_oneof![Just(Gamma::Diameter), (0.0..=1.0).prop_map(Gamma::Value)],
            prop_oneof![Just(PositionChoices::All), Just(PositionChoices::Moves)],
        ),
        (0.0..=MAX_REWARD, 0.0..=MAX_REWARD, 0.0..=100.0, 0.0..=10.0),
        (1u32..=200, 0u32..=16, any::<bool>()),
        (
            prop_oneof![Just(BottomUpIn::Skills), Just(BottomUpIn::All)],
            prop_oneof![Just(Discount::Smdp), Just(Discount::PerDecision)],
            prop_oneof![Just(ExternalReward::Once), Just(ExternalReward::EveryLevel)],
        ),
        (
            initial_q(),
            proptest::option::of(
                (2u32..=300, 0.0..=100.0, 0.0..=100.0, 0.0..=1.0)
                    .prop_map(|(window, improve, reopen, fade)| Crystallise { window, improve, reopen, fade }),
            ),
            prop_oneof![
                Just(Share::Off),
                Just(Share::Primitives),
                Just(Share::Returns),
                Just(Share::Spatial),
                Just(Share::All)
            ],
            proptest::option::of((1u32..=100, 0.0..=1.0, 0.0..=1.0).prop_map(|(window, reach, k)| Stratify {
                window,
                reach,
                keep: reach * k,
            })),
            prop_oneof![
                Just(AcrossCompletion::Always),
                Just(AcrossCompletion::Never),
                Just(AcrossCompletion::Terminal)
            ],
            prop_oneof![Just(1.0), 0.0..=1.0],
            proptest::option::of(initial_q()),
            prop_oneof![Just(1.0), 0.0..=1.0],
        ),
    )
        .prop_map(
            |(
                (kind, eta_q, eta_b, gamma, position_choices),
                (cost, r_feat, kappa, w),
                (max_skill_steps, max_depth, mask_stack),
                (bin, disc, ext),
                (
                    initial_q,
                    crystallise,
                    share,
                    stratify,
                    share_across_completion,
                    eta_q_crystallised,
                    initial_q_position_moves,
                    bottom_up_weight_crystallised,
                ),
            )| {
                LearnerConfig {
                    kind,
                    eta_q,
                    eta_b,
                    gamma,
                    cost,
                    r_feat,
                    kappa,
                    max_skill_steps,
                    max_depth,
                    bottom_up_weight: w,
                    bottom_up_in: bin,
                    discount: disc,
                    external_reward: ext,
                    mask_stack,
                    initial_q,
                    crystallise,
                    share,
                    stratify,
                    share_across_completion,
                    eta_q_crystallised,
                    initial_q_position_moves,
                    bottom_up_weight_crystallised,
                    position_choices,
                }
            },
        )
}

fn config() -> impl Strategy<Value = Config> {
    world().prop_flat_map(|world| {
        let cells = world.width * world.height;
        let phase =
            ("[a-z<>]{0,8}", 0u64..3_000, rules(cells)).prop_map(|(name, steps, rules)| Phase { name, steps, rules });
        let walls = world.walls.clone();
        // A rule on a wall could never fire and is refused: drop its position.
        let phase = phase.prop_map(move |mut p| {
            for r in &mut p.rules.rules {
                r.position = r.position.filter(|c| !walls.contains(c));
            }
            p
        });
        (Just(world), learner(), proptest::collection::vec(phase, 1..=3), 0u64..=nestedq::config::MAX_SEED).prop_map(
            |(world, learner, phases, seed)| Config {
                version: CONFIG_VERSION,
                preset: None,
                seed,
                world,
                learner,
                phases,
            },
        )
    })
}

/// Every number a table holds.
fn table_values(sim: &Simulation) -> Vec<f64> {
    match sim.learner() {
        Learner::Nested(n) => n.tables.q.iter().chain(&n.tables.b).copied().collect(),
        Learner::Narrow(n) => n.tables.q.iter().map(|&q| f64::from(q)).chain(n.tables.b.iter().copied()).collect(),
        Learner::Flat(f) => f.q.clone(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn runs_terminate_and_tables_stay_finite(config in config()) {
        prop_assert!(config.validate().is_ok(), "{:?}", config.validate());
        let mut sim = Simulation::new(&config).unwrap();
        // Each call is one primitive step, whatever the caps: 20,000 calls
        // returning is termination.
        sim.run(20_000);
        prop_assert_eq!(sim.steps(), 20_000);
        let bad = table_values(&sim).into_iter().find(|v| !v.is_finite());
        prop_assert!(bad.is_none(), "non-finite table entry {:?}", bad);
        prop_assert!(sim.stats().reward_sum.is_finite());
        prop_assert!(sim.greedy_reward_per_step(500).is_finite());
    }

    #[test]
    fn snapshots_continue_exactly(config in config(), first in 0u64..3_000, then in 1u64..3_000) {
        let mut a = Simulation::new(&config).unwrap();
        a.run(first);
        let text = Snapshot::new(a.clone(), None).to_json();
        let mut b = Snapshot::from_json(&text).map_err(|e| TestCaseError::fail(e.to_string()))?.simulation;
        a.run(then);
        b.run(then);
        prop_assert_eq!(a.checksum(), b.checksum());
    }

    #[test]
    fn links_decode_to_what_they_encode(config in config()) {
        let back = link::decode(&link::encode(&config)).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(back, config);
    }

    #[test]
    fn any_text_as_a_link_is_refused_or_valid_never_a_panic(text in ".{0,200}") {
        if let Ok(c) = link::decode(&text) {
            prop_assert!(c.validate().is_ok());
        }
    }
}

/// The extremes of every range at once, for ten million steps: the largest
/// rates, γ just below 1, the largest costs, rewards and weights, the deepest
/// stack with self-invocation allowed, the longest skills. Values may grow,
/// but only linearly in the steps, so they stay finite.
#[test]
fn the_most_extreme_configuration_stays_finite_over_ten_million_steps() {
    let mut config = nestedq::presets::preset("eq16").unwrap();
    config.learner = LearnerConfig {
        kind: LearnerKind::Nested,
        eta_q: 1.0,
        eta_b: 1.0,
        gamma: Gamma::Value(1.0 - f64::EPSILON),
        cost: MAX_REWARD,
        r_feat: MAX_REWARD,
        kappa: 100.0,
        max_skill_steps: nestedq::config::MAX_SKILL_STEPS,
        max_depth: nestedq::config::MAX_DEPTH,
        bottom_up_weight: 10.0,
        bottom_up_in: BottomUpIn::All,
        discount: Discount::PerDecision,
        external_reward: ExternalReward::EveryLevel,
        mask_stack: false,
        initial_q: InitialQ::Value(-nestedq::config::MAX_INITIAL_Q),
        crystallise: Some(Crystallise { window: 2, improve: 100.0, reopen: 0.0, fade: 0.0 }),
        share: Share::All,
        stratify: Some(Stratify { window: 1, reach: 1.0, keep: 0.0 }),
        share_across_completion: AcrossCompletion::Terminal,
        eta_q_crystallised: 0.0,
        initial_q_position_moves: Some(InitialQ::Value(nestedq::config::MAX_INITIAL_Q)),
        bottom_up_weight_crystallised: 0.0,
        position_choices: PositionChoices::All,
    };
    config.phases[0].rules.default_reward = MAX_REWARD;
    config.phases[0].rules.rules.iter_mut().for_each(|r| r.reward = -MAX_REWARD);
    let mut sim = Simulation::new(&config).unwrap();
    sim.run(10_000_000);
    let values = table_values(&sim);
    let bad = values.iter().find(|v| !v.is_finite());
    assert!(bad.is_none(), "non-finite table entry {bad:?}");
    let largest = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    println!("largest |table value| after 10^7 steps: {largest:e}");
    assert!(largest < 1e300, "largest |value| {largest:e}");
    assert!(sim.stats().reward_sum.is_finite());
}
