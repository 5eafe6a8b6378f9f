use eval::closed_loop::{Run, RunConfig};
use eval::methods;
use eval::program::Compiler;
use sim::scenario::Scenario;
use sim::world::World;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&args[1]).unwrap();
    let s = Scenario::load(&args[1], &text).unwrap_or_else(|e| panic!("{e}"));
    let world = World::new(&s);
    let compiler = Compiler::new(&s, None).unwrap();
    let names: Vec<String> = args[2..].to_vec();
    for m in methods::select(Some(&names)).unwrap() {
        let t0 = std::time::Instant::now();
        let cfg = RunConfig { rig: Default::default(), seed: 1, record: false };
        let out = Run::new(&s, &world, &m, &compiler, &cfg).unwrap().run().unwrap();
        let dt = t0.elapsed().as_secs_f64();
        let ev = sim::predicates::evaluate(&s, &world, &out.samples);
        let last = out.samples.last().unwrap();
        println!("{}: {:?} ticks {} nopath {} wall {:.2}s ({:.2} ms/tick) end ({:.2},{:.2}) t={:.1} bfa {:?} held {}", m.name, out.end, out.ticks, out.no_path_ticks, dt, dt*1000.0/out.ticks as f64, last.x, last.y, last.t, ev.bfa(), ev.all_held);
        for o in &ev.outcomes { println!("   {} held={} applied={:.2} broken={:.2}", o.predicate, o.held, o.applied_m, o.broken_m); }
        for d in &out.diagnostics { println!("   diag {d}"); }
        println!("   rules: {}", out.programs.last().map(|p| p.1.clone()).unwrap_or_default().replace('\n', " | "));
    }
}
