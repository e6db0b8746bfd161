//! Road users from SUMO's floating car data (`sumo --fcd-output fcd.xml`), read as a stream
//! (an FCD file of a few minutes is tens of megabytes).
//!
//! SUMO's conventions, converted here:
//! - a vehicle's `x`, `y` is the **centre of its front bumper**; the box centre lies half its
//!   length behind, along the heading;
//! - `angle` is the navigational heading, **degrees clockwise from north**; `yaw_deg = 90 -
//!   angle` (counter-clockwise from east);
//! - `x`, `y` are the network's metres: the network's `<location netOffset=... projParameter=...>`
//!   takes them back to the projection's metres (`x - netOffset`), and a UTM projection
//!   (`+proj=utm +zone=N [+south]`, what netconvert picks for OpenStreetMap) to longitude and
//!   latitude, which the scenario's `[site] origin` turns into site metres. A network without a
//!   projection (`projParameter="!"`) is taken to be in site metres already, less its offset.
//!   FCD written with `--fcd-output.geo` holds longitude and latitude (`fcd_geo = true`).
//! - `z`, when the file has it, is the box's bottom; else 0, the ground of a site made from
//!   OpenStreetMap.
//! - Dimensions and classes come from the `vType`s of the route files named in `vtypes`
//!   (`length`, `width`, `height`, `vClass`); what a vType leaves out takes the defaults of its
//!   class ([`Class::default_dims`]). A vehicle whose type no file declares is taken by SUMO's
//!   default type names (`DEFAULT_VEHTYPE` a car, `DEFAULT_BIKETYPE` a bicycle,
//!   `DEFAULT_PEDTYPE` a pedestrian), else as a car, and counted in [`FcdRead::undeclared_types`].
//!   `<person>` elements are pedestrians.
//! - Frames: every `<timestep>` is a frame, numbered from 0; or, at a chosen rate, the first
//!   time step at or after each tick of `1 / rate` seconds, numbered by its tick.
//! - Road users' ids (SUMO's are strings) become whole numbers from 1 in order of first
//!   appearance.

use std::collections::{BTreeSet, HashMap};
use std::io::BufRead;
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use serde::Serialize;

use super::{Class, RoadBox, Traffic};
use crate::geo::Origin;
use crate::{Error, Result};

/// An XML start element: its name and its attributes, in order.
type Element = (String, Vec<(String, String)>);

/// How an FCD file's `x`, `y` reach site metres.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Coordinates {
    /// The network's metres; the network file's `<location>` says how to leave them.
    Net(PathBuf),
    /// Longitude and latitude (`--fcd-output.geo`).
    Geo,
}

/// An FCD source as `[traffic]` names it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FcdSource {
    /// The FCD file.
    pub path: PathBuf,
    /// How its positions reach site metres.
    pub coordinates: Coordinates,
    /// Route or additional files whose `vType`s give dimensions and classes.
    pub vtypes: Vec<PathBuf>,
}

/// What [`read_fcd`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct FcdRead {
    /// The boxes by frame.
    pub traffic: Traffic,
    /// Each kept frame's SUMO time in seconds.
    pub times: Vec<f64>,
    /// SUMO's id of each road user, by roadsight id - 1.
    pub ids: Vec<String>,
    /// Vehicle types the FCD names but no `vtypes` file declares.
    pub undeclared_types: BTreeSet<String>,
}

/// A network's `<location>`: its offset and projection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NetLocation {
    /// `netOffset`: network metres = projected metres + offset.
    pub offset: [f64; 2],
    /// The UTM zone and whether it is southern, when the network is projected; `None` for
    /// `projParameter="!"`.
    pub utm: Option<(u32, bool)>,
}

/// A vehicle type: its class and dimensions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VType {
    /// The class its `vClass` maps to.
    pub class: Class,
    /// Length, width, height in metres.
    pub dims: [f64; 3],
}

/// The roadsight class of a SUMO `vClass`.
pub fn class_of_vclass(v: &str) -> Option<Class> {
    Some(match v {
        "passenger" | "private" | "taxi" | "emergency" | "authority" | "army" | "vip"
        | "delivery" | "evehicle" | "custom1" | "custom2" | "hov" => Class::Car,
        "truck" | "trailer" => Class::Truck,
        "bus" | "coach" | "tram" | "rail_urban" => Class::Bus,
        "bicycle" | "scooter" => Class::Bicycle,
        "motorcycle" | "moped" => Class::Motorcycle,
        "pedestrian" | "wheelchair" => Class::Pedestrian,
        _ => return None,
    })
}

