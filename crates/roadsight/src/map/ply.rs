//! Stanford PLY files: `ascii`, `binary_little_endian` and `binary_big_endian`, vertex x y z of
//! any scalar type, with other vertex properties and other elements (faces, edges, list
//! properties) skipped.
//!
//! The whole file is read into one buffer and decoded in place, without per-point allocation.

use std::path::Path;

use super::{MapFormat, MapInfo, PointCloud};
use crate::{Error, Result};

/// A PLY scalar type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Scalar {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    I64,
    U64,
    F32,
    F64,
}

impl Scalar {
    fn parse(name: &str) -> Option<Scalar> {
        Some(match name {
            "char" | "int8" => Scalar::I8,
            "uchar" | "uint8" => Scalar::U8,
            "short" | "int16" => Scalar::I16,
            "ushort" | "uint16" => Scalar::U16,
            "int" | "int32" => Scalar::I32,
            "uint" | "uint32" => Scalar::U32,
            "int64" | "long" => Scalar::I64,
            "uint64" | "ulong" => Scalar::U64,
            "float" | "float32" => Scalar::F32,
            "double" | "float64" => Scalar::F64,
            _ => return None,
        })
    }

    fn size(self) -> usize {
        match self {
            Scalar::I8 | Scalar::U8 => 1,
            Scalar::I16 | Scalar::U16 => 2,
            Scalar::I32 | Scalar::U32 | Scalar::F32 => 4,
            Scalar::I64 | Scalar::U64 | Scalar::F64 => 8,
        }
    }

    /// Decodes a value from the start of `b` (at least `size()` bytes).
    #[inline(always)]
    fn decode(self, b: &[u8], big_endian: bool) -> f64 {
        fn a<const N: usize>(b: &[u8], big: bool) -> [u8; N] {
            let mut out = [0u8; N];
            out.copy_from_slice(&b[..N]);
            if big {
                out.reverse();
            }
            out
        }
        let be = big_endian;
        match self {
            Scalar::I8 => f64::from(b[0] as i8),
            Scalar::U8 => f64::from(b[0]),
            Scalar::I16 => f64::from(i16::from_le_bytes(a(b, be))),
            Scalar::U16 => f64::from(u16::from_le_bytes(a(b, be))),
            Scalar::I32 => f64::from(i32::from_le_bytes(a(b, be))),
            Scalar::U32 => f64::from(u32::from_le_bytes(a(b, be))),
            Scalar::I64 => i64::from_le_bytes(a(b, be)) as f64,
            Scalar::U64 => u64::from_le_bytes(a(b, be)) as f64,
            Scalar::F32 => f64::from(f32::from_le_bytes(a(b, be))),
            Scalar::F64 => f64::from_le_bytes(a(b, be)),
        }
    }
}

/// A property: a scalar, or a list with its count and item types.
#[derive(Debug, Clone, Copy)]
enum Prop {
    Scalar(Scalar),
    List(Scalar, Scalar),
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<(String, Prop)>,
}

