//! CityJSON 1.0, 1.1 and 2.0 city models: building solids (LOD1, LOD2), TIN terrain, roads and
//! the other city objects, as triangle meshes in the model's CRS.
//!
//! - **Vertices** are the file's integers times `transform.scale` plus `transform.translate`
//!   (1.1 and 2.0 require the transform; 1.0 files without one hold coordinates).
//! - **Level of detail**: each city object keeps one geometry, the one with the highest `lod`
//!   not above the limit (`--lod`; none: the highest the object has). Geometry templates
//!   (`GeometryInstance`) are skipped and counted.
//! - **Surfaces** (their outer ring and holes) are triangulated with `earcut` on their own
//!   plane. `Solid`, `MultiSolid` and `CompositeSolid` geometries are closed shells: their
//!   interior is filled where the occupancy space is built from the mesh.
//! - **Classes** (ASPRS LAS): buildings and their parts, installations, tunnels and other
//!   constructions 6; bridges 17; `TINRelief` and `LandUse` 2 (ground); `Road`, `Railway`,
//!   `TransportSquare` 11 (road surface); `WaterBody` 9; `PlantCover` and
//!   `SolitaryVegetationObject` 5; `CityFurniture` and the rest 64.

use std::collections::HashMap;
use std::path::Path;

use serde_json::Value;

use super::mesh::Mesh;
use crate::{Error, Result};

/// One city object's chosen geometry.
#[derive(Debug, Clone, PartialEq)]
pub struct CityObject {
    /// Its key in `CityObjects`.
    pub id: String,
    /// Its CityJSON type (`Building`, `TINRelief`, ...).
    pub kind: String,
    /// The level of detail kept, as written (`"1"`, `"2.2"`).
    pub lod: String,
    /// Whether the geometry is made of closed shells.
    pub solid: bool,
    /// Its surfaces as triangles, in the model's CRS.
    pub mesh: Mesh,
    /// The outer ring of each surface.
    pub rings: Vec<Vec<[f64; 3]>>,
}

/// A city model read from CityJSON.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CityModel {
    /// The `version` member.
    pub version: String,
    /// `metadata.referenceSystem`, when given (e.g. `https://www.opengis.net/def/crs/EPSG/0/7415`).
    pub crs: Option<String>,
    /// The objects with a geometry at the chosen LOD.
    pub objects: Vec<CityObject>,
    /// Objects without a geometry at or below the LOD limit, or with templates only.
    pub skipped: usize,
}

impl CityObject {
    /// The LAS class of the object (see the module documentation).
    pub fn class(&self) -> u8 {
        class_of(&self.kind)
    }
}

/// The LAS class of a CityJSON object type.
pub fn class_of(kind: &str) -> u8 {
    match kind {
        "Bridge"
        | "BridgePart"
        | "BridgeInstallation"
        | "BridgeConstructiveElement"
        | "BridgeRoom"
        | "BridgeFurniture" => 17,
        "TINRelief" | "LandUse" => 2,
        "Road" | "Railway" | "TransportSquare" | "Waterway" => 11,
        "WaterBody" => 9,
        "PlantCover" | "SolitaryVegetationObject" => 5,
        k if k.starts_with("Building") || k.starts_with("Tunnel") || k == "OtherConstruction" => 6,
        _ => 64,
    }
}

fn lod_value(v: &Value) -> Option<f64> {
    match v {
        Value::Number(n) => n.as_f64(),
        Value::String(s) => s.trim().parse().ok(),
        _ => None,
    }
}

