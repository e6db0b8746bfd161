//! Point Cloud Library PCD files (v0.5-0.7): `DATA ascii`, `binary` and `binary_compressed`
//! (LZF), with x, y, z of any PCD numeric type among other fields.
//!
//! The whole file is read into one buffer and decoded in place: no per-point allocation, and no
//! allocation larger than what the file's bytes can describe.

use std::path::Path;

use super::{MapFormat, MapInfo, PointCloud};
use crate::{Error, Result};

/// A numeric PCD type: `TYPE` letter and `SIZE`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    F4,
    F8,
    I1,
    I2,
    I4,
    I8,
    U1,
    U2,
    U4,
    U8,
}

impl Kind {
    fn new(letter: &str, size: usize) -> Option<Kind> {
        Some(match (letter.to_ascii_uppercase().as_str(), size) {
            ("F", 4) => Kind::F4,
            ("F", 8) => Kind::F8,
            ("I", 1) => Kind::I1,
            ("I", 2) => Kind::I2,
            ("I", 4) => Kind::I4,
            ("I", 8) => Kind::I8,
            ("U", 1) => Kind::U1,
            ("U", 2) => Kind::U2,
            ("U", 4) => Kind::U4,
            ("U", 8) => Kind::U8,
            _ => return None,
        })
    }

    /// Decodes a little-endian value from the start of `b` (at least the type's size long).
    #[inline(always)]
    fn decode(self, b: &[u8]) -> f64 {
        fn a<const N: usize>(b: &[u8]) -> [u8; N] {
            let mut out = [0u8; N];
            out.copy_from_slice(&b[..N]);
            out
        }
        match self {
            Kind::F4 => f64::from(f32::from_le_bytes(a(b))),
            Kind::F8 => f64::from_le_bytes(a(b)),
            Kind::I1 => f64::from(b[0] as i8),
            Kind::I2 => f64::from(i16::from_le_bytes(a(b))),
            Kind::I4 => f64::from(i32::from_le_bytes(a(b))),
            Kind::I8 => i64::from_le_bytes(a(b)) as f64,
            Kind::U1 => f64::from(b[0]),
            Kind::U2 => f64::from(u16::from_le_bytes(a(b))),
            Kind::U4 => f64::from(u32::from_le_bytes(a(b))),
            Kind::U8 => u64::from_le_bytes(a(b)) as f64,
        }
    }
}

/// One `FIELDS` entry.
#[derive(Debug)]
struct Field {
    name: String,
    kind: Kind,
    size: usize,
    count: usize,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Data {
    Ascii,
    Binary,
    BinaryCompressed,
}

impl Data {
    fn name(self) -> &'static str {
        match self {
            Data::Ascii => "ascii",
            Data::Binary => "binary",
            Data::BinaryCompressed => "binary_compressed",
        }
    }
}

/// A parsed PCD header.
#[derive(Debug)]
struct Header {
    version: Option<String>,
    fields: Vec<Field>,
    points: usize,
    data: Data,
    /// Byte offset of the first byte after the `DATA` line.
    data_start: usize,
    /// Number of lines up to and including the `DATA` line.
    lines: usize,
}

impl Header {
    /// Bytes per point in the binary layouts.
    fn record_len(&self) -> Option<usize> {
        self.fields.iter().try_fold(0usize, |acc, f| {
            acc.checked_add(f.size.checked_mul(f.count)?)
        })
    }

    /// The index in `fields` of x, y and z.
    fn xyz(&self) -> Option<[usize; 3]> {
        let find = |n: &str| {
            self.fields
                .iter()
                .position(|f| f.name.eq_ignore_ascii_case(n))
        };
        Some([find("x")?, find("y")?, find("z")?])
    }
}

/// Reads a PCD file.
pub(crate) fn read(path: &Path) -> Result<PointCloud> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let header = parse_header(path, &bytes)?;
    let xyz = header.xyz().ok_or_else(|| {
        Error::parse(
            path,
            None,
            format!(
                "the FIELDS line has no x, y and z (it lists: {}); roadsight needs point \
                 coordinates named x y z",
                header
                    .fields
                    .iter()
                    .map(|f| f.name.as_str())
                    .collect::<Vec<_>>()
                    .join(" ")
            ),
        )
    })?;
    let body = &bytes[header.data_start..];
    let points = match header.data {
        Data::Ascii => read_ascii(path, &header, xyz, body)?,
        Data::Binary => read_binary(path, &header, xyz, body)?,
        Data::BinaryCompressed => read_compressed(path, &header, xyz, body)?,
    };
    let variant = match &header.version {
        Some(v) => format!("PCD v{v} {}", header.data.name()),
        None => format!("PCD {}", header.data.name()),
    };
    let info = MapInfo {
        path: path.to_path_buf(),
        format: MapFormat::Pcd,
        variant,
        crs: None,
        units: None,
    };
    PointCloud::validated(points, None, info)
}