impl Element {
    /// Bytes per record when the element has no list property.
    fn fixed_stride(&self) -> Option<usize> {
        self.props.iter().try_fold(0usize, |acc, (_, p)| match p {
            Prop::Scalar(s) => Some(acc + s.size()),
            Prop::List(..) => None,
        })
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Encoding {
    Ascii,
    BinaryLe,
    BinaryBe,
}

#[derive(Debug)]
struct Header {
    encoding: Encoding,
    version: String,
    elements: Vec<Element>,
    crs: Option<String>,
    data_start: usize,
    lines: usize,
}

/// Reads a PLY file.
pub(crate) fn read(path: &Path) -> Result<PointCloud> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let header = parse_header(path, &bytes)?;
    let points = read_points(path, &header, &bytes)?;
    let encoding = match header.encoding {
        Encoding::Ascii => "ascii",
        Encoding::BinaryLe => "binary_little_endian",
        Encoding::BinaryBe => "binary_big_endian",
    };
    let info = MapInfo {
        path: path.to_path_buf(),
        format: MapFormat::Ply,
        variant: format!("PLY {encoding} {}", header.version),
        crs: header.crs,
        units: None,
    };
    PointCloud::validated(points, None, info)
}

/// The vertex positions of a parsed PLY file.
fn read_points(path: &Path, header: &Header, bytes: &[u8]) -> Result<Vec<[f64; 3]>> {
    let Some(vi) = header.elements.iter().position(|e| e.name == "vertex") else {
        return Err(Error::parse(
            path,
            None,
            "the header declares no `vertex` element; roadsight reads the vertices of a PLY \
             point cloud or mesh",
        ));
    };
    let vertex = &header.elements[vi];
    let mut xyz = [0usize; 3];
    for (a, name) in ["x", "y", "z"].iter().enumerate() {
        xyz[a] = match vertex.props.iter().position(|(n, _)| n == name) {
            Some(i) if matches!(vertex.props[i].1, Prop::Scalar(_)) => i,
            Some(_) => {
                return Err(Error::parse(
                    path,
                    None,
                    format!("vertex property `{name}` is a list; it must be a number"),
                ));
            }
            None => {
                return Err(Error::parse(
                    path,
                    None,
                    format!(
                        "the vertex element has no `{name}` property (it has: {}); roadsight needs \
                         vertex coordinates x y z",
                        vertex
                            .props
                            .iter()
                            .map(|(n, _)| n.as_str())
                            .collect::<Vec<_>>()
                            .join(" ")
                    ),
                ));
            }
        };
    }
    let body = &bytes[header.data_start..];
    match header.encoding {
        Encoding::Ascii => read_ascii(path, header, vi, xyz, body),
        Encoding::BinaryLe => read_binary(path, header, vi, xyz, body, false),
        Encoding::BinaryBe => read_binary(path, header, vi, xyz, body, true),
    }
}

/// Polygons as vertex indices.
pub(crate) type Faces = Vec<Vec<usize>>;

/// Reads a PLY mesh: the vertex positions and the polygons of its `face` element (the list
/// property `vertex_indices`, or `vertex_index`), each as vertex indices.
///
/// # Errors
/// [`Error::Io`] / [`Error::Parse`] as [`read`], and for a file without faces, a face list that
/// is not a list of non-negative integers, or a face that indexes a missing vertex.
pub(crate) fn read_mesh(path: &Path) -> Result<(Vec<[f64; 3]>, Faces)> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let header = parse_header(path, &bytes)?;
    let points = read_points(path, &header, &bytes)?;
    super::check_finite(&points).map_err(|_| {
        Error::parse(
            path,
            None,
            "a vertex is not finite; remove NaN and infinite vertices",
        )
    })?;
    let Some(fi) = header.elements.iter().position(|e| e.name == "face") else {
        return Err(Error::parse(
            path,
            None,
            "the header declares no `face` element: this PLY is a point cloud, not a mesh; use \
             it as a map (`[map] path`) directly",
        ));
    };
    let face = &header.elements[fi];
    let Some(pi) = face.props.iter().position(|(n, p)| {
        (n == "vertex_indices" || n == "vertex_index") && matches!(p, Prop::List(..))
    }) else {
        return Err(Error::parse(
            path,
            None,
            "the face element has no `vertex_indices` list property; roadsight reads faces as \
             `property list <count type> <index type> vertex_indices`",
        ));
    };
    let body = &bytes[header.data_start..];
    let mut faces = Vec::with_capacity(face.count.min(body.len() / 4));
    let bad_index = |line: Option<usize>, v: f64| {
        Error::parse(
            path,
            line,
            format!(
                "a face indexes vertex {v}, but the file has {} vertices (0 to {})",
                points.len(),
                points.len().saturating_sub(1)
            ),
        )
    };
    let index =
        |v: f64| (v >= 0.0 && v.fract() == 0.0 && v < points.len() as f64).then_some(v as usize);
    match header.encoding {
        Encoding::Ascii => {
            let mut line_no = header.lines;
            let mut lines = body.split(|&b| b == b'\n').filter_map(|raw| {
                line_no += 1;
                let t = std::str::from_utf8(raw).unwrap_or("\u{fffd}").trim();
                (!t.is_empty()).then_some((line_no, t))
            });
            for element in &header.elements[..fi] {
                for _ in 0..element.count {
                    if lines.next().is_none() {
                        return Err(truncated(path, &format!("the `{}` element", element.name)));
                    }
                }
            }
            for _ in 0..face.count {
                let (line, text) = lines
                    .next()
                    .ok_or_else(|| truncated(path, "the face element"))?;
                let err = |m: String| Error::parse(path, Some(line), m);
                let mut tokens = text.split_whitespace();
                let mut number = |what: &str| -> Result<f64> {
                    let t = tokens
                        .next()
                        .ok_or_else(|| err(format!("the face line ends inside {what}")))?;
                    t.parse::<f64>()
                        .map_err(|_| err(format!("`{t}` is not a number ({what})")))
                };
                for (i, (name, prop)) in face.props.iter().enumerate() {
                    match prop {
                        Prop::Scalar(_) => {
                            number(name)?;
                        }
                        Prop::List(..) => {
                            let n = number(name)?;
                            if !(n >= 0.0 && n.fract() == 0.0) {
                                return Err(err(format!(
                                    "list length `{n}` of {name} is not a count"
                                )));
                            }
                            let mut poly = Vec::with_capacity(n as usize);
                            for _ in 0..n as usize {
                                let v = number(name)?;
                                if i == pi {
                                    poly.push(index(v).ok_or_else(|| bad_index(Some(line), v))?);
                                }
                            }
                            if i == pi {
                                faces.push(poly);
                            }
                        }
                    }
                }
            }
        }
        Encoding::BinaryLe | Encoding::BinaryBe => {
            let big = header.encoding == Encoding::BinaryBe;
            let mut pos = 0usize;
            for element in &header.elements[..fi] {
                pos = skip_element(path, element, body, pos, big)?;
            }
            for _ in 0..face.count {
                let len = record_len(face, body, pos, big)
                    .ok_or_else(|| truncated(path, "the face element"))?;
                let mut at = pos;
                for (i, (_, prop)) in face.props.iter().enumerate() {
                    match *prop {
                        Prop::Scalar(s) => at += s.size(),
                        Prop::List(count_ty, item) => {
                            let n = count_ty.decode(&body[at..], big) as usize;
                            at += count_ty.size();
                            if i == pi {
                                let mut poly = Vec::with_capacity(n);
                                for k in 0..n {
                                    let v = item.decode(&body[at + k * item.size()..], big);
                                    poly.push(index(v).ok_or_else(|| bad_index(None, v))?);
                                }
                                faces.push(poly);
                            }
                            at += n * item.size();
                        }
                    }
                }
                pos += len;
            }
        }
    }
    Ok((points, faces))
}

