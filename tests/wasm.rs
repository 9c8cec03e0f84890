//! The browser boundary, tested in headless Chromium (wasm-bindgen-test):
//! `make test` runs it with `cargo test --target wasm32-unknown-unknown`.
#![cfg(target_arch = "wasm32")]

use nestedq::wasm::{
    Playground, decode_link, encode_link, learner_settings, limits, preset_json, preset_names, validate_config,
};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

include!("common/checksums.rs");

wasm_bindgen_test_configure!(run_in_browser);

fn preset(name: &str, seed: u64) -> String {
    let mut c: serde_json::Value = serde_json::from_str(&preset_json(name).unwrap()).unwrap();
    c["seed"] = seed.into();
    c.to_string()
}

/// The preset as a version-1 document (the paper-literal learner, no walls),
/// which the checksums of tests/common/checksums.rs were taken from.
fn version_1(name: &str, seed: u64) -> String {
    let mut c: serde_json::Value = serde_json::from_str(&preset(name, seed)).unwrap();
    c["version"] = 1.into();
    for (section, field) in [("learner", "initial_q"), ("learner", "crystallise"), ("world", "walls")] {
        c[section].as_object_mut().unwrap().remove(field);
    }
    c.to_string()
}

fn get(v: &JsValue, key: &str) -> JsValue {
    js_sys::Reflect::get(v, &key.into()).unwrap()
}

fn message(e: JsValue) -> String {
    js_sys::Error::from(e).message().into()
}

#[wasm_bindgen_test]
fn the_same_seed_gives_the_native_checksum() {
    let mut p = Playground::new(&version_1("eq16", 7)).unwrap();
    p.run(20_000);
    assert_eq!(p.steps(), 20_000.0);
    assert_eq!(p.checksum(), format!("{EQ16_SEED7_20K:016x}"));

    // rooms as the preset writes it (version 2), and without its learner
    // section (the recommended learner, the same run).
    let rooms: serde_json::Value = serde_json::from_str(&preset("rooms", 7)).unwrap();
    let mut r = Playground::new(&rooms.to_string()).unwrap();
    r.run(20_000);
    assert_eq!(r.checksum(), format!("{ROOMS_SEED7_20K:016x}"));
    let mut bare = rooms.clone();
    bare.as_object_mut().unwrap().remove("learner");
    let mut r = Playground::new(&bare.to_string()).unwrap();
    r.run(20_000);
    assert_eq!(r.checksum(), format!("{ROOMS_SEED7_20K:016x}"), "without a learner section");

    let mut c: serde_json::Value = serde_json::from_str(&version_1("transfer", 3)).unwrap();
    c["learner"]["kind"] = "flat".into();
    let mut f = Playground::new(&c.to_string()).unwrap();
    f.run(12_345);
    f.run(20_000 - 12_345);
    assert_eq!(f.checksum(), format!("{FLAT_TRANSFER_SEED3_20K:016x}"));
}

#[wasm_bindgen_test]
fn links_round_trip_and_rebuild_the_same_run() {
    let config = preset("routes", 42);
    let link = encode_link(&config).unwrap();
    let back: serde_json::Value = serde_json::from_str(&decode_link(&format!("#{link}")).unwrap()).unwrap();
    assert_eq!(back, serde_json::from_str::<serde_json::Value>(&config).unwrap());
    let mut a = Playground::new(&config).unwrap();
    let mut b = Playground::from_link(&format!("http://127.0.0.1:8000/#{link}")).unwrap();
    assert_eq!(a.link(), link);
    a.run(3_000);
    b.run(3_000);
    assert_eq!(a.checksum(), b.checksum());
    let e = Playground::from_link("v1.garbage!").err().expect("a bad link is refused");
    assert!(message(e.into()).starts_with("link: "));
}

