//! The built-in sensor presets: the TOML files of the crate's `sensors/` folder.

use std::path::Path;

use super::SensorModel;
use crate::{Error, Result};

const FILES: &[(&str, &str)] = &[
    ("pandar40p", include_str!("../../sensors/pandar40p.toml")),
    ("vls128", include_str!("../../sensors/vls128.toml")),
    ("vlp16", include_str!("../../sensors/vlp16.toml")),
    ("vlp32c", include_str!("../../sensors/vlp32c.toml")),
    ("hdl32e", include_str!("../../sensors/hdl32e.toml")),
    ("hdl64e", include_str!("../../sensors/hdl64e.toml")),
    ("os1-64", include_str!("../../sensors/os1-64.toml")),
    ("os1-128", include_str!("../../sensors/os1-128.toml")),
    (
        "autoscoop-camera",
        include_str!("../../sensors/autoscoop-camera.toml"),
    ),
];

/// The names of the built-in presets, in the order `roadsight sensors` lists them.
pub const PRESET_NAMES: &[&str] = &[
    "pandar40p",
    "vls128",
    "vlp16",
    "vlp32c",
    "hdl32e",
    "hdl64e",
    "os1-64",
    "os1-128",
    "autoscoop-camera",
];

/// The built-in preset called `name`.
///
/// # Errors
/// [`Error::InvalidField`] naming the known presets when there is none of that name.
pub fn preset(name: &str) -> Result<SensorModel> {
    let (_, text) = FILES
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(name))
        .ok_or_else(|| {
            Error::field(
                "model",
                format!(
                    "unknown sensor preset `{name}`; the presets are {} (see `roadsight sensors`), \
                     or give `model_file = \"my-sensor.toml\"`",
                    PRESET_NAMES.join(", ")
                ),
            )
        })?;
    SensorModel::from_toml_str(text, Path::new(&format!("preset {name}")))
}

/// Every built-in preset.
///
/// # Errors
/// Never in a released build (the presets are tested); an error would name the broken preset.
pub fn presets() -> Result<Vec<SensorModel>> {
    PRESET_NAMES.iter().map(|n| preset(n)).collect()
}
