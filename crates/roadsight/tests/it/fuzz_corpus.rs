//! Replays the fuzz targets' seeds and corpora (`fuzz/seeds/<target>/`, `fuzz/corpus/<target>/`)
//! and the inputs that once made a reader crash (`fuzz/regressions/<target>/`) through `roadsight::fuzz::read_bytes`: no input
//! may panic, and every refusal names the file.

use std::path::{Path, PathBuf};

use roadsight::fuzz::{READERS, read_bytes};

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz")
}

fn inputs(kind: &str, reader: &str) -> Vec<PathBuf> {
    let dir = fuzz_dir().join(kind).join(reader);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    files.sort();
    files
}

#[test]
fn no_corpus_input_panics_and_every_refusal_names_the_file() {
    let mut failures = Vec::new();
    let mut replayed = 0usize;
    for (reader, _) in READERS {
        for kind in ["seeds", "corpus", "regressions"] {
            for file in inputs(kind, reader) {
                // A fuzzer running beside the test may remove a file it reduced.
                let Ok(bytes) = std::fs::read(&file) else {
                    continue;
                };
                replayed += 1;
                match std::panic::catch_unwind(|| read_bytes(reader, &bytes)) {
                    Err(_) => failures.push(format!("{}: panicked", file.display())),
                    Ok(Err(e)) if !e.to_string().contains("input-") => failures.push(format!(
                        "{}: the error does not name the file: {e}",
                        file.display()
                    )),
                    Ok(_) => {}
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    assert!(
        replayed >= READERS.len(),
        "the corpora are missing: {}",
        fuzz_dir().display()
    );
}

#[test]
fn the_seed_inputs_are_read() {
    // One valid file per reader (written by fuzz/make_seeds.py): the targets reach the parsers.
    for (reader, seed) in [
        ("las", "v1.2.las"),
        ("las", "v1.4.las"),
        ("laz", "tiny.laz"),
        ("pcd", "ascii.pcd"),
        ("pcd", "binary.pcd"),
        ("pcd", "compressed.pcd"),
        ("ply", "cube.ply"),
        ("xyz", "points.xyz"),
        ("csv", "points.csv"),
        ("osm", "block.osm"),
        ("pbf", "block.osm.pbf"),
        ("cityjson", "block.city.json"),
        ("obj", "cube.obj"),
        ("gltf", "tetra.gltf"),
        ("glb", "tetra.glb"),
        ("geojson", "polygon.geojson"),
        ("sensor", "pandar40p.toml"),
        ("sensor", "camera.toml"),
        ("poses", "poses.csv"),
        ("traffic", "traffic.csv"),
        ("fcd", "fcd.xml"),
    ] {
        let path = fuzz_dir().join("seeds").join(reader).join(seed);
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        if let Err(e) = read_bytes(reader, &bytes) {
            panic!("{reader} refuses its seed {seed}: {e}");
        }
    }
}