fn parse_header(path: &Path, bytes: &[u8]) -> Result<Header> {
    let err = |line: usize, msg: String| Error::parse(path, Some(line), msg);
    if !bytes.starts_with(b"ply\n") && !bytes.starts_with(b"ply\r\n") {
        return Err(Error::parse(
            path,
            Some(1),
            "not a PLY file: it does not start with a `ply` line; check the file or rename it to \
             its real format's extension",
        ));
    }
    let mut pos = 0usize;
    let mut line_no = 0usize;
    let mut format: Option<(Encoding, String)> = None;
    let mut elements: Vec<Element> = Vec::new();
    let mut crs = None;
    loop {
        if pos >= bytes.len() {
            return Err(Error::parse(
                path,
                None,
                "the header has no `end_header` line; the file is truncated or not a PLY file",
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
                "the header line is not text (invalid UTF-8); the header is corrupt".into(),
            )
        })?;
        let text = text.trim();
        let mut tokens = text.split_whitespace();
        let keyword = tokens.next().unwrap_or_default();
        let rest: Vec<&str> = tokens.collect();
        match keyword {
            "ply" | "" | "obj_info" => {}
            "comment" => {
                // `comment crs <text>` (or `comment crs: <text>`): keep the text as written.
                if let Some(word) = rest.first()
                    && word.trim_end_matches(':').eq_ignore_ascii_case("crs")
                {
                    let after = text["comment".len()..].trim_start();
                    let value = after.get(word.len()..).unwrap_or_default().trim();
                    if !value.is_empty() {
                        crs = Some(value.to_string());
                    }
                }
            }
            "format" => {
                let encoding = match rest.first().copied() {
                    Some("ascii") => Encoding::Ascii,
                    Some("binary_little_endian") => Encoding::BinaryLe,
                    Some("binary_big_endian") => Encoding::BinaryBe,
                    other => {
                        return Err(err(
                            line_no,
                            format!(
                                "unknown PLY format `{}`; expected ascii, binary_little_endian or \
                                 binary_big_endian",
                                other.unwrap_or_default()
                            ),
                        ));
                    }
                };
                format = Some((encoding, rest.get(1).copied().unwrap_or("1.0").to_string()));
            }
            "element" => {
                let (Some(name), Some(count)) = (rest.first(), rest.get(1)) else {
                    return Err(err(
                        line_no,
                        "an element line needs a name and a count".into(),
                    ));
                };
                let count = count.parse::<usize>().map_err(|_| {
                    err(
                        line_no,
                        format!("element `{name}` has count `{count}`, not a non-negative integer"),
                    )
                })?;
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    props: Vec::new(),
                });
            }
            "property" => {
                let Some(element) = elements.last_mut() else {
                    return Err(err(
                        line_no,
                        "a property line comes before any element line".into(),
                    ));
                };
                let ty = |name: &str| {
                    Scalar::parse(name)
                        .ok_or_else(|| err(line_no, format!("unknown property type `{name}`")))
                };
                let prop = match rest.as_slice() {
                    ["list", count, item, name] => {
                        (name.to_string(), Prop::List(ty(count)?, ty(item)?))
                    }
                    [scalar, name] => (name.to_string(), Prop::Scalar(ty(scalar)?)),
                    _ => {
                        return Err(err(
                            line_no,
                            format!(
                                "malformed property line `{text}`; expected `property <type> <name>` or `property list <count type> <item type> <name>`"
                            ),
                        ));
                    }
                };
                element.props.push(prop);
            }
            "end_header" => {
                let Some((encoding, version)) = format else {
                    return Err(err(line_no, "the header has no `format` line".into()));
                };
                return Ok(Header {
                    encoding,
                    version,
                    elements,
                    crs,
                    data_start: pos,
                    lines: line_no,
                });
            }
            other => {
                return Err(err(
                    line_no,
                    format!(
                        "unexpected header keyword `{}`; the header is corrupt",
                        other.chars().take(40).collect::<String>()
                    ),
                ));
            }
        }
    }
}

