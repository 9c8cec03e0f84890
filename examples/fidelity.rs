//! Measures how often the paper's trace shapes (Tables 1–4) emerge under the
//! defaults and under each learner variant (docs/DESIGN.md §5), over many seeds. Its output is the
//! table in docs/notebook/2026-12-13-fidelity-notes.md (summed up in docs/DESIGN.md §5):
//!
//!     cargo run --release --example fidelity -- 20
use nestedq::config::{BottomUpIn, Config, Discount, ExternalReward};
use nestedq::shapes;
use nestedq::world::Placement;
use nestedq::{presets, summary};

/// A change to the default configuration, by name.
type Variant = (&'static str, Box<dyn Fn(&mut Config) + Sync>);

fn variants() -> Vec<Variant> {
    vec![
        ("defaults (SMDP, mask stack, B of skills in Eq. 8, w_B 2)", Box::new(|_c: &mut Config| {})),
        (
            "B of every choice in Eq. 8, w_B 1 (the first reading of the paper)",
            Box::new(|c: &mut Config| {
                c.learner.bottom_up_in = BottomUpIn::All;
                c.learner.bottom_up_weight = 1.0;
            }),
        ),
        ("B of every choice in Eq. 8, w_B 2", Box::new(|c: &mut Config| c.learner.bottom_up_in = BottomUpIn::All)),
        ("B of skills, w_B 1", Box::new(|c: &mut Config| c.learner.bottom_up_weight = 1.0)),
        ("self-invocation allowed", Box::new(|c: &mut Config| c.learner.mask_stack = false)),
        ("w_B = 0", Box::new(|c: &mut Config| c.learner.bottom_up_weight = 0.0)),
        ("paper's γ per decision", Box::new(|c: &mut Config| c.learner.discount = Discount::PerDecision)),
        ("r_EXT at every level", Box::new(|c: &mut Config| c.learner.external_reward = ExternalReward::EveryLevel)),
        ("reset to a random cell", Box::new(|c: &mut Config| c.world.after_completion = Placement::Random)),
    ]
}

fn main() {
    let mut args = std::env::args().skip(1);
    let seeds: u64 = args.next().map_or(20, |s| s.parse().expect("seed count"));
    let steps: Option<u64> = args.next().map(|s| s.parse().expect("steps"));
    let only: Option<String> = args.next();
    // Extra settings for exploring: NQ_SET="learner.kappa=0.05,learner.bottom_up_weight=2"
    let extra: Vec<(String, String)> = std::env::var("NQ_SET")
        .unwrap_or_default()
        .split(',')
        .filter(|s| !s.is_empty())
        .map(|kv| {
            let (k, v) = kv.split_once('=').expect("key=value");
            (k.to_string(), v.to_string())
        })
        .collect();
    println!(
        "| setting | greedy reward/step (mean, min) | B argmax Q9/Q10 | all 4 traces functional | functional traces | exact Q11/Q25 traces | depth-2 sequences (most common) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (name, apply) in variants() {
        if only.as_deref().is_some_and(|o| !name.contains(o)) {
            continue;
        }
        let results: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..2u64)
                .map(|k| {
                    let apply = &apply;
                    let extra = &extra;
                    s.spawn(move || {
                        (1..=seeds)
                            .filter(|seed| seed % 2 == k)
                            .map(|seed| {
                                let mut c = presets::preset("eq16").unwrap();
                                c.seed = seed;
                                if let Some(n) = steps {
                                    c.phases[0].steps = n;
                                }
                                apply(&mut c);
                                for (k, v) in extra {
                                    c = c.with_setting(k, v).unwrap_or_else(|e| panic!("NQ_SET: {e}"));
                                }
                                summary::run(&c).unwrap().1
                            })
                            .collect::<Vec<_>>()
                    })
                })
                .collect();
            handles.into_iter().flat_map(|h| h.join().unwrap()).collect()
        });
        let n = results.len() as f64;
        let greedy: Vec<f64> = results.iter().map(|r| r.greedy_reward_per_step).collect();
        let mean = greedy.iter().sum::<f64>() / n;
        let min = greedy.iter().cloned().fold(f64::INFINITY, f64::min);
        let bu = results
            .iter()
            .filter(|r| r.bottom_up.as_ref().is_some_and(|b| b.blue.argmax == 9 && b.green.argmax == 10))
            .count();
        let all4 = results.iter().filter(|r| shapes::functional_count(r) == 4).count();
        let func: usize = results.iter().map(shapes::functional_count).sum();
        let exact: usize = results.iter().map(shapes::exact_count).sum();
        let mut seqs = std::collections::BTreeMap::<String, usize>::new();
        for r in &results {
            for t in r.traces.iter().flatten() {
                *seqs.entry(format!("Q{} {}: {}", t.top, t.world, shapes::second_level_text(t))).or_default() += 1;
            }
        }
        let mut seqs: Vec<_> = seqs.into_iter().collect();
        seqs.sort_by_key(|s| std::cmp::Reverse(s.1));
        let top: Vec<String> = seqs.iter().take(4).map(|(s, k)| format!("{s} ×{k}")).collect();
        println!(
            "| {name} | {mean:.3}, {min:.3} | {bu}/{} | {all4}/{} | {func}/{} | {exact}/{} | {} |",
            results.len(),
            results.len(),
            4 * results.len(),
            4 * results.len(),
            top.join("; ")
        );
    }
}
