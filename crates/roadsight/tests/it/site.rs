//! Sites from OpenStreetMap: hand-written OSM XML with known buildings, furniture and roads.

use std::path::Path;

use roadsight::geo::Origin;
use roadsight::site::osm::{read_osm, read_xml};
use roadsight::site::{SiteOptions, from_osm};

const ORIGIN: Origin = Origin {
    lat: 60.17,
    lon: 24.94,
    height_m: 0.0,
};

/// OSM XML with nodes at site positions `(x, y)` placed through `ORIGIN`.
fn xml() -> String {
    let node = |id: i64, x: f64, y: f64, tags: &str| {
        let [lon, lat] = ORIGIN.to_wgs84(x, y);
        format!("<node id=\"{id}\" lat=\"{lat:.10}\" lon=\"{lon:.10}\">{tags}</node>\n")
    };
    let mut s = String::from("<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n");
    // A 10 x 10 m building, 12.5 m high; a 20 x 5 m one with 2 levels; one with no height.
    for (id, x, y) in [
        (1, 0.0, 0.0),
        (2, 10.0, 0.0),
        (3, 10.0, 10.0),
        (4, 0.0, 10.0),
    ] {
        s += &node(id, x, y, "");
    }
    for (id, x, y) in [
        (5, -30.0, -20.0),
        (6, -10.0, -20.0),
        (7, -10.0, -15.0),
        (8, -30.0, -15.0),
    ] {
        s += &node(id, x, y, "");
    }
    for (id, x, y) in [(9, 20.0, 20.0), (10, 24.0, 20.0), (11, 24.0, 24.0)] {
        s += &node(id, x, y, "");
    }
    for (id, x, y) in [
        (40, 30.0, 30.0),
        (41, 40.0, 30.0),
        (42, 40.0, 40.0),
        (43, 30.0, 40.0),
    ] {
        s += &node(id, x, y, "");
    }
    s += &node(20, -5.0, 5.0, "<tag k=\"highway\" v=\"traffic_signals\"/>");
    s += &node(21, 5.0, -5.0, "<tag k=\"highway\" v=\"street_lamp\"/>");
    s += &node(22, -20.0, 20.0, "<tag k=\"natural\" v=\"tree\"/>");
    s += &node(23, 500.0, 500.0, "<tag k=\"highway\" v=\"street_lamp\"/>");
    s += &node(30, -40.0, -30.0, "");
    s += &node(31, 40.0, -30.0, "");
    s += "<way id=\"100\"><nd ref=\"1\"/><nd ref=\"2\"/><nd ref=\"3\"/><nd ref=\"4\"/><nd ref=\"1\"/>\
          <tag k=\"building\" v=\"yes\"/><tag k=\"height\" v=\"12.5 m\"/></way>\n";
    s += "<way id=\"101\"><nd ref=\"5\"/><nd ref=\"6\"/><nd ref=\"7\"/><nd ref=\"8\"/><nd ref=\"5\"/>\
          <tag k=\"building\" v=\"house\"/><tag k=\"building:levels\" v=\"2\"/></way>\n";
    s += "<way id=\"102\"><nd ref=\"9\"/><nd ref=\"10\"/><nd ref=\"11\"/><nd ref=\"9\"/>\
          <tag k=\"building\" v=\"yes\"/></way>\n";
    s += "<way id=\"103\"><nd ref=\"30\"/><nd ref=\"31\"/><tag k=\"highway\" v=\"primary\"/>\
          <tag k=\"lanes\" v=\"4\"/></way>\n";
    // A building drawn as a multipolygon of two open ways, one of them reversed.
    s += "<way id=\"200\"><nd ref=\"40\"/><nd ref=\"41\"/><nd ref=\"42\"/></way>\n";
    s += "<way id=\"201\"><nd ref=\"40\"/><nd ref=\"43\"/><nd ref=\"42\"/></way>\n";
    s += "<relation id=\"300\"><member type=\"way\" ref=\"200\" role=\"outer\"/>\
          <member type=\"way\" ref=\"201\" role=\"outer\"/><tag k=\"type\" v=\"multipolygon\"/>\
          <tag k=\"building\" v=\"yes\"/><tag k=\"building:levels\" v=\"5\"/></relation>\n";
    s += "</osm>\n";
    s
}

