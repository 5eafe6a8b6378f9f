//! PCD v0.7, as PCL writes it: a text header, then `ascii`, `binary` or
//! `binary_compressed` data.
//!
//! The header lists `FIELDS`, their `SIZE` in bytes, `TYPE` (`F` float, `I` signed,
//! `U` unsigned) and `COUNT` (elements per field, default 1), the cloud's `WIDTH` and
//! `HEIGHT`, `POINTS` (`WIDTH * HEIGHT`) and `DATA`. `binary` data stores one record per
//! point; `binary_compressed` stores the compressed and uncompressed sizes (two
//! little-endian `u32`) and then LZF data that decompresses to every field's values for
//! all points, one field after another. Only `x`, `y` and `z` are read (their first
//! element); any numeric type is accepted for them.

use super::lzf;
use super::CloudError;

/// The numeric type of a field.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Scalar {
    F32,
    F64,
    I8,
    I16,
    I32,
    I64,
    U8,
    U16,
    U32,
    U64,
}

impl Scalar {
    fn new(kind: &str, size: usize) -> Option<Self> {
        Some(match (kind, size) {
            ("F", 4) => Self::F32,
            ("F", 8) => Self::F64,
            ("I", 1) => Self::I8,
            ("I", 2) => Self::I16,
            ("I", 4) => Self::I32,
            ("I", 8) => Self::I64,
            ("U", 1) => Self::U8,
            ("U", 2) => Self::U16,
            ("U", 4) => Self::U32,
            ("U", 8) => Self::U64,
            _ => return None,
        })
    }

    /// Reads a little-endian value; `None` when `bytes` is shorter than the type.
    fn read(self, bytes: &[u8]) -> Option<f64> {
        fn arr<const N: usize>(b: &[u8]) -> Option<[u8; N]> {
            b.get(..N).and_then(|s| s.try_into().ok())
        }
        Some(match self {
            Self::F32 => f64::from(f32::from_le_bytes(arr(bytes)?)),
            Self::F64 => f64::from_le_bytes(arr(bytes)?),
            Self::I8 => f64::from(i8::from_le_bytes(arr(bytes)?)),
            Self::I16 => f64::from(i16::from_le_bytes(arr(bytes)?)),
            Self::I32 => f64::from(i32::from_le_bytes(arr(bytes)?)),
            Self::I64 => i64::from_le_bytes(arr(bytes)?) as f64,
            Self::U8 => f64::from(u8::from_le_bytes(arr(bytes)?)),
            Self::U16 => f64::from(u16::from_le_bytes(arr(bytes)?)),
            Self::U32 => f64::from(u32::from_le_bytes(arr(bytes)?)),
            Self::U64 => u64::from_le_bytes(arr(bytes)?) as f64,
        })
    }
}

/// Where one of `x`, `y`, `z` sits.
#[derive(Debug, Clone, Copy)]
struct Slot {
    scalar: Scalar,
    /// Byte offset of the field in a `binary` record.
    offset: usize,
    /// Byte offset of the field's block in decompressed `binary_compressed` data, per point stride.
    block: usize,
    /// Bytes per point of this field (`size * count`).
    stride: usize,
    /// Index of the field's first value on an ascii line.
    column: usize,
}

/// The parsed header.
#[derive(Debug)]
struct Header {
    xyz: [Slot; 3],
    record: usize,
    columns: usize,
    points: usize,
    data: Data,
    /// Byte offset of the data and the 1-based line it starts on.
    start: usize,
    line: usize,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Data {
    Ascii,
    Binary,
    Compressed,
}

/// Reads a PCD v0.7 file's `x`, `y`, `z`.
pub fn read_pcd(bytes: &[u8]) -> Result<Vec<[f64; 3]>, CloudError> {
    let header = parse_header(bytes)?;
    let data = bytes.get(header.start..).unwrap_or_default();
    match header.data {
        Data::Ascii => read_ascii(&header, data),
        Data::Binary => read_binary(&header, data),
        Data::Compressed => read_compressed(&header, data),
    }
}

/// Header lines as `(keyword, values)`, collected up to and including `DATA`.
#[derive(Debug, Default)]
struct Raw<'a> {
    version: Option<&'a str>,
    fields: Option<Vec<&'a str>>,
    size: Option<Vec<&'a str>>,
    kind: Option<Vec<&'a str>>,
    count: Option<Vec<&'a str>>,
    width: Option<usize>,
    height: Option<usize>,
    points: Option<usize>,
    data: Option<Data>,
}

fn parse_header(bytes: &[u8]) -> Result<Header, CloudError> {
    let mut raw = Raw::default();
    let mut start = 0;
    let mut line = 0;
    while raw.data.is_none() {
        line += 1;
        let rest = bytes.get(start..).unwrap_or_default();
        if rest.is_empty() {
            return Err(header_error(line, "the header ends before its DATA line"));
        }
        let end = rest.iter().position(|&b| b == b'\n').map_or(rest.len(), |i| i + 1);
        let text = std::str::from_utf8(&rest[..end]).map_err(|_| header_error(line, "the header is not text"))?;
        start += end;
        header_line(&mut raw, text.trim(), line)?;
    }
    build_header(raw, start, line + 1)
}

