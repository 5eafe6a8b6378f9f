//! File formats against fixtures made by independent tools (pycocotools, liblzf; see
//! `fixtures/make_fixtures.py`), and every malformed input as a clear error.

use perception::cloud::{read_cloud_file, read_kitti, read_pcd, CloudError};
use perception::mask::{Counts, Mask, MaskError, Rle};
use perception::segment::{read_gsam2, ResultError};
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(name)
}

fn json(name: &str) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(fixture(name)).unwrap()).unwrap()
}

fn mask_from_rows(rows: &[serde_json::Value]) -> Mask {
    let h = rows.len() as u32;
    let w = rows[0].as_str().unwrap().len() as u32;
    let mut m = Mask::new(w, h).unwrap();
    for (r, row) in rows.iter().enumerate() {
        for (c, ch) in row.as_str().unwrap().chars().enumerate() {
            if ch == '1' {
                m.set(c as u32, r as u32);
            }
        }
    }
    m
}

fn rle_of(v: &serde_json::Value) -> Rle {
    serde_json::from_value(v.clone()).unwrap()
}

#[test]
fn pycocotools_masks_decode_exactly() {
    let data = json("rle.json");
    for case in data["small"].as_array().unwrap() {
        let name = case["name"].as_str().unwrap();
        let rle = rle_of(&case["rle"]);
        let decoded = Mask::from_rle(&rle).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(decoded, mask_from_rows(case["rows"].as_array().unwrap()), "{name}");
        // The encoder writes pycocotools' string back.
        assert_eq!(decoded.to_rle(), rle, "{name}");
    }
}

#[test]
fn long_runs_decode_exactly() {
    let data = json("rle.json");
    for case in data["large"].as_array().unwrap() {
        let rle = rle_of(&case["rle"]);
        let [h, w] = rle.size;
        let mut expected = Mask::new(w as u32, h as u32).unwrap();
        for r in case["rects"].as_array().unwrap() {
            let r: Vec<u32> = r
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_u64().unwrap() as u32)
                .collect();
            for col in r[0]..r[2] {
                for row in r[1]..r[3] {
                    expected.set(col, row);
                }
            }
        }
        let decoded = Mask::from_rle(&rle).unwrap();
        assert_eq!(decoded, expected, "{}", case["name"]);
        assert_eq!(decoded.to_rle(), rle);
    }
}

#[test]
fn a_grounded_sam2_result_reads_every_annotation() {
    let text = std::fs::read_to_string(fixture("gsam2_result.json")).unwrap();
    let detections = read_gsam2(&text).unwrap();
    let expected = json("gsam2_expected.json");
    let expected = expected.as_array().unwrap();
    assert_eq!(detections.len(), expected.len());
    for (d, e) in detections.iter().zip(expected) {
        assert_eq!(d.class_name, e["class_name"].as_str().unwrap());
        assert_eq!(
            d.mask,
            mask_from_rows(e["rows"].as_array().unwrap()),
            "{}",
            d.class_name
        );
    }
    let scores: Vec<Option<f64>> = detections.iter().map(|d| d.score).collect();
    assert_eq!(scores, [Some(0.93), Some(0.88), Some(0.41)]);
    assert_eq!(detections[0].bbox, Some([1.5, 2.0, 30.25, 40.0]));
}

#[test]
fn an_rle_whose_size_disagrees_with_its_runs_or_the_image_is_an_error() {
    let data = json("rle.json");
    let mut rle = rle_of(&data["small"][5]["rle"]);
    rle.size = [rle.size[0], rle.size[1] + 1];
    assert!(matches!(Mask::from_rle(&rle), Err(MaskError::RleLength { .. })));
    let plain = Rle {
        size: [2, 2],
        counts: Counts::Plain(vec![1, 2]),
    };
    assert_eq!(
        Mask::from_rle(&plain),
        Err(MaskError::RleLength { expected: 4, found: 3 })
    );
    let text = std::fs::read_to_string(fixture("gsam2_result.json")).unwrap();
    let wrong = text.replace("\"img_width\": 64", "\"img_width\": 640");
    let e = read_gsam2(&wrong).unwrap_err();
    assert!(matches!(
        e,
        ResultError::ImageSize {
            index: 0,
            mask: (64, 48),
            image: (640, 48)
        }
    ));
    assert!(
        e.to_string()
            .contains("mask is 64 x 48 pixels but the image is 640 x 48"),
        "{e}"
    );
    let corrupt = text.replacen("\"counts\": \"", "\"counts\": \" ", 1);
    let e = read_gsam2(&corrupt).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("annotation 0 (`car`): RLE counts: character ' '"),
        "{e}"
    );
    assert!(matches!(
        read_gsam2("{\"annotations\": 3}"),
        Err(ResultError::Syntax(_))
    ));
    let boxes = text.replace("\"xyxy\"", "\"xywh\"");
    assert_eq!(read_gsam2(&boxes), Err(ResultError::BoxFormat("xywh".into())));
}

