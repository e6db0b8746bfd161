//! The held-out corpus of misspelled and mistyped keys (`tests/typos/`, written from the
//! documentation by someone who had not read the parser): every case exits with code 2 and
//! names the key.

use super::*;

/// Whether `text` holds `word` with no letter, digit or `_` on either side.
fn names(text: &str, word: &str) -> bool {
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    text.match_indices(word).any(|(i, _)| {
        !text[..i].chars().next_back().is_some_and(ident)
            && !text[i + word.len()..].chars().next().is_some_and(ident)
    })
}

#[test]
fn every_misspelled_or_mistyped_key_of_the_held_out_corpus_is_refused_by_name() {
    let dir = repo().join("crates/roadsight-cli/tests/typos");
    let cases = std::fs::read_to_string(dir.join("cases.tsv")).unwrap();
    let out = tempfile::tempdir().unwrap();
    let mut failed = Vec::new();
    let mut n = 0;
    for line in cases.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let cols: Vec<&str> = line.split('\t').collect();
        let (file, command, key) = (cols[0], cols[1], cols[2]);
        let path = dir.join(file);
        let run = |extra: &[&str]| {
            let mut cmd = roadsight();
            cmd.arg(command);
            if command == "optimize" {
                cmd.args(["--no-report", "--quiet", "--out"])
                    .arg(out.path().join(file))
                    .args(extra);
            }
            cmd.arg(&path)
                .timeout(std::time::Duration::from_secs(120))
                .output()
                .unwrap()
        };
        let mut o = run(&["--stop-after", "0"]);
        if String::from_utf8_lossy(&o.stderr).contains("--resume and --stop-after apply") {
            o = run(&[]);
        }
        let stderr = String::from_utf8_lossy(&o.stderr);
        n += 1;
        if o.status.code() != Some(2) || !names(&stderr, key) {
            failed.push(format!(
                "{file}: exit {:?}, `{key}` {}named: {}",
                o.status.code(),
                if names(&stderr, key) { "" } else { "not " },
                stderr.lines().next().unwrap_or("")
            ));
        }
    }
    assert!(n >= 50, "{n} cases");
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}
