//! OpenStreetMap data, read from PBF (through `osmpbf`) or XML (through `roxmltree`): the nodes
//! with their WGS84 positions and tags, the ways with their node lists and tags, and the
//! multipolygon relations with the ways of their outer rings (buildings drawn as relations), and
//! the lanelets of Lanelet2 HD maps (OSM XML with Lanelet2 tags).

use std::collections::HashMap;
use std::path::Path;

use crate::{Error, Result};

/// Tags of one element.
pub type Tags = HashMap<String, String>;

/// A way: its nodes in order and its tags.
#[derive(Debug, Clone, PartialEq)]
pub struct Way {
    /// The way's id.
    pub id: i64,
    /// Its node ids, in order (a closed way repeats its first node last).
    pub refs: Vec<i64>,
    /// Its tags.
    pub tags: Tags,
}

/// A multipolygon relation: the ways of its `outer` members, and its tags.
#[derive(Debug, Clone, PartialEq)]
pub struct Multipolygon {
    /// The relation's id.
    pub id: i64,
    /// The way ids of its outer members.
    pub outer: Vec<i64>,
    /// Its tags.
    pub tags: Tags,
}

/// A Lanelet2 lanelet (a relation tagged `type=lanelet`): the ways of its `left` and `right`
/// bounds, which run the same way.
#[derive(Debug, Clone, PartialEq)]
pub struct Lanelet {
    /// The relation's id.
    pub id: i64,
    /// The left bound's way id.
    pub left: i64,
    /// The right bound's way id.
    pub right: i64,
    /// Its tags.
    pub tags: Tags,
}

/// What an OSM file holds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Osm {
    /// Every node's `[lon, lat]` in degrees.
    pub nodes: HashMap<i64, [f64; 2]>,
    /// The tags of the nodes that have any.
    pub node_tags: HashMap<i64, Tags>,
    /// The ways, in file order.
    pub ways: Vec<Way>,
    /// The multipolygon relations, in file order.
    pub multipolygons: Vec<Multipolygon>,
    /// The Lanelet2 lanelets (HD maps in OSM XML), in file order.
    pub lanelets: Vec<Lanelet>,
}

impl Osm {
    /// The `[lon, lat]` of a way's nodes, skipping nodes the file lacks.
    pub fn way_coords(&self, w: &Way) -> Vec<[f64; 2]> {
        w.refs
            .iter()
            .filter_map(|r| self.nodes.get(r).copied())
            .collect()
    }

    /// The closed outer rings of a multipolygon, as node-id lists: its outer ways joined end
    /// to end (a way may be reversed). Rings that do not close are dropped.
    pub fn outer_rings(&self, m: &Multipolygon) -> Vec<Vec<i64>> {
        let by_id: HashMap<i64, &Way> = self
            .ways
            .iter()
            .filter(|w| m.outer.contains(&w.id))
            .map(|w| (w.id, w))
            .collect();
        let mut parts: Vec<Vec<i64>> = m
            .outer
            .iter()
            .filter_map(|id| by_id.get(id))
            .map(|w| w.refs.clone())
            .filter(|r| r.len() >= 2)
            .collect();
        let mut rings = Vec::new();
        while let Some(mut ring) = parts.pop() {
            loop {
                if ring.len() >= 4 && ring.first() == ring.last() {
                    rings.push(ring);
                    break;
                }
                let end = ring.last().copied();
                let Some(i) = parts
                    .iter()
                    .position(|p| p.first().copied() == end || p.last().copied() == end)
                else {
                    break;
                };
                let mut next = parts.swap_remove(i);
                if next.first().copied() != end {
                    next.reverse();
                }
                ring.extend(next.into_iter().skip(1));
            }
        }
        rings
    }
}

/// Reads an OSM file: `.osm.pbf` / `.pbf` as PBF, anything else as OSM XML.
///
/// # Errors
/// [`Error::Io`] when the file cannot be read; [`Error::Parse`] when it is not OSM data or
/// holds no node.
pub fn read_osm(path: &Path) -> Result<Osm> {
    let name = path.to_string_lossy().to_ascii_lowercase();
    let osm = if name.ends_with(".pbf") {
        read_pbf(path)?
    } else {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        read_xml(&text, path)?
    };
    if osm.nodes.is_empty() {
        return Err(Error::parse(path, None, "holds no OSM node"));
    }
    Ok(osm)
}