fn header_error(line: usize, message: impl Into<String>) -> CloudError {
    CloudError::Header {
        line,
        message: message.into(),
    }
}

fn header_line<'a>(raw: &mut Raw<'a>, text: &'a str, line: usize) -> Result<(), CloudError> {
    if text.is_empty() || text.starts_with('#') {
        return Ok(());
    }
    let mut words = text.split_whitespace();
    let keyword = words.next().unwrap_or_default();
    let values: Vec<&str> = words.collect();
    let number = |values: &[&str]| -> Result<usize, CloudError> {
        match values {
            [v] => v
                .parse()
                .map_err(|_| header_error(line, format!("{keyword}: `{v}` is not a whole number"))),
            _ => Err(header_error(line, format!("{keyword} takes one number"))),
        }
    };
    match keyword {
        "VERSION" => raw.version = values.first().copied(),
        "FIELDS" => raw.fields = Some(values),
        "SIZE" => raw.size = Some(values),
        "TYPE" => raw.kind = Some(values),
        "COUNT" => raw.count = Some(values),
        "WIDTH" => raw.width = Some(number(&values)?),
        "HEIGHT" => raw.height = Some(number(&values)?),
        "POINTS" => raw.points = Some(number(&values)?),
        "VIEWPOINT" => {}
        "DATA" => raw.data = Some(data_kind(&values, line)?),
        other => return Err(header_error(line, format!("unknown keyword `{other}`"))),
    }
    Ok(())
}

fn data_kind(values: &[&str], line: usize) -> Result<Data, CloudError> {
    match values {
        ["ascii"] => Ok(Data::Ascii),
        ["binary"] => Ok(Data::Binary),
        ["binary_compressed"] => Ok(Data::Compressed),
        _ => Err(header_error(
            line,
            format!(
                "DATA `{}` is not one of ascii, binary, binary_compressed",
                values.join(" ")
            ),
        )),
    }
}

fn build_header(raw: Raw<'_>, start: usize, line: usize) -> Result<Header, CloudError> {
    if let Some(v) = raw.version {
        if v != "0.7" && v != ".7" {
            return Err(CloudError::Fields(format!(
                "VERSION {v} is not supported; this reader reads PCD 0.7"
            )));
        }
    }
    let fields = raw.fields.ok_or_else(|| missing("FIELDS"))?;
    let sizes = raw.size.ok_or_else(|| missing("SIZE"))?;
    let kinds = raw.kind.ok_or_else(|| missing("TYPE"))?;
    let counts = raw.count.unwrap_or_else(|| vec!["1"; fields.len()]);
    for (name, list) in [("SIZE", &sizes), ("TYPE", &kinds), ("COUNT", &counts)] {
        if list.len() != fields.len() {
            return Err(CloudError::Fields(format!(
                "{} fields are named but {name} gives {} values",
                fields.len(),
                list.len()
            )));
        }
    }
    let width = raw.width.ok_or_else(|| missing("WIDTH"))?;
    let height = raw.height.unwrap_or(1);
    let area = width
        .checked_mul(height)
        .ok_or_else(|| CloudError::Fields("WIDTH * HEIGHT overflows".into()))?;
    let points = raw.points.unwrap_or(area);
    if points != area {
        return Err(CloudError::Fields(format!(
            "POINTS {points} is not WIDTH * HEIGHT = {width} * {height}"
        )));
    }
    let layout = layout(&fields, &sizes, &kinds, &counts, points)?;
    Ok(Header {
        xyz: layout.xyz,
        record: layout.record,
        columns: layout.columns,
        points,
        data: raw.data.unwrap_or(Data::Ascii),
        start,
        line,
    })
}

fn missing(keyword: &str) -> CloudError {
    CloudError::Fields(format!("the header has no {keyword} line"))
}

struct Layout {
    xyz: [Slot; 3],
    record: usize,
    columns: usize,
}

