//! The library's dependencies point down: every `crate::` and `super::` path of a module (outside
//! its `#[cfg(test)]` module and comments) names a module of its own top-level module or of a
//! layer below it, in the order ARCHITECTURE.md writes once (its "Layers" list), and no files
//! import one another in a circle.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

type Module = Vec<String>;

/// Every `.rs` file under `src`, by module path (`mod.rs` and `lib.rs` name their folder).
fn modules(src: &Path) -> BTreeMap<Module, PathBuf> {
    fn walk(dir: &Path, src: &Path, out: &mut BTreeMap<Module, PathBuf>) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            if p.is_dir() {
                walk(&p, src, out);
            } else if p.extension().is_some_and(|e| e == "rs") {
                let rel = p.strip_prefix(src).unwrap().with_extension("");
                let mut m: Module = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                if matches!(m.last().map(String::as_str), Some("mod" | "lib" | "main")) {
                    m.pop();
                }
                out.insert(m, p);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(src, src, &mut out);
    out
}

/// The file's text up to its test module, without `//` comments.
fn body(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap();
    let mut out = String::new();
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        if line.trim() == "#[cfg(test)]"
            && lines
                .peek()
                .is_some_and(|n| n.trim_start().starts_with("mod "))
        {
            break;
        }
        let code = line.find("//").map_or(line, |i| &line[..i]);
        out.push_str(code);
        out.push('\n');
    }
    out
}

/// The paths after each `crate::` or `super::` of `text`, a `{a, b::c}` group expanded (one
/// level, as `use` lists are written here).
fn paths(text: &str) -> Vec<(String, Vec<String>)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    for head in ["crate::", "super::"] {
        let mut from = 0;
        while let Some(i) = text[from..].find(head) {
            let at = from + i;
            from = at + head.len();
            let before = at.checked_sub(1).map(|b| bytes[b]);
            if before.is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b':') {
                continue;
            }
            // The rest of the path: identifiers, `::` and one brace group.
            let mut end = from;
            let mut depth = 0usize;
            while end < bytes.len() {
                let c = bytes[end];
                if c == b'{' {
                    depth += 1;
                } else if c == b'}' {
                    if depth == 0 {
                        break;
                    }
                    depth -= 1;
                    if depth == 0 {
                        end += 1;
                        break;
                    }
                } else if depth == 0 && !(c.is_ascii_alphanumeric() || c == b'_' || c == b':') {
                    break;
                }
                end += 1;
            }
            let tail = &text[from..end];
            let name = head.trim_end_matches(':').to_string();
            match tail.find('{') {
                None => out.push((name, split(tail))),
                Some(b) => {
                    let base = split(&tail[..b]);
                    let inner = tail[b + 1..].trim_end_matches('}');
                    for item in top_level_items(inner) {
                        let item = item.split(" as ").next().unwrap_or("").trim();
                        let mut p = base.clone();
                        p.extend(split(item).into_iter().filter(|s| s != "self"));
                        out.push((name.clone(), p));
                    }
                }
            }
        }
    }
    out
}

fn split(s: &str) -> Vec<String> {
    s.split("::")
        .map(|p| p.trim())
        .filter(|p| !p.is_empty() && !p.contains('{'))
        .map(str::to_string)
        .collect()
}