/// The line of byte `offset` in `path`, for a message (counted only when something is wrong).
fn line_at(path: &Path, offset: u64) -> Option<usize> {
    let f = std::fs::File::open(path).ok()?;
    let mut r = std::io::BufReader::new(f);
    let mut line = 1;
    let mut read = 0u64;
    let mut buf = Vec::new();
    while read < offset {
        buf.clear();
        let n = r.read_until(b'\n', &mut buf).ok()?;
        if n == 0 {
            break;
        }
        read += n as u64;
        if read <= offset && buf.last() == Some(&b'\n') {
            line += 1;
        }
    }
    Some(line)
}

/// A streaming XML reader over a file that turns its own errors into [`Error::Parse`] with the
/// line.
struct Xml {
    path: PathBuf,
    reader: quick_xml::Reader<std::io::BufReader<std::fs::File>>,
    buf: Vec<u8>,
}

impl Xml {
    fn open(path: &Path) -> Result<Xml> {
        let f = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
        let mut reader =
            quick_xml::Reader::from_reader(std::io::BufReader::with_capacity(1 << 16, f));
        reader.config_mut().trim_text(true);
        Ok(Xml {
            path: path.to_path_buf(),
            reader,
            buf: Vec::new(),
        })
    }

    fn error(&self, message: String) -> Error {
        let at = self.reader.buffer_position();
        Error::parse(&self.path, line_at(&self.path, at), message)
    }

    /// The next start or empty element's name and attributes, or `None` at the end; end tags
    /// are reported as `Some(("/name", []))`.
    fn next(&mut self) -> Result<Option<Element>> {
        loop {
            self.buf.clear();
            let ev = match self.reader.read_event_into(&mut self.buf) {
                Ok(ev) => ev,
                Err(e) => {
                    let msg = format!("not well-formed XML: {e}");
                    return Err(self.error(msg));
                }
            };
            match ev {
                Event::Start(e) | Event::Empty(e) => {
                    let out = attributes(&e).map_err(|m| {
                        Error::parse(
                            &self.path,
                            line_at(&self.path, self.reader.buffer_position()),
                            m,
                        )
                    })?;
                    return Ok(Some(out));
                }
                Event::End(e) => {
                    let name = e.name().0.to_string();
                    return Ok(Some((format!("/{name}"), Vec::new())));
                }
                Event::Eof => return Ok(None),
                _ => {}
            }
        }
    }
}

fn attributes(e: &BytesStart<'_>) -> std::result::Result<(String, Vec<(String, String)>), String> {
    let name = e.name().0.to_string();
    let mut out = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|err| format!("a malformed attribute in <{name}>: {err}"))?;
        let key = a.key.0.to_string();
        let value = a
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|err| format!("a malformed value of `{key}` in <{name}>: {err}"))?
            .into_owned();
        out.push((key, value));
    }
    Ok((name, out))
}

fn attr<'a>(attrs: &'a [(String, String)], key: &str) -> Option<&'a str> {
    attrs
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
}

