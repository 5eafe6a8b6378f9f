//! Fuzzes layer-program loading and validation: no program text may make them panic,
//! and a program that loads builds a runtime or is refused.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(program) = runtime::Program::from_str_auto(text) {
        let _ = runtime::Runtime::new(program, runtime::RuntimeConfig::default());
    }
});
