//! `normc eval --record`: a run recorded as MCAP and read back by readers that share no
//! code with the writer: the Python `mcap` package (`tests/read_mcap.py`), when
//! `python3 -c "import mcap"` works, and always a minimal reader written here from the
//! MCAP specification (magic, record opcodes and lengths, chunks), not the mcap crate.
//! Both check the topics, one message per topic per tick, the grids' geometry and cells
//! whose values the run is known to have had (copied from the loop as it ran).

use eval::closed_loop::{Run, RunConfig, TickObserver, TickView, WINDOW};
use eval::methods;
use eval::program::Compiler;
use eval::record::{self, Recorder, RunInfo, TOPICS, TOPIC_KINEMATIC, TOPIC_SPATIAL};
use serde_json::{json, Value};
use sim::world::World;
use std::collections::BTreeMap;
use std::io::Cursor;
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

/// A short hall with a carpet to cross slowly: its kinematic costmap has rule cells.
const SCENE: &str = "format: normnav-scenario
version: 1
id: record-carpet
category: region_following
world:
  extent: [-1, -3, 9, 3]
  regions:
    - {class: carpet, polygon: [[3, -2], [6, -2], [6, 2], [3, 2]]}
robot:
  start: {x: 0, y: 0, yaw_deg: 0}
  goal: [8, 0]
instructions:
  offline: [Move slowly on the carpet.]
human_path: [[0, 0, 0], [2.8, 0, 0.8], [3.2, 0, 0.3], [5.8, 0, 0.3], [6.2, 0, 0.8], [8, 0, 0]]
predicates:
  - {kind: max_speed_in, region: carpet, max_mps: 0.5}
";

/// A grid as the loop had it at one tick.
struct Snapshot {
    tick: usize,
    origin: [f64; 2],
    width: usize,
    height: usize,
    spat: Vec<u8>,
    kin: Vec<u8>,
    rule: Vec<bool>,
}

/// Records and keeps copies of the grids of every tick.
struct Tee<'r> {
    recorder: &'r mut Recorder<Cursor<Vec<u8>>>,
    copies: Vec<Snapshot>,
}

impl TickObserver for Tee<'_> {
    fn tick(&mut self, tick: &TickView<'_>) -> Result<(), String> {
        let l = tick.layers;
        let spec = *l.spat.spec();
        self.copies.push(Snapshot {
            tick: tick.index,
            origin: spec.origin,
            width: spec.width,
            height: spec.height,
            spat: l.spat.as_slice().to_vec(),
            kin: l.kin.as_slice().to_vec(),
            rule: l.vel_mask.as_slice().to_vec(),
        });
        self.recorder.tick(tick)
    }
}

struct Recorded {
    bytes: Vec<u8>,
    ticks: usize,
    expect: Value,
}

/// The run, recorded once for every test of the file.
fn recorded() -> &'static Recorded {
    static RECORDED: OnceLock<Recorded> = OnceLock::new();
    RECORDED.get_or_init(record)
}

fn record() -> Recorded {
    let suite = eval::suite::load(&[("record-carpet.yaml".to_string(), SCENE.to_string())]).unwrap();
    let scenario = &suite[0].scenario;
    let world = World::new(scenario);
    let method = methods::select(Some(&["normnav".to_string()])).unwrap().remove(0);
    let compiler = Compiler::new(scenario, None).unwrap();
    let config = RunConfig {
        rig: Default::default(),
        seed: 1,
    };
    let info = RunInfo {
        scenario: scenario.id.clone(),
        file: "record-carpet.yaml".to_string(),
        method: method.name.to_string(),
        seed: 1,
    };
    let mut recorder = Recorder::new(Cursor::new(Vec::new()), info).unwrap();
    let mut tee = Tee {
        recorder: &mut recorder,
        copies: Vec::new(),
    };
    let out = Run::new(scenario, &world, &method, &compiler, &config)
        .unwrap()
        .observe(&mut tee)
        .run()
        .unwrap();
    let copies = std::mem::take(&mut tee.copies);
    let bytes = recorder.finish().unwrap().into_inner();
    assert_eq!(copies.len(), out.ticks, "the observer heard every tick");
    assert!(out.ticks > 10, "{:?}", out.end);
    Recorded {
        bytes,
        ticks: out.ticks,
        expect: expectations(&copies, out.ticks),
    }
}

