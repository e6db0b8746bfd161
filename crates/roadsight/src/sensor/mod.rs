//! Sensor models (spinning lidars and ray-cast cameras), their beams, poses and the built-in
//! preset catalogue.
//!
//! A sensor is described by a small TOML file; the presets are the files in the crate's
//! `sensors/` folder, compiled in with their source comments. A custom sensor is a TOML file of
//! the same shape:
//!
//! ```toml
//! name = "my-lidar"
//! kind = "spinning_lidar"
//! range_m = 120.0
//! min_range_m = 0.5            # optional, default 0.5
//! range_noise_m = 0.02         # optional: range noise (std dev, m) of `simulate --noise`
//! dropout = 0.05               # optional: the chance a return is lost in `simulate --noise`
//! horizontal_fov_deg = 360.0
//! horizontal_resolution_deg = 0.2
//! elevations_deg = [15, 5, 0, -5, -15]
//! ```

use std::path::Path;

use serde::Deserialize;

use crate::{Error, Result};

mod beams;
mod pose;
mod presets;

pub use beams::{Beams, Fan};
pub use pose::Pose;
pub(crate) use pose::rotate;
pub use presets::{PRESET_NAMES, preset, presets};

/// The most beams (rays) one pose of a model may fire: 50 million, far above any real
/// sensor (a VLS-128 at 0.01 deg fires 4.6 million), well below what would not fit memory.
pub const MAX_BEAMS: usize = 50_000_000;
/// The default minimum range in metres: nearer weighted voxels are passed through.
pub const DEFAULT_MIN_RANGE_M: f64 = 0.5;

/// What kind of sensor a model is, with the parameters that shape its beams.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SensorKind {
    /// A spinning multi-channel lidar: one beam per channel at every azimuth step.
    SpinningLidar {
        /// Channel elevations in degrees, in the file's (laser-id) order.
        elevations_deg: Vec<f64>,
        /// Azimuth step in degrees.
        horizontal_resolution_deg: f64,
        /// Horizontal field of view in degrees (360 for a full revolution).
        horizontal_fov_deg: f64,
    },
    /// A ray-cast camera: `sample_rays` rays spread over a pinhole image.
    Camera {
        /// Horizontal field of view in degrees.
        horizontal_fov_deg: f64,
        /// Vertical field of view in degrees.
        vertical_fov_deg: f64,
        /// The number of rays requested; the image grid holds about this many.
        sample_rays: usize,
    },
    /// A radar: rays every `angular_resolution_deg` over its azimuth and elevation fields of
    /// view (centred on x).
    Radar {
        /// Azimuth field of view in degrees.
        azimuth_fov_deg: f64,
        /// Elevation field of view in degrees.
        elevation_fov_deg: f64,
        /// The angle between neighbouring rays in degrees.
        angular_resolution_deg: f64,
    },
    /// A solid-state lidar: `rows x columns` beams spread evenly in angle over a rectangular
    /// field of view (centred on x).
    SolidStateLidar {
        /// Horizontal field of view in degrees.
        horizontal_fov_deg: f64,
        /// Vertical field of view in degrees.
        vertical_fov_deg: f64,
        /// Beam rows (channels).
        rows: usize,
        /// Beam columns.
        columns: usize,
    },
}