/// The items of a `use` group, nested groups kept whole.
fn top_level_items(s: &str) -> Vec<&str> {
    let (mut out, mut depth, mut start) = (Vec::new(), 0usize, 0);
    for (i, c) in s.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth = depth.saturating_sub(1),
            ',' if depth == 0 => {
                out.push(&s[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    out
}

/// The modules `me` imports: the longest module each path names.
fn imports(me: &Module, text: &str, mods: &BTreeMap<Module, PathBuf>) -> BTreeSet<Module> {
    let mut out = BTreeSet::new();
    for (head, mut segs) in paths(text) {
        if head == "super" {
            let mut start: Module = me[..me.len().saturating_sub(1)].to_vec();
            while segs.first().is_some_and(|s| s == "super") {
                start.pop();
                segs.remove(0);
            }
            start.extend(segs);
            segs = start;
        }
        for n in (1..=segs.len()).rev() {
            if mods.contains_key(&segs[..n]) {
                if segs[..n] != me[..] {
                    out.insert(segs[..n].to_vec());
                }
                break;
            }
        }
    }
    out
}

/// The layers of ARCHITECTURE.md's "Layers" list, top first: each line of the fenced block
/// after the `## Layers` heading, its modules separated by commas (what follows `#` on a line
/// is a comment).
fn layers(architecture: &str) -> Vec<Vec<String>> {
    let at = architecture
        .find("\n## Layers")
        .expect("ARCHITECTURE.md has a `## Layers` section");
    let rest = &architecture[at..];
    let open = rest
        .find("```")
        .expect("the Layers section has a fenced list");
    let block = &rest[open + 3..];
    let block = &block[block.find('\n').unwrap() + 1..];
    let close = block.find("```").expect("the Layers list is closed");
    block[..close]
        .lines()
        .map(|l| l.split('#').next().unwrap_or(""))
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split(',')
                .map(|m| m.trim().to_string())
                .filter(|m| !m.is_empty())
                .collect()
        })
        .collect()
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

#[test]
fn every_top_level_module_imports_only_from_the_layers_below_it() {
    let architecture = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../ARCHITECTURE.md"),
    )
    .unwrap();
    let layers = layers(&architecture);
    let layer_of: BTreeMap<&str, usize> = layers
        .iter()
        .enumerate()
        .flat_map(|(i, l)| l.iter().map(move |m| (m.as_str(), i)))
        .collect();
    let mods = modules(&src());
    let mut wrong = Vec::new();
    for (me, path) in &mods {
        let Some(top) = me.first() else { continue };
        let Some(&mine) = layer_of.get(top.as_str()) else {
            wrong.push(format!(
                "{top} is in no layer of ARCHITECTURE.md's `## Layers`: add it there"
            ));
            continue;
        };
        for dep in imports(me, &body(path), &mods) {
            let there = &dep[0];
            if there == top {
                continue;
            }
            match layer_of.get(there.as_str()) {
                Some(&l) if l > mine => {}
                _ => wrong.push(format!(
                    "{} imports {} from a layer at or above its own ({}): move the shared part down",
                    me.join("::"),
                    dep.join("::"),
                    top
                )),
            }
        }
    }
    wrong.sort();
    wrong.dedup();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn no_files_import_one_another_in_a_circle() {
    let mods = modules(&src());
    let graph: BTreeMap<Module, BTreeSet<Module>> = mods
        .iter()
        .map(|(m, p)| (m.clone(), imports(m, &body(p), &mods)))
        .collect();
    // Each module's reach; a module that reaches itself is on a circle.
    let mut circles = Vec::new();
    for start in graph.keys() {
        let mut seen = BTreeSet::new();
        let mut stack: Vec<&Module> = graph[start].iter().collect();
        while let Some(m) = stack.pop() {
            if !seen.insert(m.clone()) {
                continue;
            }
            if let Some(next) = graph.get(m) {
                stack.extend(next);
            }
        }
        if seen.contains(start) {
            circles.push(start.join("::"));
        }
    }
    assert!(
        circles.is_empty(),
        "modules on an import circle (../shared/tools/layers.py names the circles): {}",
        circles.join(", ")
    );
}

#[test]
fn the_path_reader_expands_groups_and_supers() {
    let mut mods = BTreeMap::new();
    for m in [
        vec!["a"],
        vec!["a", "b"],
        vec!["c"],
        vec!["c", "d"],
        vec!["e"],
    ] {
        mods.insert(
            m.into_iter().map(String::from).collect::<Module>(),
            PathBuf::new(),
        );
    }
    let me: Module = vec!["a".into(), "b".into()];
    let text = "use crate::c::{d::X, self};\nuse super::super::e::Y; let z = crate::c::Z;";
    let got: Vec<String> = imports(&me, text, &mods)
        .into_iter()
        .map(|m| m.join("::"))
        .collect();
    assert_eq!(got, ["c", "c::d", "e"]);
    let arch = "x\n## Layers\n```\njobs  # top\nmap, sensor\n```\n";
    assert_eq!(
        layers(arch),
        vec![
            vec!["jobs".to_string()],
            vec!["map".into(), "sensor".into()]
        ]
    );
}