/// The cells to check: per grid, at the first tick, the tick with the most speed-rule
/// cells and the last: the corners, the centre, the smallest and largest values, and a
/// cell with and one without a speed rule.
fn expectations(copies: &[Snapshot], ticks: usize) -> Value {
    let ruled = |c: &Snapshot| c.rule.iter().filter(|r| **r).count();
    let most = copies.iter().max_by_key(|c| ruled(c)).unwrap();
    assert!(ruled(most) > 0, "the carpet's speed rule reached the kinematic costmap");
    let mut cells = Vec::new();
    for c in [&copies[0], most, copies.last().unwrap()] {
        let (w, h) = (c.width, c.height);
        let index = |i: usize| (i % w, i / w);
        let argmin = (0..w * h).min_by_key(|&i| c.spat[i]).unwrap();
        let argmax = (0..w * h).max_by_key(|&i| c.spat[i]).unwrap();
        let mut spots = vec![
            (0, 0),
            (w - 1, 0),
            (0, h - 1),
            (w - 1, h - 1),
            (w / 2, h / 2),
            (w / 3, h / 4),
        ];
        spots.extend([index(argmin), index(argmax)]);
        for &(ix, iy) in &spots {
            let i = iy * w + ix;
            cells.push(json!({"topic": TOPIC_SPATIAL, "tick": c.tick, "ix": ix, "iy": iy, "field": "cost", "value": c.spat[i], "origin": c.origin}));
        }
        let with_rule = c.rule.iter().position(|r| *r);
        let without = c.rule.iter().position(|r| !*r);
        for i in with_rule.into_iter().chain(without) {
            let (ix, iy) = index(i);
            cells.push(json!({"topic": TOPIC_KINEMATIC, "tick": c.tick, "ix": ix, "iy": iy, "field": "cost", "value": c.kin[i], "origin": c.origin}));
            cells.push(json!({"topic": TOPIC_KINEMATIC, "tick": c.tick, "ix": ix, "iy": iy, "field": "rule", "value": u8::from(c.rule[i]), "origin": c.origin}));
        }
    }
    json!({
        "scenario": "record-carpet",
        "method": "normnav",
        "ticks": ticks,
        "width": (WINDOW.size_x / WINDOW.resolution).round() as usize,
        "height": (WINDOW.size_y / WINDOW.resolution).round() as usize,
        "resolution": WINDOW.resolution,
        "start": [0.0, 0.0],
        "cells": cells,
    })
}

