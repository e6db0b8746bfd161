//! Plain-text tables for the terminal.

/// A table with a header row; columns are right-aligned except the first.
pub struct Table {
    rows: Vec<Vec<String>>,
}

impl Table {
    /// A table with these column titles.
    pub fn new(header: &[&str]) -> Table {
        Table {
            rows: vec![header.iter().map(|s| s.to_string()).collect()],
        }
    }

    /// Appends a row.
    pub fn row(&mut self, cells: Vec<String>) {
        self.rows.push(cells);
    }

    /// The table as text, one line per row, with a rule under the header.
    pub fn render(&self) -> String {
        let cols = self.rows.iter().map(Vec::len).max().unwrap_or(0);
        let widths: Vec<usize> = (0..cols)
            .map(|c| {
                self.rows
                    .iter()
                    .filter_map(|r| r.get(c))
                    .map(|s| s.chars().count())
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        let mut out = String::new();
        for (i, r) in self.rows.iter().enumerate() {
            let line: Vec<String> = (0..cols)
                .map(|c| {
                    let s = r.get(c).map(String::as_str).unwrap_or("");
                    if c == 0 {
                        format!("{s:<w$}", w = widths[c])
                    } else {
                        format!("{s:>w$}", w = widths[c])
                    }
                })
                .collect();
            out.push_str(line.join("  ").trim_end());
            out.push('\n');
            if i == 0 {
                let total = widths.iter().sum::<usize>() + 2 * cols.saturating_sub(1);
                out.push_str(&"-".repeat(total));
                out.push('\n');
            }
        }
        out
    }
}

/// `n` and the noun, singular for one: "1 building", "3 buildings" (`n` with thousands).
pub fn counted(n: usize, one: &str, many: &str) -> String {
    format!("{} {}", thousands(n), if n == 1 { one } else { many })
}

/// A number with thousands separators: 148203 -> "148,203".
pub fn thousands(n: usize) -> String {
    let s = n.to_string();
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i > 0 && (s.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

/// A pose as table cells: x, y, z in metres (2 decimals), roll, pitch, yaw in degrees (1).
pub fn pose_cells(p: &crate::sensor::Pose) -> [String; 6] {
    [
        format!("{:.2}", p.x),
        format!("{:.2}", p.y),
        format!("{:.2}", p.z),
        format!("{:.1}", p.roll_deg),
        format!("{:.1}", p.pitch_deg),
        format!("{:.1}", p.yaw_deg),
    ]
}

/// The table of placed sensors: sensor, model, how placed, the pose (as [`pose_cells`]), then
/// `more` columns (the value alone, the gain, ...).
pub fn placed_sensors_table(more: &[&str]) -> Table {
    let mut heads = vec![
        "sensor", "model", "placed", "x", "y", "z", "roll", "pitch", "yaw",
    ];
    heads.extend_from_slice(more);
    Table::new(&heads)
}

/// What a metric counts, as a column title: `LO` or `surface`.
pub fn metric_title(metric: crate::objective::Metric) -> &'static str {
    // The traffic metrics keep the static LO in the `lo` fields.
    if metric == crate::objective::Metric::Surface {
        "surface"
    } else {
        "LO"
    }
}

/// The name of a metric's own values, for tables of the placement methods (which optimise and
/// bound them directly): `LO`, `surface`, `entropy mbit`, `pairs seen`.
pub fn value_title(metric: crate::objective::Metric) -> &'static str {
    use crate::objective::Metric;
    match metric {
        Metric::Lo => "LO",
        Metric::Surface => "surface",
        Metric::TrafficEntropy => "entropy mbit",
        Metric::RoadUsersSeen => "pairs seen",
    }
}
