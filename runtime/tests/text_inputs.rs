//! Frames and programs as text, from anywhere: no text may make loading, a tick or a plan
//! panic (the fuzz targets `frame` and `program` run the same checks at length).

use proptest::prelude::*;
use runtime::{Frame, Program, Runtime, RuntimeConfig};

const GOLDEN: &str = include_str!("../../tests/golden/campus.json");

fn program() -> Program {
    Program::from_json(GOLDEN).expect("golden program")
}

/// Ticks and plans a frame on the campus program with a small grid limit.
fn run(frame: &Frame) {
    let config = RuntimeConfig {
        max_cells: Some(1 << 14),
        ..RuntimeConfig::default()
    };
    let mut rt = Runtime::new(program(), config).expect("runtime");
    if rt.tick(frame).is_ok() {
        let _ = rt.plan();
    }
}

/// A number as a frame may write it, hostile values included.
fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        (-20.0f64..20.0).prop_map(|v| v.to_string()),
        Just("0".to_string()),
        Just("-0.0".to_string()),
        Just("1e308".to_string()),
        Just("-1e308".to_string()),
        Just("1e-300".to_string()),
        Just("1e17".to_string()),
        Just("\"NaN\"".to_string()),
        Just("null".to_string()),
        Just("[]".to_string()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn any_text_is_a_frame_or_an_error(text in "\\PC{0,200}") {
        if let Ok(frame) = Frame::from_str_auto(&text) {
            run(&frame);
        }
        let _ = Program::from_str_auto(&text);
    }

    #[test]
    fn frames_with_hostile_numbers_tick_or_are_refused(
        n in proptest::collection::vec(number(), 12),
        label in prop_oneof![Just("car"), Just("pedestrian"), Just("PARKED_car"), Just(""), Just("\u{1b}[2J")],
    ) {
        let text = format!(
            r#"{{"grid": {{"resolution": {}, "width": 40, "height": 30, "origin": [{}, {}]}},
                "robot": {{"x": {}, "y": {}, "yaw": {}}},
                "points": [[{}, {}, {}]],
                "objects": [{{"label": "{label}", "box": [{}, {}, {}, 1.0]}}]}}"#,
            n[0], n[1], n[2], n[3], n[4], n[5], n[6], n[7], n[8], n[9], n[10], n[11]
        );
        if let Ok(frame) = Frame::from_str_auto(&text) {
            run(&frame);
        }
    }

    #[test]
    fn a_damaged_program_loads_or_is_refused(at in 0usize..GOLDEN.len(), byte in any::<u8>(), cut in any::<bool>()) {
        let mut bytes = GOLDEN.as_bytes().to_vec();
        if cut {
            bytes.truncate(at);
        } else if let Some(b) = bytes.get_mut(at) {
            *b = byte;
        }
        if let Ok(text) = String::from_utf8(bytes) {
            if let Ok(p) = Program::from_str_auto(&text) {
                let _ = Runtime::new(p, RuntimeConfig::default());
            }
        }
    }
}