/// The bytes of one binary record of `element` starting at `data[pos..]`, or `None` when the data
/// ends first or a list count is invalid.
fn record_len(element: &Element, data: &[u8], pos: usize, big: bool) -> Option<usize> {
    let mut at = pos;
    for (_, prop) in &element.props {
        match *prop {
            Prop::Scalar(s) => at = at.checked_add(s.size())?,
            Prop::List(count_ty, item) => {
                let b = data.get(at..at.checked_add(count_ty.size())?)?;
                let n = count_ty.decode(b, big);
                if !(n >= 0.0 && n.fract() == 0.0 && n <= data.len() as f64) {
                    return None;
                }
                at = at
                    .checked_add(count_ty.size())?
                    .checked_add((n as usize).checked_mul(item.size())?)?;
            }
        }
        if at > data.len() {
            return None;
        }
    }
    Some(at - pos)
}

/// The "data ends early" error of the binary encodings.
fn truncated(path: &Path, what: &str) -> Error {
    Error::parse(
        path,
        None,
        format!(
            "the data ends inside {what}; the file is truncated or its header's element counts \
             are wrong"
        ),
    )
}

/// Skips the records of `element` starting at `data[pos..]`; returns the position after them.
fn skip_element(
    path: &Path,
    element: &Element,
    data: &[u8],
    mut pos: usize,
    big: bool,
) -> Result<usize> {
    let what = || truncated(path, &format!("the `{}` element", element.name));
    match element.fixed_stride() {
        Some(stride) => {
            let len = element
                .count
                .checked_mul(stride)
                .filter(|&l| l <= data.len() - pos)
                .ok_or_else(what)?;
            Ok(pos + len)
        }
        None => {
            for _ in 0..element.count {
                pos += record_len(element, data, pos, big).ok_or_else(what)?;
            }
            Ok(pos)
        }
    }
}