/// Reads a SUMO network's `<location>` element.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Parse`] when it has no `<location>`, a
/// malformed `netOffset`, or a projection other than UTM or none.
pub fn read_net_location(path: &Path) -> Result<NetLocation> {
    let mut x = Xml::open(path)?;
    while let Some((name, attrs)) = x.next()? {
        if name != "location" {
            continue;
        }
        let offset = attr(&attrs, "netOffset").unwrap_or("0,0");
        let parts: Vec<f64> = offset
            .split(',')
            .map(|s| s.trim().parse::<f64>())
            .collect::<std::result::Result<_, _>>()
            .map_err(|_| {
                x.error(format!(
                    "`netOffset` must be `X,Y` in metres, got `{offset}`"
                ))
            })?;
        let [ox, oy] = parts[..] else {
            return Err(x.error(format!(
                "`netOffset` must be `X,Y` in metres, got `{offset}`"
            )));
        };
        let proj = attr(&attrs, "projParameter").unwrap_or("!").trim();
        let utm = if proj == "!" {
            None
        } else {
            let words: Vec<&str> = proj.split_whitespace().collect();
            if !words.contains(&"+proj=utm") {
                return Err(x.error(format!(
                    "the network's projection `{proj}` is not read here: roadsight reads UTM (`+proj=utm +zone=N`, netconvert's choice for OpenStreetMap) or none (`!`); run SUMO with --fcd-output.geo and set `fcd_geo = true` instead"
                )));
            }
            let zone = words
                .iter()
                .find_map(|w| w.strip_prefix("+zone="))
                .and_then(|z| z.parse::<u32>().ok())
                .filter(|z| (1..=60).contains(z))
                .ok_or_else(|| {
                    x.error(format!(
                        "the UTM projection `{proj}` names no zone from 1 to 60"
                    ))
                })?;
            Some((zone, words.contains(&"+south")))
        };
        return Ok(NetLocation {
            offset: [ox, oy],
            utm,
        });
    }
    Err(Error::parse(
        path,
        None,
        "holds no <location> element: is it a SUMO network (.net.xml)?".to_string(),
    ))
}

/// Longitude and latitude (degrees, WGS84) of UTM `easting`, `northing` in `zone` (USGS's
/// series, Snyder 1987, millimetres within a zone).
pub fn utm_to_wgs84(easting: f64, northing: f64, zone: u32, south: bool) -> [f64; 2] {
    let k0 = 0.9996;
    let a = 6_378_137.0;
    let f = 1.0 / 298.257_223_563;
    let e2: f64 = f * (2.0 - f);
    let ep2 = e2 / (1.0 - e2);
    let x = easting - 500_000.0;
    let y = if south {
        northing - 10_000_000.0
    } else {
        northing
    };
    let m = y / k0;
    let mu = m / (a * (1.0 - e2 / 4.0 - 3.0 * e2 * e2 / 64.0 - 5.0 * e2 * e2 * e2 / 256.0));
    let s = (1.0 - e2).sqrt();
    let e1 = (1.0 - s) / (1.0 + s);
    let phi1 = mu
        + (3.0 * e1 / 2.0 - 27.0 * e1.powi(3) / 32.0) * (2.0 * mu).sin()
        + (21.0 * e1 * e1 / 16.0 - 55.0 * e1.powi(4) / 32.0) * (4.0 * mu).sin()
        + (151.0 * e1.powi(3) / 96.0) * (6.0 * mu).sin()
        + (1097.0 * e1.powi(4) / 512.0) * (8.0 * mu).sin();
    let (sp, cp) = phi1.sin_cos();
    let tp = sp / cp;
    let c1 = ep2 * cp * cp;
    let t1 = tp * tp;
    let w = 1.0 - e2 * sp * sp;
    let n1 = a / w.sqrt();
    let r1 = a * (1.0 - e2) / w.powf(1.5);
    let d = x / (n1 * k0);
    let lat = phi1
        - (n1 * tp / r1)
            * (d * d / 2.0
                - (5.0 + 3.0 * t1 + 10.0 * c1 - 4.0 * c1 * c1 - 9.0 * ep2) * d.powi(4) / 24.0
                + (61.0 + 90.0 * t1 + 298.0 * c1 + 45.0 * t1 * t1 - 252.0 * ep2 - 3.0 * c1 * c1)
                    * d.powi(6)
                    / 720.0);
    let lon0 = (f64::from(zone) - 1.0) * 6.0 - 180.0 + 3.0;
    let lon = lon0.to_radians()
        + (d - (1.0 + 2.0 * t1 + c1) * d.powi(3) / 6.0
            + (5.0 - 2.0 * c1 + 28.0 * t1 - 3.0 * c1 * c1 + 8.0 * ep2 + 24.0 * t1 * t1)
                * d.powi(5)
                / 120.0)
            / cp;
    [lon.to_degrees(), lat.to_degrees()]
}