/// A sensor model: its name, beams and ranges.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorModel {
    /// The model's name, e.g. `pandar40p`.
    pub name: String,
    /// The vendor, where known.
    pub vendor: Option<String>,
    /// Maximum range in metres.
    pub range_m: f64,
    /// Minimum range in metres: weighted voxels entered nearer are passed through.
    pub min_range_m: f64,
    /// The beam pattern.
    pub kind: SensorKind,
    /// Mount height above the local ground in metres, where the model states one.
    pub mount_height_m: Option<f64>,
    /// Allowed pitch (down-tilt) in degrees, where the model states one.
    pub pitch_range_deg: Option<[f64; 2]>,
    /// The detection threshold for ground coverage in hits per square metre (AutoSCOOP's chi),
    /// where the model states one.
    pub detection_threshold_per_m2: Option<f64>,
    /// The standard deviation of the range noise of `roadsight simulate --noise`, metres
    /// (`range_noise_m`, default 0).
    pub range_noise_m: f64,
    /// The chance that a return is lost in `roadsight simulate --noise` (`dropout`, 0 to 1,
    /// default 0).
    pub dropout: f64,
    /// The comment lines at the top of the model's file: where its numbers come from.
    pub source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSensor {
    name: String,
    kind: String,
    vendor: Option<String>,
    range_m: f64,
    min_range_m: Option<f64>,
    horizontal_fov_deg: Option<f64>,
    horizontal_resolution_deg: Option<f64>,
    elevations_deg: Option<Vec<f64>>,
    uniform_elevations_deg: Option<Uniform>,
    vertical_fov_deg: Option<f64>,
    sample_rays: Option<usize>,
    mount_height_m: Option<f64>,
    pitch_range_deg: Option<[f64; 2]>,
    azimuth_fov_deg: Option<f64>,
    elevation_fov_deg: Option<f64>,
    angular_resolution_deg: Option<f64>,
    rows: Option<usize>,
    columns: Option<usize>,
    detection_threshold_per_m2: Option<f64>,
    range_noise_m: Option<f64>,
    dropout: Option<f64>,
}

/// `uniform_elevations_deg = { min, max, channels }`: channels spread evenly from `max` down
/// to `min`, both included.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Uniform {
    min: f64,
    max: f64,
    channels: usize,
}

/// The checks of a model file's values, each error naming the file and the field.
struct Fields<'a> {
    origin: &'a Path,
    kind: &'a str,
}

impl Fields<'_> {
    /// An error of field `f`.
    fn bad(&self, f: &str, why: impl Into<String>) -> Error {
        Error::field(format!("{}: {f}", self.origin.display()), why.into())
    }

    /// A value the kind needs.
    fn need(&self, v: Option<f64>, f: &str) -> Result<f64> {
        v.ok_or_else(|| self.bad(f, format!("required for kind `{}`", self.kind)))
    }

    /// A positive, finite value.
    fn positive(&self, v: f64, f: &str) -> Result<f64> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.bad(f, format!("must be a positive number, got {v}")))
        }
    }

    /// A field of view in (0, `max`] degrees.
    fn fov(&self, v: f64, f: &str, max: f64) -> Result<f64> {
        if v.is_finite() && v > 0.0 && v <= max {
            Ok(v)
        } else {
            Err(self.bad(f, format!("must be in (0, {max}] degrees, got {v}")))
        }
    }
}

