//! Configuration (JSON, defaults, validation), the live setters of a
//! simulation, and determinism — through the public API only.

use nestedq::config::{CONFIG_VERSION, Crystallise, Gamma, InitialQ, LearnerConfig, LearnerKind, Setting};
use nestedq::presets::{self, PRESETS};
use nestedq::rules::{Completion, Rule, RuleSet};
use nestedq::summary;
use nestedq::world::{Colour, Light, Panel, Placement, Switching, WorldConfig};
use nestedq::{Config, ConfigError, Simulation};

// ---------------------------------------------------------------- helpers

fn eq16() -> Config {
    presets::preset("eq16").unwrap()
}

/// Asserts that `config` is refused, naming `field` exactly, with a message
/// containing `mentions` — by `validate`, by `Simulation::new`, and (when the
/// value survives JSON) by `Config::from_json` of its JSON.
fn assert_refused(config: &Config, field: &str, mentions: &str, via_json: bool) {
    let check = |e: ConfigError, how: &str| {
        assert_eq!(e.field, field, "{how}: wrong field in {e:?}");
        assert!(e.message.contains(mentions), "{how}: message {:?} does not mention {mentions:?}", e.message);
    };
    check(config.validate().expect_err("validate accepted a bad value"), "validate");
    check(Simulation::new(config).map(|_| ()).expect_err("Simulation::new accepted a bad value"), "Simulation::new");
    if via_json {
        check(Config::from_json(&config.to_json()).expect_err("from_json accepted a bad value"), "from_json");
    }
}

/// FNV-1a over a run's transitions.
fn checksum(config: &Config, steps: u64) -> u64 {
    let mut sim = Simulation::new(config).unwrap();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut mix = |v: u64| {
        for b in v.to_le_bytes() {
            h ^= b as u64;
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    };
    for _ in 0..steps {
        let tr = sim.step();
        mix(tr.arrival as u64);
        mix(tr.reward.to_bits());
        mix(tr.completed as u64);
        mix(tr.next as u64);
    }
    h
}

fn trajectory(config: &Config, steps: u64) -> Vec<(u32, u64, bool, u32)> {
    let mut sim = Simulation::new(config).unwrap();
    (0..steps)
        .map(|_| {
            let tr = sim.step();
            (tr.arrival, tr.reward.to_bits(), tr.completed, tr.next)
        })
        .collect()
}

// ---------------------------------------------------------------- JSON

#[test]
fn every_preset_round_trips_through_json_to_an_equal_config() {
    for name in PRESETS {
        let config = presets::preset(name).unwrap();
        let json = config.to_json();
        let back = Config::from_json(&json).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(back, config, "{name}");
        assert_eq!(back.to_json(), json, "{name}: the JSON is stable");
    }
}

#[test]
fn a_config_with_every_option_changed_round_trips_through_json() {
    let mut config = presets::preset("routes").unwrap();
    config.seed = nestedq::config::MAX_SEED;
    config.preset = None;
    config.world = WorldConfig {
        width: 4,
        height: 6,
        start: 5,
        initial_configuration: 1,
        lights: vec![Light::Green, Light::None, Light::Blue],
        switching: Switching::Alternate,
        after_completion: Placement::Random,
        ..WorldConfig::default()
    };
    config.world.configurations[1].panels.push(Panel { cell: 23, colour: Colour::Blue });
    config.learner = LearnerConfig {
        kind: LearnerKind::Flat,
        eta_q: 0.37,
        eta_b: 0.003,
        gamma: Gamma::Value(0.95),
        cost: 0.5,
        r_feat: 2.25,
        kappa: 0.3,
        max_skill_steps: 17,
        max_depth: 3,
        bottom_up_weight: 0.0,
        bottom_up_in: nestedq::config::BottomUpIn::All,
        discount: nestedq::config::Discount::PerDecision,
        external_reward: nestedq::config::ExternalReward::EveryLevel,
        mask_stack: false,
        initial_q: InitialQ::Value(-7.5),
        crystallise: Some(Crystallise { window: 50, improve: 0.5, reopen: 3.0, fade: 0.25 }),
        share: nestedq::config::Share::Returns,
        stratify: Some(nestedq::config::Stratify { window: 7, reach: 0.75, keep: 0.25 }),
        share_across_completion: nestedq::config::AcrossCompletion::Terminal,
        eta_q_crystallised: 0.35,
        initial_q_position_moves: Some(InitialQ::Diameter),
        bottom_up_weight_crystallised: 0.25,
        position_choices: nestedq::config::PositionChoices::Moves,
    };
    config.world.walls = vec![2, 19];
    config.phases[0].rules.rules.push(Rule {
        light: None,
        floor: Some(nestedq::world::Floor::White),
        position: Some(23),
        reward: -0.125,
        completes: true,
    });
    config.phases[0].rules.default_reward = -3.0;
    config.validate().unwrap();
    let back = Config::from_json(&config.to_json()).unwrap();
    assert_eq!(back, config);
}

#[test]
fn missing_optional_fields_take_their_defaults() {
    let json = r#"{"version": 1, "phases": [{"name": "p", "steps": 10, "rules": {"rules": []}}]}"#;
    let config = Config::from_json(json).unwrap();
    assert_eq!(config.world, WorldConfig::default());
    assert_eq!(config.learner, LearnerConfig::default());
    assert_eq!(config.seed, 0);
    assert_eq!(config.preset, None);
    assert_eq!(config.phases[0].rules.default_reward, -1.0);
    assert_eq!(config.phases[0].rules.completion, Completion::FloorMatchesLight);
}

#[test]
fn the_defaults_are_the_papers_values() {
    let l = LearnerConfig::default();
    assert_eq!((l.eta_q, l.eta_b, l.gamma), (0.2, 0.01, Gamma::Value(0.9)));
    assert_eq!((l.cost, l.r_feat, l.kappa), (1.0, 1.0, 0.1));
    assert_eq!((l.max_skill_steps, l.max_depth), (50, 5));
    assert_eq!(l.kind, LearnerKind::Nested);
    let w = WorldConfig::default();
    assert_eq!((w.width, w.height, w.start), (5, 3, 10));
}

#[test]
fn partly_given_sections_fill_in_the_rest_from_the_defaults() {
    let json = r#"{
        "version": 1,
        "learner": {"eta_q": 0.5},
        "world": {"switching": "fixed", "lights": ["green"]},
        "phases": [{"name": "p", "steps": 10,
                    "rules": {"rules": [{"light": "blue", "reward": 2}], "completion": "marked_rules"}}]
    }"#;
    let config = Config::from_json(json).unwrap();
    assert_eq!(config.learner, LearnerConfig { eta_q: 0.5, ..LearnerConfig::default() });
    assert_eq!(
        config.world,
        WorldConfig { switching: Switching::Fixed, lights: vec![Light::Green], ..WorldConfig::default() }
    );
    let r = &config.phases[0].rules;
    assert_eq!(r.completion, Completion::MarkedRules);
    assert_eq!(
        r.rules,
        [Rule { light: Some(Light::Blue), floor: None, position: None, reward: 2.0, completes: false }]
    );
}

