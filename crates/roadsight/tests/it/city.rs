//! City plans: the junctions of a hand-made OSM file, and the budget's allocation and bound
//! against brute force.

use std::path::Path;

use roadsight::city::{self, Area, SiteGains};
use roadsight::site::osm::read_xml;

/// Metres to degrees of latitude, and of longitude at 60 N.
const LAT: f64 = 1.0 / 111_320.0;
const LON: f64 = 1.0 / (111_320.0 * 0.5);

fn node(id: i64, east_m: f64, north_m: f64, tags: &str) -> String {
    format!(
        "<node id=\"{id}\" lat=\"{:.9}\" lon=\"{:.9}\">{tags}</node>",
        60.0 + north_m * LAT,
        24.0 + east_m * LON
    )
}

const SIGNAL: &str = "<tag k=\"highway\" v=\"traffic_signals\"/>";

#[test]
fn signals_within_the_radius_are_one_junction() {
    // A: three signals 20 m apart in a chain (the ends 40 m apart: linked through the middle);
    // B: one signal 100 m east; C: two 29 m apart 200 m north; a lamp and a crossing signal
    // that is not `highway=traffic_signals` are not signals; D lies outside the box.
    let nodes = [
        node(30, 0.0, 0.0, SIGNAL),
        node(10, 20.0, 0.0, SIGNAL),
        node(20, 40.0, 0.0, SIGNAL),
        node(40, 140.0, 0.0, SIGNAL),
        node(50, 0.0, 200.0, SIGNAL),
        node(51, 29.0, 200.0, SIGNAL),
        node(60, 5.0, 5.0, "<tag k=\"highway\" v=\"street_lamp\"/>"),
        node(61, 70.0, 0.0, "<tag k=\"crossing\" v=\"traffic_signals\"/>"),
        node(70, 0.0, 5000.0, SIGNAL),
    ];
    let xml = format!("<osm version=\"0.6\">{}</osm>", nodes.join(""));
    let osm = read_xml(&xml, Path::new("hand.osm")).unwrap();
    let area = Area::parse_bbox("23.99,59.99,24.01,60.01").unwrap();
    let js = city::junctions(&osm, &area, 30.0).unwrap();
    let ids: Vec<&str> = js.iter().map(|j| j.id.as_str()).collect();
    assert_eq!(ids, ["j10", "j40", "j50"]);
    assert_eq!(js[0].signals, [10, 20, 30]);
    assert_eq!(js[1].signals, [40]);
    assert_eq!(js[2].signals, [50, 51]);
    // The centre is the mean of the signals.
    assert!((js[0].lon - (24.0 + 20.0 * LON)).abs() < 1e-9);
    assert!((js[0].lat - 60.0).abs() < 1e-9);
    assert!((js[2].lon - (24.0 + 14.5 * LON)).abs() < 1e-9);
    // A radius of 25 m still chains A (20 m steps) but splits C (29 m).
    let js = city::junctions(&osm, &area, 25.0).unwrap();
    assert_eq!(js.len(), 4);
    // 15 m splits A too; the distances are metres on the ground.
    assert_eq!(city::junctions(&osm, &area, 15.0).unwrap().len(), 6);
    assert!((city::distance_m([24.0, 60.0], [24.0 + 100.0 * LON, 60.0]) - 100.0).abs() < 0.2);
    assert!(city::junctions(&osm, &area, 0.0).is_err());
}

#[test]
fn a_polygon_area_and_bad_boxes() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("area.geojson");
    std::fs::write(
        &f,
        r#"{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {},
            "geometry": {"type": "Polygon", "coordinates": [[[24.0, 60.0], [24.1, 60.0], [24.1, 60.1], [24.0, 60.0]]]}}]}"#,
    )
    .unwrap();
    let area = Area::from_geojson(&f).unwrap();
    assert!(area.contains([24.09, 60.01]));
    assert!(!area.contains([24.01, 60.09]));
    for bad in ["24,60,23,61", "24,60,25", "a,b,c,d", "24,60,200,61"] {
        let e = Area::parse_bbox(bad).unwrap_err().to_string();
        assert!(e.contains("--bbox"), "{bad}: {e}");
    }
    std::fs::write(&f, r#"{"type": "Point", "coordinates": [24, 60]}"#).unwrap();
    assert!(
        Area::from_geojson(&f)
            .unwrap_err()
            .to_string()
            .contains("no Polygon")
    );
}

/// Three tiny sites: marginal gains that shrink, and bounds above their prefix sums.
fn tiny() -> Vec<SiteGains> {
    let site = |g: &[f64], slack: &[f64]| {
        let mut sum = 0.0;
        SiteGains {
            gains: g.to_vec(),
            bounds: g
                .iter()
                .zip(slack)
                .map(|(x, s)| {
                    sum += x;
                    sum + s
                })
                .collect(),
        }
    };
    vec![
        site(&[100.0, 40.0, 10.0], &[5.0, 30.0, 20.0]),
        site(&[70.0, 60.0, 55.0], &[0.0, 0.0, 40.0]),
        site(&[90.0, 20.0, 1.0], &[50.0, 10.0, 0.0]),
    ]
}

/// The best split of `budget` by brute force: every count per site.
fn brute(sites: &[SiteGains], budget: usize, value: impl Fn(usize, usize) -> f64) -> f64 {
    let mut best = 0.0f64;
    for a in 0..=3 {
        for b in 0..=3 {
            for c in 0..=3 {
                if a + b + c <= budget {
                    best = best.max(value(0, a) + value(1, b) + value(2, c));
                }
            }
        }
    }
    let _ = sites;
    best
}

#[test]
fn the_budget_goes_to_the_best_marginal_gains_and_the_bound_holds() {
    let sites = tiny();
    let prefix = |s: usize, k: usize| sites[s].gains[..k].iter().sum::<f64>();
    let ub = |s: usize, k: usize| if k == 0 { 0.0 } else { sites[s].bounds[k - 1] };
    for budget in 0..=9 {
        let counts = city::allocate(&sites, Some(budget));
        assert_eq!(counts.iter().sum::<usize>(), budget.min(9));
        let total = city::total(&sites, &counts);
        // Gains that shrink: the next-best sensor anywhere is the best split.
        let opt = brute(&sites, budget, prefix);
        assert_eq!(total, opt, "budget {budget}: {counts:?}");
        // The bound is the best split of the bounds, and above every split's value.
        let b = city::bound(&sites, Some(budget));
        assert_eq!(b, brute(&sites, budget, ub), "budget {budget}");
        assert!(b >= opt);
    }
    // The first sensors: 100 at site 0, then 90 at site 2, 70 at site 1, 60, 55, 40.
    assert_eq!(city::allocate(&sites, Some(3)), [1, 1, 1]);
    assert_eq!(city::allocate(&sites, Some(5)), [1, 3, 1]);
    assert_eq!(city::allocate(&sites, None), [3, 3, 3]);
    // A site whose next sensor adds nothing gets none.
    let mut flat = tiny();
    flat[2].gains[1] = 0.0;
    assert_eq!(city::allocate(&flat, Some(9)).iter().sum::<usize>(), 7);
}