fn parse_header(path: &Path, bytes: &[u8]) -> Result<Header> {
    let err = |line: usize, msg: String| Error::parse(path, Some(line), msg);
    let mut pos = 0usize;
    let mut line_no = 0usize;
    let mut version = None;
    let mut names: Option<Vec<String>> = None;
    let mut sizes: Option<Vec<usize>> = None;
    let mut types: Option<Vec<String>> = None;
    let mut counts: Option<Vec<usize>> = None;
    let mut width: Option<usize> = None;
    let mut height: Option<usize> = None;
    let mut points: Option<usize> = None;
    loop {
        if pos >= bytes.len() {
            return Err(Error::parse(
                path,
                None,
                if line_no == 0 {
                    "the file is empty; expected a PCD header (VERSION, FIELDS, ..., DATA)"
                        .to_string()
                } else {
                    "the header has no DATA line; the file is truncated or not a PCD file"
                        .to_string()
                },
            ));
        }
        let end = bytes[pos..]
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |i| pos + i + 1);
        let raw = &bytes[pos..end];
        pos = end;
        line_no += 1;
        let text = std::str::from_utf8(raw).map_err(|_| {
            err(
                line_no,
                "the header line is not text (invalid UTF-8); this is not a PCD file or its header \
                 is corrupt"
                    .into(),
            )
        })?;
        let text = text.trim();
        if text.is_empty() || text.starts_with('#') {
            continue;
        }
        let mut tokens = text.split_whitespace();
        let keyword = tokens.next().unwrap_or_default().to_ascii_uppercase();
        let rest: Vec<&str> = tokens.collect();
        let numbers = |what: &str| -> Result<Vec<usize>> {
            rest.iter()
                .map(|t| {
                    t.parse::<usize>().map_err(|_| {
                        err(
                            line_no,
                            format!("{what} value `{t}` is not a non-negative integer"),
                        )
                    })
                })
                .collect()
        };
        let one = |what: &str| -> Result<usize> {
            match numbers(what)?.as_slice() {
                [n] => Ok(*n),
                _ => Err(err(line_no, format!("{what} needs exactly one integer"))),
            }
        };
        match keyword.as_str() {
            "VERSION" => {
                let v = rest.first().copied().unwrap_or_default();
                version = Some(if v.starts_with('.') {
                    format!("0{v}")
                } else {
                    v.to_string()
                });
            }
            "FIELDS" | "COLUMNS" => names = Some(rest.iter().map(|s| s.to_string()).collect()),
            "SIZE" => sizes = Some(numbers("SIZE")?),
            "TYPE" => types = Some(rest.iter().map(|s| s.to_string()).collect()),
            "COUNT" => counts = Some(numbers("COUNT")?),
            "WIDTH" => width = Some(one("WIDTH")?),
            "HEIGHT" => height = Some(one("HEIGHT")?),
            "POINTS" => points = Some(one("POINTS")?),
            "VIEWPOINT" => {}
            "DATA" => {
                let data = match rest.first().map(|s| s.to_ascii_lowercase()).as_deref() {
                    Some("ascii") => Data::Ascii,
                    Some("binary") => Data::Binary,
                    Some("binary_compressed") => Data::BinaryCompressed,
                    other => {
                        return Err(err(
                            line_no,
                            format!(
                                "unknown DATA kind `{}`; PCD data is ascii, binary or \
                                 binary_compressed",
                                other.unwrap_or_default()
                            ),
                        ));
                    }
                };
                let names =
                    names.ok_or_else(|| err(line_no, "the header has no FIELDS line".into()))?;
                let sizes =
                    sizes.ok_or_else(|| err(line_no, "the header has no SIZE line".into()))?;
                let types =
                    types.ok_or_else(|| err(line_no, "the header has no TYPE line".into()))?;
                let counts = counts.unwrap_or_else(|| vec![1; names.len()]);
                if sizes.len() != names.len()
                    || types.len() != names.len()
                    || counts.len() != names.len()
                {
                    return Err(err(
                        line_no,
                        format!(
                            "FIELDS lists {} fields but SIZE has {}, TYPE {} and COUNT {} values; \
                             they must match",
                            names.len(),
                            sizes.len(),
                            types.len(),
                            counts.len()
                        ),
                    ));
                }
                let mut fields = Vec::with_capacity(names.len());
                for (((name, size), letter), count) in
                    names.into_iter().zip(sizes).zip(types).zip(counts)
                {
                    let kind = Kind::new(&letter, size).ok_or_else(|| {
                        err(
                            line_no,
                            format!(
                                "field `{name}` has TYPE {letter} SIZE {size}, not a PCD type (F 4, \
                                 F 8, I/U 1, 2, 4 or 8)"
                            ),
                        )
                    })?;
                    if count == 0 {
                        return Err(err(line_no, format!("field `{name}` has COUNT 0")));
                    }
                    fields.push(Field {
                        name,
                        kind,
                        size,
                        count,
                    });
                }
                let points = match (points, width, height) {
                    (Some(p), _, _) => p,
                    (None, Some(w), Some(h)) => w.checked_mul(h).ok_or_else(|| {
                        err(line_no, format!("WIDTH {w} x HEIGHT {h} is too large"))
                    })?,
                    (None, Some(w), None) => w,
                    _ => {
                        return Err(err(
                            line_no,
                            "the header has neither POINTS nor WIDTH".into(),
                        ));
                    }
                };
                let header = Header {
                    version,
                    fields,
                    points,
                    data,
                    data_start: pos,
                    lines: line_no,
                };
                if header.record_len().is_none() {
                    return Err(err(
                        line_no,
                        "the SIZE and COUNT values are impossibly large".into(),
                    ));
                }
                return Ok(header);
            }
            _ => {
                return Err(err(
                    line_no,
                    format!(
                        "unexpected header line `{}`; this is not a PCD file or its header is \
                         corrupt",
                        text.chars().take(60).collect::<String>()
                    ),
                ));
            }
        }
    }
}