// ---------------------------------------------------------------- validation

#[test]
fn eta_q_above_one_is_refused_naming_learner_eta_q() {
    let mut c = eq16();
    c.learner.eta_q = 1.5;
    assert_refused(&c, "learner.eta_q", "[0, 1]", true);
}

#[test]
fn eta_q_nan_is_refused_naming_learner_eta_q() {
    let mut c = eq16();
    c.learner.eta_q = f64::NAN;
    assert_refused(&c, "learner.eta_q", "[0, 1]", false);
    c.learner.eta_q = f64::INFINITY;
    assert_refused(&c, "learner.eta_q", "[0, 1]", false);
}

#[test]
fn gamma_of_one_is_refused_naming_learner_gamma() {
    let mut c = eq16();
    c.learner.gamma = Gamma::Value(1.0);
    assert_refused(&c, "learner.gamma", "[0, 1)", true);
    c.learner.gamma = Gamma::Value(f64::NAN);
    assert_refused(&c, "learner.gamma", "[0, 1)", false);
}

#[test]
fn max_skill_steps_of_zero_is_refused_naming_learner_max_skill_steps() {
    let mut c = eq16();
    c.learner.max_skill_steps = 0;
    assert_refused(&c, "learner.max_skill_steps", "[1, 10000]", true);
}

#[test]
fn max_depth_of_99_is_refused_naming_learner_max_depth() {
    let mut c = eq16();
    c.learner.max_depth = 99;
    assert_refused(&c, "learner.max_depth", "[0, 16]", true);
}

