//! The committed JSON Schemas of the result files (`schema/`) are the ones the result types
//! make: change a type and this fails until the schema is rewritten with
//! `ROADSIGHT_UPDATE_SCHEMA=1 cargo test -p roadsight --test it schema`.

use std::path::Path;

#[test]
fn the_committed_schemas_are_the_result_types() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../schema");
    let update = std::env::var_os("ROADSIGHT_UPDATE_SCHEMA").is_some();
    for (name, schema) in roadsight::jobs::schema::schemas() {
        let made = format!("{}\n", serde_json::to_string_pretty(&schema).unwrap());
        let path = dir.join(name);
        if update {
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(&path, &made).unwrap();
            continue;
        }
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == made,
            "{} differs from the schema of the types; rewrite it with \
             ROADSIGHT_UPDATE_SCHEMA=1 cargo test -p roadsight --test it schema",
            path.display()
        );
    }
}

#[test]
fn a_result_names_every_key_its_schema_requires() {
    // The schema's required keys of a GA result are the keys the type writes.
    let schema =
        serde_json::to_value(schemars::schema_for!(roadsight::jobs::outputs::PoseRun)).unwrap();
    let required: Vec<&str> = schema["required"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|v| v.as_str())
        .collect();
    for key in [
        "lo",
        "sensors",
        "parameters",
        "robustness",
        "elapsed_s",
        "version",
    ] {
        assert!(required.contains(&key), "{key} not required: {required:?}");
    }
}

#[test]
fn a_csv_file_has_the_columns_of_its_committed_schema() {
    // The header `write_csv` writes is the row type's fields, the properties of its schema.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("compare.csv");
    let row = roadsight::jobs::outputs::CompareLoRow {
        method: "greedy".into(),
        seed: 1,
        value: 12,
        walked: 40,
        seconds: 0.5,
    };
    roadsight::jobs::outputs::write_csv(&path, &[row]).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let mut header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(text.lines().nth(1), Some("greedy,1,12,40,0.5"));
    let schema = serde_json::to_value(schemars::schema_for!(
        roadsight::jobs::outputs::CompareLoRow
    ))
    .unwrap();
    let mut columns: Vec<&str> = schema["properties"]
        .as_object()
        .unwrap()
        .keys()
        .map(|k| k.as_str())
        .collect();
    header.sort_unstable();
    columns.sort_unstable();
    assert_eq!(header, columns);
}

#[test]
fn schema_holds_no_file_of_a_type_that_is_gone() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../schema");
    let made: Vec<&str> = roadsight::jobs::schema::schemas()
        .iter()
        .map(|(name, _)| *name)
        .collect();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        assert!(
            made.contains(&name.as_str()),
            "schema/{name} is the schema of no result type any more: remove it"
        );
    }
}