/// The "fewer points than declared" error of the binary layouts.
fn too_short(path: &Path, header: &Header, needed: Option<usize>, have: usize) -> Error {
    Error::parse(
        path,
        None,
        format!(
            "the header declares {} points ({} bytes of {} data) but only {have} bytes follow it; \
             the file is truncated or its POINTS/WIDTH/HEIGHT are wrong",
            header.points,
            needed.map_or_else(|| "too many".to_string(), |n| n.to_string()),
            header.data.name()
        ),
    )
}

fn read_binary(
    path: &Path,
    header: &Header,
    xyz: [usize; 3],
    body: &[u8],
) -> Result<Vec<[f64; 3]>> {
    let record = header.record_len().unwrap_or(usize::MAX);
    let needed = header.points.checked_mul(record);
    let data = match needed {
        Some(n) if n <= body.len() => &body[..n],
        _ => return Err(too_short(path, header, needed, body.len())),
    };
    let mut offsets = [0usize; 3];
    let mut kinds = [Kind::F4; 3];
    for (a, &fi) in xyz.iter().enumerate() {
        offsets[a] = header.fields[..fi].iter().map(|f| f.size * f.count).sum();
        kinds[a] = header.fields[fi].kind;
    }
    let mut points = Vec::with_capacity(header.points);
    if kinds == [Kind::F4; 3] && offsets == [0, 4, 8] {
        // The common layout (x y z floats first) gets a branch-free loop.
        points.extend(data.chunks_exact(record).map(|r| {
            [
                Kind::F4.decode(&r[0..4]),
                Kind::F4.decode(&r[4..8]),
                Kind::F4.decode(&r[8..12]),
            ]
        }));
    } else {
        points.extend(data.chunks_exact(record).map(|r| {
            [
                kinds[0].decode(&r[offsets[0]..]),
                kinds[1].decode(&r[offsets[1]..]),
                kinds[2].decode(&r[offsets[2]..]),
            ]
        }));
    }
    Ok(points)
}