#[test]
fn world_width_0_and_17_are_refused_naming_world_width() {
    for width in [0, 17] {
        let mut c = eq16();
        c.world.width = width;
        assert_refused(&c, "world.width", "[1, 16]", true);
    }
}

#[test]
fn a_start_cell_outside_the_grid_is_refused_naming_world_start() {
    let mut c = eq16();
    c.world.start = 15;
    assert_refused(&c, "world.start", "[0, 14]", true);
}

#[test]
fn a_panel_outside_the_grid_is_refused_naming_the_panel_cell() {
    let mut c = eq16();
    c.world.configurations[0].panels[0].cell = 15;
    assert_refused(&c, "world.configurations[0].panels[0].cell", "[0, 14]", true);
    let mut c = eq16();
    c.world.configurations[1].panels[1].cell = 99;
    assert_refused(&c, "world.configurations[1].panels[1].cell", "[0, 14]", true);
}

#[test]
fn shrinking_the_grid_under_the_default_panels_is_refused_naming_the_panel_cell() {
    let mut c = eq16();
    c.world.width = 4; // 12 cells: the default panel on 14 is off the grid
    assert_refused(&c, "world.configurations[0].panels[1].cell", "[0, 11]", true);
}

#[test]
fn two_panels_on_one_cell_are_refused_naming_the_second_panel() {
    let mut c = eq16();
    c.world.configurations[0].panels[1].cell = 0;
    assert_refused(&c, "world.configurations[0].panels[1].cell", "cell 0 already has a panel", true);
}

#[test]
fn an_empty_light_sequence_is_refused_naming_world_lights() {
    let mut c = eq16();
    c.world.lights.clear();
    assert_refused(&c, "world.lights", "1 to 32", true);
}

#[test]
fn duplicate_configuration_names_are_refused_naming_the_second_name() {
    let mut c = eq16();
    c.world.configurations[1].name = "World1".into();
    assert_refused(&c, "world.configurations[1].name", "\"World1\" is used twice", true);
}

#[test]
fn a_rule_position_outside_the_grid_is_refused_naming_the_rule_position() {
    let mut c = eq16();
    c.phases[0].rules.rules[0].position = Some(15);
    assert_refused(&c, "phases[0].rules.rules[0].position", "[0, 14]", true);
}

#[test]
fn a_reward_of_a_million_is_refused_naming_the_rule_reward() {
    let mut c = eq16();
    c.phases[0].rules.rules[0].reward = 1e6;
    assert_refused(&c, "phases[0].rules.rules[0].reward", "[-1000, 1000]", true);
    let mut c = eq16();
    c.phases[0].rules.default_reward = -1e6;
    assert_refused(&c, "phases[0].rules.default_reward", "[-1000, 1000]", true);
}

#[test]
fn a_wrong_version_is_refused_naming_version() {
    let mut c = eq16();
    c.version = CONFIG_VERSION + 1;
    assert_refused(&c, "version", &format!("reads versions 1 and {CONFIG_VERSION}, got 3"), true);
    c.version = 0;
    assert_refused(&c, "version", &format!("reads versions 1 and {CONFIG_VERSION}, got 0"), true);
    c.version = 9;
    assert_refused(&c, "version", "(made by a newer playground)", true);
}

