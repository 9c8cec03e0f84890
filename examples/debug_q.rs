use nestedq::{inspect, presets, summary, world::Light};
fn main() {
    let seed: u64 = std::env::args().nth(1).map_or(1, |s| s.parse().unwrap());
    let mut c = presets::preset("eq16").unwrap();
    c.seed = seed;
    let (sim, s) = summary::run(&c).unwrap();
    let n = sim.nested().unwrap();
    let w = sim.world();
    for t in s.traces.iter().flatten() { println!("Q{} {}: {}", t.top, t.world, nestedq::paper::second_level_text(t)); }
    for (skill, light) in [(9, Light::Blue), (10, Light::Green)] {
        let x = inspect::start_state(w, light, 0);
        let q = n.q_row(skill, x); let b = n.b_row(x);
        let avail = n.model.available(x, 1, 1 << skill);
        print!("Q{skill} at start ({light:?}): ");
        for u in 0..q.len() { if avail >> u & 1 == 1 { print!("{u}:{:.2}/{:.2} ", q[u], b[u]); } }
        println!();
    }
    let st = inspect::structure(n, w, sim.rules(), 10_000);
    for e in st.edges.iter().take(30) { print!("{:?}->{} x{}; ", e.parent, e.child, e.count); }
    println!();
}
#[allow(dead_code)]
fn _unused() {}