/// Reads the `vType`s of SUMO route or additional files.
///
/// # Errors
/// [`Error::Io`] when a file cannot be read; [`Error::Parse`] naming the line for a malformed
/// file or a non-positive dimension.
pub fn read_vtypes(paths: &[PathBuf]) -> Result<HashMap<String, VType>> {
    let mut out = HashMap::new();
    for p in paths {
        let mut x = Xml::open(p)?;
        while let Some((name, attrs)) = x.next()? {
            if name != "vType" {
                continue;
            }
            let Some(id) = attr(&attrs, "id") else {
                return Err(x.error("a <vType> without an `id`".into()));
            };
            let vclass = attr(&attrs, "vClass").unwrap_or("passenger");
            let class = class_of_vclass(vclass).unwrap_or(Class::Car);
            let mut dims = class.default_dims();
            for (k, key) in ["length", "width", "height"].iter().enumerate() {
                if let Some(v) = attr(&attrs, key) {
                    match v.parse::<f64>() {
                        Ok(v) if v.is_finite() && v > 0.0 => dims[k] = v,
                        _ => {
                            return Err(x.error(format!(
                                "vType `{id}`: `{key}` must be a positive number of metres, got `{v}`"
                            )));
                        }
                    }
                }
            }
            out.insert(id.to_string(), VType { class, dims });
        }
    }
    Ok(out)
}

/// Reads an FCD file as boxes in site metres, every time step a frame. `origin` is the
/// scenario's `[site] origin`, which UTM networks and geo FCD need.
///
/// # Errors
/// As [`read_fcd_at`].
pub fn read_fcd(source: &FcdSource, origin: Option<&Origin>) -> Result<FcdRead> {
    read_fcd_at(source, origin, None)
}