#[test]
fn an_unknown_json_field_is_an_error_not_a_panic() {
    let good = eq16().to_json();
    let top = good.replacen('{', r#"{"bogus": 1,"#, 1);
    let e = Config::from_json(&top).expect_err("an unknown top-level field was accepted");
    assert!(e.message.contains("bogus"), "{e:?}");
    let nested = good.replacen(r#""eta_q""#, r#""eta_qq": 0.2, "eta_q""#, 1);
    assert_ne!(nested, good);
    let e = Config::from_json(&nested).expect_err("an unknown learner field was accepted");
    assert!(e.message.contains("eta_qq"), "{e:?}");
    assert!(e.field.starts_with("learner"), "{e:?}");
}

#[test]
fn a_wrong_json_type_is_an_error_naming_its_field() {
    let good = eq16().to_json();
    let bad = good.replacen(r#""eta_q": 0.2"#, r#""eta_q": "fast""#, 1);
    assert_ne!(bad, good, "the preset's JSON has \"eta_q\": 0.2");
    let e = Config::from_json(&bad).expect_err("a string eta_q was accepted");
    assert_eq!(e.field, "learner.eta_q");
}

#[test]
fn truncated_json_is_an_error() {
    let good = eq16().to_json();
    for cut in [1, good.len() / 3, good.len() / 2, good.len() - 1] {
        assert!(Config::from_json(&good[..cut]).is_err(), "JSON cut at {cut} was accepted");
    }
    assert!(Config::from_json("").is_err());
}

#[test]
fn text_after_a_valid_configuration_is_refused() {
    let good = eq16().to_json();
    assert!(Config::from_json(&format!("{good}\n  \n")).is_ok(), "trailing white space is fine");
    for junk in [" junk", "}", "{}", " 1", "\n[]"] {
        let e =
            Config::from_json(&format!("{good}{junk}")).expect_err(&format!("{junk:?} after the JSON was accepted"));
        assert_eq!(e.field, "", "{e:?}");
        assert!(e.message.contains("after the JSON document"), "{e:?}");
    }
}

#[test]
fn text_after_a_valid_snapshot_is_refused() {
    let mut sim = Simulation::new(&eq16()).unwrap();
    sim.run(100);
    let good = nestedq::snapshot::Snapshot::new(sim, None).to_json();
    assert!(nestedq::snapshot::Snapshot::from_json(&good).is_ok());
    let e = nestedq::snapshot::Snapshot::from_json(&format!("{good} junk"))
        .expect_err("junk after a snapshot was accepted");
    assert_eq!(e.field, "snapshot", "{e:?}");
}

// ---------------------------------------------------------------- live setters

#[test]
fn set_rules_refuses_a_bad_rule_and_keeps_the_running_rules() {
    let mut sim = Simulation::new(&eq16()).unwrap();
    sim.run(1000);
    let mut bad = presets::eq16();
    bad.rules[1].position = Some(15);
    let e = sim.set_rules(bad).expect_err("a rule off the grid was accepted");
    assert!(e.field.ends_with("rules[1].position"), "{e:?}");
    assert!(e.message.contains("[0, 14]"), "{e:?}");
    let mut bad = presets::eq16();
    bad.rules[0].reward = 1e6;
    let e = sim.set_rules(bad).expect_err("a reward of 1e6 was accepted");
    assert!(e.field.ends_with("rules[0].reward"), "{e:?}");
    assert_eq!(*sim.rules(), presets::eq16());
    assert_eq!(sim.config().phases[0].rules, presets::eq16());
    // Still judged by Eq. 16.
    for _ in 0..5000 {
        let r = sim.step().reward;
        assert!(r == -1.0 || r == 2.0 || r == 4.0, "reward {r} is not an Eq. 16 value");
    }
}

#[test]
fn set_rules_with_good_rules_takes_effect_at_once() {
    let mut sim = Simulation::new(&eq16()).unwrap();
    sim.run(1000);
    let everywhere = RuleSet {
        rules: vec![Rule { light: None, floor: None, position: None, reward: 0.5, completes: false }],
        default_reward: -1.0,
        completion: Completion::FloorMatchesLight,
    };
    sim.set_rules(everywhere.clone()).unwrap();
    assert_eq!(*sim.rules(), everywhere);
    assert_eq!(sim.step().reward, 0.5);
}

#[test]
fn set_learner_params_refuses_switching_kind() {
    let mut sim = Simulation::new(&eq16()).unwrap();
    sim.run(100);
    let flat = LearnerConfig { kind: LearnerKind::Flat, ..LearnerConfig::default() };
    let e = sim.set_learner_params(flat).expect_err("switching to flat was accepted");
    assert_eq!(e.field, "learner.kind");
    assert_eq!(sim.config().learner.kind, LearnerKind::Nested);
    assert!(sim.nested().is_some());

    let mut config = eq16();
    config.learner.kind = LearnerKind::Flat;
    let mut sim = Simulation::new(&config).unwrap();
    let e = sim.set_learner_params(LearnerConfig::default()).expect_err("switching to nested was accepted");
    assert_eq!(e.field, "learner.kind");
    assert_eq!(sim.config().learner.kind, LearnerKind::Flat);
    assert!(sim.nested().is_none());
}

#[test]
fn set_learner_params_refuses_bad_values_and_accepts_good_ones() {
    let mut sim = Simulation::new(&eq16()).unwrap();
    let bad = LearnerConfig { eta_q: 2.0, ..LearnerConfig::default() };
    assert_eq!(sim.set_learner_params(bad).unwrap_err().field, "learner.eta_q");
    assert_eq!(sim.config().learner, LearnerConfig::default());
    let good = LearnerConfig { kappa: 0.5, ..LearnerConfig::default() };
    sim.set_learner_params(good.clone()).unwrap();
    assert_eq!(sim.config().learner, good);
    sim.run(1000);
    assert_eq!(sim.steps(), 1000);
}

// ---------------------------------------------------------------- determinism

#[test]
fn the_same_config_and_seed_give_an_identical_run() {
    let config = eq16();
    let a = checksum(&config, 20_000);
    let b = checksum(&config, 20_000);
    assert_eq!(a, b);
    // A cloned simulation continues identically too.
    let mut sim = Simulation::new(&config).unwrap();
    sim.run(5000);
    let mut copy = sim.clone();
    for _ in 0..5000 {
        assert_eq!(sim.step(), copy.step());
    }
}

#[test]
fn the_same_config_and_seed_give_an_identical_summary() {
    let mut config = eq16();
    config.phases[0].steps = 50_000;
    let (_, a) = summary::run(&config).unwrap();
    let (sim, b) = summary::run(&config).unwrap();
    assert_eq!(sim.steps(), 50_000);
    let (a, b) = (serde_json::to_string(&a).unwrap(), serde_json::to_string(&b).unwrap());
    assert_eq!(a, b);
}

#[test]
fn a_different_seed_gives_a_different_trajectory() {
    let a = eq16();
    let mut b = eq16();
    b.seed = a.seed + 1;
    assert_ne!(checksum(&a, 20_000), checksum(&b, 20_000));
    let (ta, tb) = (trajectory(&a, 20_000), trajectory(&b, 20_000));
    let differing = ta.iter().zip(&tb).filter(|(x, y)| x != y).count();
    assert!(differing > 1000, "only {differing} of 20000 steps differ between seeds");
}

/// The configuration index right after each of the first `n` completions.
fn configurations_at_completions(config: &Config, n: usize, max_steps: u64) -> Vec<usize> {
    let mut sim = Simulation::new(config).unwrap();
    let mut seen = Vec::new();
    for _ in 0..max_steps {
        if sim.step().completed {
            seen.push(sim.world().configuration());
            if seen.len() == n {
                break;
            }
        }
    }
    seen
}

#[test]
fn nested_and_flat_runs_with_one_seed_see_the_same_configurations_at_each_completion() {
    let nested = eq16();
    let mut flat = eq16();
    flat.learner.kind = LearnerKind::Flat;
    let n = 300;
    let a = configurations_at_completions(&nested, n, 2_000_000);
    let b = configurations_at_completions(&flat, n, 2_000_000);
    assert_eq!(a.len(), n, "the nested learner completed only {} times", a.len());
    assert_eq!(b.len(), n, "the flat learner completed only {} times", b.len());
    assert_eq!(a, b);
    // The sequence is a real coin, not a constant: the check above can fail.
    assert!(a.contains(&0) && a.contains(&1), "{a:?}");
    // And another seed draws another sequence.
    let mut other = nested.clone();
    other.seed += 1;
    assert_ne!(configurations_at_completions(&other, n, 2_000_000), a);
}

// ---------------------------------------------------------------- flat learner

#[test]
fn the_flat_learner_runs_and_its_summary_has_no_bottom_up_or_traces() {
    let mut config = eq16();
    config.learner.kind = LearnerKind::Flat;
    config.phases[0].steps = 30_000;
    let (sim, s) = summary::run(&config).unwrap();
    assert!(sim.nested().is_none());
    assert_eq!(sim.steps(), 30_000);
    assert_eq!(s.steps, 30_000);
    assert_eq!(s.learner, LearnerKind::Flat);
    assert!(s.bottom_up.is_none());
    assert!(s.traces.is_none());
    assert_eq!(s.choices.len(), 5, "the flat learner has the 5 primitives only");
    assert!(s.completions > 0);
    let json: serde_json::Value = serde_json::to_value(&s).unwrap();
    assert_eq!(json["learner"], "flat");
    assert!(json.get("bottom_up").is_none() && json.get("traces").is_none(), "{json}");

    // The nested summary does have them (so the check above can fail).
    let mut nested = eq16();
    nested.phases[0].steps = 30_000;
    let (_, n) = summary::run(&nested).unwrap();
    assert!(n.bottom_up.is_some() && n.traces.is_some());
}

#[test]
fn with_setting_replaces_one_dotted_value_and_refuses_unknown_paths_and_bad_values() {
    let c = nestedq::presets::preset("eq16").unwrap();
    let k = c.with_setting("learner.kappa", "0.05").unwrap();
    assert_eq!(k.learner.kappa, 0.05);
    assert_eq!(k.with_setting("learner.kappa", "0.1").unwrap(), c);
    let stay = c.with_setting("world.after_completion", "\"stay\"").unwrap();
    assert_eq!(stay.world.after_completion, nestedq::world::Placement::Stay);
    assert_eq!(c.with_setting("learner.nope", "1").unwrap_err().field, "learner.nope");
    assert_eq!(c.with_setting("learner.gamma", "1.0").unwrap_err().field, "learner.gamma");
    assert_eq!(c.with_setting("learner.gamma", "fast").unwrap_err().field, "learner.gamma");
}

#[test]
fn seeds_beyond_what_javascript_keeps_exactly_are_refused() {
    let mut config = presets::preset("eq16").unwrap();
    config.seed = nestedq::config::MAX_SEED + 1;
    let e = config.validate().unwrap_err();
    assert_eq!(e.field, "seed");
    assert!(e.message.contains("9007199254740991"), "{e}");
}

/// Hand-edited JSON a stranger might send: each is refused with the field at
/// fault, none panics or overflows the stack.
#[test]
fn hostile_json_is_refused_naming_the_field() {
    let base: serde_json::Value = serde_json::from_str(&presets::preset("eq16").unwrap().to_json()).unwrap();
    let text = |patch: &dyn Fn(&mut serde_json::Value)| {
        let mut v = base.clone();
        patch(&mut v);
        v.to_string()
    };
    let cases: Vec<(String, &str, &str)> = vec![
        (text(&|_| {}).replace("\"eta_q\":0.2", "\"eta_q\":1e999"), "learner.eta_q", ""),
        (
            text(&|v| v["world"]["configurations"][0]["panels"][0]["colour"] = "purple".into()),
            "world.configurations[0].panels[0].colour",
            "unknown variant",
        ),
        (
            text(&|v| v["phases"][0]["rules"]["rules"][0]["floor"] = "red".into()),
            "phases[0].rules.rules[0].floor",
            "unknown variant",
        ),
        (text(&|v| v["world"]["width"] = (-1).into()), "world.width", ""),
        (text(&|v| v["world"]["width"] = 1000.into()), "world.width", "[1, 16]"),
        (text(&|v| v["world"]["height"] = 0.into()), "world.height", "[1, 16]"),
        (text(&|v| v["phases"][0]["steps"] = serde_json::json!(1e30)), "phases[0].steps", ""),
        (text(&|v| v["seed"] = "<script>".into()), "seed", ""),
        (
            text(&|v| v["world"]["lights"] = serde_json::json!(["blue", "ultraviolet"])),
            "world.lights[1]",
            "unknown variant",
        ),
        (text(&|v| v["learner"]["max_depth"] = 100_000.into()), "learner.max_depth", "[0, 16]"),
        (
            text(&|v| v["world"]["configurations"][0]["name"] = "x".repeat(33).into()),
            "world.configurations[0].name",
            "1 to 32",
        ),
    ];
    for (json, field, message) in cases {
        let e = Config::from_json(&json).unwrap_err();
        assert_eq!(e.field, field, "{e}");
        assert!(e.message.contains(message), "{e}");
    }
    // Nesting far deeper than any configuration: serde_json's depth limit, not a stack overflow.
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    assert!(Config::from_json(&deep).is_err());
    let deep_field = format!("{{\"version\": 1, \"phases\": {}{}}}", "[".repeat(50_000), "]".repeat(50_000));
    assert!(Config::from_json(&deep_field).is_err());
    // Truncated and empty text.
    let full = text(&|_| {});
    for cut in [0, 1, full.len() / 2, full.len() - 1] {
        assert!(Config::from_json(&full[..cut]).is_err());
    }
}

#[test]
fn every_setting_is_found_by_its_name_and_no_other_word_names_one() {
    for s in Setting::ALL {
        assert_eq!(Setting::from_name(s.name()), Some(s), "{}", s.name());
    }
    for word in ["", "Recommended", "recommended_v2", "paper_literal", "paper"] {
        assert_eq!(Setting::from_name(word), None, "{word:?}");
    }
}
