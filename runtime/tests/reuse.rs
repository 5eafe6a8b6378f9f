//! Reuse across ticks: a runtime that ticks a sequence of frames gives each frame's layers
//! exactly as a fresh runtime does, whatever earlier ticks painted.

use runtime::frame::{Frame, FrameObject};
use runtime::{Runtime, RuntimeConfig};
use testkit::synthetic_frame;

/// Ticks `frames` in turn on one runtime and each on a fresh one: the layers must agree.
fn agree(frames: &[Frame]) {
    let (program, _) = synthetic_frame(60, 0, 8, 3);
    let mut reused = Runtime::new(program.clone(), RuntimeConfig::default()).unwrap_or_else(|e| panic!("{e}"));
    for (k, frame) in frames.iter().enumerate() {
        let mut fresh = Runtime::new(program.clone(), RuntimeConfig::default()).unwrap_or_else(|e| panic!("{e}"));
        let expected = fresh.tick(frame).unwrap_or_else(|e| panic!("{e}")).clone();
        let got = reused.tick(frame).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            *got == expected,
            "frame {k}: a reused runtime left cells of an earlier tick"
        );
    }
}

#[test]
fn moving_and_vanishing_boxes_leave_nothing_behind() {
    let (_, base) = synthetic_frame(60, 500, 8, 3);
    let shifted = |dx: f64| {
        let mut f = base.clone();
        f.objects.iter_mut().for_each(|o: &mut FrameObject| {
            o.bbox[0] += dx;
            o.bbox[2] += dx;
        });
        f
    };
    let mut few = base.clone();
    few.objects.truncate(2);
    let mut none = base.clone();
    none.objects.clear();
    let (_, bigger) = synthetic_frame(80, 500, 8, 3);
    let (_, other) = synthetic_frame(60, 500, 8, 9);
    agree(&[
        base.clone(),
        shifted(0.7),
        few,
        shifted(-1.3),
        none,
        bigger,
        base.clone(),
        other,
        base,
    ]);
}