fn read_pbf(path: &Path) -> Result<Osm> {
    use osmpbf::{Element, ElementReader};
    if !path.exists() {
        return Err(Error::io(
            path,
            std::io::Error::from(std::io::ErrorKind::NotFound),
        ));
    }
    let reader = ElementReader::from_path(path)
        .map_err(|e| Error::parse(path, None, format!("not an OSM PBF file: {e}")))?;
    let mut osm = Osm::default();
    let tags_of = |it: &mut dyn Iterator<Item = (&str, &str)>| -> Tags {
        it.map(|(k, v)| (k.to_string(), v.to_string())).collect()
    };
    reader
        .for_each(|el| match el {
            Element::Node(n) => {
                osm.nodes.insert(n.id(), [n.lon(), n.lat()]);
                let t = tags_of(&mut n.tags());
                if !t.is_empty() {
                    osm.node_tags.insert(n.id(), t);
                }
            }
            Element::DenseNode(n) => {
                osm.nodes.insert(n.id(), [n.lon(), n.lat()]);
                let t = tags_of(&mut n.tags());
                if !t.is_empty() {
                    osm.node_tags.insert(n.id(), t);
                }
            }
            Element::Way(w) => osm.ways.push(Way {
                id: w.id(),
                refs: w.refs().collect(),
                tags: tags_of(&mut w.tags()),
            }),
            Element::Relation(r) => {
                let tags = tags_of(&mut r.tags());
                if tags.get("type").is_some_and(|t| t == "multipolygon") {
                    let outer = r
                        .members()
                        .filter(|m| {
                            m.member_type == osmpbf::RelMemberType::Way
                                && m.role()
                                    .is_ok_and(|role| role == "outer" || role.is_empty())
                        })
                        .map(|m| m.member_id)
                        .collect();
                    osm.multipolygons.push(Multipolygon {
                        id: r.id(),
                        outer,
                        tags,
                    });
                } else if tags.get("type").is_some_and(|t| t == "lanelet") {
                    let bound = |want: &str| {
                        r.members()
                            .find(|m| {
                                m.member_type == osmpbf::RelMemberType::Way
                                    && m.role().is_ok_and(|role| role == want)
                            })
                            .map(|m| m.member_id)
                    };
                    if let (Some(left), Some(right)) = (bound("left"), bound("right")) {
                        osm.lanelets.push(Lanelet {
                            id: r.id(),
                            left,
                            right,
                            tags,
                        });
                    }
                }
            }
        })
        .map_err(|e| Error::parse(path, None, format!("not a valid OSM PBF file: {e}")))?;
    Ok(osm)
}

/// Parses OSM XML text (`path` names it in errors).
///
/// # Errors
/// [`Error::Parse`] naming the line of malformed XML or of a node without a valid position.
pub fn read_xml(text: &str, path: &Path) -> Result<Osm> {
    let doc = roxmltree::Document::parse(text).map_err(|e| {
        Error::parse(
            path,
            Some(e.pos().row as usize),
            format!("not OSM XML: {e}"),
        )
    })?;
    let line = |n: &roxmltree::Node| doc.text_pos_at(n.range().start).row as usize;
    let mut osm = Osm::default();
    let tags = |n: &roxmltree::Node| -> Tags {
        n.children()
            .filter(|c| c.has_tag_name("tag"))
            .filter_map(|c| Some((c.attribute("k")?.to_string(), c.attribute("v")?.to_string())))
            .collect()
    };
    for n in doc.root_element().children().filter(|n| n.is_element()) {
        match n.tag_name().name() {
            "node" => {
                let get = |k: &str| n.attribute(k).and_then(|v| v.parse::<f64>().ok());
                let (Some(id), Some(lat), Some(lon)) = (
                    n.attribute("id").and_then(|v| v.parse::<i64>().ok()),
                    get("lat"),
                    get("lon"),
                ) else {
                    return Err(Error::parse(
                        path,
                        Some(line(&n)),
                        "a <node> needs a numeric id, lat and lon",
                    ));
                };
                if !(lat.abs() <= 90.0 && lon.abs() <= 180.0) {
                    return Err(Error::parse(
                        path,
                        Some(line(&n)),
                        format!("node {id}: lat {lat}, lon {lon} is not a WGS84 position"),
                    ));
                }
                osm.nodes.insert(id, [lon, lat]);
                let t = tags(&n);
                if !t.is_empty() {
                    osm.node_tags.insert(id, t);
                }
            }
            "way" => {
                let Some(id) = n.attribute("id").and_then(|v| v.parse::<i64>().ok()) else {
                    return Err(Error::parse(
                        path,
                        Some(line(&n)),
                        "a <way> needs a numeric id",
                    ));
                };
                let refs = n
                    .children()
                    .filter(|c| c.has_tag_name("nd"))
                    .filter_map(|c| c.attribute("ref")?.parse::<i64>().ok())
                    .collect();
                osm.ways.push(Way {
                    id,
                    refs,
                    tags: tags(&n),
                });
            }
            "relation" => {
                let t = tags(&n);
                if t.get("type").is_some_and(|v| v == "multipolygon") {
                    let outer = n
                        .children()
                        .filter(|c| {
                            c.has_tag_name("member")
                                && c.attribute("type") == Some("way")
                                && matches!(c.attribute("role"), Some("outer") | Some("") | None)
                        })
                        .filter_map(|c| c.attribute("ref")?.parse::<i64>().ok())
                        .collect();
                    osm.multipolygons.push(Multipolygon {
                        id: n.attribute("id").and_then(|v| v.parse().ok()).unwrap_or(0),
                        outer,
                        tags: t,
                    });
                } else if t.get("type").is_some_and(|v| v == "lanelet") {
                    let bound = |want: &str| {
                        n.children()
                            .find(|c| {
                                c.has_tag_name("member")
                                    && c.attribute("type") == Some("way")
                                    && c.attribute("role") == Some(want)
                            })
                            .and_then(|c| c.attribute("ref")?.parse::<i64>().ok())
                    };
                    if let (Some(left), Some(right)) = (bound("left"), bound("right")) {
                        osm.lanelets.push(Lanelet {
                            id: n.attribute("id").and_then(|v| v.parse().ok()).unwrap_or(0),
                            left,
                            right,
                            tags: t,
                        });
                    }
                }
            }
            _ => {}
        }
    }
    Ok(osm)
}

