//! The live Grounded-SAM-2 client against a mock server: the request it sends, the
//! detections it reads, and the failures it reports.
#![cfg(feature = "http")]

use perception::http::GroundedSam2Http;
use perception::mask::Mask;
use perception::segment::{write_gsam2, Detection, EncodedImage, SegmentError, Segmenter};
use perception::synth::{paper_calibration, Cuboid, Scene};
use perception::{Perception, PerceptionConfig, PerceptionError};
use runtime::frame::Pose;
use std::time::Duration;

fn image() -> EncodedImage {
    EncodedImage::from_file_bytes(vec![0x89, b'P', b'N', b'G', 1, 2, 3], "frame.png")
}

fn result() -> (String, Vec<Detection>) {
    let mut mask = Mask::new(8, 6).unwrap();
    mask.set(2, 3);
    let detections = vec![Detection {
        class_name: "car".into(),
        score: Some(0.75),
        bbox: Some([1.0, 2.0, 3.0, 4.0]),
        mask,
    }];
    (write_gsam2(&detections, (8, 6)), detections)
}

#[test]
fn the_image_and_prompt_are_posted_and_the_result_is_read() {
    let mut server = mockito::Server::new();
    let (body, detections) = result();
    let mock = server
        .mock("POST", "/segment")
        .match_query(mockito::Matcher::AllOf(vec![
            mockito::Matcher::UrlEncoded("prompt".into(), "car. person.".into()),
            mockito::Matcher::UrlEncoded("box_threshold".into(), "0.35".into()),
        ]))
        .match_header("content-type", "image/png")
        .match_body(vec![0x89, b'P', b'N', b'G', 1, 2, 3])
        .with_status(200)
        .with_body(body)
        .create();
    let mut client = GroundedSam2Http::new(&format!("{}/segment", server.url()), Duration::from_secs(5)).unwrap();
    client.box_threshold = Some(0.35);
    let got = client.segment(&image(), "car. person.").unwrap();
    mock.assert();
    assert_eq!(got, detections);
}

#[test]
fn http_errors_and_bad_answers_are_reported() {
    let mut server = mockito::Server::new();
    let any = mockito::Matcher::Any;
    let _busy = server
        .mock("POST", "/busy")
        .match_query(any.clone())
        .with_status(503)
        .with_body("model loading")
        .create();
    let _junk = server
        .mock("POST", "/junk")
        .match_query(any)
        .with_status(200)
        .with_body("{\"boxes\": []}")
        .create();
    let url = |path: &str| format!("{}{path}", server.url());
    let mut busy = GroundedSam2Http::new(&url("/busy"), Duration::from_secs(5)).unwrap();
    assert_eq!(
        busy.segment(&image(), "car."),
        Err(SegmentError::Status {
            code: 503,
            body: "model loading".into()
        })
    );
    let mut junk = GroundedSam2Http::new(&url("/junk"), Duration::from_secs(5)).unwrap();
    let e = junk.segment(&image(), "car.").unwrap_err();
    assert!(matches!(e, SegmentError::Response(_)), "{e}");
    // Nothing listens on port 1 of the loopback address.
    let mut closed = GroundedSam2Http::new("http://127.0.0.1:1/segment", Duration::from_secs(2)).unwrap();
    assert!(matches!(
        closed.segment(&image(), "car."),
        Err(SegmentError::Transport(_))
    ));
}

#[test]
fn perception_prompts_the_service_with_the_program_vocabulary() {
    let calib = paper_calibration(160, 120, 90.0).unwrap();
    let scene = Scene {
        cuboids: vec![Cuboid::on_ground("car", 3.0, 0.0, [1.0, 1.0, 0.3])],
        ground_label: None,
    };
    let masks = scene.render_masks(&calib, &Pose::default());
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/golden/campus.json");
    let program = runtime::Program::from_str_auto(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut server = mockito::Server::new();
    let mock = server
        .mock("POST", "/")
        .match_query(mockito::Matcher::UrlEncoded(
            "prompt".into(),
            program.vocabulary.prompt.clone(),
        ))
        .with_body(write_gsam2(&masks, (160, 120)))
        .create();
    let mut client = GroundedSam2Http::new(&server.url(), Duration::from_secs(5)).unwrap();
    let mut p = Perception::new(calib.clone(), Some(&program), PerceptionConfig::default()).unwrap();
    let cloud: Vec<[f64; 3]> = Vec::new();
    let frame = p
        .segment_and_process(&mut client, &image(), &cloud, Pose::default())
        .unwrap();
    mock.assert();
    assert!(frame.objects.is_empty(), "no cloud, no object");
    assert_eq!(p.stats().no_points, 1);
    let mut down = GroundedSam2Http::new("http://127.0.0.1:1/", Duration::from_secs(2)).unwrap();
    let e = p
        .segment_and_process(&mut down, &image(), &cloud, Pose::default())
        .unwrap_err();
    assert!(matches!(e, PerceptionError::Segmenter(SegmentError::Transport(_))));
}