fn lod_text(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// The surfaces of a geometry's `boundaries`: each a list of rings of vertex indices.
fn surfaces(kind: &str, b: &Value) -> Option<Vec<Vec<Vec<usize>>>> {
    let depth = match kind {
        "MultiSurface" | "CompositeSurface" => 0,
        "Solid" => 1,
        "MultiSolid" | "CompositeSolid" => 2,
        _ => return None,
    };
    let mut level: Vec<&Value> = vec![b];
    for _ in 0..depth {
        level = level
            .iter()
            .flat_map(|v| v.as_array().into_iter().flatten())
            .collect();
    }
    let mut out = Vec::new();
    for surface in level
        .iter()
        .flat_map(|v| v.as_array().into_iter().flatten())
    {
        let rings = surface.as_array()?;
        let mut s = Vec::with_capacity(rings.len());
        for ring in rings {
            let r: Option<Vec<usize>> = ring
                .as_array()?
                .iter()
                .map(|i| i.as_u64().map(|i| i as usize))
                .collect();
            s.push(r?);
        }
        out.push(s);
    }
    Some(out)
}

/// Reads a CityJSON file. `max_lod` limits the level of detail kept (e.g. 1.2 or 2.2).
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Parse`] for a file that is not JSON or
/// not CityJSON, a bad `transform`, a boundary that indexes a missing vertex, or a model with
/// no surface at the LOD asked for.
pub fn read_cityjson(path: &Path, max_lod: Option<f64>) -> Result<CityModel> {
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let json: Value = serde_json::from_slice(&bytes)
        .map_err(|e| Error::parse(path, Some(e.line()), format!("not valid JSON: {e}")))?;
    let bad = |m: String| Error::parse(path, None, m);
    if json.get("type").and_then(Value::as_str) != Some("CityJSON") {
        return Err(bad(
            "not a CityJSON file: its `type` is not \"CityJSON\" (CityJSONSeq files: join them with `cjio`, or read the first line's header and features as one model)".into(),
        ));
    }
    let version = json
        .get("version")
        .and_then(Value::as_str)
        .unwrap_or_default()
        .to_string();
    if !["1.0", "1.1", "2.0"].iter().any(|v| version.starts_with(v)) {
        return Err(bad(format!(
            "CityJSON version `{version}` is not supported; roadsight reads 1.0, 1.1 and 2.0 (upgrade with `cjio FILE upgrade save OUT`)"
        )));
    }
    let (scale, translate) = match json.get("transform") {
        Some(t) => {
            let three = |key: &str| -> Result<[f64; 3]> {
                let a = t
                    .get(key)
                    .and_then(Value::as_array)
                    .filter(|a| a.len() == 3);
                let v: Option<Vec<f64>> = a.and_then(|a| a.iter().map(Value::as_f64).collect());
                match v.as_deref() {
                    Some([x, y, z]) if [x, y, z].iter().all(|c| c.is_finite()) => Ok([*x, *y, *z]),
                    _ => Err(bad(format!("`transform.{key}` must be three numbers"))),
                }
            };
            (three("scale")?, three("translate")?)
        }
        None if version.starts_with("1.0") => ([1.0; 3], [0.0; 3]),
        None => {
            return Err(bad(format!(
                "CityJSON {version} requires a `transform` (scale and translate); the file has none"
            )));
        }
    };
    let raw = json
        .get("vertices")
        .and_then(Value::as_array)
        .ok_or_else(|| bad("the file has no `vertices` array".into()))?;
    let mut vertices = Vec::with_capacity(raw.len());
    for (k, v) in raw.iter().enumerate() {
        let c: Option<Vec<f64>> = v
            .as_array()
            .filter(|a| a.len() == 3)
            .and_then(|a| a.iter().map(Value::as_f64).collect());
        let Some([x, y, z]) = c.as_deref().map(|c| [c[0], c[1], c[2]]) else {
            return Err(bad(format!("vertex {k} is not three numbers")));
        };
        let p = [
            x * scale[0] + translate[0],
            y * scale[1] + translate[1],
            z * scale[2] + translate[2],
        ];
        if p.iter().any(|c| !c.is_finite()) {
            return Err(bad(format!(
                "vertex {k} is {p:?} after the transform (scale {scale:?}, translate {translate:?}): not a finite coordinate; check the transform"
            )));
        }
        vertices.push(p);
    }
    let crs = json
        .pointer("/metadata/referenceSystem")
        .and_then(Value::as_str)
        .map(str::to_string);
    let objects = json
        .get("CityObjects")
        .and_then(Value::as_object)
        .ok_or_else(|| bad("the file has no `CityObjects` member".into()))?;
    let mut model = CityModel {
        version,
        crs,
        objects: Vec::new(),
        skipped: 0,
    };
    let mut cut = earcut::Earcut::new();
    let (mut flat, mut local, mut tris) = (Vec::new(), Vec::new(), Vec::<usize>::new());
    let mut ids: Vec<&String> = objects.keys().collect();
    ids.sort();
    for id in ids {
        let obj = &objects[id];
        let kind = obj
            .get("type")
            .and_then(Value::as_str)
            .unwrap_or("GenericCityObject");
        let best = obj
            .get("geometry")
            .and_then(Value::as_array)
            .into_iter()
            .flatten()
            .filter_map(|g| {
                let lod = lod_value(g.get("lod")?)?;
                let t = g.get("type")?.as_str()?;
                (surfaces(t, &Value::Null).is_some() && max_lod.is_none_or(|m| lod <= m + 1e-9))
                    .then_some((lod, g))
            })
            .max_by(|a, b| a.0.total_cmp(&b.0));
        let Some((_, g)) = best else {
            model.skipped += 1;
            continue;
        };
        let t = g.get("type").and_then(Value::as_str).unwrap_or_default();
        let boundaries = g.get("boundaries").unwrap_or(&Value::Null);
        let surfs = surfaces(t, boundaries).ok_or_else(|| {
            bad(format!(
                "object `{id}`: its {t} boundaries are not nested arrays of vertex indices"
            ))
        })?;
        let mut mesh = Mesh::default();
        let mut rings = Vec::with_capacity(surfs.len());
        let mut index: HashMap<usize, usize> = HashMap::new();
        for s in &surfs {
            local.clear();
            let mut holes = Vec::new();
            for (r, ring) in s.iter().enumerate() {
                if r > 0 {
                    holes.push(local.len());
                }
                for &i in ring {
                    if i >= vertices.len() {
                        return Err(bad(format!(
                            "object `{id}` indexes vertex {i}, but the file has {}",
                            vertices.len()
                        )));
                    }
                    local.push(i);
                }
            }
            let Some(outer) = s.first().map(Vec::len).filter(|&n| n >= 3) else {
                continue;
            };
            let pts: Vec<[f64; 3]> = local.iter().map(|&i| vertices[i]).collect();
            rings.push(pts[..outer].to_vec());
            if !earcut::utils3d::project3d_to_2d(&pts, outer, &mut flat) {
                continue;
            }
            cut.earcut(flat.iter().copied(), &holes, &mut tris);
            for t in tris.chunks_exact(3) {
                let tri = [t[0], t[1], t[2]].map(|k| {
                    let g = local[k];
                    let n = mesh.vertices.len();
                    *index.entry(g).or_insert_with(|| {
                        mesh.vertices.push(vertices[g]);
                        n
                    })
                });
                mesh.triangles.push(tri);
            }
        }
        if mesh.triangles.is_empty() {
            model.skipped += 1;
            continue;
        }
        model.objects.push(CityObject {
            id: id.clone(),
            kind: kind.to_string(),
            lod: lod_text(&g["lod"]),
            solid: t.ends_with("Solid"),
            mesh,
            rings,
        });
    }
    if model.objects.is_empty() {
        return Err(bad(match max_lod {
            Some(l) => format!(
                "no city object has a surface geometry at LOD {l} or below; try a higher --lod"
            ),
            None => {
                "no city object has a surface geometry (MultiSurface, CompositeSurface or a solid)"
                    .into()
            }
        }));
    }
    Ok(model)
}
