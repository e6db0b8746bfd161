//! The README's commands name files that exist: every path in its `sh` blocks and in its inline
//! `roadsight ...` commands is in the repository, or under a folder an earlier command writes
//! (`--out DIR`).

use super::*;

/// The commands of the README: the lines of its `sh` blocks, then its inline `` `roadsight
/// ...` `` spans.
fn commands(readme: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut in_sh = false;
    for line in readme.lines() {
        if line.trim_start().starts_with("```") {
            in_sh = !in_sh && line.trim() == "```sh";
            continue;
        }
        if in_sh && !line.trim_start().starts_with('#') && !line.trim().is_empty() {
            out.push(line.trim().to_string());
        }
    }
    for span in readme.split('`').skip(1).step_by(2) {
        if span.starts_with("roadsight ") || span.starts_with("cargo run") {
            out.push(span.to_string());
        }
    }
    out
}

#[test]
fn every_file_the_readmes_commands_name_exists_or_is_written_before() {
    let root = repo();
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let exts = [
        ".toml", ".laz", ".las", ".pcd", ".ply", ".xyz", ".pbf", ".osm", ".json", ".csv", ".obj",
        ".glb", ".gltf", ".geojson",
    ];
    let mut written: Vec<String> = Vec::new();
    let mut missing = Vec::new();
    let mut checked = 0;
    for cmd in commands(&readme) {
        let words: Vec<&str> = cmd.split_whitespace().collect();
        for (i, w) in words.iter().enumerate() {
            let w = w.trim_end_matches([',', ';', ')']);
            let after_out = i > 0 && ["--out", "--resume"].contains(&words[i - 1]);
            if after_out {
                written.push(w.trim_end_matches('/').to_string());
                continue;
            }
            let looks_like_path = !w.starts_with('-')
                && !w.contains("://")
                && !w.chars().any(|c| c.is_ascii_uppercase())
                && !w.contains('*')
                && (w.starts_with("examples/")
                    || w.starts_with("crates/")
                    || exts.iter().any(|e| w.ends_with(e)));
            if !looks_like_path {
                continue;
            }
            checked += 1;
            let by_earlier = written
                .iter()
                .any(|d| w == d || w.starts_with(&format!("{d}/")));
            if !by_earlier && !root.join(w).exists() {
                missing.push(format!("{w} (in `{cmd}`)"));
            }
        }
    }
    assert!(checked >= 10, "{checked} paths");
    assert!(missing.is_empty(), "{}", missing.join("\n"));
}
