//! Writes a short synthetic drive for `normc ground --sequence`:
//! `cargo run -p normnav-perception --example record_drive -- DIR [FRAMES]`.

use perception::synth::{demo_street, paper_calibration, record};
use runtime::frame::Pose;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let dir = args.next().ok_or("usage: record_drive DIR [FRAMES]")?;
    let frames: u32 = args.next().map_or(Ok(5), |n| n.parse())?;
    let calib = paper_calibration(640, 480, 87.0)?;
    let (scene, pattern) = demo_street();
    // The robot drives 0.3 m forward per frame.
    let poses: Vec<Pose> = (0..frames)
        .map(|k| Pose {
            x: 0.3 * f64::from(k),
            y: 0.0,
            yaw: 0.0,
        })
        .collect();
    record(&scene, &calib, &poses, &pattern, std::path::Path::new(&dir))?;
    println!("{dir}/frames.csv");
    Ok(())
}