fn read_binary(
    path: &Path,
    header: &Header,
    vi: usize,
    xyz: [usize; 3],
    data: &[u8],
    big: bool,
) -> Result<Vec<[f64; 3]>> {
    // Skip the elements before the vertices.
    let mut pos = 0usize;
    for element in &header.elements[..vi] {
        pos = skip_element(path, element, data, pos, big)?;
    }
    let vertex = &header.elements[vi];
    let mut types = [Scalar::F32; 3];
    for a in 0..3 {
        if let Prop::Scalar(s) = vertex.props[xyz[a]].1 {
            types[a] = s;
        }
    }
    let rest = &data[pos..];
    let (points, vertex_len) = read_vertices(path, vertex, xyz, types, rest, big)?;
    // Walk the elements after the vertices too: a file that ends inside them is truncated, and
    // a wrong count before them shows up here as misaligned data.
    let mut pos = pos + vertex_len;
    for element in &header.elements[vi + 1..] {
        pos = skip_element(path, element, data, pos, big)?;
    }
    Ok(points)
}

/// Decodes the vertex element at the start of `rest`; returns the points and the bytes used.
fn read_vertices(
    path: &Path,
    vertex: &Element,
    xyz: [usize; 3],
    types: [Scalar; 3],
    rest: &[u8],
    big: bool,
) -> Result<(Vec<[f64; 3]>, usize)> {
    let mut offsets = [0usize; 3];
    match vertex.fixed_stride() {
        Some(stride) => {
            for a in 0..3 {
                offsets[a] = vertex.props[..xyz[a]]
                    .iter()
                    .map(|(_, p)| match p {
                        Prop::Scalar(s) => s.size(),
                        Prop::List(..) => 0,
                    })
                    .sum();
            }
            let needed = vertex.count.checked_mul(stride);
            let body = match needed {
                Some(n) if n <= rest.len() => &rest[..n],
                _ => {
                    return Err(Error::parse(
                        path,
                        None,
                        format!(
                            "the header declares {} vertices of {stride} bytes but only {} bytes \
                             of vertex data follow; the file is truncated or the count is wrong",
                            vertex.count,
                            rest.len()
                        ),
                    ));
                }
            };
            let mut points = Vec::with_capacity(vertex.count);
            points.extend(body.chunks_exact(stride).map(|r| {
                [
                    types[0].decode(&r[offsets[0]..], big),
                    types[1].decode(&r[offsets[1]..], big),
                    types[2].decode(&r[offsets[2]..], big),
                ]
            }));
            Ok((points, body.len()))
        }
        None => {
            // Vertices with list properties: walk record by record.
            let mut points = Vec::with_capacity(vertex.count.min(rest.len() / 3));
            let mut at = 0usize;
            for _ in 0..vertex.count {
                let len = record_len(vertex, rest, at, big)
                    .ok_or_else(|| truncated(path, "the vertex element"))?;
                let mut p = [0.0; 3];
                let mut field_at = at;
                for (i, (_, prop)) in vertex.props.iter().enumerate() {
                    match *prop {
                        Prop::Scalar(s) => {
                            if let Some(a) = xyz.iter().position(|&x| x == i) {
                                p[a] = s.decode(&rest[field_at..], big);
                            }
                            field_at += s.size();
                        }
                        Prop::List(count_ty, item) => {
                            let n = count_ty.decode(&rest[field_at..], big) as usize;
                            field_at += count_ty.size() + n * item.size();
                        }
                    }
                }
                points.push(p);
                at += len;
            }
            Ok((points, at))
        }
    }
}