impl RawSensor {
    /// A spinning lidar: its channels' elevations (a list, or spread evenly), its horizontal
    /// step and field of view, at most [`MAX_BEAMS`] beams.
    fn spinning_lidar(&self, c: &Fields<'_>) -> Result<SensorKind> {
        let elevations_deg = match (&self.elevations_deg, &self.uniform_elevations_deg) {
            (Some(e), None) => e.clone(),
            (None, Some(u)) => {
                if u.channels == 0
                    || u.channels > 4096
                    || u.min.is_nan()
                    || u.max.is_nan()
                    || u.min > u.max
                {
                    return Err(c.bad(
                        "uniform_elevations_deg",
                        "needs 1 to 4096 channels and min <= max",
                    ));
                }
                let n = u.channels;
                (0..n)
                    .map(|i| {
                        if n == 1 {
                            u.max
                        } else {
                            u.max - (u.max - u.min) * i as f64 / (n - 1) as f64
                        }
                    })
                    .collect()
            }
            _ => {
                return Err(c.bad(
                    "elevations_deg",
                    "kind `spinning_lidar` needs exactly one of `elevations_deg` (a list) \
                     or `uniform_elevations_deg = { min, max, channels }`",
                ));
            }
        };
        if elevations_deg.is_empty() {
            return Err(c.bad("elevations_deg", "needs at least one channel"));
        }
        if let Some(e) = elevations_deg
            .iter()
            .find(|e| !(e.is_finite() && e.abs() <= 90.0))
        {
            return Err(c.bad(
                "elevations_deg",
                format!("elevations must be within -90..90 degrees, got {e}"),
            ));
        }
        let step = c.positive(
            c.need(self.horizontal_resolution_deg, "horizontal_resolution_deg")?,
            "horizontal_resolution_deg",
        )?;
        let hfov = c.fov(
            self.horizontal_fov_deg.unwrap_or(360.0),
            "horizontal_fov_deg",
            360.0,
        )?;
        if step > hfov {
            return Err(c.bad(
                "horizontal_resolution_deg",
                format!("must not exceed horizontal_fov_deg ({hfov})"),
            ));
        }
        let beams = elevations_deg.len() as f64 * (hfov / step).round();
        if beams > MAX_BEAMS as f64 {
            return Err(c.bad(
                "horizontal_resolution_deg",
                format!(
                    "{step} deg over {hfov} deg fires {beams:.0} beams per pose, more than the {MAX_BEAMS} roadsight walks; real lidars step 0.01 deg or more"
                ),
            ));
        }
        Ok(SensorKind::SpinningLidar {
            elevations_deg,
            horizontal_resolution_deg: step,
            horizontal_fov_deg: hfov,
        })
    }

    /// A camera: its two fields of view and its sampled rays.
    fn camera(&self, c: &Fields<'_>) -> Result<SensorKind> {
        let sample_rays = self.sample_rays.unwrap_or(0);
        if sample_rays == 0 || sample_rays > MAX_BEAMS {
            return Err(c.bad(
                "sample_rays",
                "required for kind `camera`: a positive number of rays (at most 1e8)",
            ));
        }
        let [horizontal_fov_deg, vertical_fov_deg] = self.image_fovs(c)?;
        Ok(SensorKind::Camera {
            horizontal_fov_deg,
            vertical_fov_deg,
            sample_rays,
        })
    }

    /// The horizontal and vertical fields of view of an image-like sensor (a camera, a
    /// solid-state lidar), each in (0, 179] degrees.
    fn image_fovs(&self, c: &Fields<'_>) -> Result<[f64; 2]> {
        Ok([
            c.fov(
                c.need(self.horizontal_fov_deg, "horizontal_fov_deg")?,
                "horizontal_fov_deg",
                179.0,
            )?,
            c.fov(
                c.need(self.vertical_fov_deg, "vertical_fov_deg")?,
                "vertical_fov_deg",
                179.0,
            )?,
        ])
    }

    /// A radar: its azimuth and elevation fields of view and its angular resolution.
    fn radar(&self, c: &Fields<'_>) -> Result<SensorKind> {
        let res = c.positive(
            c.need(self.angular_resolution_deg, "angular_resolution_deg")?,
            "angular_resolution_deg",
        )?;
        let az = c.fov(
            c.need(self.azimuth_fov_deg, "azimuth_fov_deg")?,
            "azimuth_fov_deg",
            360.0,
        )?;
        let el = c.fov(
            c.need(self.elevation_fov_deg, "elevation_fov_deg")?,
            "elevation_fov_deg",
            179.0,
        )?;
        if (az / res) * (el / res) > 1e8 {
            return Err(c.bad(
                "angular_resolution_deg",
                "gives more than 1e8 rays; use a coarser one",
            ));
        }
        Ok(SensorKind::Radar {
            azimuth_fov_deg: az,
            elevation_fov_deg: el,
            angular_resolution_deg: res,
        })
    }