fn read_compressed(
    path: &Path,
    header: &Header,
    xyz: [usize; 3],
    body: &[u8],
) -> Result<Vec<[f64; 3]>> {
    let corrupt = |msg: String| Error::parse(path, None, msg);
    if body.len() < 8 {
        return Err(corrupt(
            "binary_compressed data must start with its compressed and uncompressed sizes, but the \
             file ends first; it is truncated"
                .into(),
        ));
    }
    let compressed = u32::from_le_bytes([body[0], body[1], body[2], body[3]]) as usize;
    let uncompressed = u32::from_le_bytes([body[4], body[5], body[6], body[7]]) as usize;
    let input = body.get(8..8 + compressed).ok_or_else(|| {
        corrupt(format!(
            "the compressed block declares {compressed} bytes but only {} follow; the file is \
             truncated",
            body.len() - 8
        ))
    })?;
    let record = header.record_len().unwrap_or(usize::MAX);
    let needed = header.points.checked_mul(record);
    if needed != Some(uncompressed) {
        return Err(corrupt(format!(
            "the header declares {} points of {record} bytes ({} bytes) but the compressed block \
             holds {uncompressed}; the POINTS/WIDTH/HEIGHT or FIELDS lines are wrong",
            header.points,
            needed.map_or_else(|| "too many".to_string(), |n| n.to_string()),
        )));
    }
    // LZF expands at most 88-fold (3 input bytes for 264 output bytes).
    if uncompressed > compressed.saturating_mul(88) {
        return Err(corrupt(format!(
            "the compressed block declares {uncompressed} bytes from only {compressed}, more than \
             LZF can expand; the file is corrupt"
        )));
    }
    let mut data = Vec::with_capacity(uncompressed);
    lzf_decompress(input, &mut data, uncompressed).map_err(|e| {
        corrupt(format!(
            "the LZF-compressed data is corrupt ({e}); re-export the file"
        ))
    })?;
    // The uncompressed block stores fields one after another (all x, then all y, ...).
    let n = header.points;
    let mut columns: [(&[u8], usize, Kind); 3] = [(&[], 1, Kind::F4); 3];
    for (a, &fi) in xyz.iter().enumerate() {
        let start: usize = header.fields[..fi]
            .iter()
            .map(|f| f.size * f.count * n)
            .sum();
        let f = &header.fields[fi];
        let stride = f.size * f.count;
        columns[a] = (&data[start..start + stride * n], stride, f.kind);
    }
    let mut points = Vec::with_capacity(n);
    let col = |a: usize| {
        let (bytes, stride, kind) = columns[a];
        bytes.chunks_exact(stride).map(move |b| kind.decode(b))
    };
    points.extend(col(0).zip(col(1)).zip(col(2)).map(|((x, y), z)| [x, y, z]));
    Ok(points)
}

/// Decompresses LZF (liblzf's format, as PCL writes it) into `out`, which must end up exactly
/// `expected` bytes long.
fn lzf_decompress(
    input: &[u8],
    out: &mut Vec<u8>,
    expected: usize,
) -> std::result::Result<(), String> {
    let mut i = 0usize;
    let eof = || "it ends inside a block".to_string();
    while i < input.len() {
        let ctrl = usize::from(input[i]);
        i += 1;
        if ctrl < 32 {
            let len = ctrl + 1;
            let literal = input.get(i..i + len).ok_or_else(eof)?;
            if out.len() + len > expected {
                return Err(format!("it expands past the declared {expected} bytes"));
            }
            out.extend_from_slice(literal);
            i += len;
        } else {
            let mut len = ctrl >> 5;
            if len == 7 {
                len += usize::from(*input.get(i).ok_or_else(eof)?);
                i += 1;
            }
            len += 2;
            let back = ((ctrl & 0x1f) << 8) + usize::from(*input.get(i).ok_or_else(eof)?) + 1;
            i += 1;
            if back > out.len() {
                return Err(format!(
                    "a back reference points {back} bytes back from byte {}",
                    out.len()
                ));
            }
            if out.len() + len > expected {
                return Err(format!("it expands past the declared {expected} bytes"));
            }
            let start = out.len() - back;
            if back >= len {
                out.extend_from_within(start..start + len);
            } else {
                for k in 0..len {
                    let b = out[start + k];
                    out.push(b);
                }
            }
        }
    }
    if out.len() != expected {
        return Err(format!(
            "it expands to {} bytes, not the declared {expected}",
            out.len()
        ));
    }
    Ok(())
}

fn read_ascii(path: &Path, header: &Header, xyz: [usize; 3], body: &[u8]) -> Result<Vec<[f64; 3]>> {
    let values_per_point: usize = header.fields.iter().map(|f| f.count).sum();
    let mut index = [0usize; 3];
    for (a, &fi) in xyz.iter().enumerate() {
        index[a] = header.fields[..fi].iter().map(|f| f.count).sum();
    }
    let last = index.iter().copied().max().unwrap_or(0);
    // Each point takes at least "0 0 0\n".
    let mut points = Vec::with_capacity(header.points.min(body.len() / 6));
    let mut line_no = header.lines;
    let mut rest = body;
    while points.len() < header.points && !rest.is_empty() {
        let end = rest
            .iter()
            .position(|&b| b == b'\n')
            .map_or(rest.len(), |i| i + 1);
        let raw = &rest[..end];
        rest = &rest[end..];
        line_no += 1;
        let err = |msg: String| Error::parse(path, Some(line_no), msg);
        let text = std::str::from_utf8(raw)
            .map_err(|_| err("the line is not text (invalid UTF-8); the file is corrupt".into()))?;
        let text = text.trim();
        if text.is_empty() {
            continue;
        }
        let mut p = [0.0f64; 3];
        let mut found = 0usize;
        for (k, token) in text.split_whitespace().enumerate().take(last + 1) {
            found = k + 1;
            if let Some(a) = index.iter().position(|&i| i == k) {
                let v = token.parse::<f64>().map_err(|_| {
                    err(format!(
                        "`{token}` is not a number (field {})",
                        header.fields[xyz[a]].name
                    ))
                })?;
                if !v.is_finite() {
                    return Err(err(format!(
                        "non-finite coordinate `{token}`; remove NaN and infinite points first \
                         (e.g. pcl::removeNaNFromPointCloud)"
                    )));
                }
                p[a] = v;
            }
        }
        if found <= last {
            return Err(err(format!(
                "the line has {found} values but FIELDS/COUNT declare {values_per_point}"
            )));
        }
        points.push(p);
    }
    if points.len() < header.points {
        return Err(Error::parse(
            path,
            None,
            format!(
                "the header declares {} points but the data has only {}; the file is truncated or \
                 its POINTS/WIDTH/HEIGHT are wrong",
                header.points,
                points.len()
            ),
        ));
    }
    Ok(points)
}

