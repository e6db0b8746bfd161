//! City-wide plans: the signal-controlled junctions of an area, found in an OpenStreetMap
//! extract, and one sensor budget shared among them by marginal gain.
//!
//! **Junctions.** The nodes tagged `highway=traffic_signals` inside the area (a WGS84 box, or a
//! GeoJSON polygon) are clustered by single linkage: two signals closer than the radius
//! (default 30 m, on the local east-north plane) belong to one junction, and so do all signals
//! linked through such pairs. A junction's centre is the mean of its signals' latitudes and
//! longitudes; its id is `j` and the smallest OSM node id among them, and junctions are listed
//! by that id (so the list, and every site's name, does not depend on the file's order).
//!
//! **The budget.** Each site's placement gives its sensors in greedy order (each the one that
//! adds the most LO to those before it) with their marginal gains, and the greedy's bound on the
//! best LO of every count of sensors. The city takes the next-best sensor anywhere: a queue of
//! every site's next gain, the largest first (ties to the site listed first), until the budget
//! is spent or no sensor adds anything. The bound of the city is the largest sum of per-site
//! bounds any split of the budget reaches (a knapsack over the sites, solved exactly), so the
//! gap between the city's total and it holds for every split.

use std::collections::BinaryHeap;
use std::path::Path;

use crate::site::osm::Osm;
use crate::{Error, Result};

/// Metres per degree of latitude (the WGS84 mean).
const M_PER_DEG: f64 = 111_320.0;

/// Where the junctions are sought.
#[derive(Debug, Clone, PartialEq)]
pub enum Area {
    /// `[min_lon, min_lat, max_lon, max_lat]`, degrees.
    BBox([f64; 4]),
    /// Polygons of `[lon, lat]` rings (the first ring of each is its outline; holes are
    /// the further rings).
    Polygons(Vec<Vec<Vec<[f64; 2]>>>),
}

impl Area {
    /// Parses `MINLON,MINLAT,MAXLON,MAXLAT`.
    ///
    /// # Errors
    /// [`Error::Input`] naming `--bbox` for anything else.
    pub fn parse_bbox(s: &str) -> Result<Area> {
        let b = crate::geo::LonLatBox::parse(s)?;
        Ok(Area::BBox([b.min_lon, b.min_lat, b.max_lon, b.max_lat]))
    }

    /// Reads a GeoJSON file: a Polygon or MultiPolygon geometry, a Feature of one, or a
    /// FeatureCollection of them (all its polygons).
    ///
    /// # Errors
    /// [`Error::Io`] or [`Error::Parse`] naming the file.
    pub fn from_geojson(path: &Path) -> Result<Area> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let v: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| Error::parse(path, Some(e.line()), format!("invalid JSON: {e}")))?;
        let mut polys = Vec::new();
        collect_polygons(&v, &mut polys).map_err(|m| Error::parse(path, None, m))?;
        if polys.is_empty() {
            return Err(Error::parse(
                path,
                None,
                "holds no Polygon or MultiPolygon: give the area as a GeoJSON polygon of [lon, lat]",
            ));
        }
        Ok(Area::Polygons(polys))
    }

    /// Whether `[lon, lat]` is inside.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        match self {
            Area::BBox([a, b, c, d]) => p[0] >= *a && p[0] <= *c && p[1] >= *b && p[1] <= *d,
            Area::Polygons(polys) => polys.iter().any(|rings| {
                rings
                    .first()
                    .is_some_and(|outer| crate::objective::coverage::inside(outer, p))
                    && !rings[1..]
                        .iter()
                        .any(|hole| crate::objective::coverage::inside(hole, p))
            }),
        }
    }

    /// `[min_lon, min_lat, max_lon, max_lat]` of the area.
    pub fn bounds(&self) -> [f64; 4] {
        match self {
            Area::BBox(b) => *b,
            Area::Polygons(polys) => {
                let mut b = [
                    f64::INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                ];
                for p in polys.iter().flatten().flatten() {
                    b[0] = b[0].min(p[0]);
                    b[1] = b[1].min(p[1]);
                    b[2] = b[2].max(p[0]);
                    b[3] = b[3].max(p[1]);
                }
                b
            }
        }
    }
}