    /// A solid-state lidar: its fields of view and its grid of rows by columns.
    fn solid_state_lidar(&self, c: &Fields<'_>) -> Result<SensorKind> {
        let rows = self.rows.unwrap_or(0);
        let columns = self.columns.unwrap_or(0);
        if rows == 0 || columns == 0 || rows.saturating_mul(columns) > 100_000_000 {
            return Err(c.bad(
                "rows",
                "kind `solid_state_lidar` needs `rows` and `columns`, positive, at most 1e8 beams",
            ));
        }
        let [horizontal_fov_deg, vertical_fov_deg] = self.image_fovs(c)?;
        Ok(SensorKind::SolidStateLidar {
            horizontal_fov_deg,
            vertical_fov_deg,
            rows,
            columns,
        })
    }

    /// Checks the mounting limits and the detection threshold; the range noise and the
    /// dropout, 0 when not given.
    fn mounting_and_noise(&self, c: &Fields<'_>) -> Result<(f64, f64)> {
        if let Some([lo, hi]) = self.pitch_range_deg
            && !(lo.is_finite() && hi.is_finite() && lo <= hi && lo >= -90.0 && hi <= 90.0)
        {
            return Err(c.bad(
                "pitch_range_deg",
                "must be [lo, hi] degrees within -90..90 with lo <= hi",
            ));
        }
        if let Some(h) = self.mount_height_m
            && !(h.is_finite() && h >= 0.0)
        {
            return Err(c.bad("mount_height_m", "must be a height of at least 0 m"));
        }
        if let Some(d) = self.detection_threshold_per_m2
            && !(d.is_finite() && d > 0.0)
        {
            return Err(c.bad(
                "detection_threshold_per_m2",
                "must be a positive density (hits per square metre)",
            ));
        }
        let range_noise_m = self.range_noise_m.unwrap_or(0.0);
        if !(range_noise_m.is_finite() && range_noise_m >= 0.0) {
            return Err(c.bad(
                "range_noise_m",
                format!("must be a standard deviation of at least 0 metres, got {range_noise_m}"),
            ));
        }
        let dropout = self.dropout.unwrap_or(0.0);
        if !(0.0..=1.0).contains(&dropout) {
            return Err(c.bad(
                "dropout",
                format!("must be a chance from 0 to 1, got {dropout}"),
            ));
        }
        Ok((range_noise_m, dropout))
    }
}

impl SensorModel {
    /// The horizontal field of view in degrees (360 for a full revolution).
    pub fn horizontal_fov_deg(&self) -> f64 {
        match &self.kind {
            SensorKind::SpinningLidar {
                horizontal_fov_deg, ..
            }
            | SensorKind::Camera {
                horizontal_fov_deg, ..
            }
            | SensorKind::SolidStateLidar {
                horizontal_fov_deg, ..
            } => *horizontal_fov_deg,
            SensorKind::Radar {
                azimuth_fov_deg, ..
            } => *azimuth_fov_deg,
        }
    }

    /// Parses a model from TOML text; `origin` names the text in errors (a file name or
    /// `preset NAME`).
    ///
    /// # Errors
    /// [`Error::Parse`] for malformed TOML or a missing key, [`Error::InvalidField`] for values
    /// out of range.
    pub fn from_toml_str(text: &str, origin: &Path) -> Result<SensorModel> {
        let raw: RawSensor = toml::from_str(text)
            .map_err(|e| Error::parse(origin, None, format!("invalid sensor model: {e}")))?;
        let source = text
            .lines()
            .take_while(|l| l.trim_start().starts_with('#') || l.trim().is_empty())
            .filter_map(|l| l.trim_start().strip_prefix('#'))
            .map(|l| l.trim())
            .collect::<Vec<_>>()
            .join("\n");
        let c = Fields {
            origin,
            kind: &raw.kind,
        };
        let range_m = c.positive(raw.range_m, "range_m")?;
        let min_range_m = raw.min_range_m.unwrap_or(DEFAULT_MIN_RANGE_M);
        if !(min_range_m.is_finite() && min_range_m >= 0.0 && min_range_m < range_m) {
            return Err(c.bad(
                "min_range_m",
                format!("must be at least 0 and below range_m ({range_m}), got {min_range_m}"),
            ));
        }
        let kind = match raw.kind.as_str() {
            "spinning_lidar" => raw.spinning_lidar(&c)?,
            "camera" => raw.camera(&c)?,
            "radar" => raw.radar(&c)?,
            "solid_state_lidar" => raw.solid_state_lidar(&c)?,
            other => {
                return Err(c.bad(
                    "kind",
                    format!(
                        "unknown sensor kind `{other}`; use `spinning_lidar`, `solid_state_lidar`, `camera` or `radar`"
                    ),
                ));
            }
        };
        let (range_noise_m, dropout) = raw.mounting_and_noise(&c)?;
        Ok(SensorModel {
            name: raw.name,
            vendor: raw.vendor,
            range_m,
            min_range_m,
            kind,
            mount_height_m: raw.mount_height_m,
            pitch_range_deg: raw.pitch_range_deg,
            detection_threshold_per_m2: raw.detection_threshold_per_m2,
            range_noise_m,
            dropout,
            source,
        })
    }

