use eval::methods;
use eval::program::Compiler;
use sim::grounding::Grounding;
use sim::scenario::Scenario;
use sim::sensors::Rig;
use sim::world::World;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let text = std::fs::read_to_string(&args[1]).unwrap();
    let s = Scenario::load(&args[1], &text).unwrap();
    let world = World::new(&s);
    let compiler = Compiler::new(&s, None).unwrap();
    let m = methods::select(Some(&["normnav".to_string()])).unwrap().remove(0);
    let c = compiler.compile(&s, &m, &[]).unwrap();
    println!("prompt {:?}", c.program.vocabulary.prompt);
    let mut rig = Rig::new(Default::default(), 1).unwrap();
    let mut g = Grounding::new(rig.calibration().clone(), &c.program, eval::closed_loop::WINDOW).unwrap();
    let pose = s.start_pose();
    println!("answer road {:?}", g.answer("road"));
    for k in 0..3 {
        let cloud = rig.lidar(&world, &pose);
        let det = rig.camera(&world, &pose, &|cl| g.answer(cl));
        println!("cloud {} dets {:?}", cloud.len(), det.iter().map(|d| (d.class_name.clone(), d.mask.count())).collect::<Vec<_>>());
        let f = g.process(&cloud, &det, pose).unwrap();
        println!("tick {k}: objects {:?}", f.objects.iter().map(|o| (o.label.clone(), o.bbox)).collect::<Vec<_>>());
    }
}
