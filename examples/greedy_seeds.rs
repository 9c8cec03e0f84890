use nestedq::{presets, summary};
fn main() {
    let wb: f64 = std::env::args().nth(1).map_or(1.0, |s| s.parse().unwrap());
    for seed in 1..=20 {
        let mut c = presets::preset("eq16").unwrap();
        c.seed = seed;
        c.learner.bottom_up_weight = wb;
        let (sim, s) = summary::run(&c).unwrap();
        if s.greedy_reward_per_step < -0.3 {
            let n = sim.nested().unwrap();
            let st = nestedq::inspect::structure(n, sim.world(), sim.rules(), 2000);
            print!("seed {seed} greedy {:.3}: ", s.greedy_reward_per_step);
            for e in st.edges.iter().take(12) { print!("{:?}->{} x{}; ", e.parent, e.child, e.count); }
            println!();
        }
    }
}
