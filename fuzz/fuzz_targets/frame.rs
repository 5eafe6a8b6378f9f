//! Fuzzes frame loading and the tick: no frame text may make either panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use std::sync::OnceLock;

fn program() -> &'static runtime::Program {
    static PROGRAM: OnceLock<runtime::Program> = OnceLock::new();
    PROGRAM.get_or_init(|| {
        let text = include_str!("../../tests/golden/campus.json");
        runtime::Program::from_json(text).expect("the golden program loads")
    })
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(frame) = runtime::Frame::from_str_auto(text) else { return };
    let config = runtime::RuntimeConfig {
        max_cells: Some(1 << 16),
        ..Default::default()
    };
    if let Ok(mut rt) = runtime::Runtime::new(program().clone(), config) {
        if rt.tick(&frame).is_ok() {
            let _ = rt.plan();
        }
    }
});
