//! Geo-referencing of the site frame: a local east-north-up (ENU) tangent plane.
//!
//! A scenario may state where its site frame sits on the Earth:
//!
//! ```toml
//! [site]
//! origin = { lat = 60.1699, lon = 24.9384, height_m = 0.0 }   # WGS84 degrees, ellipsoidal metres
//! ```
//!
//! The site frame is then the ENU plane tangent to the WGS84 ellipsoid at that origin: x east,
//! y north, z up, in metres. A WGS84 point (RFC 7946 GeoJSON is longitude, latitude) is converted
//! through Earth-centred coordinates exactly (no map projection), so distances in the site frame
//! are true to well under a centimetre across a few kilometres; heights are taken on the
//! ellipsoid at `height_m`.

use crate::{Error, Result};

const A: f64 = 6_378_137.0;
const F: f64 = 1.0 / 298.257_223_563;

/// A site frame tied to the Earth.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Origin {
    /// Latitude in degrees (WGS84).
    pub lat: f64,
    /// Longitude in degrees (WGS84).
    pub lon: f64,
    /// Ellipsoidal height in metres.
    #[serde(default)]
    pub height_m: f64,
}

fn ecef(lat: f64, lon: f64, h: f64) -> [f64; 3] {
    let e2 = F * (2.0 - F);
    let (sl, cl) = lat.to_radians().sin_cos();
    let (so, co) = lon.to_radians().sin_cos();
    let n = A / (1.0 - e2 * sl * sl).sqrt();
    [
        (n + h) * cl * co,
        (n + h) * cl * so,
        (n * (1.0 - e2) + h) * sl,
    ]
}

impl Origin {
    /// Checks the origin.
    ///
    /// # Errors
    /// [`Error::InvalidField`] (`site.origin`) for a latitude outside -90..90, a longitude
    /// outside -180..180 or a non-finite height.
    pub fn validate(&self) -> Result<()> {
        let ok = self.lat.is_finite()
            && self.lat.abs() <= 90.0
            && self.lon.is_finite()
            && self.lon.abs() <= 180.0
            && self.height_m.is_finite();
        if !ok {
            return Err(Error::field(
                "site.origin",
                "needs lat in -90..90 and lon in -180..180 degrees (WGS84) and a finite height_m",
            ));
        }
        Ok(())
    }

    /// Site (x east, y north) of a WGS84 point at the origin's height.
    pub fn to_site(&self, lon: f64, lat: f64) -> [f64; 2] {
        let o = ecef(self.lat, self.lon, self.height_m);
        let p = ecef(lat, lon, self.height_m);
        let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
        let (sl, cl) = self.lat.to_radians().sin_cos();
        let (so, co) = self.lon.to_radians().sin_cos();
        [
            -so * d[0] + co * d[1],
            -sl * co * d[0] - sl * so * d[1] + cl * d[2],
        ]
    }

    /// The WGS84 (longitude, latitude) of a site point (x east, y north, on the tangent plane).
    pub fn to_wgs84(&self, x: f64, y: f64) -> [f64; 2] {
        let o = ecef(self.lat, self.lon, self.height_m);
        let (sl, cl) = self.lat.to_radians().sin_cos();
        let (so, co) = self.lon.to_radians().sin_cos();
        // ENU (x, y, 0) to ECEF.
        let p = [
            o[0] - so * x - sl * co * y,
            o[1] + co * x - sl * so * y,
            o[2] + cl * y,
        ];
        // ECEF to geodetic (Bowring's iteration); the point lies slightly above the ellipsoid,
        // so project it back along the local vertical: only lon and lat are wanted.
        let e2 = F * (2.0 - F);
        let lon = p[1].atan2(p[0]);
        let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
        let mut lat = p[2].atan2(r * (1.0 - e2));
        for _ in 0..8 {
            let s = lat.sin();
            let n = A / (1.0 - e2 * s * s).sqrt();
            lat = (p[2] + e2 * n * s).atan2(r);
        }
        [lon.to_degrees(), lat.to_degrees()]
    }
}

/// `--bbox` as four finite numbers, the minima first and below the maxima (GDAL's and PDAL's
/// `MINX,MINY,MAXX,MAXY` order); `form` says what they are in the messages.
///
/// # Errors
/// [`Error::Input`] naming `--bbox`, `form` and what was given.
pub fn parse_corners(s: &str, form: &str) -> Result<[f64; 4]> {
    let v: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<std::result::Result<_, _>>()
        .map_err(|_| Error::Input(format!("--bbox takes {form}, got `{s}`")))?;
    match v[..] {
        [a, b, c, d] if a < c && b < d && v.iter().all(|x| x.is_finite()) => Ok([a, b, c, d]),
        _ => Err(Error::Input(format!(
            "--bbox takes {form}, the minima first and below the maxima, got `{s}`"
        ))),
    }
}

/// A box of WGS84 longitudes and latitudes in degrees, the minima below the maxima.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LonLatBox {
    /// West edge, degrees east.
    pub min_lon: f64,
    /// South edge, degrees north.
    pub min_lat: f64,
    /// East edge, degrees east.
    pub max_lon: f64,
    /// North edge, degrees north.
    pub max_lat: f64,
}

impl LonLatBox {
    /// Parses `MINLON,MINLAT,MAXLON,MAXLAT` in degrees.
    ///
    /// # Errors
    /// [`Error::Input`] naming `--bbox` for anything else, or for a box off the Earth
    /// (longitudes beyond 180, latitudes beyond 90).
    pub fn parse(s: &str) -> Result<LonLatBox> {
        let [a, b, c, d] = parse_corners(s, "MINLON,MINLAT,MAXLON,MAXLAT in degrees")?;
        let on_earth = [a, c].iter().all(|x| (-180.0..=180.0).contains(x))
            && [b, d].iter().all(|y| (-90.0..=90.0).contains(y));
        if !on_earth {
            return Err(Error::Input(format!(
                "--bbox takes MINLON,MINLAT,MAXLON,MAXLAT in degrees (longitudes within 180, latitudes within 90), got `{s}`"
            )));
        }
        Ok(LonLatBox {
            min_lon: a,
            min_lat: b,
            max_lon: c,
            max_lat: d,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_within_a_centimetre_over_two_kilometres() {
        let o = Origin {
            lat: 60.1699,
            lon: 24.9384,
            height_m: 20.0,
        };
        for (x, y) in [
            (0.0, 0.0),
            (2000.0, 0.0),
            (0.0, -2000.0),
            (1414.0, 1414.0),
            (-1999.0, 37.5),
        ] {
            let [lon, lat] = o.to_wgs84(x, y);
            let back = o.to_site(lon, lat);
            assert!(
                (back[0] - x).abs() < 0.01 && (back[1] - y).abs() < 0.01,
                "{x},{y} -> {back:?}"
            );
        }
        // One degree of latitude is about 111.4 km at 60 N.
        let p = o.to_site(24.9384, 60.1799);
        assert!((p[1] - 1114.0).abs() < 5.0 && p[0].abs() < 0.01, "{p:?}");
        assert!(Origin { lat: 95.0, ..o }.validate().is_err());
    }
}