fn expected_points() -> Vec<[f64; 3]> {
    let v = json("cloud_points.json");
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let a = p.as_array().unwrap();
            [0, 1, 2].map(|i| f64::from(f32::from_bits(a[i].as_u64().unwrap() as u32)))
        })
        .collect()
}

fn same(a: &[[f64; 3]], b: &[[f64; 3]]) -> bool {
    a.len() == b.len()
        && a.iter()
            .zip(b)
            .all(|(p, q)| p.iter().zip(q).all(|(x, y)| x == y || (x.is_nan() && y.is_nan())))
}

#[test]
fn the_three_pcd_encodings_give_the_same_points() {
    let expected = expected_points();
    assert_eq!(expected.len(), 200);
    for name in ["cloud_ascii.pcd", "cloud_binary.pcd", "cloud_binary_compressed.pcd"] {
        let points = read_cloud_file(&fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"));
        let first = points.iter().zip(&expected).position(|(p, q)| !same(&[*p], &[*q]));
        assert!(
            same(&points, &expected),
            "{name}: {} points, first difference at {first:?}",
            points.len()
        );
    }
}

fn pcd_with(header: &str, data: &[u8]) -> Vec<u8> {
    let mut bytes = header.as_bytes().to_vec();
    bytes.extend_from_slice(data);
    bytes
}

const XYZ: &str = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\n";

#[test]
fn corrupt_pcd_headers_are_errors() {
    let cases: [(&str, &str); 8] = [
        (
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
            "3 fields are named but SIZE gives 2 values",
        ),
        (
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
            "field `z`: TYPE F with SIZE 2 is not a PCD type",
        ),
        (
            "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\nDATA ascii\n1 2\n",
            "needs fields x, y and z",
        ),
        (
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH two\nDATA ascii\n",
            "WIDTH: `two` is not a whole number",
        ),
        (
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nPOINTS 3\nDATA ascii\n",
            "POINTS 3 is not WIDTH * HEIGHT",
        ),
        (
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA zip\n",
            "DATA `zip` is not one of",
        ),
        (
            "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\n",
            "the header ends before its DATA line",
        ),
        (
            "VERSION 0.5\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
            "VERSION 0.5 is not supported",
        ),
    ];
    for (text, message) in cases {
        let e = read_pcd(text.as_bytes()).unwrap_err();
        assert!(e.to_string().contains(message), "{text:?}: {e}");
    }
    let e = read_pcd(b"VERSION 0.7\nFELDS x y z\n").unwrap_err();
    assert_eq!(
        e,
        CloudError::Header {
            line: 2,
            message: "unknown keyword `FELDS`".into()
        }
    );
    assert!(matches!(
        read_pcd(b"\xff\xfe\n"),
        Err(CloudError::Header { line: 1, .. })
    ));
}

#[test]
fn truncated_pcd_data_is_an_error() {
    let binary = pcd_with(&format!("{XYZ}DATA binary\n"), &[0u8; 20]);
    assert_eq!(
        read_pcd(&binary),
        Err(CloudError::Truncated {
            expected: 24,
            found: 20,
            unit: "bytes"
        })
    );
    let ascii = pcd_with(&format!("{XYZ}DATA ascii\n"), b"1 2 3\n");
    assert_eq!(
        read_pcd(&ascii),
        Err(CloudError::Truncated {
            expected: 2,
            found: 1,
            unit: "lines"
        })
    );
    let bad_line = pcd_with(&format!("{XYZ}DATA ascii\n"), b"1 2 3\n4 5\n");
    assert_eq!(
        read_pcd(&bad_line).unwrap_err(),
        CloudError::Ascii {
            line: 11,
            message: "2 values, the fields need 3".into()
        }
    );
    let bad_number = pcd_with(&format!("{XYZ}DATA ascii\n"), b"1 2 3\n4 five 6\n");
    assert!(read_pcd(&bad_number)
        .unwrap_err()
        .to_string()
        .contains("`five` is not a number"));
    let real = std::fs::read(fixture("cloud_binary_compressed.pcd")).unwrap();
    let cut = &real[..real.len() - 10];
    assert!(matches!(
        read_pcd(cut),
        Err(CloudError::Truncated { unit: "bytes", .. })
    ));
    let mut wrong_size = real.clone();
    let at = real.windows(18).position(|w| w == b"binary_compressed\n").unwrap() + 18;
    wrong_size[at + 4] ^= 1;
    assert!(read_pcd(&wrong_size)
        .unwrap_err()
        .to_string()
        .contains("the uncompressed size"));
    let mut corrupt = real.clone();
    corrupt[at + 8] = 0xff;
    assert!(matches!(read_pcd(&corrupt), Err(CloudError::Compressed(_))));
    let compressed = pcd_with(&format!("{XYZ}DATA binary_compressed\n"), &[1, 0]);
    assert!(matches!(
        read_pcd(&compressed),
        Err(CloudError::Truncated { expected: 8, .. })
    ));
}

#[test]
fn mismatched_field_sizes_in_binary_data_are_an_error() {
    // A header claiming 8-byte doubles over data written as float32.
    let header = "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nWIDTH 2\nDATA binary\n";
    let data: Vec<u8> = [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0]
        .iter()
        .flat_map(|v| v.to_le_bytes())
        .collect();
    assert_eq!(
        read_pcd(&pcd_with(header, &data)),
        Err(CloudError::Truncated {
            expected: 48,
            found: 24,
            unit: "bytes"
        })
    );
    let compressed_header = "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nWIDTH 2\nDATA binary_compressed\n";
    let mut body = 24u32.to_le_bytes().to_vec();
    body.extend(24u32.to_le_bytes());
    body.extend([23u8]);
    body.extend(&data);
    let e = read_pcd(&pcd_with(compressed_header, &body)).unwrap_err();
    assert!(
        e.to_string()
            .contains("the uncompressed size 24 is not POINTS * record size = 2 * 24"),
        "{e}"
    );
}

#[test]
fn binary_pcd_of_doubles_and_integers_reads() {
    let header = "VERSION 0.7\nFIELDS z i x y\nSIZE 8 1 2 4\nTYPE F U I I\nWIDTH 1\nDATA binary\n";
    let mut data = 1.5f64.to_le_bytes().to_vec();
    data.push(7);
    data.extend((-3i16).to_le_bytes());
    data.extend(100_000i32.to_le_bytes());
    assert_eq!(
        read_pcd(&pcd_with(header, &data)).unwrap(),
        vec![[-3.0, 100_000.0, 1.5]]
    );
}

#[test]
fn kitti_files_read_and_partial_ones_are_errors() {
    let dir = std::env::temp_dir().join(format!("perception-formats-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("000000.bin");
    let floats = [1.0f32, 2.0, 3.0, 0.5, 4.0, 5.0, 6.0, 0.25];
    std::fs::write(&path, floats.iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>()).unwrap();
    assert_eq!(read_cloud_file(&path).unwrap(), vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
    assert_eq!(read_kitti(&[0; 17]), Err(CloudError::KittiLength { len: 17 }));
    let missing = read_cloud_file(&dir.join("missing.pcd")).unwrap_err();
    assert!(matches!(missing, CloudError::Io { .. }));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn written_grounded_sam2_results_read_back() {
    let text = std::fs::read_to_string(fixture("gsam2_result.json")).unwrap();
    let detections = read_gsam2(&text).unwrap();
    let written = perception::segment::write_gsam2(&detections, (64, 48));
    assert_eq!(read_gsam2(&written).unwrap(), detections);
}