    /// Reads a model from a TOML file.
    ///
    /// # Errors
    /// [`Error::Io`] when the file cannot be read, else as [`SensorModel::from_toml_str`].
    pub fn from_file(path: impl AsRef<Path>) -> Result<SensorModel> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        SensorModel::from_toml_str(&text, path)
    }

    /// The number of channels (rows of the camera image).
    pub fn channels(&self) -> usize {
        match &self.kind {
            SensorKind::SpinningLidar { elevations_deg, .. } => elevations_deg.len(),
            SensorKind::Camera { .. } => self.camera_grid()[1],
            SensorKind::Radar { .. } | SensorKind::SolidStateLidar { .. } => {
                self.angular_grid().1.len()
            }
        }
    }

    /// The lowest and highest beam elevation in degrees, in the sensor frame.
    pub fn vertical_span_deg(&self) -> [f64; 2] {
        match &self.kind {
            SensorKind::SpinningLidar { elevations_deg, .. } => [
                elevations_deg.iter().copied().fold(f64::INFINITY, f64::min),
                elevations_deg
                    .iter()
                    .copied()
                    .fold(f64::NEG_INFINITY, f64::max),
            ],
            SensorKind::Camera {
                vertical_fov_deg, ..
            }
            | SensorKind::SolidStateLidar {
                vertical_fov_deg, ..
            } => [-vertical_fov_deg / 2.0, vertical_fov_deg / 2.0],
            SensorKind::Radar {
                elevation_fov_deg, ..
            } => [-elevation_fov_deg / 2.0, elevation_fov_deg / 2.0],
        }
    }

    /// The number of azimuth steps of a spinning lidar (columns of a camera image).
    pub fn azimuth_steps(&self) -> usize {
        match &self.kind {
            SensorKind::SpinningLidar {
                horizontal_resolution_deg,
                horizontal_fov_deg,
                ..
            } => azimuth_steps(*horizontal_fov_deg, *horizontal_resolution_deg),
            SensorKind::Camera { .. } => self.camera_grid()[0],
            SensorKind::Radar { .. } | SensorKind::SolidStateLidar { .. } => {
                self.angular_grid().0.len()
            }
        }
    }

    /// Azimuths and elevations in degrees of a radar's or solid-state lidar's angular grid:
    /// `(azimuths of the columns, elevations of the rows, top row first)`, at cell centres,
    /// centred on x.
    fn angular_grid(&self) -> (Vec<f64>, Vec<f64>) {
        let spread = |fov: f64, n: usize| -> Vec<f64> {
            (0..n)
                .map(|i| -fov / 2.0 + (i as f64 + 0.5) * fov / n as f64)
                .collect()
        };
        match &self.kind {
            SensorKind::Radar {
                azimuth_fov_deg,
                elevation_fov_deg,
                angular_resolution_deg,
            } => {
                let na = ((azimuth_fov_deg / angular_resolution_deg).round() as usize).max(1);
                let ne = ((elevation_fov_deg / angular_resolution_deg).round() as usize).max(1);
                let mut el = spread(*elevation_fov_deg, ne);
                el.reverse();
                (spread(*azimuth_fov_deg, na), el)
            }
            SensorKind::SolidStateLidar {
                horizontal_fov_deg,
                vertical_fov_deg,
                rows,
                columns,
            } => {
                let mut el = spread(*vertical_fov_deg, *rows);
                el.reverse();
                (spread(*horizontal_fov_deg, *columns), el)
            }
            _ => (Vec::new(), Vec::new()),
        }
    }

    /// The number of beams in one revolution (one camera frame).
    pub fn beams_per_revolution(&self) -> usize {
        self.channels() * self.azimuth_steps()
    }

    /// Columns and rows of a camera's ray grid: `columns * rows` is close to `sample_rays`
    /// and `columns / rows` follows the image's aspect ratio.
    fn camera_grid(&self) -> [usize; 2] {
        match &self.kind {
            SensorKind::Camera {
                horizontal_fov_deg,
                vertical_fov_deg,
                sample_rays,
                ..
            } => {
                let aspect = (horizontal_fov_deg.to_radians() / 2.0).tan()
                    / (vertical_fov_deg.to_radians() / 2.0).tan();
                let cols = ((*sample_rays as f64 * aspect).sqrt().round() as usize).max(1);
                let rows = (*sample_rays as f64 / cols as f64).round().max(1.0) as usize;
                [cols, rows]
            }
            _ => [0, 0],
        }
    }

    /// Unit beam directions in the sensor frame (x forward, y left, z up), channel-major: all
    /// azimuths of the first channel, then the second, and so on.
    ///
    /// A spinning lidar fires elevation `e` at azimuths `a = b * step` for
    /// `b in 0..round(360 / step)` (a full revolution; a narrower field of view is centred on
    /// x: `a = -fov / 2 + b * step` for `b in 0..=round(fov / step)`), direction
    /// `(cos e cos a, cos e sin a, sin e)`. A camera's rays go through the centres of a pinhole
    /// image grid.
    pub fn beam_directions(&self) -> Vec<[f64; 3]> {
        match &self.kind {
            SensorKind::SpinningLidar { elevations_deg, .. } => {
                let azimuths = self.azimuths_deg().unwrap_or_default();
                let mut dirs = Vec::with_capacity(azimuths.len() * elevations_deg.len());
                for e in elevations_deg {
                    let (se, ce) = e.to_radians().sin_cos();
                    for a in &azimuths {
                        let (sa, ca) = a.to_radians().sin_cos();
                        dirs.push([ce * ca, ce * sa, se]);
                    }
                }
                dirs
            }
            SensorKind::Radar { .. } | SensorKind::SolidStateLidar { .. } => {
                let (az, el) = self.angular_grid();
                let mut dirs = Vec::with_capacity(az.len() * el.len());
                for e in &el {
                    let (se, ce) = e.to_radians().sin_cos();
                    for a in &az {
                        let (sa, ca) = a.to_radians().sin_cos();
                        dirs.push([ce * ca, ce * sa, se]);
                    }
                }
                dirs
            }
            SensorKind::Camera {
                horizontal_fov_deg,
                vertical_fov_deg,
                ..
            } => {
                let [cols, rows] = self.camera_grid();
                let th = (horizontal_fov_deg.to_radians() / 2.0).tan();
                let tv = (vertical_fov_deg.to_radians() / 2.0).tan();
                let mut dirs = Vec::with_capacity(cols * rows);
                for r in 0..rows {
                    let v = tv * (1.0 - 2.0 * (r as f64 + 0.5) / rows as f64);
                    for c in 0..cols {
                        let u = th * (1.0 - 2.0 * (c as f64 + 0.5) / cols as f64);
                        let n = (1.0 + u * u + v * v).sqrt();
                        dirs.push([1.0 / n, u / n, v / n]);
                    }
                }
                dirs
            }
        }
    }

    /// The azimuths of a spinning lidar in degrees, in firing order (`None` for a camera).
    pub fn azimuths_deg(&self) -> Option<Vec<f64>> {
        match &self.kind {
            SensorKind::SpinningLidar {
                horizontal_resolution_deg,
                horizontal_fov_deg,
                ..
            } => {
                let steps = azimuth_steps(*horizontal_fov_deg, *horizontal_resolution_deg);
                let start = if is_full_turn(*horizontal_fov_deg) {
                    0.0
                } else {
                    -horizontal_fov_deg / 2.0
                };
                Some(
                    (0..steps)
                        .map(|b| start + b as f64 * horizontal_resolution_deg)
                        .collect(),
                )
            }
            _ => None,
        }
    }

    /// A one-word name of the kind, as `roadsight sensors` prints it.
    pub fn kind_name(&self) -> &'static str {
        match self.kind {
            SensorKind::SpinningLidar { .. } => "spinning_lidar",
            SensorKind::SolidStateLidar { .. } => "solid_state_lidar",
            SensorKind::Camera { .. } => "camera",
            SensorKind::Radar { .. } => "radar",
        }
    }
}

