//! Text point files (`.xyz`, `.txt`, `.csv`, `.pts`): x y z in the first three columns,
//! separated by whitespace, commas or semicolons (detected from the first data line), with an
//! optional header line and `#` or `//` comment lines.

use std::fs::File;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

use super::{MapFormat, MapInfo, PointCloud};
use crate::{Error, Result};

/// Lines longer than this are not point records (the file is probably binary).
const MAX_LINE: u64 = 1 << 20;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Delimiter {
    Whitespace,
    Comma,
    Semicolon,
}

impl Delimiter {
    fn detect(line: &str) -> Delimiter {
        if line.contains(';') {
            Delimiter::Semicolon
        } else if line.contains(',') {
            Delimiter::Comma
        } else {
            Delimiter::Whitespace
        }
    }

    fn name(self) -> &'static str {
        match self {
            Delimiter::Whitespace => "whitespace-separated",
            Delimiter::Comma => "comma-separated",
            Delimiter::Semicolon => "semicolon-separated",
        }
    }
}

/// Parses the first three fields of `line` as numbers; the error describes what was found.
fn parse_xyz(line: &str, delimiter: Delimiter) -> std::result::Result<[f64; 3], String> {
    let mut fields: Box<dyn Iterator<Item = &str>> = match delimiter {
        Delimiter::Whitespace => Box::new(line.split_whitespace()),
        Delimiter::Comma => Box::new(line.split(',').map(str::trim)),
        Delimiter::Semicolon => Box::new(line.split(';').map(str::trim)),
    };
    let mut p = [0.0; 3];
    for (i, slot) in p.iter_mut().enumerate() {
        let Some(field) = fields.next() else {
            return Err(format!(
                "{i} column{} ({} line)",
                if i == 1 { "" } else { "s" },
                delimiter.name()
            ));
        };
        *slot = match field.parse::<f64>() {
            Ok(v) => v,
            // Semicolon-separated files often use decimal commas.
            Err(_) if delimiter == Delimiter::Semicolon && field.contains(',') => field
                .replace(',', ".")
                .parse::<f64>()
                .map_err(|_| format!("`{field}` in column {}", i + 1))?,
            Err(_) => {
                let shown: String = field.chars().take(40).collect();
                return Err(format!("`{shown}` in column {}", i + 1));
            }
        };
    }
    Ok(p)
}

/// Reads a text point file.
pub(crate) fn read(path: &Path) -> Result<PointCloud> {
    let file = File::open(path).map_err(|e| Error::io(path, e))?;
    let mut reader = BufReader::with_capacity(1 << 16, file);
    let mut buf = Vec::with_capacity(256);
    let mut line_no = 0usize;
    let mut delimiter: Option<Delimiter> = None;
    let mut seen_content = false;
    let mut header = false;
    let mut points = Vec::new();
    loop {
        buf.clear();
        let n = (&mut reader)
            .take(MAX_LINE)
            .read_until(b'\n', &mut buf)
            .map_err(|e| Error::io(path, e))?;
        if n == 0 {
            break;
        }
        line_no += 1;
        if n as u64 == MAX_LINE && buf.last() != Some(&b'\n') {
            return Err(Error::parse(
                path,
                Some(line_no),
                format!(
                    "the line is longer than {} MiB; this is not a text point file (x y z per line)",
                    MAX_LINE >> 20
                ),
            ));
        }
        let text = std::str::from_utf8(&buf).map_err(|e| {
            Error::parse(
                path,
                Some(line_no),
                format!(
                    "invalid UTF-8 at byte {} of the line; save the file as UTF-8 or ASCII text \
                     (or check that it is not a binary file)",
                    e.valid_up_to() + 1
                ),
            )
        })?;
        let text = text.trim_start_matches('\u{feff}').trim();
        if text.is_empty() || text.starts_with('#') || text.starts_with("//") {
            continue;
        }
        let first = !seen_content;
        seen_content = true;
        let d = delimiter.unwrap_or_else(|| Delimiter::detect(text));
        match parse_xyz(text, d) {
            Ok(p) => {
                if !p.iter().all(|c| c.is_finite()) {
                    return Err(Error::parse(
                        path,
                        Some(line_no),
                        format!(
                            "non-finite coordinate ({}, {}, {}); remove NaN and infinite points \
                             first",
                            p[0], p[1], p[2]
                        ),
                    ));
                }
                delimiter = Some(d);
                points.push(p);
            }
            // The first non-comment line may be a header (`x,y,z,intensity`, a .pts count, ...).
            Err(_) if first => header = true,
            Err(found) => {
                return Err(Error::parse(
                    path,
                    Some(line_no),
                    format!(
                        "expected at least 3 numeric columns (x y z), found {found}; every line \
                         after the optional header must start with x y z"
                    ),
                ));
            }
        }
    }
    let variant = format!(
        "XYZ {}{}",
        delimiter.unwrap_or(Delimiter::Whitespace).name(),
        if header { ", with header" } else { "" }
    );
    let info = MapInfo {
        path: path.to_path_buf(),
        format: MapFormat::Xyz,
        variant,
        crs: None,
        units: None,
    };
    PointCloud::validated(points, None, info)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used)]