/// As [`read_fcd`], keeping one time step per tick of `1 / rate_hz` seconds when a rate is
/// given.
///
/// # Errors
/// [`Error::Io`] when a file cannot be read; [`Error::Parse`] naming the line and the
/// attribute for a malformed FCD (a missing or non-numeric `x`, `y`, `angle` or `time`);
/// [`Error::InvalidField`] for `[site] origin` missing where the coordinates need it.
pub fn read_fcd_at(
    source: &FcdSource,
    origin: Option<&Origin>,
    rate_hz: Option<f64>,
) -> Result<FcdRead> {
    let location = match &source.coordinates {
        Coordinates::Net(net) => Some(read_net_location(net)?),
        Coordinates::Geo => None,
    };
    let needs_origin = location.is_none_or(|l| l.utm.is_some());
    let origin = match (needs_origin, origin) {
        (true, None) => {
            return Err(Error::field(
                "site.origin",
                "the traffic is geo-referenced (a UTM network or --fcd-output.geo): the scenario needs `[site] origin = { lat = ..., lon = ... }` to place it",
            ));
        }
        (_, o) => o.copied(),
    };
    let to_site = |x: f64, y: f64| -> [f64; 2] {
        match (location, origin) {
            (Some(l), o) => {
                let (px, py) = (x - l.offset[0], y - l.offset[1]);
                match (l.utm, o) {
                    (Some((zone, south)), Some(o)) => {
                        let [lon, lat] = utm_to_wgs84(px, py, zone, south);
                        o.to_site(lon, lat)
                    }
                    _ => [px, py],
                }
            }
            (None, Some(o)) => o.to_site(x, y),
            (None, None) => [x, y],
        }
    };
    let vtypes = read_vtypes(&source.vtypes)?;
    let mut ids: HashMap<String, u32> = HashMap::new();
    let mut names = Vec::new();
    let mut undeclared = BTreeSet::new();
    let mut rows = Vec::new();
    let mut times = Vec::new();
    let mut kept = Vec::new();
    let mut x = Xml::open(&source.path)?;
    let mut saw_fcd = false;
    // The frame the current time step belongs to, when it is kept.
    let mut current: Option<u64> = None;
    let mut steps = 0u64;
    let mut last_tick: Option<u64> = None;
    while let Some((name, attrs)) = x.next()? {
        match name.as_str() {
            "fcd-export" => saw_fcd = true,
            "timestep" => {
                let t = attr(&attrs, "time").unwrap_or("");
                let Ok(t) = t.parse::<f64>() else {
                    return Err(x.error(format!("<timestep> needs a numeric `time`, got `{t}`")));
                };
                current = match rate_hz {
                    None => Some(steps),
                    Some(r) => {
                        let tick = (t * r + 1e-6).floor().max(0.0) as u64;
                        if last_tick.is_some_and(|l| tick <= l) {
                            None
                        } else {
                            last_tick = Some(tick);
                            Some(tick)
                        }
                    }
                };
                if let Some(f) = current {
                    times.push(t);
                    kept.push(f);
                }
                steps += 1;
            }
            "/timestep" => current = None,
            "vehicle" | "person" => {
                let Some(frame) = current else { continue };
                let num = |key: &str, x: &Xml| -> Result<f64> {
                    let v = attr(&attrs, key).unwrap_or("");
                    match v.parse::<f64>() {
                        Ok(v) if v.is_finite() => Ok(v),
                        _ => Err(x.error(format!("<{name}> needs a numeric `{key}`, got `{v}`"))),
                    }
                };
                let px = num("x", &x)?;
                let py = num("y", &x)?;
                let angle = num("angle", &x)?;
                let z = match attr(&attrs, "z") {
                    Some(_) => num("z", &x)?,
                    None => 0.0,
                };
                let Some(sumo_id) = attr(&attrs, "id") else {
                    return Err(x.error(format!("<{name}> without an `id`")));
                };
                let key = format!("{name}:{sumo_id}");
                let next = names.len() as u32 + 1;
                let id = *ids.entry(key).or_insert_with(|| {
                    names.push(sumo_id.to_string());
                    next
                });
                let ty = attr(&attrs, "type").unwrap_or(if name == "person" {
                    "DEFAULT_PEDTYPE"
                } else {
                    "DEFAULT_VEHTYPE"
                });
                let vt = match vtypes.get(ty) {
                    Some(v) => *v,
                    None => {
                        let class = if name == "person" {
                            Class::Pedestrian
                        } else {
                            match ty {
                                "DEFAULT_BIKETYPE" => Class::Bicycle,
                                "DEFAULT_PEDTYPE" => Class::Pedestrian,
                                "DEFAULT_VEHTYPE" => Class::Car,
                                _ => {
                                    undeclared.insert(ty.to_string());
                                    Class::Car
                                }
                            }
                        };
                        VType {
                            class,
                            dims: class.default_dims(),
                        }
                    }
                };
                let [l, w, h] = vt.dims;
                let yaw_deg = 90.0 - angle;
                let (s, c) = yaw_deg.to_radians().sin_cos();
                let [fx, fy] = to_site(px, py);
                rows.push((
                    frame,
                    RoadBox {
                        id,
                        class: vt.class,
                        x: fx - 0.5 * l * c,
                        y: fy - 0.5 * l * s,
                        z,
                        length_m: l,
                        width_m: w,
                        height_m: h,
                        yaw_deg: yaw_deg.rem_euclid(360.0),
                    },
                ));
            }
            _ => {}
        }
    }
    if !saw_fcd {
        return Err(Error::parse(
            &source.path,
            None,
            "holds no <fcd-export>: is it SUMO's --fcd-output?".to_string(),
        ));
    }
    let mut traffic = Traffic::from_rows(rows);
    // Kept time steps without a road user are frames too: they hold no pair, but count in p(v).
    let have: BTreeSet<u64> = traffic.frames.iter().map(|f| f.frame).collect();
    for f in kept {
        if !have.contains(&f) {
            traffic.frames.push(super::Frame {
                frame: f,
                boxes: Vec::new(),
            });
        }
    }
    traffic.frames.sort_by_key(|f| f.frame);
    Ok(FcdRead {
        traffic,
        times,
        ids: names,
        undeclared_types: undeclared,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utm_goes_back_to_the_degrees_pyproj_gives() {
        // pyproj 3 (PROJ), `Proj('+proj=utm +zone=Z [+south] +ellps=WGS84')(lon, lat)`.
        let cases = [
            (24.93985, 60.17045, 385693.6638, 6672177.1032, 35, false),
            (27.0, 60.0, 500000.0, 6651411.1904, 35, false),
            (21.5, -33.9, 546228.1763, 6248819.2302, 34, true),
            (11.2, 48.1, 663788.4020, 5329755.9495, 32, false),
        ];
        for (lon, lat, e, n, zone, south) in cases {
            let [lo, la] = utm_to_wgs84(e, n, zone, south);
            // 1e-7 degrees is about a centimetre.
            assert!(
                (lo - lon).abs() < 1e-7 && (la - lat).abs() < 1e-7,
                "{lo} {la} for {lon} {lat}"
            );
        }
    }
}
