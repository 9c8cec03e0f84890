//! Configuration versions: what was shared before version 2 replays bit for
//! bit (tests/fixtures/v1/, written by the engine before version 2), and a
//! version-2 document fills what it leaves out with the recommended learner.

use nestedq::config::{AcrossCompletion, CONFIG_VERSION, Config, Crystallise, InitialQ, LearnerConfig, Setting, Share};
use nestedq::snapshot::Snapshot;
use nestedq::{Simulation, link, presets};

include!("common/checksums.rs");

const V1_LINK: &str = include_str!("fixtures/v1/eq16-seed7.link");
const V1_SNAPSHOT: &str = include_str!("fixtures/v1/corridor-500-steps.snapshot.json");

fn phases() -> &'static str {
    r#""phases": [{"name": "p", "steps": 10, "rules": {"rules": []}}]"#
}

/// A document of each version in `older` whose learner sets `field` to
/// `json` is refused, naming the field and the version that holds it.
fn refused_before(needs: u32, older: std::ops::RangeInclusive<u32>, field: &str, json: &str) {
    for version in older {
        let text = format!(r#"{{"version": {version}, "learner": {{"{field}": {json}}}, {}}}"#, phases());
        let e = Config::from_json(&text).unwrap_err();
        assert_eq!(e.field, format!("learner.{field}"), "version {version}: {e:?}");
        assert!(e.message.contains(&format!("version {needs}")), "version {version}: {e:?}");
    }
}

#[test]
fn a_link_made_before_version_2_replays_bit_for_bit() {
    let c = link::decode(V1_LINK).unwrap();
    assert_eq!(c.version, 1);
    assert_eq!(c.learner.setting(), Some(Setting::PaperLiteral));
    let mut sim = Simulation::new(&c).unwrap();
    sim.run(20_000);
    assert_eq!(sim.checksum(), EQ16_SEED7_20K, "got {:#018x}", sim.checksum());
}

#[test]
fn a_snapshot_saved_before_version_2_loads_and_continues_bit_for_bit() {
    let snap = Snapshot::from_json(V1_SNAPSHOT).unwrap();
    // Nothing about it changed: it is written back byte for byte.
    assert_eq!(snap.to_json(), V1_SNAPSHOT.trim_end());
    let mut sim = snap.simulation;
    assert_eq!(sim.config().version, 1);
    sim.run(500);
    assert_eq!(sim.checksum(), 0x452f_5409_5d39_cff8, "got {:#018x}", sim.checksum());
}

#[test]
fn a_version_2_document_that_leaves_a_learner_field_out_gets_version_2s_recommended_value() {
    let c = Config::from_json(&format!(r#"{{"version": 2, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::recommended_v2());
    assert_eq!(c.learner.share, Share::Off, "version 2's defaults never share");
    let c =
        Config::from_json(&format!(r#"{{"version": 2, "learner": {{"initial_q": "zero"}}, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner.initial_q, InitialQ::Zero);
    assert_eq!(c.learner.crystallise, LearnerConfig::recommended_v2().crystallise);
    let c =
        Config::from_json(&format!(r#"{{"version": 2, "learner": {{"crystallise": null}}, {}}}"#, phases())).unwrap();
    assert_eq!((c.learner.initial_q, c.learner.crystallise), (InitialQ::Diameter, None));
    // A version-1 document gets the paper's learner.
    let c = Config::from_json(&format!(r#"{{"version": 1, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::paper_literal());
}

#[test]
fn a_version_3_document_that_leaves_a_learner_field_out_gets_version_3s_recommended_value() {
    let c = Config::from_json(&format!(r#"{{"version": 3, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::recommended_v3());
    assert_eq!((c.learner.share, c.learner.share_across_completion), (Share::Spatial, AcrossCompletion::Never));
    assert_eq!(c.learner.initial_q, InitialQ::Diameter);
    assert_eq!(c.learner.crystallise, LearnerConfig::recommended_v2().crystallise);
    // Only what is left out: a field given keeps its value.
    let c = Config::from_json(&format!(r#"{{"version": 3, "learner": {{"share": "off"}}, {}}}"#, phases())).unwrap();
    assert_eq!((c.learner.share, c.learner.share_across_completion), (Share::Off, AcrossCompletion::Never));
}

#[test]
fn a_version_4_document_that_leaves_a_learner_field_out_gets_version_4s_recommended_value() {
    let c = Config::from_json(&format!(r#"{{"version": 4, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::recommended_v4());
    assert_eq!((c.learner.share, c.learner.share_across_completion), (Share::Spatial, AcrossCompletion::Terminal));
    assert_eq!(
        LearnerConfig { share_across_completion: AcrossCompletion::Never, ..c.learner },
        LearnerConfig::recommended_v3()
    );
    for (json, value) in [
        ("true", AcrossCompletion::Always),
        ("false", AcrossCompletion::Never),
        (r#""terminal""#, AcrossCompletion::Terminal),
    ] {
        let text = format!(r#"{{"version": 4, "learner": {{"share_across_completion": {json}}}, {}}}"#, phases());
        let c = Config::from_json(&text).unwrap();
        assert_eq!(c.learner.share_across_completion, value, "{json}");
        assert_eq!(Config::from_json(&c.to_json()).unwrap(), c, "{json} reads back the same");
    }
    // "terminal" is version 4's: an older document naming it is refused, by name.
    refused_before(4, 2..=3, "share_across_completion", r#""terminal""#);
    let text = format!(r#"{{"version": 4, "learner": {{"share_across_completion": "sometimes"}}, {}}}"#, phases());
    let e = Config::from_json(&text).unwrap_err();
    assert_eq!(e.field, "learner.share_across_completion", "{e:?}");
    assert!(e.message.contains(r#"true, false or "terminal""#), "{e:?}");
}

#[test]
fn a_version_5_document_that_leaves_a_learner_field_out_gets_version_5s_recommended_value() {
    let c = Config::from_json(&format!(r#"{{"version": 5, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::recommended_v5());
    assert_eq!(c.learner.eta_q_crystallised, 0.1);
    assert_eq!(LearnerConfig { eta_q_crystallised: 1.0, ..c.learner }, LearnerConfig::recommended_v4());
    // A value given keeps it, and reads back the same; 1 is written out,
    // since left out it would mean version 5's 0.1.
    for value in [0.0, 0.25, 1.0] {
        let text = format!(r#"{{"version": 5, "learner": {{"eta_q_crystallised": {value}}}, {}}}"#, phases());
        let c = Config::from_json(&text).unwrap();
        assert_eq!(c.learner.eta_q_crystallised, value);
        assert!(c.to_json().contains("eta_q_crystallised"), "{value}");
        assert_eq!(Config::from_json(&c.to_json()).unwrap(), c, "{value} reads back the same");
    }
    // Outside [0, 1], or not a number: refused, naming the field and the range.
    for bad in ["1.5", "-0.1", r#""tenth""#] {
        let text = format!(r#"{{"version": 5, "learner": {{"eta_q_crystallised": {bad}}}, {}}}"#, phases());
        let e = Config::from_json(&text).unwrap_err();
        assert_eq!(e.field, "learner.eta_q_crystallised", "{bad}: {e:?}");
    }
    let e = Config::from_json(&format!(r#"{{"version": 5, "learner": {{"eta_q_crystallised": 2}}, {}}}"#, phases()))
        .unwrap_err();
    assert!(e.message.contains("[0, 1]"), "{e:?}");
    // A value other than 1 is version 5's: an older document naming it is
    // refused, by name; 1 (η_Q unchanged) is what every older version runs.
    for version in [1, 2, 3, 4] {
        let text = format!(r#"{{"version": {version}, "learner": {{"eta_q_crystallised": 0.1}}, {}}}"#, phases());
        let e = Config::from_json(&text).unwrap_err();
        assert_eq!(e.field, "learner.eta_q_crystallised", "version {version}: {e:?}");
        assert!(e.message.contains("version 5"), "{e:?}");
        let text = format!(r#"{{"version": {version}, "learner": {{"eta_q_crystallised": 1}}, {}}}"#, phases());
        assert!(Config::from_json(&text).is_ok(), "version {version} with 1");
    }
    // A version-4 document is written without the field, as version 4 wrote it.
    let v4 = Config::from_json(&format!(r#"{{"version": 4, {}}}"#, phases())).unwrap();
    assert!(!v4.to_json().contains("eta_q_crystallised"), "{}", v4.to_json());
}

#[test]
fn a_version_6_document_that_leaves_a_learner_field_out_gets_version_6s_later_crystallisation() {
    let c = Config::from_json(&format!(r#"{{"version": 6, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::recommended_v6());
    assert_eq!(c.learner.initial_q_position_moves, None, "version 6 starts every Q alike");
    let rule = c.learner.crystallise.clone().unwrap();
    assert_eq!((rule.window, rule.fade, rule.improve, rule.reopen), (800, 0.85, 1.0, 4.0));
    assert_eq!(
        LearnerConfig { crystallise: Some(Crystallise::default()), ..c.learner.clone() },
        LearnerConfig::recommended_v5()
    );
    // A partial rule gets the rest from its version's rule: version 6's for
    // a version-6 document, version 2's (as before) for versions 2 to 5.
    let partial = |version: u32| {
        let text = format!(r#"{{"version": {version}, "learner": {{"crystallise": {{"improve": 2}}}}, {}}}"#, phases());
        Config::from_json(&text).unwrap().learner.crystallise.unwrap()
    };
    assert_eq!(partial(6), Crystallise { improve: 2.0, ..Crystallise::v6() });
    for version in 2..=5 {
        assert_eq!(partial(version), Crystallise { improve: 2.0, ..Crystallise::default() }, "version {version}");
    }
    // Version 6 needs no new field: its rule in a version-5 document runs
    // the same and stays version 5 (a setting chosen there keeps the version).
    let v5 = Config::from_json(&format!(r#"{{"version": 5, {}}}"#, phases())).unwrap();
    let moved = v5.clone().under(Setting::RecommendedV6);
    assert_eq!((moved.version, moved.learner.clone()), (5, LearnerConfig::recommended_v6()));
    assert_eq!(Config::from_json(&moved.to_json()).unwrap(), moved, "written out and read back");
    // Every version's rule is written out whole, so it reads back the same
    // under any version's defaults.
    assert!(c.to_json().contains(r#""window": 800"#), "{}", c.to_json());
    assert_eq!(Config::from_json(&c.to_json()).unwrap(), c);
}

#[test]
fn a_version_7_document_that_leaves_a_learner_field_out_starts_the_position_skills_moves_at_0() {
    let c = Config::from_json(&format!(r#"{{"version": 7, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::recommended_v7());
    assert_eq!(c.learner.initial_q_position_moves, Some(InitialQ::Zero));
    assert_eq!(LearnerConfig { initial_q_position_moves: None, ..c.learner.clone() }, LearnerConfig::recommended_v6());
    // null is the versions before 7: every Q from initial_q.
    let text = format!(r#"{{"version": 7, "learner": {{"initial_q_position_moves": null}}, {}}}"#, phases());
    let same = Config::from_json(&text).unwrap();
    assert_eq!(same.learner, LearnerConfig::recommended_v6());
    assert!(same.to_json().contains(r#""initial_q_position_moves": null"#), "{}", same.to_json());
    assert_eq!(Config::from_json(&same.to_json()).unwrap(), same, "written out and read back");
    for (json, want) in [(r#""diameter""#, InitialQ::Diameter), ("-3", InitialQ::Value(-3.0))] {
        let text = format!(r#"{{"version": 7, "learner": {{"initial_q_position_moves": {json}}}, {}}}"#, phases());
        assert_eq!(Config::from_json(&text).unwrap().learner.initial_q_position_moves, Some(want), "{json}");
    }
    for bad in [r#""half""#, "1e9", "true"] {
        let text = format!(r#"{{"version": 7, "learner": {{"initial_q_position_moves": {bad}}}, {}}}"#, phases());
        let e = Config::from_json(&text).unwrap_err();
        assert_eq!(e.field, "learner.initial_q_position_moves", "{bad}: {e:?}");
    }
    // A value other than null is version 7's: an older document naming it is
    // refused by name, and a live edit (or a setting) upgrades the experiment.
    refused_before(7, 2..=6, "initial_q_position_moves", r#""zero""#);
    let v6 = Config::from_json(&format!(r#"{{"version": 6, {}}}"#, phases())).unwrap();
    assert!(!v6.to_json().contains("initial_q_position_moves"), "version 6 writes no new field");
    let up = v6.clone().under(Setting::RecommendedV7);
    assert_eq!((up.version, up.learner.clone()), (7, LearnerConfig::recommended_v7()));
    assert_eq!(v6.under(Setting::RecommendedV6).version, 6);
}

#[test]
fn a_version_8_document_that_leaves_a_learner_field_out_fades_a_crystallised_skills_bottom_up_term() {
    let c = Config::from_json(&format!(r#"{{"version": 8, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::recommended());
    assert_eq!(c.learner.bottom_up_weight_crystallised, 0.25);
    assert_eq!(
        LearnerConfig { bottom_up_weight_crystallised: 1.0, ..c.learner.clone() },
        LearnerConfig::recommended_v7()
    );
    // 1 is the versions before 8: w_B·B unchanged by crystallisation.
    let text = format!(r#"{{"version": 8, "learner": {{"bottom_up_weight_crystallised": 1}}, {}}}"#, phases());
    let same = Config::from_json(&text).unwrap();
    assert_eq!(same.learner, LearnerConfig::recommended_v7());
    assert!(same.to_json().contains(r#""bottom_up_weight_crystallised": 1.0"#), "{}", same.to_json());
    assert_eq!(Config::from_json(&same.to_json()).unwrap(), same, "written out and read back");
    let half = format!(r#"{{"version": 8, "learner": {{"bottom_up_weight_crystallised": 0.5}}, {}}}"#, phases());
    assert_eq!(Config::from_json(&half).unwrap().learner.bottom_up_weight_crystallised, 0.5);
    for bad in ["-0.1", "1.5", r#""half""#] {
        let text = format!(r#"{{"version": 8, "learner": {{"bottom_up_weight_crystallised": {bad}}}, {}}}"#, phases());
        let e = Config::from_json(&text).unwrap_err();
        assert_eq!(e.field, "learner.bottom_up_weight_crystallised", "{bad}: {e:?}");
    }
    // A value other than 1 is version 8's: an older document naming it is
    // refused by name, and a live edit (or a setting) upgrades the experiment.
    refused_before(8, 2..=7, "bottom_up_weight_crystallised", "0");
    let v7 = Config::from_json(&format!(r#"{{"version": 7, {}}}"#, phases())).unwrap();
    assert!(!v7.to_json().contains("bottom_up_weight_crystallised"), "version 7 writes no new field");
    let up = v7.clone().under(Setting::Recommended);
    assert_eq!((up.version, up.learner.clone()), (8, LearnerConfig::recommended()));
    assert_eq!(v7.under(Setting::RecommendedV7).version, 7);
    let e = Config::from_json(&format!(r#"{{"version": 9, {}}}"#, phases())).unwrap_err();
    assert_eq!(e.field, "version");
    assert!(e.message.contains("1 to 8") && e.message.contains("newer"), "{e:?}");
}

#[test]
fn a_live_edit_to_the_settling_factor_upgrades_a_version_4_experiment_to_version_5() {
    let c = Config::from_json(&format!(r#"{{"version": 4, {}}}"#, phases())).unwrap();
    let settled = LearnerConfig { eta_q_crystallised: 0.1, ..c.learner.clone() };
    let up = Config { learner: settled, ..c.clone() }.upgraded_if_needed();
    assert_eq!(up.version, 5);
    assert!(up.validate().is_ok());
    assert_eq!(up.learner, LearnerConfig::recommended_v5());
    assert_eq!(c.upgraded_if_needed().version, 4);
}

#[test]
fn a_live_edit_to_terminal_sharing_upgrades_an_older_experiment_to_version_4() {
    let c = Config::from_json(&format!(r#"{{"version": 3, {}}}"#, phases())).unwrap();
    let terminal = LearnerConfig { share_across_completion: AcrossCompletion::Terminal, ..c.learner.clone() };
    let up = Config { learner: terminal, ..c.clone() }.upgraded_if_needed();
    assert_eq!(up.version, 4);
    assert!(up.validate().is_ok());
    // Nothing else about it changes, and an edit that needs no new version keeps the old one.
    assert_eq!(Config { version: 3, ..up.clone() }.learner, up.learner);
    assert_eq!(c.clone().upgraded_if_needed().version, 3);
}

#[test]
fn a_version_1_document_with_a_version_2_field_is_refused_naming_it() {
    for (field, json) in [
        ("learner.initial_q", r#""learner": {"initial_q": -5}"#),
        ("learner.crystallise", r#""learner": {"crystallise": {"window": 50}}"#),
        ("world.walls", r#""world": {"walls": [3]}"#),
    ] {
        let e = Config::from_json(&format!(r#"{{"version": 1, {json}, {}}}"#, phases())).unwrap_err();
        assert_eq!(e.field, field, "{e:?}");
        assert!(e.message.contains("version 2"), "{e:?}");
    }
    let e = Config::from_json(&format!(r#"{{{}}}"#, phases())).unwrap_err();
    assert_eq!(e.field, "version");
}

#[test]
fn a_configuration_is_written_as_version_8_with_every_learner_field_so_it_reads_back_the_same() {
    let c = presets::preset("eq16").unwrap();
    assert_eq!(c.version, CONFIG_VERSION);
    let text = c.to_json();
    assert!(text.contains(r#""version": 8"#), "{text}");
    assert!(text.contains(r#""eta_q_crystallised": 1.0"#), "{text}");
    assert!(text.contains(r#""bottom_up_weight_crystallised": 1.0"#), "{text}");
    assert!(text.contains(r#""initial_q_position_moves": null"#), "{text}");
    assert!(text.contains(r#""initial_q": "zero""#) && text.contains(r#""crystallise": null"#), "{text}");
    // The paper's learner does not share: said, since left out it would.
    assert!(text.contains(r#""share": "off""#) && text.contains(r#""share_across_completion": true"#), "{text}");
    assert_eq!(Config::from_json(&text).unwrap(), c);
    assert_eq!(link::decode(&link::encode(&c)).unwrap(), c);
    // A version-2 configuration is written as version 2, its text unchanged
    // by version 3 (no new field named), and reads back the same.
    let v2 = Config { version: 2, learner: LearnerConfig::recommended_v2(), ..c.clone() };
    let text = v2.to_json();
    assert!(text.contains(r#""version": 2"#) && !text.contains("share"), "{text}");
    assert_eq!(Config::from_json(&text).unwrap(), v2);
    assert_eq!(link::decode(&link::encode(&v2)).unwrap(), v2);
    // A version-3 configuration names its sharing as version 3 wrote it.
    let v3 = Config { version: 3, learner: LearnerConfig::recommended_v3(), ..c.clone() };
    let text = v3.to_json();
    assert!(text.contains(r#""version": 3"#) && text.contains(r#""share_across_completion": false"#), "{text}");
    assert_eq!(Config::from_json(&text).unwrap(), v3);
}

#[test]
fn bad_version_2_learner_values_are_refused_naming_the_field() {
    for (json, field, mentions) in [
        (r#"{"initial_q": "warm"}"#, "learner.initial_q", "diameter"),
        (r#"{"initial_q": 1e9}"#, "learner.initial_q", "[-1000000, 1000000]"),
        (r#"{"crystallise": {"window": 1}}"#, "learner.crystallise.window", "[2, 1000000]"),
        (r#"{"crystallise": {"fade": 1.5}}"#, "learner.crystallise.fade", "[0, 1]"),
        (r#"{"crystallise": {"reopen": -1}}"#, "learner.crystallise.reopen", "[0, 100]"),
        (r#"{"crystallise": {"windows": 3}}"#, "learner.crystallise", "windows"),
    ] {
        let e = Config::from_json(&format!(r#"{{"version": 2, "learner": {json}, {}}}"#, phases())).unwrap_err();
        assert!(e.field.starts_with(field), "{json}: {e:?}");
        assert!(e.message.contains(mentions), "{json}: {e:?}");
    }
}

#[test]
fn the_diameter_start_value_scales_with_the_costs_the_rewards_and_the_world() {
    // Paper world: D = 5 + 3 − 2 = 6, C + R_FEAT + 1 = 3: −3·(1 − 0.9⁶)/0.1.
    let paper = presets::preset("eq16").unwrap();
    let want = -3.0 * (1.0 - 0.9f64.powi(6)) / 0.1;
    assert!((InitialQ::Diameter.value(&paper) - want).abs() < 1e-12);
    // rooms: the wall lengthens the longest shortest path beyond 8 + 8 − 2.
    let rooms = presets::preset("rooms").unwrap();
    assert!(rooms.world.diameter() > 14, "diameter {}", rooms.world.diameter());
    let mut cheap = paper.clone();
    cheap.learner.cost = 0.0;
    assert!(InitialQ::Diameter.value(&cheap) > InitialQ::Diameter.value(&paper));
}

#[test]
fn a_version_2_snapshot_round_trips_with_its_crystallisation_state_and_bad_state_is_refused() {
    // A small world, so every mask of the snapshot fits serde_json's numbers
    // (the test edits it as a JSON tree).
    let text = r#"{"version": 2, "seed": 4, "world": {"width": 3, "height": 2, "start": 0, "walls": [1],
        "configurations": [{"name": "W", "panels": [{"cell": 2, "colour": "blue"}]}], "lights": ["blue"]},
        "phases": [{"name": "p", "steps": 100000, "rules": {"rules": [{"light": "blue", "floor": "blue", "reward": 2}]}}]}"#;
    let mut sim = Simulation::new(&Config::from_json(text).unwrap()).unwrap();
    sim.run(60_000);
    let text = Snapshot::new(sim.clone(), None).to_json();
    let mut back = Snapshot::from_json(&text).unwrap().simulation;
    sim.run(1_000);
    back.run(1_000);
    assert_eq!(sim.checksum(), back.checksum(), "a version-2 snapshot continues exactly");

    let mut tree: serde_json::Value = serde_json::from_str(&text).unwrap();
    let crystal = &mut tree["simulation"]["learner"]["Nested"]["tables"]["crystal"];
    assert!(crystal.is_object(), "no crystallisation state in the snapshot");
    crystal["scale"][3] = 2.0.into();
    let e = Snapshot::from_json(&tree.to_string()).unwrap_err();
    assert!(e.field.ends_with("crystal.scale[3]"), "{e:?}");
    tree["simulation"]["learner"]["Nested"]["tables"].as_object_mut().unwrap().remove("crystal");
    let e = Snapshot::from_json(&tree.to_string()).unwrap_err();
    assert!(e.field.ends_with("tables.crystal"), "{e:?}");
}