fn ring(v: &serde_json::Value) -> std::result::Result<Vec<[f64; 2]>, String> {
    v.as_array()
        .ok_or("a ring must be an array of [lon, lat] positions")?
        .iter()
        .map(|p| {
            let lon = p.get(0).and_then(serde_json::Value::as_f64);
            let lat = p.get(1).and_then(serde_json::Value::as_f64);
            match (lon, lat) {
                (Some(lon), Some(lat)) => Ok([lon, lat]),
                _ => Err(format!("{p} is not a [lon, lat] position")),
            }
        })
        .collect()
}

fn collect_polygons(
    v: &serde_json::Value,
    out: &mut Vec<Vec<Vec<[f64; 2]>>>,
) -> std::result::Result<(), String> {
    let rings_of = |c: &serde_json::Value| -> std::result::Result<Vec<Vec<[f64; 2]>>, String> {
        c.as_array()
            .ok_or("a Polygon's coordinates must be an array of rings")?
            .iter()
            .map(ring)
            .collect()
    };
    match v.get("type").and_then(serde_json::Value::as_str) {
        Some("FeatureCollection") => {
            for f in v
                .get("features")
                .and_then(serde_json::Value::as_array)
                .ok_or("a FeatureCollection needs `features`")?
            {
                collect_polygons(f, out)?;
            }
        }
        Some("Feature") => {
            if let Some(g) = v.get("geometry") {
                collect_polygons(g, out)?;
            }
        }
        Some("Polygon") => out.push(rings_of(
            v.get("coordinates")
                .ok_or("a Polygon needs `coordinates`")?,
        )?),
        Some("MultiPolygon") => {
            for p in v
                .get("coordinates")
                .and_then(serde_json::Value::as_array)
                .ok_or("a MultiPolygon needs `coordinates`")?
            {
                out.push(rings_of(p)?);
            }
        }
        _ => {}
    }
    Ok(())
}

/// A signal-controlled junction: its signals and their centre.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize, schemars::JsonSchema)]
pub struct Junction {
    /// `j` and the smallest OSM node id of its signals.
    pub id: String,
    /// The mean latitude of its signals, degrees.
    pub lat: f64,
    /// The mean longitude, degrees.
    pub lon: f64,
    /// The OSM node ids of its `highway=traffic_signals` nodes, ascending.
    pub signals: Vec<i64>,
}

/// The distance in metres between two `[lon, lat]` points close to each other (the local
/// east-north plane at their mean latitude).
pub fn distance_m(a: [f64; 2], b: [f64; 2]) -> f64 {
    let lat = 0.5 * (a[1] + b[1]);
    let dx = (b[0] - a[0]) * M_PER_DEG * lat.to_radians().cos();
    let dy = (b[1] - a[1]) * M_PER_DEG;
    dx.hypot(dy)
}

/// The junctions of `osm` inside `area`: its `highway=traffic_signals` nodes clustered within
/// `radius_m` (see the module docs).
///
/// # Errors
/// [`Error::Input`] for a radius that is not a positive number of metres.
pub fn junctions(osm: &Osm, area: &Area, radius_m: f64) -> Result<Vec<Junction>> {
    if !(radius_m.is_finite() && radius_m > 0.0) {
        return Err(Error::Input(
            "--radius must be a positive number of metres (signals closer than it are one junction)".into(),
        ));
    }
    let mut signals: Vec<(i64, [f64; 2])> = osm
        .node_tags
        .iter()
        .filter(|(_, t)| t.get("highway").is_some_and(|h| h == "traffic_signals"))
        .filter_map(|(id, _)| osm.nodes.get(id).map(|p| (*id, *p)))
        .filter(|(_, p)| area.contains(*p))
        .collect();
    signals.sort_by_key(|(id, _)| *id);
    let n = signals.len();
    let mut parent: Vec<usize> = (0..n).collect();
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    // Sorted by latitude, a pair further apart in latitude than the radius is not looked at.
    let mut by_lat: Vec<usize> = (0..n).collect();
    by_lat.sort_by(|&a, &b| signals[a].1[1].total_cmp(&signals[b].1[1]));
    let dlat = radius_m / M_PER_DEG;
    for (x, &i) in by_lat.iter().enumerate() {
        for &j in &by_lat[x + 1..] {
            if signals[j].1[1] - signals[i].1[1] > dlat {
                break;
            }
            if distance_m(signals[i].1, signals[j].1) <= radius_m {
                let (a, b) = (root(&mut parent, i), root(&mut parent, j));
                if a != b {
                    parent[a.max(b)] = a.min(b);
                }
            }
        }
    }
    let mut groups: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    for i in 0..n {
        let r = root(&mut parent, i);
        groups.entry(r).or_default().push(i);
    }
    let mut out: Vec<Junction> = groups
        .into_values()
        .map(|members| {
            let k = members.len() as f64;
            let lon = members.iter().map(|&i| signals[i].1[0]).sum::<f64>() / k;
            let lat = members.iter().map(|&i| signals[i].1[1]).sum::<f64>() / k;
            let ids: Vec<i64> = members.iter().map(|&i| signals[i].0).collect();
            Junction {
                id: format!("j{}", ids[0]),
                lat,
                lon,
                signals: ids,
            }
        })
        .collect();
    out.sort_by_key(|j| j.signals[0]);
    Ok(out)
}