#[wasm_bindgen_test]
fn rules_learner_and_world_change_live_without_forgetting() {
    let mut p = Playground::new(&preset("eq16", 1)).unwrap();
    p.run(5_000);
    let before = p.invocations().to_vec();
    let eq18: serde_json::Value = serde_json::from_str(&preset("eq18", 1)).unwrap();
    p.set_rules(&eq18["phases"][0]["rules"].to_string()).unwrap();
    assert_eq!(p.steps(), 5_000.0, "a rule edit keeps the step count");
    assert_eq!(p.invocations().to_vec(), before, "and everything counted");
    let cfg: serde_json::Value = serde_json::from_str(&p.config_json()).unwrap();
    assert_eq!(cfg["phases"][0]["rules"], eq18["phases"][0]["rules"]);

    let mut learner = cfg["learner"].clone();
    learner["kappa"] = 0.05.into();
    p.set_learner(&learner.to_string()).unwrap();
    learner["eta_q"] = 7.into();
    let e = message(p.set_learner(&learner.to_string()).err().unwrap().into());
    assert!(e.contains("learner.eta_q"), "{e}");

    let mut world = cfg["world"].clone();
    world["configurations"][0]["panels"][0]["cell"] = 4.into();
    p.set_world(&world.to_string()).unwrap();
    let view = p.world_view();
    let floors = get(&get(&view, "floors"), "0");
    assert_eq!(
        get(&floors, "4").as_string().unwrap(),
        world["configurations"][0]["panels"][0]["colour"].as_str().unwrap()
    );
    world["width"] = 4.into();
    let e = message(p.set_world(&world.to_string()).err().unwrap().into());
    assert!(e.starts_with("world.width"), "{e}");
    p.run(1_000);
    assert_eq!(p.steps(), 6_000.0);
    let e = message(p.set_rules("{\"rules\": 3}").err().unwrap().into());
    assert!(e.starts_with("rules"), "{e}");
}

#[wasm_bindgen_test]
fn every_view_reads() {
    let mut p = Playground::new(&preset("eq16", 2)).unwrap();
    p.set_compare_flat(true).unwrap();
    p.run(30_000);
    assert_eq!(p.flat_steps(), Some(30_000.0));
    assert!(p.flat_reward_sum().unwrap() < 0.0);

    let view = p.world_view();
    assert_eq!(get(&view, "width").as_f64(), Some(5.0));
    assert!(js_sys::Array::from(&get(&view, "path")).length() >= 1);
    let stack = js_sys::Array::from(&get(&view, "stack"));
    assert!(stack.length() >= 1, "at least the last primitive is shown");

    let choices = js_sys::Array::from(&p.choices());
    let nc = choices.length();
    assert_eq!(nc, 26);
    let perf = p.performance().to_vec();
    assert_eq!(perf.len() % nc as usize, 0);
    assert!(perf.iter().any(|v| v.is_finite()));
    assert!(p.performance_width() >= 1.0);

    let b = p.bottom_up(1, 0, 0).unwrap().to_vec();
    assert_eq!(b.len(), nc as usize);
    assert_eq!(p.available(1, 0, 0).unwrap().length(), nc);
    assert!(p.bottom_up(3, 0, 0).is_err());

    let s = p.structure(2_000).unwrap();
    assert!(js_sys::Array::from(&get(&s, "edges")).length() > 0);
    let t = p.trace(9, 0, 0, p.default_trace_light(9)).unwrap();
    assert!(get(&t, "table").as_string().unwrap().starts_with("Level Down"));
    assert!(js_sys::Array::from(&get(&t, "cells")).length() >= 1);
    assert!(p.trace(99, 0, 0, 0).is_err());
    let pol = js_sys::Array::from(&p.policy(9, 1, 0).unwrap());
    assert_eq!(pol.length(), 15);
    assert!(p.greedy_reward_per_step(1_000).is_finite());
    assert!((p.optimum_reward_per_step().unwrap() + 0.2).abs() < 1e-6);

    let snap = p.snapshot();
    let mut q = Playground::from_snapshot(&snap).unwrap();
    p.run(2_000);
    q.run(2_000);
    assert_eq!(p.checksum(), q.checksum(), "a snapshot continues exactly");
    assert!(Playground::from_snapshot("{}").is_err());

    assert_eq!(preset_names(), nestedq::presets::PRESETS.map(String::from));
    assert_eq!(get(&limits(), "max_side").as_f64(), Some(16.0));
    assert!(validate_config("{\"version\": 1}").is_err());
    p.reset_learner();
    assert_eq!(p.steps(), 0.0);
    p.reset_world();
    assert_eq!(get(&p.world_view(), "position").as_f64(), get(&p.world_view(), "start").as_f64());
}