/// Writes `points` as a binary PCD v0.7 file with fields x y z: `F 4` when every coordinate is
/// within ±65 536 (float error under 4 mm), else `F 8` so that large (e.g. UTM) coordinates keep
/// their millimetres. The file appears atomically: it is written next to `path` and renamed.
///
/// # Errors
/// [`Error::InvalidField`] for a non-finite coordinate, [`Error::Io`] when the file cannot be
/// written.
pub fn write_binary(path: &Path, points: &[[f64; 3]]) -> Result<()> {
    super::check_finite(points)?;
    let small = points.iter().all(|p| p.iter().all(|c| c.abs() <= 65_536.0));
    let (size, value_len) = if small { (4, 4) } else { (8, 8) };
    let n = points.len();
    let mut bytes = format!(
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE {size} {size} \
         {size}\nTYPE F F F\nCOUNT 1 1 1\nWIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS \
         {n}\nDATA binary\n"
    )
    .into_bytes();
    bytes.reserve(n * 3 * value_len);
    for p in points {
        for &c in p {
            if small {
                bytes.extend_from_slice(&(c as f32).to_le_bytes());
            } else {
                bytes.extend_from_slice(&c.to_le_bytes());
            }
        }
    }
    crate::fsutil::write_atomically(path, |tmp| {
        std::fs::write(tmp, &bytes).map_err(|e| Error::io(tmp, e))
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used)]
pub(crate) mod tests {
    use super::*;

    /// A greedy LZF compressor (liblzf's format) for fixtures.
    pub(crate) fn lzf_compress(input: &[u8]) -> Vec<u8> {
        fn flush(out: &mut Vec<u8>, lit: &mut Vec<u8>) {
            for c in lit.chunks(32) {
                out.push((c.len() - 1) as u8);
                out.extend_from_slice(c);
            }
            lit.clear();
        }
        let mut out = Vec::new();
        let mut lit = Vec::new();
        let mut table = vec![usize::MAX; 1 << 14];
        let mut i = 0;
        while i + 2 < input.len() {
            let h = ((usize::from(input[i]) << 16
                | usize::from(input[i + 1]) << 8
                | usize::from(input[i + 2]))
            .wrapping_mul(2_654_435_761)
                >> 8)
                & ((1 << 14) - 1);
            let cand = table[h];
            table[h] = i;
            if cand != usize::MAX && i - cand <= 8192 && input[cand..cand + 3] == input[i..i + 3] {
                let max = (input.len() - i).min(264);
                let mut len = 3;
                while len < max && input[cand + len] == input[i + len] {
                    len += 1;
                }
                flush(&mut out, &mut lit);
                let off = i - cand - 1;
                let l = len - 2;
                if l < 7 {
                    out.push(((l << 5) | (off >> 8)) as u8);
                } else {
                    out.push(((7 << 5) | (off >> 8)) as u8);
                    out.push((l - 7) as u8);
                }
                out.push((off & 0xff) as u8);
                i += len;
            } else {
                lit.push(input[i]);
                i += 1;
            }
        }
        lit.extend_from_slice(&input[i..]);
        flush(&mut out, &mut lit);
        out
    }

    /// A binary_compressed PCD with fields x y z (F 4), intensity (F 4), label (U 1) and a
    /// 2-wide `_` padding field.
    pub(crate) fn compressed_pcd(points: &[[f64; 3]]) -> Vec<u8> {
        let n = points.len();
        let mut soa = Vec::new();
        for a in 0..3 {
            for p in points {
                soa.extend_from_slice(&(p[a] as f32).to_le_bytes());
            }
        }
        for (i, _) in points.iter().enumerate() {
            soa.extend_from_slice(&(i as f32 * 0.5).to_le_bytes());
        }
        for (i, _) in points.iter().enumerate() {
            soa.push((i % 7) as u8);
        }
        soa.extend(std::iter::repeat_n(0u8, 2 * n));
        let packed = lzf_compress(&soa);
        let mut out = format!(
            "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity label _\n\
             SIZE 4 4 4 4 1 1\nTYPE F F F F U U\nCOUNT 1 1 1 1 1 2\nWIDTH {n}\nHEIGHT 1\n\
             VIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA binary_compressed\n"
        )
        .into_bytes();
        out.extend_from_slice(&(packed.len() as u32).to_le_bytes());
        out.extend_from_slice(&(soa.len() as u32).to_le_bytes());
        out.extend_from_slice(&packed);
        out
    }

    fn grid(n: usize) -> Vec<[f64; 3]> {
        (0..n)
            .map(|i| {
                [
                    (i % 10) as f64 * 0.5,
                    (i / 10) as f64 * 0.25,
                    1.0 + (i % 3) as f64,
                ]
            })
            .collect()
    }

    fn read_bytes(dir: &Path, bytes: &[u8]) -> Result<PointCloud> {
        let path = dir.join("t.pcd");
        std::fs::write(&path, bytes).unwrap();
        read(&path)
    }

    fn header(
        fields: &str,
        size: &str,
        ty: &str,
        count: Option<&str>,
        n: usize,
        data: &str,
    ) -> String {
        let count = count.map(|c| format!("COUNT {c}\n")).unwrap_or_default();
        format!(
            "# .PCD v0.7 - Point Cloud Data file format\nVERSION .7\nFIELDS {fields}\nSIZE {size}\nTYPE {ty}\n\
             {count}WIDTH {n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {data}\n"
        )
    }

    #[test]
    fn lzf_round_trip() {
        let mut data: Vec<u8> = (0..5000u32)
            .flat_map(|i| ((i / 7) as f32).to_le_bytes())
            .collect();
        data.extend(std::iter::repeat_n(9u8, 1000));
        data.extend((0..300u32).map(|i| (i * 31 % 251) as u8));
        let packed = lzf_compress(&data);
        assert!(packed.len() < data.len() / 2);
        let mut out = Vec::new();
        lzf_decompress(&packed, &mut out, data.len()).unwrap();
        assert_eq!(out, data);
        // literal-only LZF is valid too
        let literal: Vec<u8> = data[..100]
            .chunks(32)
            .flat_map(|c| std::iter::once((c.len() - 1) as u8).chain(c.iter().copied()))
            .collect();
        let mut out = Vec::new();
        lzf_decompress(&literal, &mut out, 100).unwrap();
        assert_eq!(out, data[..100]);
        // corrupt streams
        for bad in [&[0x20u8, 0][..], &[5, 1, 2], &[0xE0], &[0x40]] {
            assert!(lzf_decompress(bad, &mut Vec::new(), 100).is_err());
        }
        assert!(lzf_decompress(&packed, &mut Vec::new(), data.len() - 1).is_err());
        assert!(lzf_decompress(&packed, &mut Vec::new(), data.len() + 1).is_err());
    }

    #[test]
    fn ascii_with_other_fields_and_counts() {
        let dir = tempfile::tempdir().unwrap();
        let mut s = header(
            "rgb x normal y z",
            "4 4 4 8 4",
            "U F F F F",
            Some("1 1 3 1 1"),
            3,
            "ascii",
        );
        s.push_str("7 1.5 0 0 1 2.5 3.5\n\n8 -1 0 0 1 -2 -3\r\n9 1e3 0 0 1 2e3 3e-3\n");
        let pc = read_bytes(dir.path(), s.as_bytes()).unwrap();
        assert_eq!(
            pc.points,
            vec![[1.5, 2.5, 3.5], [-1.0, -2.0, -3.0], [1000.0, 2000.0, 0.003]]
        );
        assert_eq!(pc.info.variant, "PCD v0.7 ascii");
        assert_eq!(pc.info.format, MapFormat::Pcd);
        assert!(pc.classification.is_none());
    }

    #[test]
    fn binary_f4_and_f8_with_padding() {
        let dir = tempfile::tempdir().unwrap();
        let pts = grid(50);
        // x y z floats first: the fast path
        let mut b = header(
            "x y z intensity",
            "4 4 4 4",
            "F F F F",
            None,
            pts.len(),
            "binary",
        )
        .into_bytes();
        for p in &pts {
            for c in p {
                b.extend_from_slice(&(*c as f32).to_le_bytes());
            }
            b.extend_from_slice(&7f32.to_le_bytes());
        }
        let pc = read_bytes(dir.path(), &b).unwrap();
        assert_eq!(pc.points, pts);
        assert_eq!(pc.info.variant, "PCD v0.7 binary");
        // doubles behind other fields, one of them a 3-wide u16
        let mut b = header(
            "t z _ y x",
            "1 8 2 8 8",
            "U F U F F",
            Some("1 1 3 1 1"),
            pts.len(),
            "binary",
        )
        .into_bytes();
        for p in &pts {
            b.push(1);
            b.extend_from_slice(&p[2].to_le_bytes());
            b.extend_from_slice(&[0; 6]);
            b.extend_from_slice(&p[1].to_le_bytes());
            b.extend_from_slice(&p[0].to_le_bytes());
        }
        b.extend_from_slice(b"trailing bytes are ignored");
        let pc = read_bytes(dir.path(), &b).unwrap();
        assert_eq!(pc.points, pts);
        // integer coordinates
        let mut b = header("x y z", "2 4 1", "I U U", None, 2, "binary").into_bytes();
        for (x, y, z) in [(-3i16, 70_000u32, 200u8), (5, 1, 0)] {
            b.extend_from_slice(&x.to_le_bytes());
            b.extend_from_slice(&y.to_le_bytes());
            b.push(z);
        }
        let pc = read_bytes(dir.path(), &b).unwrap();
        assert_eq!(pc.points, vec![[-3.0, 70_000.0, 200.0], [5.0, 1.0, 0.0]]);
    }

    #[test]
    fn binary_compressed() {
        let dir = tempfile::tempdir().unwrap();
        let pts = grid(1000);
        let pc = read_bytes(dir.path(), &compressed_pcd(&pts)).unwrap();
        assert_eq!(pc.points, pts);
        assert_eq!(pc.info.variant, "PCD v0.7 binary_compressed");
        // doubles, z first
        let n = pts.len();
        let mut soa = Vec::new();
        for a in [2, 0, 1] {
            for p in &pts {
                soa.extend_from_slice(&p[a].to_le_bytes());
            }
        }
        let packed = lzf_compress(&soa);
        let mut b = header("z x y", "8 8 8", "F F F", None, n, "binary_compressed").into_bytes();
        b.extend_from_slice(&(packed.len() as u32).to_le_bytes());
        b.extend_from_slice(&(soa.len() as u32).to_le_bytes());
        b.extend_from_slice(&packed);
        let pc = read_bytes(dir.path(), &b).unwrap();
        assert_eq!(pc.points, pts);
    }

    #[test]
    fn write_binary_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("w.pcd");
        let pts = grid(30);
        write_binary(&path, &pts).unwrap();
        let pc = read(&path).unwrap();
        assert_eq!(pc.points, pts);
        // UTM-sized coordinates are written as doubles and keep their millimetres
        let utm: Vec<[f64; 3]> = pts
            .iter()
            .map(|p| [p[0] + 500_000.123, p[1] + 4_000_000.456, p[2]])
            .collect();
        write_binary(&path, &utm).unwrap();
        assert_eq!(read(&path).unwrap().points, utm);
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
        assert!(write_binary(&path, &[[f64::NAN, 0.0, 0.0]]).is_err());
        assert_eq!(
            read(&path).unwrap().points,
            utm,
            "a failed write leaves the old file"
        );
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn compressed_fixture() {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/small_compressed.pcd");
        if !path.exists() {
            eprintln!("skipping: {} is missing", path.display());
            return;
        }
        let pc = read(&path).unwrap();
        assert_eq!(pc.points, fixture_points());
        assert_eq!(pc.info.variant, "PCD v0.7 binary_compressed");
    }

    fn fixture_points() -> Vec<[f64; 3]> {
        // a 20 x 20 m ground patch at 0.5 m with a 2 m high wall along x = 5
        let mut pts = Vec::new();
        for i in 0..40 {
            for j in 0..40 {
                pts.push([i as f64 * 0.5 - 10.0, j as f64 * 0.5 - 10.0, 0.0]);
            }
        }
        for j in 0..40 {
            for k in 1..=4 {
                pts.push([5.0, j as f64 * 0.5 - 10.0, k as f64 * 0.5]);
            }
        }
        pts
    }

    #[test]
    #[ignore = "writes a fixture; run by hand with --ignored"]
    fn make_compressed_fixture() {
        let path =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/small_compressed.pcd");
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, compressed_pcd(&fixture_points())).unwrap();
    }

    #[test]
    fn malformed_files_are_errors() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let parse = |bytes: &[u8]| match read_bytes(d, bytes) {
            Err(Error::Parse { message, .. }) => message,
            other => panic!("expected a parse error, got {other:?}"),
        };
        parse(b"");
        parse(b"\x00\x01\x02garbage\xff\xfe");
        parse(b"hello\nworld\n");
        parse(
            header("x y z", "4 4 4", "F F F", None, 3, "ascii")
                .split("DATA")
                .next()
                .unwrap()
                .as_bytes(),
        );
        parse(header("x y", "4 4", "F F", None, 1, "ascii").as_bytes());
        parse(header("x y z", "4 4", "F F F", None, 1, "ascii").as_bytes());
        parse(header("x y z", "4 4 3", "F F F", None, 1, "ascii").as_bytes());
        parse(header("x y z", "4 4 4", "F F F", Some("1 0 1"), 1, "ascii").as_bytes());
        parse(header("x y z", "4 4 4", "F F F", None, 1, "zip").as_bytes());
        // ascii: lying count, short line, NaN, bad number, invalid UTF-8 (line numbers count the header)
        let h = header("x y z", "4 4 4", "F F F", None, 3, "ascii");
        let lines = h.lines().count();
        assert!(parse(format!("{h}1 2 3\n4 5 6\n").as_bytes()).contains("only 2"));
        let e = read_bytes(d, format!("{h}1 2 3\n4 5\n7 8 9\n").as_bytes()).unwrap_err();
        assert!(
            matches!(e, Error::Parse { line: Some(l), .. } if l == lines + 2),
            "{e}"
        );
        let e = read_bytes(d, format!("{h}1 2 3\nnan 5 6\n7 8 9\n").as_bytes()).unwrap_err();
        assert!(e.to_string().contains("non-finite"), "{e}");
        parse(format!("{h}1 2 3\n4 x 6\n7 8 9\n").as_bytes());
        let mut b = format!("{h}1 2 3\n").into_bytes();
        b.extend_from_slice(b"4 \xff 6\n7 8 9\n");
        let e = read_bytes(d, &b).unwrap_err();
        assert!(
            matches!(e, Error::Parse { line: Some(l), .. } if l == lines + 2),
            "{e}"
        );
        // binary: lying and huge counts, NaN
        let pts = grid(10);
        let mut b = header("x y z", "4 4 4", "F F F", None, 11, "binary").into_bytes();
        for p in &pts {
            for c in p {
                b.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        assert!(parse(&b).contains("declares 11 points"));
        let huge =
            String::from_utf8_lossy(&b).replace("POINTS 11", &format!("POINTS {}", usize::MAX));
        parse(huge.as_bytes());
        let mut b = header("x y z", "4 4 4", "F F F", None, 1, "binary").into_bytes();
        b.extend_from_slice(&[0, 0, 0xc0, 0x7f, 0, 0, 0, 0, 0, 0, 0, 0]);
        assert!(parse(&b).contains("non-finite"));
        // binary_compressed: lying count, truncated block, huge sizes, corrupt stream
        let good = compressed_pcd(&pts);
        let marker = b"DATA binary_compressed\n";
        let body_at = good
            .windows(marker.len())
            .position(|w| w == marker)
            .unwrap()
            + marker.len();
        let head = std::str::from_utf8(&good[..body_at]).unwrap();
        let mut b = head.replacen("POINTS 10", "POINTS 11", 1).into_bytes();
        b.extend_from_slice(&good[body_at..]);
        assert!(parse(&b).contains("declares 11 points"));
        for cut in [body_at, body_at + 3, body_at + 8, good.len() - 1] {
            parse(&good[..cut]);
        }
        let mut b = good.clone();
        b[body_at + 4..body_at + 8].copy_from_slice(&u32::MAX.to_le_bytes());
        parse(&b);
        let mut b = good.clone();
        b[body_at..body_at + 4].copy_from_slice(&u32::MAX.to_le_bytes());
        parse(&b);
        let mut b = good.clone();
        b[body_at + 8] = 0xff;
        parse(&b);
        // no points
        let e = read_bytes(
            d,
            header("x y z", "4 4 4", "F F F", None, 0, "binary").as_bytes(),
        )
        .unwrap_err();
        assert!(matches!(e, Error::EmptyMap { .. }), "{e}");
    }

    /// Corrupts bytes all over valid files of each kind: every outcome is a value, not a panic.
    #[test]
    fn corrupted_bytes_never_panic() {
        let dir = tempfile::tempdir().unwrap();
        let pts = grid(200);
        let mut ascii = header("x y z", "4 4 4", "F F F", None, pts.len(), "ascii");
        for p in &pts {
            ascii.push_str(&format!("{} {} {}\n", p[0], p[1], p[2]));
        }
        let path = dir.path().join("b.pcd");
        write_binary(&path, &pts).unwrap();
        let files = [
            ascii.into_bytes(),
            std::fs::read(&path).unwrap(),
            compressed_pcd(&pts),
        ];
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        for f in &files {
            for cut in (0..f.len()).step_by(37) {
                let _ = read_bytes(dir.path(), &f[..cut]);
            }
            for _ in 0..300 {
                let mut b = f.clone();
                for _ in 0..3 {
                    state ^= state << 13;
                    state ^= state >> 7;
                    state ^= state << 17;
                    let i = (state as usize) % b.len();
                    b[i] = (state >> 40) as u8;
                }
                let _ = read_bytes(dir.path(), &b);
            }
        }
    }
}
