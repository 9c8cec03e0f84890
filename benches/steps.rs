//! Primitive steps per second: the nested learner and the flat baseline on
//! `eq16`, each after 200,000 steps of training (so the hierarchy exists),
//! and a plain hand-written flat Q-learning loop on the same world as the
//! in-process baseline docs/guide.md "Speed" quotes ratios against. Then
//! the nested learner under both settings side by side on the 8 × 8
//! "opposite free" world and on `four-rooms` (issue 27: recommended over
//! paper-literal per step), each after 200,000 steps; and the recommended
//! learner on `four-rooms` with f32 and with f64 tables.
//!
//!     cargo bench --bench steps
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nestedq::config::{Config, LearnerKind, Setting};
use nestedq::{Simulation, presets};
use std::hint::black_box;

const BATCH: u64 = 100_000;

fn trained(kind: LearnerKind) -> Simulation {
    let mut c = presets::preset("eq16").unwrap();
    c.learner.kind = kind;
    let mut sim = Simulation::new(&c).unwrap();
    sim.run(200_000);
    sim
}

/// The reference point: ε-free greedy-with-counter flat Q-learning written
/// inline over arrays, no engine types (what "a plain hand-written flat Q
/// loop" means in the issue).
fn plain_flat_loop(
    q: &mut [f64; 135 * 5],
    pos: &mut usize,
    light: &mut usize,
    config: &mut usize,
    rng: &mut u64,
    steps: u64,
) -> f64 {
    let mut total = 0.0;
    for _ in 0..steps {
        let floor = |c: usize, p: usize| match (c, p) {
            (0, 0) | (1, 14) => 2,
            (0, 14) | (1, 0) => 1,
            _ => 0,
        };
        let x = ((*light + 1) * 3 + floor(*config, *pos)) * 15 + *pos;
        *rng ^= *rng << 13;
        *rng ^= *rng >> 7;
        *rng ^= *rng << 17;
        let a = if rng.is_multiple_of(10) {
            (*rng >> 8) as usize % 5
        } else {
            let row = &q[x * 5..x * 5 + 5];
            (0..5).fold(0, |b, i| if row[i] > row[b] { i } else { b })
        };
        let (col, r) = (*pos % 5, *pos / 5);
        *pos = match a {
            0 if r < 2 => *pos + 5,
            1 if r > 0 => *pos - 5,
            2 if col > 0 => *pos - 1,
            3 if col < 4 => *pos + 1,
            _ => *pos,
        };
        let f = floor(*config, *pos);
        let reward = match (*light, f) {
            (0, 1) => 2.0,
            (1, 2) => 4.0,
            _ => -1.0,
        };
        let done = (*light == 0 && f == 1) || (*light == 1 && f == 2);
        let xa = ((*light + 1) * 3 + f) * 15 + *pos;
        if done {
            *light ^= 1;
            *config = (*rng >> 20) as usize & 1;
            *pos = 10;
        }
        let xn = if done { ((*light + 1) * 3 + floor(*config, *pos)) * 15 + *pos } else { xa };
        let next = q[xn * 5..xn * 5 + 5].iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        q[x * 5 + a] += 0.2 * (reward + 0.9 * next - q[x * 5 + a]);
        total += reward;
    }
    total
}

fn steps(c: &mut Criterion) {
    let mut g = c.benchmark_group("steps");
    g.throughput(Throughput::Elements(BATCH));
    g.sample_size(20);
    let mut q = [0.0; 135 * 5];
    let (mut pos, mut light, mut config, mut rng) = (10, 0, 0, 0x9E37_79B9_7F4A_7C15u64);
    g.bench_function("plain_flat_loop", |b| {
        b.iter(|| black_box(plain_flat_loop(&mut q, &mut pos, &mut light, &mut config, &mut rng, BATCH)))
    });
    let mut flat = trained(LearnerKind::Flat);
    g.bench_function("flat", |b| b.iter(|| flat.run(black_box(BATCH))));
    let mut nested = trained(LearnerKind::Nested);
    g.bench_function("nested", |b| b.iter(|| nested.run(black_box(BATCH))));
    g.finish();
}

fn trained_under(mut c: Config, setting: Setting) -> Simulation {
    c.seed = 1;
    let mut sim = Simulation::new(&c.under(setting)).unwrap();
    sim.run(200_000);
    sim
}

fn settings(c: &mut Criterion) {
    let worlds = [
        ("8x8", Config::from_json(include_str!("../examples/worlds/8x8-opposite-free.json")).unwrap()),
        ("four-rooms", presets::preset("four-rooms").unwrap()),
    ];
    let mut g = c.benchmark_group("settings");
    g.throughput(Throughput::Elements(BATCH / 4));
    g.sample_size(10);
    for (name, config) in worlds {
        for setting in [Setting::PAPER_LITERAL, Setting::RECOMMENDED] {
            let mut sim = trained_under(config.clone(), setting);
            g.bench_function(format!("{name}/{}", setting.name()), |b| b.iter(|| sim.run(black_box(BATCH / 4))));
        }
    }
    g.finish();
}

/// The recommended learner on `four-rooms` with its tables stored as f32
/// values and u32 counts (what worlds above 64 cells use) and as f64, side
/// by side, each after 200,000 steps.
fn storage(c: &mut Criterion) {
    use nestedq::nested::Nested;
    use nestedq::values::Value;
    use nestedq::world::World;
    fn stepping<V: Value>(config: &Config) -> impl FnMut(u64) {
        let mut world = World::new(&config.world, 1).unwrap();
        let rules = config.phases[0].rules.clone();
        let mut n: Nested<V> = Nested::for_world(&world, &config.learner, nestedq::sim::start_values(config), 2);
        let mut run = move |steps: u64| {
            for _ in 0..steps {
                n.step(&mut world, &rules);
            }
        };
        run(200_000);
        run
    }
    let config = presets::preset("four-rooms").unwrap();
    let mut g = c.benchmark_group("storage");
    g.throughput(Throughput::Elements(BATCH / 4));
    g.sample_size(10);
    let mut wide = stepping::<f64>(&config);
    g.bench_function("four-rooms/f64", |b| b.iter(|| wide(black_box(BATCH / 4))));
    let mut narrow = stepping::<f32>(&config);
    g.bench_function("four-rooms/f32", |b| b.iter(|| narrow(black_box(BATCH / 4))));
    g.finish();
}

criterion_group!(benches, steps, settings, storage);
criterion_main!(benches);