fn layout(
    fields: &[&str],
    sizes: &[&str],
    kinds: &[&str],
    counts: &[&str],
    points: usize,
) -> Result<Layout, CloudError> {
    let mut xyz: [Option<Slot>; 3] = [None; 3];
    let (mut offset, mut columns) = (0usize, 0usize);
    for (((name, size), kind), count) in fields.iter().zip(sizes).zip(kinds).zip(counts) {
        let size: usize = size
            .parse()
            .map_err(|_| CloudError::Fields(format!("field `{name}`: SIZE `{size}` is not a whole number")))?;
        let count: usize =
            count.parse().ok().filter(|&c| c >= 1).ok_or_else(|| {
                CloudError::Fields(format!("field `{name}`: COUNT `{count}` is not a whole number >= 1"))
            })?;
        let scalar = Scalar::new(kind, size).ok_or_else(|| {
            CloudError::Fields(format!(
                "field `{name}`: TYPE {kind} with SIZE {size} is not a PCD type (F 4/8, I or U 1/2/4/8)"
            ))
        })?;
        let stride = size * count;
        let slot = Slot {
            scalar,
            offset,
            block: offset,
            stride,
            column: columns,
        };
        if let Some(axis) = ["x", "y", "z"].iter().position(|a| a == name) {
            xyz[axis] = Some(slot);
        }
        offset += stride;
        columns += count;
    }
    let [Some(x), Some(y), Some(z)] = xyz else {
        return Err(CloudError::Fields(format!(
            "the cloud needs fields x, y and z; it has {}",
            fields.join(" ")
        )));
    };
    // `offset` is the record size; a block offset is the record offset times the point count.
    let mut xyz = [x, y, z];
    for slot in &mut xyz {
        slot.block = slot
            .offset
            .checked_mul(points)
            .ok_or_else(|| CloudError::Fields("the cloud's size overflows".into()))?;
    }
    Ok(Layout {
        xyz,
        record: offset,
        columns,
    })
}

fn read_binary(header: &Header, data: &[u8]) -> Result<Vec<[f64; 3]>, CloudError> {
    let expected = header
        .points
        .checked_mul(header.record)
        .ok_or_else(|| CloudError::Fields("the cloud's size overflows".into()))?;
    if data.len() < expected {
        return Err(CloudError::Truncated {
            expected,
            found: data.len(),
            unit: "bytes",
        });
    }
    let point = |record: &[u8]| {
        header.xyz.map(|s| {
            record
                .get(s.offset..)
                .and_then(|b| s.scalar.read(b))
                .unwrap_or(f64::NAN)
        })
    };
    Ok(data
        .chunks_exact(header.record.max(1))
        .take(header.points)
        .map(point)
        .collect())
}

/// The most one LZF byte can expand to: a three-byte reference writes 264 bytes.
const LZF_MAX_RATIO: usize = 88;

fn read_compressed(header: &Header, data: &[u8]) -> Result<Vec<[f64; 3]>, CloudError> {
    let word = |at: usize| {
        data.get(at..at + 4)
            .and_then(|b| b.try_into().ok())
            .map(u32::from_le_bytes)
    };
    let (Some(packed), Some(unpacked)) = (word(0), word(4)) else {
        return Err(CloudError::Truncated {
            expected: 8,
            found: data.len(),
            unit: "bytes",
        });
    };
    let (packed, unpacked) = (packed as usize, unpacked as usize);
    let expected = header.points.checked_mul(header.record);
    if expected != Some(unpacked) {
        return Err(CloudError::Compressed(format!(
            "the uncompressed size {unpacked} is not POINTS * record size = {} * {}",
            header.points, header.record
        )));
    }
    let body = data.get(8..8 + packed).ok_or(CloudError::Truncated {
        expected: packed,
        found: data.len().saturating_sub(8),
        unit: "bytes",
    })?;
    if unpacked > packed.saturating_mul(LZF_MAX_RATIO) + 32 {
        return Err(CloudError::Compressed(format!(
            "{packed} compressed bytes cannot hold {unpacked} bytes"
        )));
    }
    let raw = lzf::decompress(body, unpacked).map_err(|e| CloudError::Compressed(e.to_string()))?;
    let value = |s: &Slot, i: usize| {
        raw.get(s.block + i * s.stride..)
            .and_then(|b| s.scalar.read(b))
            .unwrap_or(f64::NAN)
    };
    Ok((0..header.points).map(|i| header.xyz.map(|s| value(&s, i))).collect())
}

fn read_ascii(header: &Header, data: &[u8]) -> Result<Vec<[f64; 3]>, CloudError> {
    let text = std::str::from_utf8(data).map_err(|e| CloudError::Ascii {
        line: header.line,
        message: format!("not text (invalid byte at offset {})", e.valid_up_to()),
    })?;
    let mut points = Vec::with_capacity(header.points.min(text.len() / 2));
    let lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty());
    for (index, line) in lines.take(header.points) {
        points.push(ascii_point(header, line, header.line + index)?);
    }
    if points.len() < header.points {
        return Err(CloudError::Truncated {
            expected: header.points,
            found: points.len(),
            unit: "lines",
        });
    }
    Ok(points)
}

fn ascii_point(header: &Header, line: &str, number: usize) -> Result<[f64; 3], CloudError> {
    let values: Vec<&str> = line.split_whitespace().collect();
    if values.len() != header.columns {
        return Err(CloudError::Ascii {
            line: number,
            message: format!("{} values, the fields need {}", values.len(), header.columns),
        });
    }
    let mut point = [0.0; 3];
    for (axis, slot) in header.xyz.iter().enumerate() {
        let word = values.get(slot.column).copied().unwrap_or_default();
        point[axis] = word.parse().map_err(|_| CloudError::Ascii {
            line: number,
            message: format!("`{word}` is not a number"),
        })?;
    }
    Ok(point)
}
