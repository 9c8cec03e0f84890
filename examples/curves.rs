use nestedq::{presets, Simulation};
fn main() {
    let seed: u64 = std::env::args().nth(1).map_or(1, |s| s.parse().unwrap());
    let steps: u64 = std::env::args().nth(2).map_or(200_000, |s| s.parse().unwrap());
    let mut c = presets::preset("eq16").unwrap();
    c.seed = seed;
    let mut sim = Simulation::new(&c).unwrap();
    sim.run(steps);
    let st = sim.stats();
    println!("width {}", st.history.width());
    for u in [11, 25, 9, 10] {
        let cv = st.history.curve(u, st.steps);
        let m: Vec<String> = cv.iter().step_by(4).take(64).map(|p| p.mean.map_or("-".into(), |m| format!("{m:.0}"))).collect();
        println!("Q{u}: {}", m.join(" "));
    }
}
