//! The CLI's experiments at scale: `reproduce` writes a report whose figures
//! are well-formed SVG with data in them, identically on any thread count;
//! `sweep` shards cover the sweep and `merge` puts them back; `run --link`
//! runs what a share link describes; bad flags are refused by name.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn nestedq(args: &[&str], threads: Option<&str>) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_nestedq"));
    c.args(args);
    if let Some(t) = threads {
        c.env("RAYON_NUM_THREADS", t);
    }
    c.output().expect("the binary runs")
}

fn ok(args: &[&str]) -> String {
    let o = nestedq(args, None);
    assert!(o.status.success(), "{args:?} failed: {}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

/// A fresh scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("nestedq-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn reproduce(out: &Path, threads: &str) {
    let o =
        nestedq(&["reproduce", "--seeds", "2", "--steps-scale", "0.02", "--out", out.to_str().unwrap()], Some(threads));
    assert!(o.status.success(), "reproduce failed: {}", String::from_utf8_lossy(&o.stderr));
}

/// Points plotted in an SVG: polyline/polygon vertices plus rects and circles
/// (the background rect aside).
fn plotted(doc: &roxmltree::Document) -> usize {
    doc.descendants()
        .map(|n| match n.tag_name().name() {
            "polyline" | "polygon" => n.attribute("points").map_or(0, |p| p.split_whitespace().count()),
            "rect" | "circle" => 1,
            "path" => n.attribute("d").map_or(0, |d| d.matches(['L', 'l']).count()),
            _ => 0,
        })
        .sum::<usize>()
        - 1
}

#[test]
fn reproduce_writes_every_figure_as_well_formed_svg_with_data_and_lists_every_claim() {
    let out = scratch("report");
    reproduce(&out, "2");
    let index = std::fs::read_to_string(out.join("index.md")).unwrap();
    let figures: Vec<&str> = index
        .lines()
        .filter_map(|l| l.strip_prefix("!["))
        .filter_map(|l| l.split("](").nth(1))
        .map(|l| l.trim_end_matches(')'))
        .collect();
    for want in ["fig5", "fig6", "fig7", "fig8a", "nested_vs_flat", "transfer"] {
        assert!(figures.iter().any(|f| f.contains(want)), "no {want} figure in {figures:?}");
    }
    for f in &figures {
        let text = std::fs::read_to_string(out.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{f} is not well-formed XML: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "svg", "{f}");
        let n = plotted(&doc);
        assert!(n >= 20, "{f} plots only {n} points");
    }
    for claim in 1..=8 {
        assert!(index.contains(&format!("\n| {claim} | ")), "claim {claim} missing from the claims table");
    }
    assert!(index.contains("reproduce --seeds 2 --steps-scale 0.02"), "the command is recorded");
    assert!(index.contains("scaled by 0.02"), "the step scale is recorded");
    assert!(index.contains("| Level Down | Command | Comments |"), "trace tables");
    assert!(index.contains("| eq16 (Eq. 16), reset to start after completion (the default) | -0.200 |"));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn reproduce_gives_the_same_report_on_one_and_two_threads() {
    let (a, b) = (scratch("t1"), scratch("t2"));
    reproduce(&a, "1");
    reproduce(&b, "2");
    let strip = |d: &Path| -> String {
        std::fs::read_to_string(d.join("index.md"))
            .unwrap()
            .lines()
            .filter(|l| !l.contains("reproduce --seeds"))
            .collect()
    };
    assert_eq!(strip(&a), strip(&b));
    for e in std::fs::read_dir(&a).unwrap() {
        let name = e.unwrap().file_name();
        if name.to_string_lossy().ends_with(".svg") || name == "claims.json" {
            assert_eq!(
                std::fs::read(a.join(&name)).unwrap(),
                std::fs::read(b.join(&name)).unwrap(),
                "{name:?} differs"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn sweep_shards_merge_back_into_the_whole_sweep() {
    let d = scratch("sweep");
    let p = |n: &str| d.join(n).to_str().unwrap().to_string();
    let base = [
        "sweep",
        "--preset",
        "eq16",
        "--steps",
        "3000",
        "--set",
        "eta_q=0.1,0.2",
        "--set",
        "learner.kappa=0.05",
        "--seeds",
        "3",
    ];
    let whole = ok(&[&base[..], &["--out", &p("all.jsonl")]].concat());
    assert!(whole.is_empty());
    for i in 0..2 {
        ok(&[&base[..], &["--shard", &format!("{i}/2"), "--out", &p(&format!("runs-{i}.jsonl"))]].concat());
    }
    let lines = |n: &str| std::fs::read_to_string(d.join(n)).unwrap().lines().count();
    assert_eq!((lines("all.jsonl"), lines("runs-0.jsonl"), lines("runs-1.jsonl")), (6, 3, 3));
    let table = ok(&["merge", &p("runs-1.jsonl"), &p("runs-0.jsonl"), "--out", &p("merged.jsonl")]);
    assert!(table.contains("learner.eta_q=0.1 learner.kappa=0.05 | 3 |"), "{table}");
    assert!(table.contains("learner.eta_q=0.2 learner.kappa=0.05 | 3 |"), "{table}");
    assert!(!table.contains("missing"), "{table}");
    // Every group states both figures' IQM and median with intervals, and the
    // table how they were resampled; the same files give the same intervals,
    // in any order; the count and seed given are the ones stated.
    let rows: Vec<&str> = table.lines().filter(|l| l.starts_with("| learner.")).collect();
    assert_eq!(rows.len(), 2, "{table}");
    assert!(rows.iter().all(|r| r.matches("IQM ").count() == 2 && r.matches("; median ").count() == 2), "{table}");
    assert!(table.contains("10000 resamples, seed 0."), "{table}");
    assert_eq!(ok(&["merge", &p("runs-1.jsonl"), &p("runs-0.jsonl")]), table, "the same files twice");
    assert_eq!(ok(&["merge", &p("runs-0.jsonl"), &p("runs-1.jsonl")]), table, "the files in another order");
    let seeded = ok(&["merge", &p("all.jsonl"), "--resamples", "500", "--bootstrap-seed", "9"]);
    assert!(seeded.contains("500 resamples, seed 9."), "{seeded}");
    let mut all: Vec<String> =
        std::fs::read_to_string(d.join("all.jsonl")).unwrap().lines().map(String::from).collect();
    let merged: Vec<String> =
        std::fs::read_to_string(d.join("merged.jsonl")).unwrap().lines().map(String::from).collect();
    all.sort_by_key(|l| serde_json::from_str::<serde_json::Value>(l).unwrap()["index"].as_u64());
    let parse =
        |v: &[String]| v.iter().map(|l| serde_json::from_str::<serde_json::Value>(l).unwrap()).collect::<Vec<_>>();
    assert_eq!(parse(&all), parse(&merged), "sharded and merged = the whole sweep");
    let one = ok(&["merge", &p("runs-0.jsonl")]);
    assert!(one.contains("3 run(s) missing: 1, 3, 5"), "{one}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn sweep_first_seed_runs_seeds_from_it_and_each_line_is_run_json_of_that_seed() {
    let link = ok(&["link", "--preset", "eq16", "--steps", "2000", "--seed", "41"]);
    let link = link.trim();
    // The page's own parameters after `&` are outside the experiment.
    let page_link = format!("http://127.0.0.1/#{link}&seeds=3");
    let out = ok(&["sweep", "--link", &page_link, "--first-seed", "41", "--seeds", "3"]);
    let lines: Vec<serde_json::Value> = out.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(
        lines.iter().map(|l| (l["index"].as_u64(), l["seed"].as_u64())).collect::<Vec<_>>(),
        [(Some(0), Some(41)), (Some(1), Some(42)), (Some(2), Some(43))]
    );
    for l in &lines {
        let seed = l["seed"].to_string();
        let run: serde_json::Value =
            serde_json::from_str(&ok(&["run", "--link", link, "--seed", &seed, "--json"])).unwrap();
        assert_eq!(run["checksum"], l["checksum"], "seed {seed}");
    }
}

#[test]
fn run_link_runs_the_experiment_the_link_describes() {
    let link = ok(&["config", "--preset", "eq16", "--link"]);
    let link = link.trim();
    assert!(link.starts_with("v1."));
    let from_link =
        ok(&["run", "--link", &format!("http://localhost:8000/#{link}"), "--steps", "5000", "--seed", "3", "--json"]);
    let from_preset = ok(&["run", "--preset", "eq16", "--steps", "5000", "--seed", "3", "--json"]);
    assert_eq!(from_link, from_preset);
    let bad = nestedq(&["run", "--link", "v1.@@@"], None);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--link"));
}

#[test]
fn bad_flags_are_refused_naming_the_flag_and_range() {
    let cases: [(&[&str], &[&str]); 17] = [
        (
            &["sweep", "--steps", "100", "--first-seed", "9007199254740990", "--seeds", "3"],
            &["--first-seed", "at most 9007199254740989", "2^53"],
        ),
        (&["reproduce", "--first-seed", "9007199254740991", "--seeds", "2"], &["--first-seed", "2^53"]),
        (&["sweep", "--steps", "100", "--shard", "3/2"], &["--shard", "[0, 1]"]),
        (&["sweep", "--steps", "100", "--shard", "0/0"], &["--shard", "≥ 1"]),
        (&["sweep", "--steps", "100", "--seeds", "0"], &["--seeds", "1..=100000"]),
        (&["reproduce", "--seeds", "0"], &["--seeds", "1..=10000"]),
        (&["reproduce", "--steps-scale", "0"], &["--steps-scale", "(0, 10]"]),
        (&["merge", "--resamples", "0", "/nonexistent/runs.jsonl"], &["--resamples", "1..=1000000"]),
        (&["merge", "--resamples", "1000001", "/nonexistent/runs.jsonl"], &["--resamples", "1..=1000000"]),
        (&["sweep", "--steps", "100", "--set", "learner.nope=1"], &["--set", "learner.nope", "no such setting"]),
        (&["sweep", "--steps", "100", "--set", "gamma=2"], &["--set", "learner.gamma", "[0, 1)"]),
        // Hostile files and values: bounded reads, fields named.
        (&["run", "--config", "/dev/zero"], &["/dev/zero", "larger than 524288 bytes"]),
        (&["run", "--config", "/nonexistent/x.json"], &["/nonexistent/x.json"]),
        (&["run", "--link", "v1.<script>"], &["--link", "link: ", "base64"]),
        (&["run", "--link", "v7.AAAA"], &["--link", "newer playground"]),
        (&["run", "--seed", "9007199254740992", "--steps", "10"], &["seed", "9007199254740991"]),
        (&["run", "--seed=-1"], &["--seed", "-1"]),
    ];
    for (args, wants) in cases {
        let o = nestedq(args, None);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?} succeeded");
        assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
        for w in wants {
            assert!(err.contains(w), "{args:?}: {err} does not name {w}");
        }
    }
}

#[test]
fn link_prints_a_link_that_run_link_replays_exactly() {
    let checksum = |out: &str| -> String {
        let v: serde_json::Value = serde_json::from_str(out).expect("run --json prints JSON");
        v["checksum"].as_str().expect("a checksum").to_string()
    };
    let args = ["--preset", "transfer", "--steps", "30000", "--seed", "7"];
    let link = ok(&[&["link"][..], &args[..], &["--base", "https://example.org/play/"]].concat());
    let link = link.trim();
    assert!(link.starts_with("https://example.org/play/#v1."), "{link}");
    let direct = ok(&[&["run"][..], &args[..], &["--json"]].concat());
    let replayed = ok(&["run", "--link", link, "--json"]);
    assert_eq!(checksum(&replayed), checksum(&direct), "the link replays a different run");

    // Without a base (none is published yet) it prints the bare payload, says
    // so on stderr, and that payload replays too.
    let o = nestedq(&[&["link"][..], &args[..]].concat(), None);
    assert!(o.status.success());
    let bare = String::from_utf8(o.stdout).unwrap();
    assert!(bare.starts_with("v1."), "{bare}");
    assert!(String::from_utf8_lossy(&o.stderr).contains("--base"));
    assert_eq!(checksum(&ok(&["run", "--link", bare.trim(), "--json"])), checksum(&direct));
}

#[test]
fn version_names_the_commit_and_links_carry_it_beside_the_configuration() {
    let v = ok(&["--version"]);
    assert_eq!(v.trim(), format!("nestedq {}", nestedq::version::TAG));
    assert!(nestedq::version::TAG.starts_with(&format!("{}+", env!("CARGO_PKG_VERSION"))));
    let link = ok(&["link", "--preset", "eq16", "--steps", "2000"]);
    let link = link.trim();
    assert!(link.ends_with(&format!("~{}", nestedq::version::TAG)), "{link}");
    let run = |l: &str| {
        let o = nestedq(&["run", "--link", l, "--json"], None);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        (String::from_utf8(o.stdout).unwrap(), String::from_utf8(o.stderr).unwrap())
    };
    let (same, quiet) = run(link);
    assert!(!quiet.contains("made by engine"), "{quiet}");
    // Another engine's tag, or none (a link from before tags): the same run;
    // only the other engine is noted.
    let body = link.split_once('~').unwrap().0;
    let (other, note) = run(&format!("{body}~0.0.1+0000000"));
    assert_eq!(other, same);
    assert!(note.contains("made by engine 0.0.1+0000000"), "{note}");
    let (old, quiet) = run(body);
    assert_eq!(old, same);
    assert!(!quiet.contains("made by engine"), "{quiet}");
}

#[test]
fn link_refuses_a_base_that_is_not_a_page_address() {
    for base in ["ftp://example.org/", "example.org", "https://example.org/#v1.x", "https://exa mple.org/"] {
        let o = nestedq(&["link", "--preset", "eq16", "--base", base], None);
        assert!(!o.status.success(), "--base {base} was accepted");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("--base"), "the error does not name --base: {err}");
    }
}

#[test]
fn reproduce_beyond_measures_every_world_under_every_setting_and_claim_7() {
    let out = scratch("beyond");
    let o = nestedq(
        &["reproduce", "--beyond", "--seeds", "2", "--steps-scale", "0.01", "--out", out.to_str().unwrap()],
        Some("2"),
    );
    assert!(o.status.success(), "reproduce --beyond failed: {}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("beyond.json")).unwrap()).unwrap();
    let rows = json["rows"].as_array().unwrap();
    let settings = nestedq::config::Setting::ALL.len();
    let worlds = nestedq::experiments::beyond::World::ALL.len();
    assert_eq!(rows.len(), worlds * settings, "every world × every setting");
    for r in rows {
        assert_eq!(r["seeds"], 2);
        let steps: Vec<f64> = r["steps"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        assert!(steps[0] <= steps[1] && steps[1] <= steps[2] && steps[2] <= 300_000.0, "{r}");
    }
    assert_eq!(json["seeds"].as_array().unwrap().len(), worlds * settings * 2, "every (world, setting, seed)");
    for o in json["seeds"].as_array().unwrap() {
        let large = ["FourRooms", "Rooms12x12", "Rooms16x16"].iter().any(|w| o["world"] == *w);
        let want = if large && o["setting"] == "paper-literal" { 50_000 } else { 300_000 };
        assert_eq!(o["budget"], want, "{o}");
    }
    assert_eq!(json["schedule"]["budget"], 300_000, "30 M scaled by 0.01");
    let claim_7 = json["claim_7"].as_array().unwrap();
    assert_eq!(claim_7.len(), settings);
    assert!(claim_7.iter().all(|c| c["seeds"] == 2));
    let md = std::fs::read_to_string(out.join("beyond.md")).unwrap();
    assert!(md.contains("| 8×8 | paper-literal |") && md.contains("| rooms (8×8, walls) | recommended |"));
    assert!(
        md.contains("| four-rooms (11×11) | recommended |")
            && md.contains("| four rooms, 12×12 | paper-literal |")
            && md.contains("| four rooms, 16×16 | recommended |")
    );
    assert!(md.contains("## Claim 7"));
    assert!(md.contains("reproduce --beyond --seeds 2"), "the command is recorded");
    let svg = std::fs::read_to_string(out.join("beyond_steps_to_threshold.svg")).unwrap();
    let doc = roxmltree::Document::parse(&svg).expect("the figure is well-formed SVG");
    assert!(plotted(&doc) >= 20, "a dot per seed: {} points", plotted(&doc));
    assert!(md.contains("(beyond_steps_to_threshold.svg)"), "the report shows the figure");
}

#[test]
fn reproduce_beyond_refuses_a_setting_since_it_measures_both() {
    let o = nestedq(&["reproduce", "--beyond", "--setting", "recommended"], None);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--setting") && err.contains("--beyond"), "{err}");
}

#[test]
#[cfg(target_os = "linux")]
fn a_full_disk_on_stdout_is_an_error_naming_it_not_a_panic() {
    let o = Command::new(env!("CARGO_BIN_EXE_nestedq"))
        .args(["config", "--preset", "rooms"])
        .stdout(std::fs::File::create("/dev/full").unwrap())
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.starts_with("error: writing to stdout: No space left on device"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_reader_that_stops_early_ends_the_output_quietly() {
    // Far more output than a pipe buffers (each line is a whole run summary),
    // read by nobody: the write fails with a broken pipe.
    let mut child = Command::new(env!("CARGO_BIN_EXE_nestedq"))
        .args(["sweep", "--preset", "eq16", "--steps", "1", "--seeds", "300"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn sweep_values_may_be_json_with_commas_of_their_own() {
    let out = ok(&[
        "sweep",
        "--preset",
        "eq16",
        "--steps",
        "200",
        "--seeds",
        "1",
        "--set",
        r#"stratify={"window":20,"reach":0.9,"keep":0.5},null"#,
    ]);
    let lines: Vec<serde_json::Value> = out.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    assert_eq!(lines.len(), 2, "two values of one axis: {out}");
    assert_eq!(lines[0]["settings"]["learner.stratify"]["window"], 20, "a bare learner field name expands");
    assert_eq!(lines[1]["settings"]["learner.stratify"], serde_json::Value::Null);
}

/// The examples of a document: every block opened by a line "```" whose next
/// line is "$ nestedq <args>", with the lines it shows up to its "..." or its
/// end.
fn doc_examples(doc: &str) -> Vec<(String, Vec<String>)> {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(doc)).unwrap();
    text.split("```\n$ nestedq ")
        .skip(1)
        .map(|block| {
            let (command, shown) = block.split_once('\n').unwrap();
            let shown = shown.lines().take_while(|l| *l != "..." && *l != "```").map(String::from).collect();
            (command.to_string(), shown)
        })
        .collect()
}

/// Each `$ nestedq …` example of the README and the user guide shows the
/// lines the binary prints (up to its `...`): a user who types it sees that.
#[test]
fn the_documents_examples_are_what_the_binary_prints() {
    for (doc, at_least) in [("README.md", 1), ("docs/guide.md", 1)] {
        let examples = doc_examples(doc);
        assert!(examples.len() >= at_least, "{doc} has {} `$ nestedq` examples", examples.len());
        for (command, shown) in examples {
            assert!(shown.len() >= 3, "{doc}: `nestedq {command}` shows its output: {shown:?}");
            let args: Vec<&str> = command.split_whitespace().collect();
            let printed = ok(&args);
            let printed: Vec<&str> = printed.lines().take(shown.len()).collect();
            assert_eq!(printed, shown, "{doc}: `nestedq {command}` differs from what it prints");
        }
    }
}