fn read_ascii(
    path: &Path,
    header: &Header,
    vi: usize,
    xyz: [usize; 3],
    data: &[u8],
) -> Result<Vec<[f64; 3]>> {
    let mut line_no = header.lines;
    let mut rest = data;
    // The next non-blank line, with its number; `None` at the end of the data.
    let mut next_line = |line_no: &mut usize| -> Result<Option<&str>> {
        loop {
            if rest.is_empty() {
                return Ok(None);
            }
            let end = rest
                .iter()
                .position(|&b| b == b'\n')
                .map_or(rest.len(), |i| i + 1);
            let raw = &rest[..end];
            rest = &rest[end..];
            *line_no += 1;
            let text = std::str::from_utf8(raw).map_err(|_| {
                Error::parse(
                    path,
                    Some(*line_no),
                    "the line is not text (invalid UTF-8); the file is corrupt",
                )
            })?;
            let text = text.trim();
            if !text.is_empty() {
                return Ok(Some(text));
            }
        }
    };
    let ended = |element: &Element, found: usize| {
        Error::parse(
            path,
            None,
            format!(
                "the header declares {} `{}` records but the data ends after {found}; the file is \
                 truncated or the count is wrong",
                element.count, element.name
            ),
        )
    };
    for element in &header.elements[..vi] {
        for k in 0..element.count {
            if next_line(&mut line_no)?.is_none() {
                return Err(ended(element, k));
            }
        }
    }
    let vertex = &header.elements[vi];
    let mut points = Vec::with_capacity(vertex.count.min(data.len() / 6));
    for k in 0..vertex.count {
        let Some(text) = next_line(&mut line_no)? else {
            return Err(ended(vertex, k));
        };
        let err = |msg: String| Error::parse(path, Some(line_no), msg);
        let mut tokens = text.split_whitespace();
        let mut p = [0.0; 3];
        let mut seen = 0;
        for (i, (name, prop)) in vertex.props.iter().enumerate() {
            if seen == 3 {
                break;
            }
            let mut take = || {
                tokens.next().ok_or_else(|| {
                    err(format!(
                        "the vertex line ends before property `{name}`; each vertex line needs the \
                         header's {} properties",
                        vertex.props.len()
                    ))
                })
            };
            match prop {
                Prop::Scalar(_) => {
                    let token = take()?;
                    if let Some(a) = xyz.iter().position(|&x| x == i) {
                        let v = token.parse::<f64>().map_err(|_| {
                            err(format!("`{token}` is not a number (property {name})"))
                        })?;
                        if !v.is_finite() {
                            return Err(err(format!(
                                "non-finite coordinate `{token}`; remove NaN and infinite vertices first"
                            )));
                        }
                        p[a] = v;
                        seen += 1;
                    }
                }
                Prop::List(..) => {
                    let token = take()?;
                    let n = token.parse::<usize>().map_err(|_| {
                        err(format!(
                            "list length `{token}` of property {name} is not a count"
                        ))
                    })?;
                    for _ in 0..n {
                        take()?;
                    }
                }
            }
        }
        points.push(p);
    }
    Ok(points)
}