#[test]
fn buildings_furniture_and_roads_from_osm_xml() {
    let osm = read_xml(&xml(), Path::new("fixture.osm")).unwrap();
    let opts = SiteOptions {
        origin: ORIGIN,
        radius_m: 50.0,
        spacing_m: 0.2,
    };
    let site = from_osm(&osm, &opts).unwrap();
    // Four buildings: 100 m2 x 12.5 m, 100 m2 x 6 m (2 levels), 8 m2 x 9 m (the default), and
    // the multipolygon's 100 m2 x 15 m (5 levels).
    assert_eq!(site.buildings.len(), 4);
    let mut b = site.buildings.clone();
    b.sort_by(|x, y| x.1.total_cmp(&y.1));
    let expect = [(100.0, 6.0), (8.0, 9.0), (100.0, 12.5), (100.0, 15.0)];
    for ((a, h), (ea, eh)) in b.iter().zip(expect) {
        assert!((a - ea).abs() / ea < 1e-3, "area {a} vs {ea}");
        assert_eq!(*h, eh);
    }
    let volume: f64 = site.buildings.iter().map(|(a, h)| a * h).sum();
    assert!((volume - 3422.0).abs() < 3.0, "{volume}");
    // The signal and the near lamp are candidates, 0.5 m above their poles; the far lamp is
    // outside the crop.
    assert_eq!(site.mounts.len(), 2);
    let signal = site
        .mounts
        .iter()
        .find(|m| m.kind == "traffic_signals")
        .unwrap();
    assert!((signal.position[0] + 5.0).abs() < 1e-3 && (signal.position[1] - 5.0).abs() < 1e-3);
    assert_eq!(signal.position[2], 6.5);
    assert_eq!(site.trees, 1);
    // The road: one segment, 4 lanes of 3.25 m.
    assert_eq!(site.roads.len(), 1);
    let area = roadsight::objective::coverage::ring_area(&site.roads[0]).abs();
    assert!((area - 80.0 * 13.0).abs() < 1.0, "{area}");
    // Every point is inside the crop; the roof of the tall building is at 12.5 m.
    assert!(
        site.points
            .iter()
            .all(|p| p[0].abs() <= 50.0 && p[1].abs() <= 50.0)
    );
    assert!(
        site.points
            .iter()
            .any(|p| (p[2] - 12.5).abs() < 1e-9 && p[0] > 1.0 && p[0] < 9.0)
    );
    for class in [2u8, 5, 6, 64] {
        assert!(site.classes.contains(&class), "class {class}");
    }
}

#[test]
fn a_centre_outside_the_extract_is_a_clear_error() {
    let osm = read_xml(&xml(), Path::new("fixture.osm")).unwrap();
    let opts = SiteOptions {
        origin: Origin {
            lat: 10.0,
            lon: 10.0,
            height_m: 0.0,
        },
        radius_m: 50.0,
        spacing_m: 0.5,
    };
    let e = from_osm(&osm, &opts).unwrap_err().to_string();
    assert!(e.contains("--center"), "{e}");
}

#[test]
fn malformed_osm_names_the_file_and_line() {
    let e = read_xml(
        "<osm>\n<node id=\"1\" lat=\"x\" lon=\"2\"/>\n</osm>",
        Path::new("bad.osm"),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("bad.osm") && e.contains('2'), "{e}");
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("junk.osm.pbf");
    std::fs::write(&p, b"not a pbf").unwrap();
    let e = read_osm(&p).unwrap_err().to_string();
    assert!(e.contains("junk.osm.pbf"), "{e}");
}

mod meshes {
    use roadsight::grid::SpaceSpec;
    use roadsight::site::mesh::{cuboid, read_obj, sphere, voxelize};

    fn spec(voxel_m: f64) -> SpaceSpec {
        SpaceSpec {
            min: [-5.0, -5.0, -5.0],
            max: [5.0, 5.0, 5.0],
            voxel_m,
        }
    }

    #[test]
    fn a_solid_cube_and_sphere_match_their_volumes() {
        // A 4 m cube on voxel boundaries: exactly 10 x 10 x 10 voxels of 0.4 m inside.
        let cube = cuboid([-2.2, -2.2, -2.2], [1.8, 1.8, 1.8]);
        assert!(cube.is_closed());
        let mut s = roadsight::grid::OccupancySpace::empty(spec(0.4)).unwrap();
        cube.fill_solid(&mut s);
        assert_eq!(s.weighted_count(), 1000);
        // A sphere of radius 3 m at 0.2 m voxels: within 2 % of 4/3 pi r^3 (the mesh is
        // inscribed, so slightly smaller).
        let ball = sphere([0.0, 0.0, 0.0], 3.0, 64, 128);
        assert!(ball.is_closed());
        let mut s = roadsight::grid::OccupancySpace::empty(spec(0.2)).unwrap();
        ball.fill_solid(&mut s);
        let v = s.weighted_count() as f64 * 0.2f64.powi(3);
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 27.0;
        assert!((v - exact).abs() / exact < 0.02, "{v} vs {exact}");
        // Surfaces and interior together cover at least the interior.
        let full = voxelize(&ball, spec(0.2), 0.1, true).unwrap();
        assert!(full.weighted_count() >= s.weighted_count());
    }

    #[test]
    fn a_mesh_and_its_sampled_cloud_give_the_same_voxels() {
        let dir = tempfile::tempdir().unwrap();
        let obj = dir.path().join("box.obj");
        std::fs::write(
            &obj,
            "v -1 -1 0\nv 3 -1 0\nv 3 2 0\nv -1 2 0\nv -1 -1 4\nv 3 -1 4\nv 3 2 4\nv -1 2 4\n\
             f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 4 8 5 1\n",
        )
        .unwrap();
        let mesh = read_obj(&obj).unwrap();
        assert_eq!(mesh.triangles.len(), 12);
        assert!(mesh.is_closed());
        let direct = voxelize(&mesh, spec(0.4), 0.2, false).unwrap();
        let cloud = dir.path().join("box.ply");
        roadsight::map::write_map(&cloud, &mesh.sample(0.2), None).unwrap();
        let read = roadsight::map::read_map(&cloud).unwrap();
        let via = roadsight::grid::OccupancySpace::from_cloud(spec(0.4), &read).unwrap();
        assert_eq!(direct.weighted_count(), via.weighted_count());
        assert!(direct.weighted_count() > 0);
        let bad = dir.path().join("bad.obj");
        std::fs::write(&bad, "v 0 0 0\nf 1 2 3\n").unwrap();
        assert!(read_obj(&bad).unwrap_err().to_string().contains("bad.obj"));
    }
}
