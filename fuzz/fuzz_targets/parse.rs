//! Fuzzes the parser and the formatter: no input may make either panic.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(s) = std::str::from_utf8(data) {
        let _ = grammar::parse(s);
        let _ = grammar::format::format_source(s);
    }
});
