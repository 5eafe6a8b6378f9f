//! After the first tick, ticks of same-size frames allocate nothing.

use runtime::frame::GridSource;
use runtime::{Runtime, RuntimeConfig};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use testkit::synthetic_frame;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn ticks_and_plans_after_the_first_do_not_allocate() {
    let (program, frame) = synthetic_frame(120, 5_000, 20, 7);
    let mut rolling = frame.clone();
    rolling.grid = GridSource::Rolling {
        rolling: Default::default(),
    };
    let mut moved = rolling.clone();
    moved.robot.x += 0.37;
    moved.robot.yaw += 0.5;
    let mut rt = Runtime::new(program, RuntimeConfig::default()).unwrap();
    rt.tick(&frame).unwrap();
    rt.plan().unwrap();
    rt.tick(&rolling).unwrap();
    rt.plan().unwrap();
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for i in 0..20 {
        let f = [&frame, &rolling, &moved][i % 3];
        let l = rt.tick(f).unwrap();
        assert!(l.stats.points_obstacle > 0);
        assert!(l.blocked.is_none(), "a tick leaves the planning space to plan");
        if i % 2 == 0 {
            let planned = rt.plan().unwrap();
            assert!(planned
                .blocked
                .as_ref()
                .is_some_and(|b| b.as_slice().iter().any(|c| *c)));
        }
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(after - before, 0, "allocations during 20 warm ticks");
}
