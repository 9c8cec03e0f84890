//! Configuration versions: what was shared before version 2 replays bit for
//! bit (tests/fixtures/v1/, written by the engine before version 2), and a
//! version-2 document fills what it leaves out with the recommended learner.

use nestedq::config::{
    AcrossCompletion, CONFIG_VERSION, Config, Crystallise, Gamma, InitialQ, LearnerConfig, Setting, Share,
};
use nestedq::snapshot::Snapshot;
use nestedq::{Simulation, link, presets};

use crate::checksums::*;

const V1_LINK: &str = include_str!("fixtures/v1/eq16-seed7.link");
const V1_SNAPSHOT: &str = include_str!("fixtures/v1/corridor-500-steps.snapshot.json");

fn phases() -> &'static str {
    r#""phases": [{"name": "p", "steps": 10, "rules": {"rules": []}}]"#
}

#[test]
fn a_link_made_before_version_2_replays_bit_for_bit() {
    let c = link::decode(V1_LINK).unwrap();
    assert_eq!(c.version, 1);
    assert_eq!(c.learner.setting(), Some(Setting::PAPER_LITERAL));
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
fn a_version_2_document_that_leaves_a_learner_field_out_gets_the_recommended_value() {
    let c = Config::from_json(&format!(r#"{{"version": 2, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::recommended());
    let l = &c.learner;
    assert_eq!((l.initial_q, l.initial_q_position_moves), (InitialQ::Diameter, Some(InitialQ::Zero)));
    assert_eq!((l.share, l.share_across_completion), (Share::Spatial, AcrossCompletion::Terminal));
    assert_eq!((l.eta_q_crystallised, l.bottom_up_weight_crystallised), (0.1, 0.25));
    let rule = l.crystallise.clone().unwrap();
    assert_eq!((rule.window, rule.improve, rule.reopen, rule.fade), (800, 1.0, 4.0, 0.85));
    // Only what is left out: a field given keeps its value, the rest as before.
    let c =
        Config::from_json(&format!(r#"{{"version": 2, "learner": {{"initial_q": "zero"}}, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig { initial_q: InitialQ::Zero, ..LearnerConfig::recommended() });
    let c =
        Config::from_json(&format!(r#"{{"version": 2, "learner": {{"crystallise": null}}, {}}}"#, phases())).unwrap();
    assert_eq!((c.learner.initial_q, c.learner.crystallise), (InitialQ::Diameter, None));
    let c = Config::from_json(&format!(r#"{{"version": 2, "learner": {{"share": "off"}}, {}}}"#, phases())).unwrap();
    assert_eq!((c.learner.share, c.learner.share_across_completion), (Share::Off, AcrossCompletion::Terminal));
    // A partial crystallisation rule gets the rest from the recommended rule.
    let text = format!(r#"{{"version": 2, "learner": {{"crystallise": {{"improve": 2}}}}, {}}}"#, phases());
    let rule = Config::from_json(&text).unwrap().learner.crystallise.unwrap();
    assert_eq!(rule, Crystallise { improve: 2.0, ..Crystallise::default() });
    // A version-1 document gets the paper's learner.
    let c = Config::from_json(&format!(r#"{{"version": 1, {}}}"#, phases())).unwrap();
    assert_eq!(c.learner, LearnerConfig::paper_literal());
}

#[test]
fn every_version_2_learner_value_reads_back_the_same_and_a_bad_one_is_refused_by_name() {
    let read = |field: &str, json: &str| {
        let text = format!(r#"{{"version": 2, "learner": {{"{field}": {json}}}, {}}}"#, phases());
        let c = Config::from_json(&text);
        if let Ok(c) = &c {
            // Written out whole (a paper's value too: left out it would mean
            // the recommended one), so it reads back the same.
            assert!(c.to_json().contains(&format!(r#""{field}""#)), "{field} {json}: {}", c.to_json());
            assert_eq!(&Config::from_json(&c.to_json()).unwrap(), c, "{field} {json} reads back the same");
        }
        c
    };
    for (json, want) in [
        ("true", AcrossCompletion::Always),
        ("false", AcrossCompletion::Never),
        (r#""terminal""#, AcrossCompletion::Terminal),
    ] {
        assert_eq!(read("share_across_completion", json).unwrap().learner.share_across_completion, want, "{json}");
    }
    for value in [0.0, 0.25, 1.0] {
        let c = read("eta_q_crystallised", &value.to_string()).unwrap();
        assert_eq!(c.learner.eta_q_crystallised, value);
        let c = read("bottom_up_weight_crystallised", &value.to_string()).unwrap();
        assert_eq!(c.learner.bottom_up_weight_crystallised, value);
    }
    for (json, want) in
        [("null", None), (r#""diameter""#, Some(InitialQ::Diameter)), ("-3", Some(InitialQ::Value(-3.0)))]
    {
        assert_eq!(read("initial_q_position_moves", json).unwrap().learner.initial_q_position_moves, want, "{json}");
    }
    for (field, bad, mentions) in [
        ("share_across_completion", r#""sometimes""#, r#"true, false or "terminal""#),
        ("eta_q_crystallised", "1.5", "[0, 1]"),
        ("eta_q_crystallised", "-0.1", "[0, 1]"),
        ("eta_q_crystallised", r#""tenth""#, ""),
        ("bottom_up_weight_crystallised", "1.5", "[0, 1]"),
        ("bottom_up_weight_crystallised", r#""half""#, ""),
        ("initial_q_position_moves", r#""half""#, "diameter"),
        ("initial_q_position_moves", "1e9", "[-1000000, 1000000]"),
        ("initial_q_position_moves", "true", ""),
    ] {
        let e = read(field, bad).unwrap_err();
        assert_eq!(e.field, format!("learner.{field}"), "{bad}: {e:?}");
        assert!(e.message.contains(mentions), "{bad}: {e:?}");
    }
}

#[test]
fn a_version_1_document_with_a_field_beyond_the_paper_is_refused_naming_it() {
    for (field, json) in [
        ("learner.gamma", r#""learner": {"gamma": "diameter"}"#),
        ("learner.initial_q", r#""learner": {"initial_q": -5}"#),
        ("learner.crystallise", r#""learner": {"crystallise": {"window": 50}}"#),
        ("world.walls", r#""world": {"walls": [3]}"#),
        ("learner.share", r#""learner": {"share": "spatial"}"#),
        ("learner.stratify", r#""learner": {"stratify": {}}"#),
        ("learner.share_across_completion", r#""learner": {"share_across_completion": "terminal"}"#),
        ("learner.share_across_completion", r#""learner": {"share_across_completion": false}"#),
        ("learner.eta_q_crystallised", r#""learner": {"eta_q_crystallised": 0.1}"#),
        ("learner.initial_q_position_moves", r#""learner": {"initial_q_position_moves": "zero"}"#),
        ("learner.bottom_up_weight_crystallised", r#""learner": {"bottom_up_weight_crystallised": 0}"#),
        ("learner.position_choices", r#""learner": {"position_choices": "moves"}"#),
    ] {
        let e = Config::from_json(&format!(r#"{{"version": 1, {json}, {}}}"#, phases())).unwrap_err();
        assert_eq!(e.field, field, "{json}: {e:?}");
        assert!(e.message.contains("version 2"), "{json}: {e:?}");
    }
    // The paper's own values are version 1's.
    for json in [
        r#""learner": {"eta_q_crystallised": 1, "bottom_up_weight_crystallised": 1}"#,
        r#""learner": {"share": "off", "initial_q": "zero", "initial_q_position_moves": null}"#,
    ] {
        assert!(Config::from_json(&format!(r#"{{"version": 1, {json}, {}}}"#, phases())).is_ok(), "{json}");
    }
    let e = Config::from_json(&format!(r#"{{{}}}"#, phases())).unwrap_err();
    assert_eq!(e.field, "version");
}

#[test]
fn a_development_version_is_refused_naming_it_and_a_later_one_as_newer() {
    for version in 3..=8 {
        let e = Config::from_json(&format!(r#"{{"version": {version}, {}}}"#, phases())).unwrap_err();
        assert_eq!(e.field, "version", "{e:?}");
        let m = &e.message;
        assert!(m.contains(&format!("got {version}")) && m.contains("development format"), "{e:?}");
        assert!(!m.contains("newer"), "version {version} was made by an older build: {e:?}");
    }
    let e = Config::from_json(&format!(r#"{{"version": 9, {}}}"#, phases())).unwrap_err();
    assert_eq!(e.field, "version");
    assert!(e.message.contains("versions 1 and 2") && e.message.contains("newer"), "{e:?}");
    let e = Config::from_json(&format!(r#"{{"version": 0, {}}}"#, phases())).unwrap_err();
    assert!(e.message.contains("got 0") && !e.message.contains("newer"), "{e:?}");
    // A document built in code is refused alike.
    let c = Config { version: 5, ..presets::preset("eq16").unwrap() };
    assert!(c.validate().unwrap_err().message.contains("development format"));
}

#[test]
fn a_live_edit_beyond_the_paper_upgrades_a_version_1_experiment_to_version_2() {
    let v1 = Config { version: 1, ..presets::preset("eq16").unwrap() };
    assert!(v1.validate().is_ok());
    for learner in [
        LearnerConfig { eta_q_crystallised: 0.1, ..v1.learner.clone() },
        LearnerConfig { share_across_completion: AcrossCompletion::Terminal, ..v1.learner.clone() },
        LearnerConfig { initial_q_position_moves: Some(InitialQ::Zero), ..v1.learner.clone() },
    ] {
        let up = Config { learner: learner.clone(), ..v1.clone() }.upgraded_if_needed();
        assert_eq!((up.version, &up.learner), (2, &learner));
        assert!(up.validate().is_ok());
    }
    // A setting: the recommended one needs version 2, the paper's keeps version 1.
    let up = v1.clone().under(Setting::RECOMMENDED);
    assert_eq!((up.version, up.learner.clone()), (2, LearnerConfig::recommended()));
    assert_eq!(Config::from_json(&up.to_json()).unwrap(), up, "written out and read back");
    assert_eq!(v1.clone().under(Setting::PAPER_LITERAL).version, 1);
    assert_eq!(v1.upgraded_if_needed().version, 1);
}

#[test]
fn a_configuration_is_written_as_version_2_with_every_learner_field_so_it_reads_back_the_same() {
    let c = presets::preset("eq16").unwrap();
    assert_eq!((c.version, CONFIG_VERSION), (2, 2));
    let text = c.to_json();
    assert!(text.contains(r#""version": 2"#), "{text}");
    assert!(text.contains(r#""eta_q_crystallised": 1.0"#), "{text}");
    assert!(text.contains(r#""bottom_up_weight_crystallised": 1.0"#), "{text}");
    assert!(text.contains(r#""initial_q_position_moves": null"#), "{text}");
    assert!(text.contains(r#""initial_q": "zero""#) && text.contains(r#""crystallise": null"#), "{text}");
    // The paper's learner does not share: said, since left out it would.
    assert!(text.contains(r#""share": "off""#) && text.contains(r#""share_across_completion": true"#), "{text}");
    assert_eq!(Config::from_json(&text).unwrap(), c);
    assert_eq!(link::decode(&link::encode(&c)).unwrap(), c);
    // The recommended learner is written out whole too, so it reads back
    // the same whatever the defaults become.
    let rec = Config { learner: LearnerConfig::recommended(), ..c.clone() };
    let text = rec.to_json();
    assert!(text.contains(r#""window": 800"#) && text.contains(r#""share": "spatial""#), "{text}");
    assert_eq!(Config::from_json(&text).unwrap(), rec);
    assert_eq!(link::decode(&link::encode(&rec)).unwrap(), rec);
    // A version-1 configuration is written as version 1 wrote it.
    let v1 = Config { version: 1, ..c };
    let text = v1.to_json();
    assert!(text.contains(r#""version": 1"#) && !text.contains("share") && !text.contains("walls"), "{text}");
    assert_eq!(Config::from_json(&text).unwrap(), v1);
}

#[test]
fn bad_version_2_learner_values_are_refused_naming_the_field() {
    for (json, field, mentions) in [
        (r#"{"initial_q": "warm"}"#, "learner.initial_q", "diameter"),
        (r#"{"gamma": "width"}"#, "learner.gamma", r#"a number in [0, 1) or "diameter""#),
        (r#"{"gamma": 1}"#, "learner.gamma", r#"a number in [0, 1) or "diameter""#),
        (r#"{"gamma": true}"#, "learner.gamma", "diameter"),
        (r#"{"position_choices": "skills"}"#, "learner.position_choices", "moves"),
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

/// An open `w` × `h` eq16-like world of version 2: its start bottom left,
/// blue and green panels in the other bottom and top corners.
fn open_world(w: u32, h: u32, learner: &str) -> Config {
    let (right, top) = (w - 1, (h - 1) * w);
    Config::from_json(&format!(
        r#"{{"version": 2, "world": {{"width": {w}, "height": {h}, "start": 0,
        "configurations": [{{"name": "W", "panels": [{{"cell": {right}, "colour": "blue"}}, {{"cell": {top}, "colour": "green"}}]}}],
        "lights": ["blue"]}}, "learner": {learner}, {}}}"#,
        phases()
    ))
    .unwrap()
}

#[test]
fn a_diameter_discount_is_the_papers_up_to_15_moves_across_and_1_minus_1_5_over_d_beyond() {
    let g = |d| Gamma::Diameter.for_diameter(d);
    assert_eq!([g(0), g(6), g(14), g(15)], [0.9; 4]);
    assert_eq!([g(16), g(20), g(30)], [0.90625, 0.925, 0.95]);
    assert_eq!(Gamma::Value(0.5).for_diameter(30), 0.5, "a number is kept");
    // The recommended learner's; a version-2 document that leaves it out gets it.
    assert_eq!(LearnerConfig::recommended().gamma, Gamma::Diameter);
    assert_eq!(LearnerConfig::paper_literal().gamma, Gamma::Value(0.9));
    let c = open_world(16, 16, "{}");
    assert_eq!(c.learner.gamma, Gamma::Diameter);
    assert!(c.to_json().contains(r#""gamma": "diameter""#));
    assert_eq!(c.world.diameter(), 30);
    // The learner is built with the number; a snapshot holds it and loads.
    let sim = Simulation::new(&c).unwrap();
    assert_eq!(sim.nested().unwrap().model().params.gamma, Gamma::Value(0.95));
    let back = Snapshot::from_json(&Snapshot::new(sim.clone(), None).to_json()).unwrap().simulation;
    assert_eq!(back.checksum(), sim.checksum());
    // Start values use the same γ: D = 30 steps of C + R_FEAT + 1 = 3 each.
    let want = -3.0 * (1.0 - 0.95f64.powi(30)) / (1.0 - 0.95);
    assert!((InitialQ::Diameter.value(&c) - want).abs() < 1e-9, "{}", InitialQ::Diameter.value(&c));
    // Paper-literal keeps 0.9 in the same world.
    let paper = Simulation::new(&c.clone().under(Setting::PAPER_LITERAL)).unwrap();
    assert_eq!(paper.nested().unwrap().model().params.gamma, Gamma::Value(0.9));
}

#[test]
fn a_diameter_discount_follows_walls_drawn_while_the_learner_runs() {
    // 8 × 8 open: 14 moves across, the paper's γ.
    let mut sim = Simulation::new(&open_world(8, 8, "{}")).unwrap();
    sim.run(500);
    assert_eq!(sim.nested().unwrap().model().params.gamma, Gamma::Value(0.9));
    // A wall across row 4 but its last cell: from cell 56 (top left) to 0,
    // 7 + 7 + 7 = 21 moves.
    let mut world = sim.config().world.clone();
    world.walls = (32..39).collect();
    sim.set_world(world).unwrap();
    assert_eq!(sim.config().world.diameter(), 21);
    assert_eq!(sim.nested().unwrap().model().params.gamma, Gamma::Value(1.0 - 1.5 / 21.0));
    sim.check().expect("the learner's γ matches the document's in this world");
    sim.run(500);
    // A number stays what it is.
    let mut fixed = Simulation::new(&open_world(8, 8, r#"{"gamma": 0.8}"#)).unwrap();
    let mut world = fixed.config().world.clone();
    world.walls = (32..39).collect();
    fixed.set_world(world).unwrap();
    assert_eq!(fixed.nested().unwrap().model().params.gamma, Gamma::Value(0.8));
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