fn is_full_turn(fov_deg: f64) -> bool {
    (fov_deg - 360.0).abs() < 1e-9
}

fn azimuth_steps(fov_deg: f64, step_deg: f64) -> usize {
    if is_full_turn(fov_deg) {
        ((360.0 / step_deg).round() as usize).max(1)
    } else {
        (fov_deg / step_deg).round() as usize + 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_parses_and_keeps_its_source() {
        for name in PRESET_NAMES {
            let m = preset(name).unwrap();
            assert_eq!(&m.name, name);
            assert!(!m.source.is_empty(), "{name} lost its source comment");
            assert!(m.beams_per_revolution() > 0);
        }
    }

    #[test]
    fn pandar40p_fires_72000_beams_channel_major() {
        let m = preset("pandar40p").unwrap();
        assert_eq!(m.channels(), 40);
        assert_eq!(m.azimuth_steps(), 1800);
        assert_eq!(m.vertical_span_deg(), [-25.0, 15.0]);
        let d = m.beam_directions();
        assert_eq!(d.len(), 72_000);
        // First channel is +15 deg, azimuth 0 then 0.2 deg.
        let e = 15f64.to_radians();
        assert!((d[0][0] - e.cos()).abs() < 1e-12 && (d[0][2] - e.sin()).abs() < 1e-12);
        assert!((d[1][1] - e.cos() * 0.2f64.to_radians().sin()).abs() < 1e-12);
        // The second channel starts after 1800 azimuths.
        assert!((d[1800][2] - 11f64.to_radians().sin()).abs() < 1e-12);
    }

    #[test]
    fn uniform_channels_span_min_to_max() {
        let m = preset("os1-64").unwrap();
        assert_eq!(m.channels(), 64);
        assert_eq!(m.vertical_span_deg(), [-22.5, 22.5]);
        assert_eq!(m.azimuth_steps(), 1024);
    }

    #[test]
    fn vls128_fires_230400_beams() {
        assert_eq!(preset("vls128").unwrap().beams_per_revolution(), 230_400);
    }

    #[test]
    fn camera_grid_is_close_to_its_ray_count_and_inside_its_fov() {
        let m = preset("autoscoop-camera").unwrap();
        let d = m.beam_directions();
        assert!(
            (d.len() as f64 - 30720.0).abs() / 30720.0 < 0.01,
            "{}",
            d.len()
        );
        let half = 40f64.to_radians().tan();
        for v in d {
            assert!((v[1] / v[0]).abs() <= half + 1e-12 && (v[2] / v[0]).abs() <= half + 1e-12);
        }
    }

    #[test]
    fn bad_models_are_rejected_with_the_field() {
        let p = Path::new("x.toml");
        let base = "name='a'\nkind='spinning_lidar'\nrange_m=10\nhorizontal_resolution_deg=1\n";
        let e = SensorModel::from_toml_str(base, p).unwrap_err().to_string();
        assert!(e.contains("elevations_deg"), "{e}");
        let e = SensorModel::from_toml_str(&format!("{base}elevations_deg=[0]\nmin_range_m=20"), p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("min_range_m"), "{e}");
        for (key, bad) in [("dropout", "1.5"), ("range_noise_m", "-0.1")] {
            let e =
                SensorModel::from_toml_str(&format!("{base}elevations_deg=[0]\n{key}={bad}"), p)
                    .unwrap_err()
                    .to_string();
            assert!(e.contains(&format!("x.toml: {key}")), "{e}");
        }
        let ok = SensorModel::from_toml_str(
            &format!("{base}elevations_deg=[0]\nrange_noise_m=0.02\ndropout=0.1"),
            p,
        )
        .unwrap();
        assert_eq!((ok.range_noise_m, ok.dropout), (0.02, 0.1));
        let e = SensorModel::from_toml_str("name='a'\nkind='sonar'\nrange_m=1", p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("sonar"), "{e}");
        let e = SensorModel::from_toml_str("name='a'\nkind='camera'\nrange_m=-1", p)
            .unwrap_err()
            .to_string();
        assert!(e.contains("range_m"), "{e}");
    }

    #[test]
    fn radar_and_solid_state_grids_span_their_fields_of_view() {
        let radar = "name='r'\nkind='radar'\nrange_m=150\nazimuth_fov_deg=90\nelevation_fov_deg=10\n\
                     angular_resolution_deg=1\npitch_range_deg=[0, 20]\n";
        let m = SensorModel::from_toml_str(radar, Path::new("r.toml")).unwrap();
        assert_eq!(m.kind_name(), "radar");
        assert_eq!((m.channels(), m.azimuth_steps()), (10, 90));
        assert_eq!(m.pitch_range_deg, Some([0.0, 20.0]));
        let d = m.beam_directions();
        assert_eq!(d.len(), 900);
        let az: Vec<f64> = d.iter().map(|v| v[1].atan2(v[0]).to_degrees()).collect();
        assert!((az[0] + 44.5).abs() < 1e-9 && (az[89] - 44.5).abs() < 1e-9);
        assert!(
            (d[0][2].asin().to_degrees() - 4.5).abs() < 1e-9,
            "first row is the top one"
        );
        let ss = "name='s'\nkind='solid_state_lidar'\nrange_m=100\nhorizontal_fov_deg=120\n\
                  vertical_fov_deg=25\nrows=128\ncolumns=1200\n";
        let m = SensorModel::from_toml_str(ss, Path::new("s.toml")).unwrap();
        assert_eq!(m.beams_per_revolution(), 128 * 1200);
        let [lo, hi] = m.vertical_span_deg();
        assert_eq!((lo, hi), (-12.5, 12.5));
        let bad = SensorModel::from_toml_str(
            "name='s'\nkind='solid_state_lidar'\nrange_m=1\n",
            Path::new("s.toml"),
        );
        assert!(bad.unwrap_err().to_string().contains("rows"));
        let bad = SensorModel::from_toml_str(
            &format!("{radar}detection_threshold_per_m2 = -1\n"),
            Path::new("r.toml"),
        );
        assert!(
            bad.unwrap_err()
                .to_string()
                .contains("detection_threshold_per_m2")
        );
    }

    #[test]
    fn narrow_fov_is_centred() {
        let text = "name='a'\nkind='spinning_lidar'\nrange_m=10\nhorizontal_fov_deg=90\n\
                    horizontal_resolution_deg=45\nelevations_deg=[0]";
        let m = SensorModel::from_toml_str(text, Path::new("a.toml")).unwrap();
        let d = m.beam_directions();
        assert_eq!(d.len(), 3);
        assert!((d[0][1] + 45f64.to_radians().sin()).abs() < 1e-12);
        assert!((d[1][0] - 1.0).abs() < 1e-12);
    }
}