mod tests {
    use super::*;

    fn read_text(dir: &Path, name: &str, bytes: &[u8]) -> Result<PointCloud> {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        read(&path)
    }

    const EXPECTED: [[f64; 3]; 3] = [
        [1.5, 2.5, 3.5],
        [-1.0, -2.0, -3.0],
        [500000.125, 4e6, 0.001],
    ];

    #[test]
    fn delimiters_headers_and_comments() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let cases: [(&str, &str, &str); 6] = [
            (
                "a.xyz",
                "1.5 2.5 3.5\n-1 -2 -3\n500000.125\t4e6   0.001 7 8\n",
                "XYZ whitespace-separated",
            ),
            (
                "b.csv",
                "\u{feff}x,y,z,intensity\r\n1.5,2.5,3.5,9\r\n-1, -2 , -3,9\r\n\r\n500000.125,4000000,0.001,9\r\n",
                "XYZ comma-separated, with header",
            ),
            (
                "c.txt",
                "# exported\n// by hand\n1.5;2.5;3.5\n-1;-2;-3\n500000.125;4e6;1e-3",
                "XYZ semicolon-separated",
            ),
            (
                "d.txt",
                "X;Y;Z\n1,5;2,5;3,5\n-1;-2;-3\n500000,125;4000000;0,001\n",
                "XYZ semicolon-separated, with header",
            ),
            (
                "e.xyz",
                "//X Y Z\n1.5 2.5 3.5\n\n  # mid comment\n-1 -2 -3\n500000.125 4e6 0.001\n",
                "XYZ whitespace-separated",
            ),
            (
                "f.pts",
                "3\n1.5 2.5 3.5 10 1 2 3\n-1 -2 -3 10 1 2 3\n500000.125 4e6 0.001 10 1 2 3\n",
                "XYZ whitespace-separated, with header",
            ),
        ];
        for (name, text, variant) in cases {
            let pc = read_text(d, name, text.as_bytes()).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(pc.points, EXPECTED, "{name}");
            assert_eq!(pc.info.variant, variant, "{name}");
            assert_eq!(pc.info.format, MapFormat::Xyz);
            assert!(pc.classification.is_none() && pc.info.crs.is_none());
        }
    }

    fn parse_error(dir: &Path, text: &[u8]) -> (Option<usize>, String) {
        match read_text(dir, "bad.xyz", text) {
            Err(Error::Parse { line, message, .. }) => (line, message),
            other => panic!("expected a parse error, got {other:?}"),
        }
    }

    #[test]
    fn malformed_lines_name_their_line() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let (line, msg) = parse_error(d, b"x y z\n1 2 3\n# c\n4 5\n");
        assert_eq!(line, Some(4));
        assert!(
            msg.starts_with("expected at least 3 numeric columns (x y z), found 2 columns"),
            "{msg}"
        );
        let (line, msg) = parse_error(d, b"1,2,3\n4,abc,6\n");
        assert_eq!(line, Some(2));
        assert!(msg.contains("found `abc` in column 2"), "{msg}");
        // a second header-like line is an error
        let (line, _) = parse_error(d, b"x y z\nname a b\n1 2 3\n");
        assert_eq!(line, Some(2));
        // the delimiter is fixed by the first data line
        let (line, _) = parse_error(d, b"1 2 3\n4,5,6\n");
        assert_eq!(line, Some(2));
        let (line, msg) = parse_error(d, b"1 2 3\n4 nan 6\n");
        assert_eq!(line, Some(2));
        assert!(msg.contains("non-finite"), "{msg}");
        let (line, _) = parse_error(d, b"1 2 3\ninf 5 6\n");
        assert_eq!(line, Some(2));
        let (line, msg) = parse_error(d, b"1 2 3\n4 5 6\n7 \xff\xfe 9\n");
        assert_eq!(line, Some(3));
        assert!(msg.contains("UTF-8"), "{msg}");
        let mut long = b"1 2 3\n".to_vec();
        long.extend(std::iter::repeat_n(b'7', (MAX_LINE + 10) as usize));
        let (line, _) = parse_error(d, &long);
        assert_eq!(line, Some(2));
        // empty files and files of comments and a header only hold no point
        for text in [&b""[..], b"\n\n", b"# nothing\n", b"x,y,z\n"] {
            assert!(matches!(
                read_text(d, "e.xyz", text),
                Err(Error::EmptyMap { .. })
            ));
        }
        let missing = d.join("missing.xyz");
        assert!(matches!(read(&missing), Err(Error::Io { .. })));
    }

    #[test]
    fn garbage_never_panics() {
        let dir = tempfile::tempdir().unwrap();
        let mut state = 0xdead_beef_cafe_f00du64;
        for len in [1usize, 7, 100, 5000] {
            for _ in 0..20 {
                let bytes: Vec<u8> = (0..len)
                    .map(|_| {
                        state ^= state << 13;
                        state ^= state >> 7;
                        state ^= state << 17;
                        b"0123456789 ,;.-e\n\rnx#/\xff"[(state % 22) as usize]
                    })
                    .collect();
                let _ = read_text(dir.path(), "g.xyz", &bytes);
            }
        }
    }
}