#[wasm_bindgen_test]
fn walls_free_cells_settings_and_crystallisation_read() {
    let rooms: serde_json::Value = serde_json::from_str(&preset("rooms", 2)).unwrap();
    let mut p = Playground::new(&rooms.to_string()).unwrap();
    let walls: Vec<f64> =
        js_sys::Array::from(&get(&p.world_view(), "walls")).iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(walls, [4.0, 12.0, 20.0, 36.0, 44.0, 52.0, 60.0]);
    let free = p.free_cells().to_vec();
    assert_eq!(free.len(), 57);
    assert!(free.contains(&56) && free.contains(&28) && !free.contains(&4));
    assert_eq!(p.setting().as_deref(), Some("recommended"));
    assert!(p.initial_q() < -1.0);
    assert_eq!(p.initial_q_position_moves(), 0.0, "recommended: the position skills' moves from 0");
    p.run(1_000);
    let c = p.crystal();
    assert_eq!(get(&c, "threshold").as_f64(), Some(0.05));
    let skills = js_sys::Array::from(&get(&c, "skills"));
    assert_eq!(skills.length(), 70);
    assert_eq!(get(&skills.get(0), "choice").as_f64(), Some(5.0), "the first skill is choice 5");
    assert!(js_sys::Array::is_array(&get(&c, "log")));

    // A version-1 experiment given the recommended learner's fields becomes version 2.
    let mut v1 = Playground::new(&version_1("eq16", 1)).unwrap();
    assert_eq!(v1.setting().as_deref(), Some("paper-literal"));
    assert_eq!((v1.initial_q(), v1.initial_q_position_moves()), (0.0, 0.0));
    assert!(v1.crystal().is_null(), "crystallisation off");
    assert_eq!(v1.free_cells().length(), 15);
    let settings = js_sys::Array::from(&learner_settings());
    let names: Vec<String> = settings.iter().map(|s| get(&s, "name").as_string().unwrap()).collect();
    assert_eq!(names, ["paper-literal", "recommended"]);
    assert!(get(&settings.get(1), "about").as_string().unwrap().contains("version-2"), "each row says what it is");
    assert_eq!(get(&settings.get(1), "share").as_string().as_deref(), Some("spatial"));
    assert_eq!(get(&settings.get(1), "share_across_completion").as_string().as_deref(), Some("terminal"));
    assert_eq!(get(&settings.get(1), "eta_q_crystallised").as_f64(), Some(0.1));
    assert_eq!(get(&get(&settings.get(1), "crystallise"), "window").as_f64(), Some(800.0));
    assert_eq!(get(&get(&settings.get(1), "crystallise"), "fade").as_f64(), Some(0.85));
    assert_eq!(get(&settings.get(1), "initial_q_position_moves").as_string().as_deref(), Some("zero"));
    assert_eq!(get(&settings.get(1), "bottom_up_weight_crystallised").as_f64(), Some(0.25));
    assert_eq!(get(&settings.get(1), "initial_q").as_string().as_deref(), Some("diameter"));
    assert_eq!(get(&settings.get(1), "gamma").as_string().as_deref(), Some("diameter"));
    assert_eq!(get(&settings.get(0), "gamma").as_f64(), Some(0.9));
    assert_eq!(get(&settings.get(1), "position_choices").as_string().as_deref(), Some("all"));
    assert_eq!(get(&settings.get(0), "share").as_string().as_deref(), Some("off"));
    assert_eq!(get(&settings.get(0), "share_across_completion").as_bool(), Some(true));
    assert_eq!(get(&settings.get(0), "initial_q").as_string().as_deref(), Some("zero"));
    assert!(get(&settings.get(0), "crystallise").is_null());
    // The recommended fields, given to the version-1 experiment live.
    let mut learner: serde_json::Value =
        serde_json::from_str::<serde_json::Value>(&v1.config_json()).unwrap()["learner"].clone();
    let recommended = js_sys::Object::from(settings.get(1));
    for key in js_sys::Object::keys(&recommended).iter() {
        let field = key.as_string().unwrap();
        if field == "name" || field == "about" {
            continue;
        }
        learner[&field] =
            serde_json::from_str(&js_sys::JSON::stringify(&get(&recommended, &field)).unwrap().as_string().unwrap())
                .unwrap();
    }
    v1.set_learner(&learner.to_string()).unwrap();
    assert_eq!(v1.setting().as_deref(), Some("recommended"));
    let now: serde_json::Value = serde_json::from_str(&v1.config_json()).unwrap();
    assert_eq!(now["version"], 2);
    let back: serde_json::Value = serde_json::from_str(&decode_link(&v1.link()).unwrap()).unwrap();
    assert_eq!(back["learner"], now["learner"]);
}