fn python_has_mcap() -> bool {
    Command::new("python3")
        .args(["-c", "import mcap"])
        .output()
        .is_ok_and(|o| o.status.success())
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("normnav-eval-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_recorded_run_reads_back_the_same_with_independent_readers() {
    let recorded = recorded();
    // The reader written from the specification, always.
    let file = spec::read(&recorded.bytes).unwrap_or_else(|e| panic!("not an MCAP file: {e}"));
    spec::check(&file, &recorded.expect);
    assert!(file.library.starts_with("normnav-eval"), "{}", file.library);
    // The Python `mcap` package, when it is installed.
    if !python_has_mcap() {
        eprintln!(
            "\n*** WARNING: python3 with the `mcap` package is not available, so the recording was NOT \
             read back by the Python MCAP reader; only by this test's own reader written from the MCAP \
             specification. Install it with `pip install mcap` to run both. ***\n"
        );
        return;
    }
    let dir = scratch("record");
    let (mcap, expect) = (dir.join("run.mcap"), dir.join("expect.json"));
    std::fs::write(&mcap, &recorded.bytes).unwrap();
    std::fs::write(&expect, serde_json::to_vec_pretty(&recorded.expect).unwrap()).unwrap();
    let script = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/read_mcap.py");
    let o = Command::new("python3")
        .arg(&script)
        .arg(&mcap)
        .arg(&expect)
        .output()
        .unwrap();
    let (stdout, stderr) = (String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "read_mcap.py failed:\n{stdout}\n{stderr}");
    assert!(stdout.contains(&format!("{} ticks each", recorded.ticks)), "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_specification_reader_catches_a_damaged_file() {
    let recorded = recorded();
    let mut cut = recorded.bytes.clone();
    cut.truncate(cut.len() - 3);
    assert!(spec::read(&cut).err().unwrap().contains("magic"));
    let mut bad = recorded.bytes.clone();
    bad[0] = b'X';
    assert!(spec::read(&bad).is_err());
}

#[test]
fn a_recording_is_written_to_a_file_in_a_new_folder() {
    let dir = scratch("record-file");
    let path = dir.join("sub/run.mcap");
    let info = RunInfo {
        scenario: "s".into(),
        file: "s.yaml".into(),
        method: "m".into(),
        seed: 0,
    };
    let recorder = record::create(&path, info).unwrap();
    recorder.finish().unwrap();
    let file = spec::read(&std::fs::read(&path).unwrap()).unwrap();
    assert_eq!(file.topics(), TOPICS.iter().map(|t| t.to_string()).collect::<Vec<_>>());
    assert_eq!(file.messages.len(), 0);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A minimal MCAP reader after the specification (https://mcap.dev/spec): the magic
/// `0x89 M C A P 0 \r \n` at both ends, then records of `opcode: u8, length: u64 LE,
/// body`; strings and byte arrays are prefixed by a `u32` length, maps by their byte
/// length. Chunks (`0x06`) hold records themselves, compressed with zstd or not.
mod spec {
    use super::*;

    pub const MAGIC: [u8; 8] = [0x89, b'M', b'C', b'A', b'P', b'0', b'\r', b'\n'];
    const HEADER: u8 = 0x01;
    const FOOTER: u8 = 0x02;
    const SCHEMA: u8 = 0x03;
    const CHANNEL: u8 = 0x04;
    const MESSAGE: u8 = 0x05;
    const CHUNK: u8 = 0x06;
    const STATISTICS: u8 = 0x0B;
    const DATA_END: u8 = 0x0F;

    pub struct Channel {
        pub topic: String,
        pub schema_id: u16,
        pub encoding: String,
    }

    pub struct Message {
        pub channel: u16,
        pub log_time: u64,
        pub data: Vec<u8>,
    }

    pub struct File {
        pub library: String,
        pub schemas: BTreeMap<u16, (String, String)>,
        pub channels: BTreeMap<u16, Channel>,
        pub messages: Vec<Message>,
        /// The Statistics record's message count.
        pub statistics_count: Option<u64>,
    }

    impl File {
        pub fn topics(&self) -> Vec<String> {
            self.channels.values().map(|c| c.topic.clone()).collect()
        }

        pub fn channel(&self, topic: &str) -> u16 {
            *self.channels.iter().find(|(_, c)| c.topic == topic).unwrap().0
        }
    }

    /// Reads fields off a record body.
    struct Fields<'a> {
        bytes: &'a [u8],
        at: usize,
    }

    impl<'a> Fields<'a> {
        fn new(bytes: &'a [u8]) -> Self {
            Self { bytes, at: 0 }
        }

        fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
            let end = self.at.checked_add(n).filter(|e| *e <= self.bytes.len());
            let end = end.ok_or_else(|| format!("a field of {n} bytes runs past its record"))?;
            let out = &self.bytes[self.at..end];
            self.at = end;
            Ok(out)
        }

        fn u8(&mut self) -> Result<u8, String> {
            Ok(self.take(1)?[0])
        }

        fn u16(&mut self) -> Result<u16, String> {
            Ok(u16::from_le_bytes(self.take(2)?.try_into().unwrap()))
        }

        fn u32(&mut self) -> Result<u32, String> {
            Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
        }

        fn u64(&mut self) -> Result<u64, String> {
            Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
        }

        fn string(&mut self) -> Result<String, String> {
            let n = self.u32()? as usize;
            String::from_utf8(self.take(n)?.to_vec()).map_err(|e| e.to_string())
        }

        fn bytes_u32(&mut self) -> Result<&'a [u8], String> {
            let n = self.u32()? as usize;
            self.take(n)
        }

        fn rest(&mut self) -> &'a [u8] {
            let out = &self.bytes[self.at..];
            self.at = self.bytes.len();
            out
        }

        fn done(&self) -> bool {
            self.at == self.bytes.len()
        }
    }

    /// Splits a run of records into `(opcode, body)`.
    fn records(bytes: &[u8]) -> Result<Vec<(u8, &[u8])>, String> {
        let mut f = Fields::new(bytes);
        let mut out = Vec::new();
        while !f.done() {
            let op = f.u8()?;
            let len = usize::try_from(f.u64()?).map_err(|e| e.to_string())?;
            out.push((op, f.take(len)?));
            if op == DATA_END {
                break;
            }
        }
        Ok(out)
    }

    pub fn read(bytes: &[u8]) -> Result<File, String> {
        if bytes.len() < 16 || bytes[..8] != MAGIC || bytes[bytes.len() - 8..] != MAGIC {
            return Err("the file does not begin and end with the MCAP magic".into());
        }
        // The footer: the last record, 1 + 8 + 20 bytes before the closing magic.
        let footer_at = bytes.len() - 8 - 29;
        let mut footer = Fields::new(&bytes[footer_at..bytes.len() - 8]);
        if footer.u8()? != FOOTER || footer.u64()? != 20 {
            return Err("no footer record before the closing magic".into());
        }
        let summary_start = footer.u64()? as usize;
        let body = &bytes[8..footer_at];
        let data = records(body)?;
        let mut file = File {
            library: String::new(),
            schemas: BTreeMap::new(),
            channels: BTreeMap::new(),
            messages: Vec::new(),
            statistics_count: None,
        };
        let Some((HEADER, header)) = data.first().copied() else {
            return Err("the first record is not a header".into());
        };
        let mut h = Fields::new(header);
        let _profile = h.string()?;
        file.library = h.string()?;
        if data.last().map(|r| r.0) != Some(DATA_END) {
            return Err("the data section does not end with a DataEnd record".into());
        }
        for &(op, body) in &data[1..] {
            match op {
                CHUNK => {
                    let mut c = Fields::new(body);
                    let (_start, _end) = (c.u64()?, c.u64()?);
                    let size = c.u64()? as usize;
                    let _crc = c.u32()?;
                    let compression = c.string()?;
                    let n = c.u64()? as usize;
                    let inner = c.take(n)?;
                    let plain = match compression.as_str() {
                        "" => inner.to_vec(),
                        "zstd" => zstd::decode_all(inner).map_err(|e| e.to_string())?,
                        other => return Err(format!("compression `{other}` not read here")),
                    };
                    if plain.len() != size {
                        return Err(format!("a chunk holds {} bytes, it says {size}", plain.len()));
                    }
                    for (op, body) in records(&plain)? {
                        record(&mut file, op, body)?;
                    }
                }
                _ => record(&mut file, op, body)?,
            }
        }
        if summary_start > 0 {
            for (op, body) in records(&bytes[summary_start..footer_at])? {
                if op == STATISTICS {
                    file.statistics_count = Some(Fields::new(body).u64()?);
                }
            }
        }
        Ok(file)
    }

    fn record(file: &mut File, op: u8, body: &[u8]) -> Result<(), String> {
        let mut f = Fields::new(body);
        match op {
            SCHEMA => {
                let id = f.u16()?;
                let name = f.string()?;
                let encoding = f.string()?;
                f.bytes_u32()?;
                file.schemas.insert(id, (name, encoding));
            }
            CHANNEL => {
                let id = f.u16()?;
                let schema_id = f.u16()?;
                let topic = f.string()?;
                let encoding = f.string()?;
                let channel = Channel {
                    topic,
                    schema_id,
                    encoding,
                };
                file.channels.insert(id, channel);
            }
            MESSAGE => {
                let channel = f.u16()?;
                let _sequence = f.u32()?;
                let log_time = f.u64()?;
                let _publish_time = f.u64()?;
                let data = f.rest().to_vec();
                file.messages.push(Message {
                    channel,
                    log_time,
                    data,
                });
            }
            _ => {}
        }
        Ok(())
    }

    /// Decodes standard base64 (with padding), as the grids' `data` is written.
    fn base64(text: &str) -> Vec<u8> {
        let value = |c: u8| match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            _ => panic!("not base64: {c}"),
        };
        let mut out = Vec::new();
        for quad in text.as_bytes().chunks(4) {
            let digits: Vec<u8> = quad.iter().filter(|c| **c != b'=').map(|c| value(*c)).collect();
            let n = digits.iter().fold(0u32, |n, d| (n << 6) | u32::from(*d)) << (6 * (4 - digits.len()));
            out.extend_from_slice(&n.to_be_bytes()[1..digits.len()]);
        }
        out
    }

    /// The checks of `read_mcap.py`, on this reader's output.
    pub fn check(file: &File, expect: &Value) {
        let ticks = expect["ticks"].as_u64().unwrap() as usize;
        assert_eq!(file.topics(), TOPICS.iter().map(|t| t.to_string()).collect::<Vec<_>>());
        for c in file.channels.values() {
            assert_eq!(c.encoding, "json", "{}", c.topic);
            let (name, encoding) = &file.schemas[&c.schema_id];
            assert_eq!(encoding, "jsonschema");
            assert!(name.starts_with("foxglove.") || name == "normnav.Speed", "{name}");
        }
        assert_eq!(file.statistics_count, Some((ticks * TOPICS.len()) as u64));
        for topic in TOPICS {
            let id = file.channel(topic);
            let times: Vec<u64> = file
                .messages
                .iter()
                .filter(|m| m.channel == id)
                .map(|m| m.log_time)
                .collect();
            assert_eq!(times.len(), ticks, "{topic}: one message per tick");
            assert!(
                times.iter().enumerate().all(|(k, t)| *t == k as u64 * 100_000_000),
                "{topic}: log times 100 ms apart"
            );
        }
        let grid = |topic: &str, tick: u64| -> Value {
            let id = file.channel(topic);
            let m = file
                .messages
                .iter()
                .find(|m| m.channel == id && m.log_time == tick * 100_000_000);
            serde_json::from_slice(&m.unwrap().data).unwrap()
        };
        let first = grid(TOPIC_SPATIAL, 0);
        assert_eq!(first["column_count"], expect["width"]);
        assert_eq!(first["cell_size"]["x"], expect["resolution"]);
        let cells = expect["cells"].as_array().unwrap();
        for c in cells {
            let g = grid(c["topic"].as_str().unwrap(), c["tick"].as_u64().unwrap());
            let data = base64(g["data"].as_str().unwrap());
            let row_stride = g["row_stride"].as_u64().unwrap() as usize;
            assert_eq!(data.len() / row_stride, expect["height"].as_u64().unwrap() as usize);
            let offset = g["fields"]
                .as_array()
                .unwrap()
                .iter()
                .find(|f| f["name"] == c["field"])
                .unwrap()["offset"]
                .as_u64()
                .unwrap() as usize;
            let (ix, iy) = (c["ix"].as_u64().unwrap() as usize, c["iy"].as_u64().unwrap() as usize);
            let i = iy * row_stride + ix * g["cell_stride"].as_u64().unwrap() as usize + offset;
            assert_eq!(u64::from(data[i]), c["value"].as_u64().unwrap(), "{c}");
            assert_eq!(g["pose"]["position"]["x"], c["origin"][0], "{c}");
        }
    }

    #[test]
    fn base64_decodes_the_standard_alphabet() {
        assert_eq!(base64("TWFu"), b"Man");
        assert_eq!(base64("TWE="), b"Ma");
        assert_eq!(base64("TQ=="), b"M");
        assert_eq!(base64("AP8="), [0, 255]);
    }
}
