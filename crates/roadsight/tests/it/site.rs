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
fn lanelet2_lights_walls_and_lanelets() {
    let node = |id: i64, x: f64, y: f64| {
        let [lon, lat] = ORIGIN.to_wgs84(x, y);
        format!("<node id='{id}' lat='{lat:.10}' lon='{lon:.10}'><tag k='ele' v='3'/></node>\n")
    };
    let mut s = String::from("<?xml version='1.0'?>\n<osm version='0.6' generator='JOSM'>\n");
    for (id, x, y) in [
        (1, 0.0, 0.0),
        (2, 20.0, 0.0),
        (3, 0.0, 3.5),
        (4, 20.0, 3.5),
        (5, 10.0, 8.0),
        (6, 10.6, 8.0),
        (7, -5.0, -5.0),
        (8, -5.0, 5.0),
    ] {
        s += &node(id, x, y);
    }
    // The right bound runs the other way, as Lanelet2 allows.
    s += "<way id='10'><nd ref='3'/><nd ref='4'/><tag k='type' v='line_thin'/></way>\n";
    s += "<way id='11'><nd ref='2'/><nd ref='1'/><tag k='type' v='curbstone'/></way>\n";
    s += "<way id='12'><nd ref='5'/><nd ref='6'/><tag k='type' v='traffic_light'/><tag k='subtype' v='red_yellow_green'/></way>\n";
    s += "<way id='13'><nd ref='7'/><nd ref='8'/><tag k='type' v='wall'/></way>\n";
    s += "<relation id='20'><member type='way' ref='10' role='left'/><member type='way' ref='11' role='right'/>\
          <tag k='type' v='lanelet'/><tag k='subtype' v='road'/></relation>\n";
    s += "<relation id='21'><member type='way' ref='10' role='left'/><member type='way' ref='11' role='right'/>\
          <tag k='type' v='lanelet'/><tag k='subtype' v='crosswalk'/></relation>\n";
    s += "</osm>\n";
    let osm = read_xml(&s, Path::new("l2.osm")).unwrap();
    assert_eq!(osm.lanelets.len(), 2);
    let opts = SiteOptions {
        origin: ORIGIN,
        radius_m: 30.0,
        spacing_m: 0.25,
    };
    let site = from_osm(&osm, &opts).unwrap();
    assert_eq!(site.mounts.len(), 1);
    let m = &site.mounts[0];
    assert_eq!(m.kind, "traffic_light");
    assert!((m.position[0] - 10.3).abs() < 0.01 && (m.position[1] - 8.0).abs() < 0.01);
    assert!((m.position[2] - 6.5).abs() < 1e-9);
    // One road lanelet, 20 x 3.5 m, untwisted; the crosswalk is not road.
    assert_eq!(site.roads.len(), 1);
    let a = roadsight::objective::coverage::ring_area(&site.roads[0]).abs();
    assert!((a - 70.0).abs() < 0.1, "{a}");
    // The wall: 3 m high at x = -5.
    let wall_top = site
        .points
        .iter()
        .filter(|p| (p[0] + 5.0).abs() < 0.01)
        .map(|p| p[2])
        .fold(0.0, f64::max);
    assert!((wall_top - 3.0).abs() < 1e-6, "{wall_top}");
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

mod mesh_formats {
    use roadsight::grid::{OccupancySpace, SpaceSpec};
    use roadsight::site::mesh::{Mesh, read_mesh, voxelize};

    fn spec() -> SpaceSpec {
        SpaceSpec {
            min: [-5.0, -5.0, -5.0],
            max: [15.0, 5.0, 5.0],
            voxel_m: 0.4,
        }
    }

    /// The volume of a closed mesh, as filled voxels of 0.4 m.
    fn filled(mesh: &Mesh) -> usize {
        let mut s = OccupancySpace::empty(spec()).unwrap();
        mesh.fill_solid(&mut s);
        s.weighted_count()
    }

    const CUBE_V: [[f32; 3]; 8] = [
        [-2.2, -2.2, -2.2],
        [1.8, -2.2, -2.2],
        [1.8, 1.8, -2.2],
        [-2.2, 1.8, -2.2],
        [-2.2, -2.2, 1.8],
        [1.8, -2.2, 1.8],
        [1.8, 1.8, 1.8],
        [-2.2, 1.8, 1.8],
    ];
    const CUBE_F: [[u32; 4]; 6] = [
        [0, 3, 2, 1],
        [4, 5, 6, 7],
        [0, 1, 5, 4],
        [1, 2, 6, 5],
        [2, 3, 7, 6],
        [3, 0, 4, 7],
    ];

    #[test]
    fn ply_faces_ascii_and_binary_give_the_cube() {
        let dir = tempfile::tempdir().unwrap();
        let mut ascii = String::from(
            "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n\
             element face 6\nproperty list uchar int vertex_indices\nproperty uchar red\nend_header\n",
        );
        for v in CUBE_V {
            ascii += &format!("{} {} {}\n", v[0], v[1], v[2]);
        }
        for f in CUBE_F {
            ascii += &format!("4 {} {} {} {} 200\n", f[0], f[1], f[2], f[3]);
        }
        let a = dir.path().join("cube.ply");
        std::fs::write(&a, ascii).unwrap();
        let mesh = read_mesh(&a).unwrap();
        assert_eq!(mesh.triangles.len(), 12);
        assert!(mesh.is_closed());
        assert_eq!(filled(&mesh), 1000);

        let mut bin = b"ply\nformat binary_big_endian 1.0\nelement vertex 8\nproperty double x\nproperty double y\nproperty double z\n\
             element face 6\nproperty list uchar uint vertex_indices\nend_header\n"
            .to_vec();
        for v in CUBE_V {
            for c in v {
                bin.extend_from_slice(&f64::from(c).to_be_bytes());
            }
        }
        for f in CUBE_F {
            bin.push(4);
            for i in f {
                bin.extend_from_slice(&i.to_be_bytes());
            }
        }
        let b = dir.path().join("cube_be.ply");
        std::fs::write(&b, &bin).unwrap();
        let mesh_b = read_mesh(&b).unwrap();
        assert_eq!(mesh_b.triangles, mesh.triangles);
        assert_eq!(filled(&mesh_b), 1000);
        // A face that indexes a missing vertex, a truncated file, a cloud without faces.
        let bad = dir.path().join("bad.ply");
        std::fs::write(&bad, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").unwrap();
        let e = read_mesh(&bad).unwrap_err().to_string();
        assert!(
            e.contains("bad.ply") && e.contains("line 13") && e.contains("vertex 7"),
            "{e}"
        );
        std::fs::write(&bad, &bin[..bin.len() - 5]).unwrap();
        let e = read_mesh(&bad).unwrap_err().to_string();
        assert!(e.contains("truncated"), "{e}");
        std::fs::write(&bad, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n").unwrap();
        let e = read_mesh(&bad).unwrap_err().to_string();
        assert!(e.contains("point cloud"), "{e}");
    }

    /// A glTF cube (y-up) under a node moved 10 m along +x: positions f32, u16 indices.
    fn cube_buffer() -> Vec<u8> {
        let mut buf = Vec::new();
        for v in CUBE_V {
            // Site (x, y, z) is glTF (x, z, -y).
            for c in [v[0], v[2], -v[1]] {
                buf.extend_from_slice(&c.to_le_bytes());
            }
        }
        for f in CUBE_F {
            for i in [f[0], f[1], f[2], f[0], f[2], f[3]] {
                buf.extend_from_slice(&(i as u16).to_le_bytes());
            }
        }
        buf
    }

    fn cube_json(uri: Option<String>) -> serde_json::Value {
        let mut buffer = serde_json::json!({"byteLength": 96 + 72});
        if let Some(u) = uri {
            buffer["uri"] = serde_json::Value::String(u);
        }
        serde_json::json!({
            "asset": {"version": "2.0"},
            "scene": 0,
            "scenes": [{"nodes": [0]}],
            "nodes": [{"translation": [10.0, 0.0, 0.0], "children": [1]}, {"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
            "buffers": [buffer],
            "bufferViews": [
                {"buffer": 0, "byteOffset": 0, "byteLength": 96},
                {"buffer": 0, "byteOffset": 96, "byteLength": 72}
            ],
            "accessors": [
                {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3",
                 "min": [-2.2, -2.2, -1.8], "max": [1.8, 1.8, 2.2]},
                {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"}
            ]
        })
    }

    #[test]
    fn gltf_and_glb_give_the_cube_z_up_and_moved() {
        use base64::Engine as _;
        let dir = tempfile::tempdir().unwrap();
        let buf = cube_buffer();
        let uri = format!(
            "data:application/octet-stream;base64,{}",
            base64::engine::general_purpose::STANDARD.encode(&buf)
        );
        let g = dir.path().join("cube.gltf");
        std::fs::write(&g, cube_json(Some(uri)).to_string()).unwrap();
        // GLB: header, JSON chunk (padded with spaces), BIN chunk.
        let mut js = cube_json(None).to_string().into_bytes();
        while !js.len().is_multiple_of(4) {
            js.push(b' ');
        }
        let mut bin = buf.clone();
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        let total = 12 + 8 + js.len() + 8 + bin.len();
        let mut glb = Vec::new();
        glb.extend_from_slice(b"glTF");
        glb.extend_from_slice(&2u32.to_le_bytes());
        glb.extend_from_slice(&(total as u32).to_le_bytes());
        glb.extend_from_slice(&(js.len() as u32).to_le_bytes());
        glb.extend_from_slice(b"JSON");
        glb.extend_from_slice(&js);
        glb.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        glb.extend_from_slice(b"BIN\0");
        glb.extend_from_slice(&bin);
        let b = dir.path().join("cube.glb");
        std::fs::write(&b, &glb).unwrap();
        for path in [&g, &b] {
            let mesh = read_mesh(path).unwrap();
            assert_eq!(mesh.triangles.len(), 12, "{}", path.display());
            assert!(mesh.is_closed());
            let xs: Vec<f64> = mesh.vertices.iter().map(|v| v[0]).collect();
            let min = xs.iter().copied().fold(f64::INFINITY, f64::min);
            assert!((min - 7.8).abs() < 1e-5, "{min}");
            for (v, w) in mesh.vertices.iter().zip(CUBE_V) {
                assert!((v[0] - 10.0 - f64::from(w[0])).abs() < 1e-5);
                assert!((v[1] - f64::from(w[1])).abs() < 1e-5);
                assert!((v[2] - f64::from(w[2])).abs() < 1e-5);
            }
            // The same cube moved: 1000 voxels of 0.4 m once its corner sits on the grid.
            let full = voxelize(&mesh, spec(), 0.2, true).unwrap();
            assert!(full.weighted_count() >= 1000);
        }
        let bad = dir.path().join("bad.glb");
        std::fs::write(&bad, &glb[..glb.len() - 20]).unwrap();
        let e = read_mesh(&bad).unwrap_err().to_string();
        assert!(e.contains("bad.glb"), "{e}");
        let e = read_mesh(&dir.path().join("x.stl"))
            .unwrap_err()
            .to_string();
        assert!(e.contains(".gltf"), "{e}");
    }
}

mod city_models {
    use std::path::Path;

    use roadsight::grid::{OccupancySpace, SpaceSpec};
    use roadsight::site::cityjson::read_cityjson;
    use roadsight::site::terrain::{Ground, Part, from_meshes};

    fn block() -> std::path::PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/cityjson/block.city.json")
    }

    fn volume(mesh: &roadsight::site::mesh::Mesh) -> f64 {
        let spec = SpaceSpec {
            min: [121_000.0 - 0.0, 487_000.0 - 0.0, -0.5],
            max: [121_040.0, 487_020.0, 20.0],
            voxel_m: 0.25,
        };
        let mut s = OccupancySpace::empty(spec).unwrap();
        mesh.fill_solid(&mut s);
        s.weighted_count() as f64 * 0.25f64.powi(3)
    }

    #[test]
    fn the_transform_lods_and_classes_are_applied() {
        let m = read_cityjson(&block(), None).unwrap();
        assert_eq!(m.version, "2.0");
        assert!(m.crs.as_deref().unwrap().ends_with("7415"));
        // The bench is a template only.
        assert_eq!(m.skipped, 1);
        let kinds: Vec<(&str, &str, u8)> = m
            .objects
            .iter()
            .map(|o| (o.id.as_str(), o.lod.as_str(), o.class()))
            .collect();
        assert_eq!(
            kinds,
            [
                ("b1", "2.2", 6),
                ("b2", "1.2", 6),
                ("street", "1", 11),
                ("terrain", "1", 2)
            ]
        );
        let b1 = &m.objects[0];
        assert!(b1.solid && b1.mesh.is_closed());
        // Integers times 0.001 plus the translation.
        let zmax = b1.mesh.vertices.iter().map(|v| v[2]).fold(0.0, f64::max);
        assert!((zmax - 12.0).abs() < 1e-9);
        assert!(
            b1.mesh
                .vertices
                .iter()
                .any(|v| (v[0] - 121_010.0).abs() < 1e-9 && (v[1] - 487_005.0).abs() < 1e-9)
        );
        // LOD2: 10 x 10 x 8 walls and a 4 m gable: 1000 m3; LOD1: 10 x 10 x 9.
        let v2 = volume(&b1.mesh);
        assert!((v2 - 1000.0).abs() < 1.0, "{v2}");
        let lod1 = read_cityjson(&block(), Some(1.3)).unwrap();
        assert_eq!(lod1.objects[0].lod, "1.2");
        let v1 = volume(&lod1.objects[0].mesh);
        assert!((v1 - 900.0).abs() < 1.0, "{v1}");
        let v_b2 = volume(&m.objects[1].mesh);
        assert!((v_b2 - 1200.0).abs() < 1.0, "{v_b2}");
        let e = read_cityjson(&block(), Some(0.5)).unwrap_err().to_string();
        assert!(e.contains("--lod"), "{e}");
    }

    #[test]
    fn a_site_from_the_model_keeps_the_tin_as_ground() {
        let m = read_cityjson(&block(), None).unwrap();
        let parts: Vec<Part<'_>> = m
            .objects
            .iter()
            .map(|o| Part {
                mesh: &o.mesh,
                class: o.class(),
            })
            .collect();
        let crop = ([121_000.0 - 5.0, 487_000.0 - 5.0], [121_035.0, 487_015.0]);
        let s = from_meshes(&parts, &Ground::None, 0.5, Some(crop)).unwrap();
        assert_eq!(s.points.len(), s.classes.len());
        assert!(
            s.points
                .iter()
                .all(|p| p[0] >= crop.0[0] && p[0] <= crop.1[0] && p[1] <= crop.1[1])
        );
        for class in [2, 6, 11] {
            assert!(s.classes.contains(&class), "class {class}");
        }
        assert_eq!(s.buildings.len(), 2);
        assert!((s.buildings[0].0 - 100.0).abs() < 1e-6 && (s.buildings[0].1 - 12.0).abs() < 1e-9);
        assert!((s.buildings[1].0 - 80.0).abs() < 1e-6);
        // A flat ground at 2 m instead; a LAS ground class; a crop with nothing in it.
        let flat = from_meshes(
            &parts[..2],
            &Ground::parse("flat:2").unwrap(),
            0.5,
            Some(crop),
        )
        .unwrap();
        let ground: Vec<_> = flat
            .points
            .iter()
            .zip(&flat.classes)
            .filter(|(_, c)| **c == 2)
            .collect();
        assert_eq!(ground.len(), 81 * 41);
        assert!(ground.iter().all(|(p, _)| p[2] == 2.0));
        let dir = tempfile::tempdir().unwrap();
        let las = dir.path().join("ground.laz");
        roadsight::map::write_map(
            &las,
            &[[121_001.0, 487_001.0, 0.3], [121_002.0, 487_001.0, 9.0]],
            Some(&[2, 5]),
        )
        .unwrap();
        let g = from_meshes(
            &parts[..1],
            &Ground::parse(las.to_str().unwrap()).unwrap(),
            0.5,
            Some(crop),
        )
        .unwrap();
        assert_eq!(g.classes.iter().filter(|&&c| c == 2).count(), 1);
        let e = from_meshes(&parts, &Ground::None, 0.5, Some(([0.0, 0.0], [1.0, 1.0])))
            .unwrap_err()
            .to_string();
        assert!(e.contains("--bbox"), "{e}");
        assert!(Ground::parse("flat:x").is_err());
    }

    #[test]
    fn malformed_city_models_name_the_problem() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("c.json");
        let cases = [
            ("{", "line 1"),
            (r#"{"type":"FeatureCollection"}"#, "not a CityJSON"),
            (r#"{"type":"CityJSON","version":"3.0"}"#, "3.0"),
            (
                r#"{"type":"CityJSON","version":"2.0","CityObjects":{},"vertices":[]}"#,
                "transform",
            ),
            (
                r#"{"type":"CityJSON","version":"2.0","transform":{"scale":[1,1],"translate":[0,0,0]},"CityObjects":{},"vertices":[]}"#,
                "transform.scale",
            ),
            (
                r#"{"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},"CityObjects":{"a":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"1","boundaries":[[[0,1,9]]]}]}},"vertices":[[0,0,0],[1,0,0],[0,1,0]]}"#,
                "vertex 9",
            ),
            (
                r#"{"type":"CityJSON","version":"2.0","transform":{"scale":[1,1,1],"translate":[0,0,0]},"CityObjects":{},"vertices":[[0,0]]}"#,
                "vertex 0",
            ),
        ];
        for (text, want) in cases {
            std::fs::write(&f, text).unwrap();
            let e = read_cityjson(&f, None).unwrap_err().to_string();
            assert!(e.contains("c.json") && e.contains(want), "{text}: {e}");
        }
    }
}

#[test]
fn a_road_that_crosses_the_crop_is_clipped_to_it_not_dropped() {
    // One segment from x = -300 to 300 m, both nodes far outside the 50 m crop.
    let node = |id: i64, x: f64, y: f64| {
        let [lon, lat] = ORIGIN.to_wgs84(x, y);
        format!("<node id=\"{id}\" lat=\"{lat:.10}\" lon=\"{lon:.10}\"/>\n")
    };
    let mut s = String::from("<?xml version=\"1.0\"?>\n<osm version=\"0.6\">\n");
    s += &node(1, -300.0, 10.0);
    s += &node(2, 300.0, 10.0);
    s += &node(3, 0.0, 0.0);
    s += "<node id=\"4\" lat=\"60.17\" lon=\"24.94\"><tag k=\"highway\" v=\"street_lamp\"/></node>\n";
    s += "<way id=\"10\"><nd ref=\"1\"/><nd ref=\"2\"/><tag k=\"highway\" v=\"residential\"/></way>\n";
    s += "</osm>\n";
    let osm = read_xml(&s, Path::new("long.osm")).unwrap();
    let opts = SiteOptions {
        origin: ORIGIN,
        radius_m: 50.0,
        spacing_m: 0.5,
    };
    let site = from_osm(&osm, &opts).unwrap();
    assert_eq!(site.roads.len(), 1, "{:?}", site.roads);
    let road = &site.roads[0];
    assert!(
        road.iter()
            .all(|p| p[0].abs() <= 50.0 + 1e-9 && p[1].abs() <= 50.0 + 1e-9)
    );
    // 100 m of the crop, 2 lanes of 3.25 m.
    let area = roadsight::objective::coverage::ring_area(road).abs();
    assert!((area - 100.0 * 6.5).abs() < 0.5, "{area}");
}
