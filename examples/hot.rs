use nestedq::{presets, Simulation, config::LearnerKind};
fn main() {
    let flat = std::env::args().nth(1).is_some();
    let mut c = presets::preset("eq16").unwrap();
    if flat { c.learner.kind = LearnerKind::Flat; }
    let mut sim = Simulation::new(&c).unwrap();
    sim.run(200_000);
    let t = std::time::Instant::now();
    sim.run(5_000_000);
    eprintln!("{:.1} M steps/s", 5.0 / t.elapsed().as_secs_f64());
}
