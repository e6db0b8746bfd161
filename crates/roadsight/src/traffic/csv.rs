//! Road users from CSV: one box per line, under the header
//! `frame,id,class,x,y,z,length_m,width_m,height_m,yaw_deg`.
//!
//! - `frame`: a whole number, the frame the box belongs to (frames need not be consecutive or
//!   sorted; they are read in ascending order);
//! - `id`: a whole number of at least 1, the same road user in every frame (0 labels the static
//!   map in simulated scans);
//! - `class`: `car`, `truck`, `bus`, `bicycle`, `motorcycle` or `pedestrian`;
//! - `x`, `y`: the box centre in site metres (east, north); `z`: its bottom, usually the ground;
//! - `length_m` (along the heading), `width_m`, `height_m`: positive metres;
//! - `yaw_deg`: the heading in degrees, counter-clockwise from +x (east).
//!
//! A bad row is an error naming the file, the line and the field.

use std::collections::HashSet;
use std::path::Path;

use super::{Class, RoadBox, Traffic};
use crate::{Error, Result};

/// The header every traffic CSV starts with.
pub const HEADER: &str = "frame,id,class,x,y,z,length_m,width_m,height_m,yaw_deg";

/// Reads a traffic CSV.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Parse`] naming the line and the field
/// for a wrong header, a missing or malformed value, an unknown class, a non-positive size or
/// one road user twice in a frame.
pub fn read_csv(path: &Path) -> Result<Traffic> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    parse_csv(&text, path)
}

