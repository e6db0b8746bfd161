//! A sensor model prepared for walking: its beams' unit directions and ranges, and a spinning
//! lidar's channels and azimuths for the fan walk.

use super::{SensorKind, SensorModel};

/// The beams of a spinning lidar as channels and azimuths.
#[derive(Debug, Clone, PartialEq)]
pub struct Fan {
    /// Channel elevations in radians.
    pub elevations_rad: Vec<f64>,
    /// Azimuths in radians, in the sensor frame.
    pub azimuths_rad: Vec<f64>,
}

/// A sensor model prepared for walking: its unit beam directions in the sensor frame and its
/// ranges.
#[derive(Debug, Clone)]
pub struct Beams {
    /// The model's name.
    pub name: String,
    /// Unit directions in the sensor frame, channel-major.
    pub dirs: Vec<[f64; 3]>,
    /// Maximum range in metres.
    pub range_m: f64,
    /// Minimum range in metres.
    pub min_range_m: f64,
    /// The channels and azimuths of a spinning lidar, for the fan walk.
    pub fan: Option<Fan>,
}

impl Beams {
    /// Prepares `model`'s beams.
    pub fn new(model: &SensorModel) -> Beams {
        let fan = match (&model.kind, model.azimuths_deg()) {
            (SensorKind::SpinningLidar { elevations_deg, .. }, Some(az)) => Some(Fan {
                elevations_rad: elevations_deg.iter().map(|e| e.to_radians()).collect(),
                azimuths_rad: az.iter().map(|a| a.to_radians()).collect(),
            }),
            _ => None,
        };
        Beams {
            name: model.name.clone(),
            dirs: model.beam_directions(),
            range_m: model.range_m,
            min_range_m: model.min_range_m,
            fan,
        }
    }
}