/// Writes `points` as a binary little-endian PLY with one `vertex` element of double x y z. The
/// file appears atomically: it is written next to `path` and renamed.
///
/// # Errors
/// [`Error::InvalidField`] for a non-finite coordinate, [`Error::Io`] when the file cannot be
/// written.
pub fn write_binary_le(path: &Path, points: &[[f64; 3]]) -> Result<()> {
    super::check_finite(points)?;
    let mut bytes = format!(
        "ply\nformat binary_little_endian 1.0\ncomment written by roadsight\nelement vertex {}\n\
         property double x\nproperty double y\nproperty double z\nend_header\n",
        points.len()
    )
    .into_bytes();
    bytes.reserve(points.len() * 24);
    for p in points {
        for c in p {
            bytes.extend_from_slice(&c.to_le_bytes());
        }
    }
    crate::fsutil::write_atomically(path, |tmp| {
        std::fs::write(tmp, &bytes).map_err(|e| Error::io(tmp, e))
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used)]
mod tests {
    use super::*;

    fn pts(n: usize) -> Vec<[f64; 3]> {
        (0..n)
            .map(|i| [i as f64 * 0.5, -(i as f64) * 0.25, 100.0 + (i % 4) as f64])
            .collect()
    }

    fn read_bytes(dir: &Path, bytes: &[u8]) -> Result<PointCloud> {
        let path = dir.join("t.ply");
        std::fs::write(&path, bytes).unwrap();
        read(&path)
    }

    /// A mesh: a `material` element with a list before the vertices (x y z of `ty`, plus
    /// `nx` and a `uchar red`), then faces.
    fn binary_ply(points: &[[f64; 3]], double: bool, big: bool, crs: Option<&str>) -> Vec<u8> {
        let ty = if double { "double" } else { "float" };
        let enc = if big {
            "binary_big_endian"
        } else {
            "binary_little_endian"
        };
        let crs = crs
            .map(|c| format!("comment crs {c}\n"))
            .unwrap_or_default();
        let mut b = format!(
            "ply\r\nformat {enc} 1.0\r\ncomment made by a test\r\n{crs}obj_info x\r\nelement material 2\r\n\
             property uchar id\r\nproperty list uchar int tags\r\nelement vertex {}\r\nproperty {ty} nx\r\n\
             property {ty} x\r\nproperty {ty} y\r\nproperty {ty} z\r\nproperty uchar red\r\n\
             element face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n",
            points.len()
        )
        .into_bytes();
        let int = |v: i32| {
            if big {
                v.to_be_bytes()
            } else {
                v.to_le_bytes()
            }
        };
        b.extend([1, 2]);
        b.extend(int(7));
        b.extend(int(8));
        b.extend([2, 0]);
        for p in points {
            for c in std::iter::once(&0.5).chain(p) {
                if double {
                    b.extend(if big {
                        c.to_be_bytes()
                    } else {
                        c.to_le_bytes()
                    });
                } else {
                    let c = *c as f32;
                    b.extend(if big {
                        c.to_be_bytes()
                    } else {
                        c.to_le_bytes()
                    });
                }
            }
            b.push(200);
        }
        b.push(3);
        for i in 0..3 {
            b.extend(int(i));
        }
        b
    }

    #[test]
    fn binary_le_and_be_float_and_double() {
        let dir = tempfile::tempdir().unwrap();
        let p = pts(20);
        for double in [false, true] {
            for big in [false, true] {
                let pc = read_bytes(dir.path(), &binary_ply(&p, double, big, Some("EPSG:32633")))
                    .unwrap();
                assert_eq!(pc.points, p, "double {double} big {big}");
                let enc = if big {
                    "binary_big_endian"
                } else {
                    "binary_little_endian"
                };
                assert_eq!(pc.info.variant, format!("PLY {enc} 1.0"));
                assert_eq!(pc.info.crs.as_deref(), Some("EPSG:32633"));
                assert_eq!(pc.info.format, MapFormat::Ply);
            }
        }
    }

    #[test]
    fn vertex_with_list_property() {
        let dir = tempfile::tempdir().unwrap();
        let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty list uchar float w\n\
                      property float x\nproperty float y\nproperty float z\nend_header\n"
            .to_vec();
        b.push(2);
        b.extend(9f32.to_le_bytes());
        b.extend(9f32.to_le_bytes());
        for c in [1f32, 2., 3.] {
            b.extend(c.to_le_bytes());
        }
        b.push(0);
        for c in [4f32, 5., 6.] {
            b.extend(c.to_le_bytes());
        }
        let pc = read_bytes(dir.path(), &b).unwrap();
        assert_eq!(pc.points, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        assert!(pc.info.crs.is_none());
        // cut inside the second vertex
        assert!(read_bytes(dir.path(), &b[..b.len() - 2]).is_err());
    }

    #[test]
    fn ascii_with_faces_and_lists() {
        let dir = tempfile::tempdir().unwrap();
        let s = "ply\nformat ascii 1.0\ncomment crs  PROJCS[\"x\"]  \ncomment crsx no\nelement edge 1\nproperty int a\nproperty int b\n\
                 element vertex 3\nproperty list uchar int n\nproperty float x\nproperty double y\nproperty float z\n\
                 property uchar red\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n\
                 0 1\n2 5 6 1.5 2.5 3.5 255\n\n0 -1 -2 -3 0\r\n1 9 1e3 2e3 3e3 7\n3 0 1 2\n";
        let pc = read_bytes(dir.path(), s.as_bytes()).unwrap();
        assert_eq!(
            pc.points,
            vec![
                [1.5, 2.5, 3.5],
                [-1.0, -2.0, -3.0],
                [1000.0, 2000.0, 3000.0]
            ]
        );
        assert_eq!(pc.info.variant, "PLY ascii 1.0");
        assert_eq!(pc.info.crs.as_deref(), Some("PROJCS[\"x\"]"));
    }

    #[test]
    fn write_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("w.ply");
        let p: Vec<[f64; 3]> = pts(100)
            .iter()
            .map(|q| [q[0] + 500_000.123, q[1] + 4e6, q[2]])
            .collect();
        write_binary_le(&path, &p).unwrap();
        let pc = read(&path).unwrap();
        assert_eq!(pc.points, p);
        assert_eq!(pc.info.variant, "PLY binary_little_endian 1.0");
        assert!(write_binary_le(&path, &[[0.0, f64::INFINITY, 0.0]]).is_err());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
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
        parse(b"\xff\xfe garbage");
        parse(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
        parse(b"ply\nformat zip 1.0\nend_header\n");
        parse(b"ply\nformat ascii 1.0\nproperty float x\nend_header\n");
        parse(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n");
        parse(b"ply\nformat ascii 1.0\nelement vertex x\nend_header\n");
        parse(b"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nend_header\n3 0 1 2\n");
        parse(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n");
        parse(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\nproperty float y\nproperty float z\nend_header\n1 2 3 4\n");
        parse(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nfoo\nend_header\n");
        parse(b"ply\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n");
        // ascii: lying count, short line, NaN, invalid UTF-8, bad list count (with line numbers)
        let h = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
        assert!(parse(format!("{h}1 2 3\n4 5 6\n").as_bytes()).contains("ends after 2"));
        let e = read_bytes(d, format!("{h}1 2 3\n4 5\n7 8 9\n").as_bytes()).unwrap_err();
        assert!(matches!(e, Error::Parse { line: Some(9), .. }), "{e}");
        let e = read_bytes(d, format!("{h}1 2 3\n4 NaN 6\n7 8 9\n").as_bytes()).unwrap_err();
        assert!(
            matches!(e, Error::Parse { line: Some(9), .. }) && e.to_string().contains("non-finite"),
            "{e}"
        );
        let mut b = format!("{h}1 2 3\n4 5 6\n").into_bytes();
        b.extend(b"7 \xc3\x28 9\n");
        let e = read_bytes(d, &b).unwrap_err();
        assert!(matches!(e, Error::Parse { line: Some(10), .. }), "{e}");
        // binary: lying counts (vertices, faces after them, a list element before them), truncation
        let good = binary_ply(&pts(10), false, false, None);
        let text = String::from_utf8_lossy(&good).into_owned();
        for (from, to) in [
            ("element vertex 10", "element vertex 11".to_string()),
            (
                "element vertex 10",
                format!("element vertex {}", usize::MAX),
            ),
            ("element face 1", "element face 2".to_string()),
            (
                "element material 2",
                format!("element material {}", u64::MAX),
            ),
        ] {
            let header_len = text.find("end_header\r\n").unwrap() + 12;
            let mut b = text[..header_len].replacen(from, &to, 1).into_bytes();
            b.extend_from_slice(&good[header_len..]);
            parse(&b);
        }
        let header_len = text.find("end_header\r\n").unwrap() + 12;
        for cut in [
            header_len - 5,
            header_len,
            header_len + 3,
            header_len + 12,
            good.len() - 20,
        ] {
            parse(&good[..cut]);
        }
        // a binary NaN
        let mut b = b"ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty double x\nproperty double y\nproperty double z\nend_header\n".to_vec();
        for c in [1.0, f64::NAN, 2.0] {
            b.extend(f64::to_be_bytes(c));
        }
        assert!(parse(&b).contains("non-finite"));
        // no vertices
        let e = read_bytes(d, b"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n").unwrap_err();
        assert!(matches!(e, Error::EmptyMap { .. }), "{e}");
    }

    /// Corrupts bytes all over valid files: every outcome is a value, never a panic.
    #[test]
    fn corrupted_bytes_never_panic() {
        let dir = tempfile::tempdir().unwrap();
        let p = pts(50);
        let mut ascii = "ply\nformat ascii 1.0\nelement vertex 50\nproperty list uchar int n\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n".to_string();
        for q in &p {
            ascii.push_str(&format!("1 4 {} {} {}\n", q[0], q[1], q[2]));
        }
        ascii.push_str("3 0 1 2\n");
        let files = [
            ascii.into_bytes(),
            binary_ply(&p, false, false, None),
            binary_ply(&p, true, true, Some("x")),
        ];
        let mut state = 0x1234_5678_9abc_def1u64;
        for f in &files {
            for cut in (0..f.len()).step_by(13) {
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
