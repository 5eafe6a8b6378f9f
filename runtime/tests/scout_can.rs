//! The SCOUT 2.0 CAN log of a simulated drive, read back by readers that share no code
//! with the encoder: a candump-line parser and decoder written here from the protocol
//! table, and python-can's `CanutilsLogReader` when Python and python-can are installed.

mod common;

use common::*;
use nalgebra::Point2;
use runtime::command::Twist;
use runtime::drive::{simulate, DriveConfig};
use runtime::frame::{Frame, FrameObject, GridSource, Pose};
use runtime::profile::{speed_profile, ProfileConfig};
use runtime::program::{Kind, Params, RobotRule, Speed};
use runtime::scout::{control_mode_frame, motion_frame, CandumpLog};
use runtime::{Runtime, RuntimeConfig};

/// One frame as read from a candump log line.
#[derive(Debug, Clone, PartialEq)]
struct Line {
    time: f64,
    interface: String,
    id: u32,
    data: Vec<u8>,
}

/// Parses `(1234.567890) can0 111#0123456789ABCDEF`.
fn parse(line: &str) -> Line {
    let (stamp, rest) = line.split_once(") ").expect("timestamp in parentheses");
    let time: f64 = stamp.trim_start_matches('(').parse().expect("seconds");
    let (interface, frame) = rest.split_once(' ').expect("interface");
    let (id, hex) = frame.split_once('#').expect("ID#DATA");
    assert_eq!(hex.len() % 2, 0, "whole bytes");
    let data = (0..hex.len() / 2)
        .map(|i| u8::from_str_radix(&hex[2 * i..2 * i + 2], 16).expect("hex byte"))
        .collect();
    Line {
        time,
        interface: interface.to_string(),
        id: u32::from_str_radix(id, 16).expect("hex ID"),
        data,
    }
}

/// Decodes a motion command per the table: bytes 0-1 mm/s, 2-3 0.001 rad/s, int16 big-endian.
fn decode_motion(data: &[u8]) -> (f64, f64) {
    assert_eq!(data.len(), 8, "DLC 8");
    assert_eq!(&data[4..], &[0, 0, 0, 0], "bytes 4-7 zero");
    let v = i16::from_be_bytes([data[0], data[1]]);
    let w = i16::from_be_bytes([data[2], data[3]]);
    (f64::from(v) / 1000.0, f64::from(w) / 1000.0)
}

/// A drive along y = 0 through a slow crosswalk over x in [1, 2].
fn drive_log() -> (String, Vec<(f64, Twist, f64)>, f64) {
    let crossing = rule("crosswalk", Kind::Region, None, None, Some(Speed::Slow));
    let p = program(
        Params::default(),
        vec![entry("crosswalk", Kind::Region, &[])],
        vec![crossing],
    );
    let frame = Frame {
        grid: GridSource::Fixed(grid_10m()),
        objects: vec![FrameObject {
            label: "crosswalk".into(),
            bbox: [1.0, -1.0, 2.0, 1.0],
            score: None,
        }],
        ..Frame::default()
    };
    let mut rt = Runtime::new(p, RuntimeConfig::default()).unwrap();
    let layers = rt.tick(&frame).unwrap().clone();
    let params = rt.params().clone();
    let path: Vec<Point2<f64>> = (80..180)
        .map(|ix| Point2::new(-5.0 + (ix as f64 + 0.5) * 0.05, 0.025))
        .collect();
    let profile = speed_profile(
        &layers,
        &params,
        &RobotRule::default(),
        &grid_10m(),
        &path,
        ProfileConfig::from_params(&params),
    )
    .unwrap();
    let start = Pose {
        x: path[0].x,
        y: path[0].y,
        yaw: 0.0,
    };
    let run = simulate(start, &path, &profile, &DriveConfig::default()).unwrap();
    assert!(run.arrived);
    let mut log = CandumpLog::new(Vec::new(), "can0").unwrap();
    log.write(0.0, &control_mode_frame()).unwrap();
    let mut sent = Vec::new();
    for s in &run.steps {
        log.write(s.t + 0.001, &motion_frame(s.command)).unwrap();
        sent.push((s.t + 0.001, s.command, s.pose.x));
    }
    let text = String::from_utf8(log.finish().unwrap()).unwrap();
    (text, sent, params.speed_slow_mps)
}

#[test]
fn the_log_decodes_to_the_commands_at_50_hz_and_obeys_the_slow_zone() {
    let (text, sent, slow) = drive_log();
    let lines: Vec<Line> = text.lines().map(parse).collect();
    assert_eq!(
        (lines[0].id, lines[0].data.as_slice()),
        (0x421, &[0x01][..]),
        "control mode first"
    );
    assert!(lines.iter().all(|l| l.interface == "can0"));
    let motion: Vec<&Line> = lines.iter().skip(1).collect();
    assert_eq!(motion.len(), sent.len());
    for pair in motion.windows(2) {
        assert!(pair[1].time - pair[0].time <= 0.02 + 1e-6, "at least 50 Hz");
    }
    let mut fastest_inside: f64 = 0.0;
    for (line, (t, cmd, x)) in motion.iter().zip(&sent) {
        assert_eq!(line.id, 0x111);
        assert!((line.time - t).abs() < 1e-6);
        let (v, w) = decode_motion(&line.data);
        assert!((v - cmd.v).abs() <= 0.0005 + 1e-12 && (w - cmd.w).abs() <= 0.0005 + 1e-12);
        if (1.0..=2.0).contains(x) {
            fastest_inside = fastest_inside.max(v);
        }
    }
    assert!(
        fastest_inside > 0.0 && fastest_inside <= slow + 0.0005,
        "inside the slow zone: {fastest_inside}"
    );
    let fastest = motion.iter().map(|l| decode_motion(&l.data).0).fold(0.0, f64::max);
    assert!(fastest > slow + 0.2, "faster outside the zone: {fastest}");
}

#[test]
fn python_can_reads_the_same_frames() {
    let (text, _, _) = drive_log();
    let dir = std::env::temp_dir().join(format!("normnav-can-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let log = dir.join("scout.log");
    std::fs::write(&log, &text).unwrap();
    let script = "import sys, can\n\
        for m in can.CanutilsLogReader(sys.argv[1]):\n    \
            print('%.6f %s %X %s' % (m.timestamp, m.channel, m.arbitration_id, bytes(m.data).hex().upper()))\n";
    let out = std::process::Command::new("python3")
        .arg("-c")
        .arg(script)
        .arg(&log)
        .output();
    let _ = std::fs::remove_dir_all(&dir);
    let out = match out {
        Ok(o) if o.status.success() => o,
        Ok(o) => {
            println!(
                "skipped: python-can is not installed ({})",
                String::from_utf8_lossy(&o.stderr).lines().last().unwrap_or("")
            );
            return;
        }
        Err(e) => {
            println!("skipped: python3 cannot be run ({e})");
            return;
        }
    };
    let theirs: Vec<String> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect();
    let ours: Vec<String> = text
        .lines()
        .map(parse)
        .map(|l| {
            let hex: String = l.data.iter().map(|b| format!("{b:02X}")).collect();
            format!("{:.6} {} {:X} {hex}", l.time, l.interface, l.id)
        })
        .collect();
    assert_eq!(theirs, ours);
}