/// `s` escaped for an XML attribute value.
fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\n' => out.push_str("&#10;"),
            c => out.push(c),
        }
    }
    out
}

/// Writes the part of `osm` within the square of half side `half_m` around `origin` as OSM XML
/// (API 0.6, what `netconvert --osm-files` reads): every way with a node inside, with all its
/// nodes (complete ways, as `osmium extract --strategy complete_ways` cuts), and the tagged
/// nodes inside. Relations are left out: SUMO builds its roads from the ways. Elements are in
/// id order, so the file depends only on the data.
///
/// # Errors
/// [`Error::Write`] when the file cannot be written.
pub fn write_cut_xml(
    osm: &Osm,
    origin: &crate::geo::Origin,
    half_m: f64,
    path: &Path,
) -> Result<usize> {
    use std::fmt::Write as _;
    let inside = |ll: &[f64; 2]| {
        let p = origin.to_site(ll[0], ll[1]);
        p[0].abs() <= half_m && p[1].abs() <= half_m
    };
    let mut ways: Vec<&Way> = osm
        .ways
        .iter()
        .filter(|w| w.refs.iter().any(|r| osm.nodes.get(r).is_some_and(&inside)))
        .collect();
    ways.sort_by_key(|w| w.id);
    let mut nodes: Vec<i64> = ways.iter().flat_map(|w| w.refs.iter().copied()).collect();
    nodes.extend(
        osm.node_tags
            .keys()
            .filter(|id| osm.nodes.get(id).is_some_and(&inside)),
    );
    nodes.sort_unstable();
    nodes.dedup();
    let tags_xml = |s: &mut String, t: &Tags| {
        let mut keys: Vec<&String> = t.keys().collect();
        keys.sort();
        for k in keys {
            let _ = writeln!(
                s,
                "    <tag k=\"{}\" v=\"{}\"/>",
                xml_escape(k),
                xml_escape(&t[k])
            );
        }
    };
    let (lo, hi) = (
        origin.to_wgs84(-half_m, -half_m),
        origin.to_wgs84(half_m, half_m),
    );
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        s,
        "<osm version=\"0.6\" generator=\"roadsight\">\n  <bounds minlat=\"{:.7}\" minlon=\"{:.7}\" maxlat=\"{:.7}\" maxlon=\"{:.7}\"/>",
        lo[1], lo[0], hi[1], hi[0]
    );
    let mut written = 0;
    for id in &nodes {
        let Some(ll) = osm.nodes.get(id) else {
            continue;
        };
        written += 1;
        match osm.node_tags.get(id).filter(|t| !t.is_empty()) {
            None => {
                let _ = writeln!(
                    s,
                    "  <node id=\"{id}\" lat=\"{:.7}\" lon=\"{:.7}\"/>",
                    ll[1], ll[0]
                );
            }
            Some(t) => {
                let _ = writeln!(
                    s,
                    "  <node id=\"{id}\" lat=\"{:.7}\" lon=\"{:.7}\">",
                    ll[1], ll[0]
                );
                tags_xml(&mut s, t);
                s.push_str("  </node>\n");
            }
        }
    }
    for w in &ways {
        let _ = writeln!(s, "  <way id=\"{}\">", w.id);
        for r in w.refs.iter().filter(|r| osm.nodes.contains_key(r)) {
            let _ = writeln!(s, "    <nd ref=\"{r}\"/>");
        }
        tags_xml(&mut s, &w.tags);
        s.push_str("  </way>\n");
    }
    s.push_str("</osm>\n");
    crate::fsutil::write_file(path, s.as_bytes())?;
    Ok(written + ways.len())
}