/// What the budget allocation knows of one site: the marginal gains of its sensors in greedy
/// order, and the bound on its best LO for each count (entry `k - 1`: `k` sensors).
#[derive(Debug, Clone, PartialEq)]
pub struct SiteGains {
    /// Marginal gains, in the order the sensors are taken.
    pub gains: Vec<f64>,
    /// Bounds for 1, 2, ... sensors (at least the value of the first `k` gains).
    pub bounds: Vec<f64>,
}

/// How many sensors each site gets: the next-best sensor anywhere until `budget` sensors are
/// taken (all of them without a budget) or none adds anything.
pub fn allocate(sites: &[SiteGains], budget: Option<usize>) -> Vec<usize> {
    #[derive(PartialEq)]
    struct Next(f64, usize);
    impl Eq for Next {}
    impl PartialOrd for Next {
        fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
            Some(self.cmp(other))
        }
    }
    impl Ord for Next {
        fn cmp(&self, other: &Self) -> std::cmp::Ordering {
            self.0
                .total_cmp(&other.0)
                .then_with(|| other.1.cmp(&self.1))
        }
    }
    let mut counts = vec![0usize; sites.len()];
    let mut queue: BinaryHeap<Next> = sites
        .iter()
        .enumerate()
        .filter_map(|(i, s)| s.gains.first().map(|g| Next(*g, i)))
        .collect();
    let limit = budget.unwrap_or(usize::MAX);
    let mut taken = 0;
    while taken < limit {
        let Some(Next(gain, i)) = queue.pop() else {
            break;
        };
        if gain <= 0.0 {
            break;
        }
        counts[i] += 1;
        taken += 1;
        if let Some(g) = sites[i].gains.get(counts[i]) {
            queue.push(Next(*g, i));
        }
    }
    counts
}

/// The budget in sensors: `sensors` as given, or as many as `money` buys at `price` each.
///
/// # Errors
/// [`Error::Input`] for both at once, or money without a positive price.
pub fn budget_of(
    sensors: Option<usize>,
    money: Option<f64>,
    price: Option<f64>,
) -> Result<Option<usize>> {
    match (sensors, money, price) {
        (Some(_), Some(_), _) => Err(Error::Input(
            "give the budget in sensors (--budget) or in money (--budget-price), not both".into(),
        )),
        (Some(b), None, _) => Ok(Some(b)),
        (None, Some(m), Some(p)) if p > 0.0 && p.is_finite() && m >= 0.0 && m.is_finite() => {
            Ok(Some((m / p + 1e-9).floor() as usize))
        }
        (None, Some(_), _) => Err(Error::Input(
            "--budget-price needs a positive --price per sensor and a budget of 0 or more".into(),
        )),
        (None, None, _) => Ok(None),
    }
}

/// The city's total: the sum of each site's first `counts` gains.
pub fn total(sites: &[SiteGains], counts: &[usize]) -> f64 {
    sites
        .iter()
        .zip(counts)
        .map(|(s, &k)| s.gains.iter().take(k).sum::<f64>())
        .sum()
}

/// No split of `budget` sensors (every sensor of every site without one) among the sites
/// reaches more than this: the largest sum of per-site bounds over the splits (a knapsack over
/// the sites by dynamic programming).
pub fn bound(sites: &[SiteGains], budget: Option<usize>) -> f64 {
    let most: usize = sites.iter().map(|s| s.bounds.len()).sum();
    let b = budget.unwrap_or(most).min(most);
    // best[j]: the largest sum of bounds with j sensors among the sites so far.
    let mut best = vec![0.0f64; b + 1];
    for s in sites {
        let mut next = best.clone();
        for (k, ub) in s.bounds.iter().enumerate() {
            let k = k + 1;
            for j in k..=b {
                next[j] = next[j].max(best[j - k] + ub);
            }
        }
        best = next;
    }
    best.iter().copied().fold(0.0, f64::max)
}
