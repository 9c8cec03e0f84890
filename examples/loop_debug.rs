use nestedq::{nested::Observer, presets, summary, world::Transition};
struct Rec(Vec<(usize, Option<usize>, usize)>, Vec<u32>);
impl Observer for Rec {
    fn invoke(&mut self, d: usize, p: Option<usize>, c: usize) { self.0.push((d, p, c)); }
    fn stepped(&mut self, t: &Transition) { self.1.push(t.arrival); }
}
fn main() {
    let seed: u64 = std::env::args().nth(1).unwrap().parse().unwrap();
    let wb: f64 = std::env::args().nth(2).unwrap().parse().unwrap();
    let mut c = presets::preset("eq16").unwrap();
    c.seed = seed; c.learner.bottom_up_weight = wb;
    let (sim, _) = summary::run(&c).unwrap();
    let n = sim.nested().unwrap();
    let mut w = sim.world().clone();
    let mut rt = n.runtime.fresh_copy();
    let mut rec = Rec(vec![], vec![]);
    for _ in 0..60 { n.greedy_step(&mut rt, &mut w, sim.rules(), &mut rec); }
    let l = w.layout();
    for (i, s) in rec.1.iter().enumerate().take(12) { print!("{:?} ", l.sensors(*s)); if i % 3 == 2 { println!(); } }
    println!("{:?}", &rec.0[..12]);
    for &x in &rec.1[4..6] {
        let skill = rec.0.iter().find(|e| e.0 == 1).unwrap().2;
        let q = n.q_row(skill, x); let b = n.b_row(x);
        println!("skill Q{skill} at {:?}:", l.sensors(x));
        for u in 0..q.len() { print!("{u}:{:.2}/{:.2} ", q[u], b[u]); }
        println!();
    }
}