/// Parses traffic CSV `text` read from `path`.
///
/// # Errors
/// As [`read_csv`].
pub fn parse_csv(text: &str, path: &Path) -> Result<Traffic> {
    let bad = |line: usize, message: String| Error::parse(path, Some(line), message);
    let mut lines = text.lines().enumerate();
    let header = lines
        .by_ref()
        .find(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| (i + 1, l.trim().trim_start_matches('\u{feff}')));
    let Some((hline, header)) = header else {
        return Err(Error::parse(
            path,
            None,
            format!("the file is empty: it needs the header `{HEADER}` and one box per line"),
        ));
    };
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let expected: Vec<&str> = HEADER.split(',').collect();
    if names != expected {
        let wrong = names
            .iter()
            .zip(&expected)
            .position(|(a, b)| a != b)
            .unwrap_or(names.len().min(expected.len()));
        let found = names.get(wrong).copied().unwrap_or("(nothing)");
        let want = expected.get(wrong).copied().unwrap_or("(no more columns)");
        return Err(bad(
            hline,
            format!(
                "the header must be `{HEADER}`; column {} is `{found}` where `{want}` belongs",
                wrong + 1
            ),
        ));
    }
    let mut rows = Vec::new();
    let mut seen: HashSet<(u64, u32)> = HashSet::new();
    for (i, line) in lines {
        let line_no = i + 1;
        if line.trim().is_empty() {
            continue;
        }
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != expected.len() {
            return Err(bad(
                line_no,
                format!(
                    "{} values where the header has {} ({HEADER})",
                    cells.len(),
                    expected.len()
                ),
            ));
        }
        let whole = |k: usize| -> Result<u64> {
            cells[k].parse::<u64>().map_err(|_| {
                bad(
                    line_no,
                    format!(
                        "`{}` must be a whole number, got `{}`",
                        expected[k], cells[k]
                    ),
                )
            })
        };
        let num = |k: usize| -> Result<f64> {
            match cells[k].parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(bad(
                    line_no,
                    format!(
                        "`{}` must be a finite number, got `{}`",
                        expected[k], cells[k]
                    ),
                )),
            }
        };
        let frame = whole(0)?;
        let id = whole(1)?;
        let id = match u32::try_from(id) {
            Ok(id) if id >= 1 => id,
            _ => {
                return Err(bad(
                    line_no,
                    format!(
                        "`id` must be a whole number from 1 to {} (0 labels the static map), got `{}`",
                        u32::MAX,
                        cells[1]
                    ),
                ));
            }
        };
        let class = Class::parse(cells[2]).ok_or_else(|| {
            bad(
                line_no,
                format!(
                    "`class` must be one of car, truck, bus, bicycle, motorcycle, pedestrian; got `{}`",
                    cells[2]
                ),
            )
        })?;
        let b = RoadBox {
            id,
            class,
            x: num(3)?,
            y: num(4)?,
            z: num(5)?,
            length_m: num(6)?,
            width_m: num(7)?,
            height_m: num(8)?,
            yaw_deg: num(9)?,
        };
        for (k, v) in [(6, b.length_m), (7, b.width_m), (8, b.height_m)] {
            if v <= 0.0 {
                return Err(bad(
                    line_no,
                    format!(
                        "`{}` must be a positive number of metres, got {v}",
                        expected[k]
                    ),
                ));
            }
        }
        if !seen.insert((frame, id)) {
            return Err(bad(
                line_no,
                format!("road user {id} appears twice in frame {frame}"),
            ));
        }
        rows.push((frame, b));
    }
    if rows.is_empty() {
        return Err(Error::parse(
            path,
            None,
            "holds the header but no box: add one line per road user and frame".to_string(),
        ));
    }
    Ok(Traffic::from_rows(rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(s: &str) -> Result<Traffic> {
        parse_csv(s, Path::new("t.csv"))
    }

    #[test]
    fn rows_become_frames_in_order() -> Result<()> {
        let t = parse(&format!(
            "{HEADER}\n2,1,car,1,2,0,4.5,1.8,1.5,90\n1,1,car,0,2,0,4.5,1.8,1.5,90\n1,2,pedestrian,5,5,0,0.5,0.5,1.8,0\n"
        ))?;
        assert_eq!(t.frames.len(), 2);
        assert_eq!(t.frames[0].frame, 1);
        assert_eq!(t.frames[0].boxes.len(), 2);
        assert_eq!(t.frames[1].boxes[0].x, 1.0);
        assert_eq!(t.pairs(), 3);
        Ok(())
    }

    #[test]
    fn a_bad_row_names_its_line_and_field() {
        let msg = |s: &str| match parse(s) {
            Err(e) => e.to_string(),
            Ok(_) => String::from("accepted"),
        };
        let m = msg(&format!(
            "{HEADER}\n1,1,car,1,2,0,4.5,1.8,1.5,90\n1,2,lorry,1,2,0,4,2,2,0\n"
        ));
        assert!(
            m.contains("line 3") && m.contains("`class`") && m.contains("lorry"),
            "{m}"
        );
        let m = msg(&format!("{HEADER}\n1,1,car,1,x,0,4.5,1.8,1.5,90\n"));
        assert!(m.contains("line 2") && m.contains("`y`"), "{m}");
        let m = msg(&format!("{HEADER}\n1,1,car,1,2,0,-4.5,1.8,1.5,90\n"));
        assert!(m.contains("`length_m`") && m.contains("positive"), "{m}");
        let m = msg(&format!("{HEADER}\n1,0,car,1,2,0,4.5,1.8,1.5,90\n"));
        assert!(m.contains("`id`"), "{m}");
        let m = msg(&format!(
            "{HEADER}\n1,3,car,1,2,0,4.5,1.8,1.5,90\n1,3,car,1,2,0,4.5,1.8,1.5,90\n"
        ));
        assert!(m.contains("line 3") && m.contains("twice"), "{m}");
        let m = msg("frame,id,kind,x,y,z,length_m,width_m,height_m,yaw_deg\n");
        assert!(
            m.contains("line 1") && m.contains("column 3") && m.contains("`class`"),
            "{m}"
        );
        let m = msg(&format!("{HEADER}\n1,1,car,1,2,0,4.5,1.8\n"));
        assert!(m.contains("8 values"), "{m}");
        let m = msg(&format!("{HEADER}\n"));
        assert!(m.contains("no box"), "{m}");
    }
}
