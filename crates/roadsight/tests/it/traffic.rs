//! Road users: SUMO's FCD converted to boxes, and vehicles hiding one another on the synthetic
//! sample.

use std::path::{Path, PathBuf};

use roadsight::objective::{Beams, Evaluator, Fixed, Kernel, Metric, Scratch};
use roadsight::placement::greedy::{Constraints, lazy_greedy};
use roadsight::placement::sets::CoverageSets;
use roadsight::raycast::Traversal;
use roadsight::sensor::{Pose, preset};
use roadsight::traffic::fcd::{Coordinates, FcdSource, read_fcd, read_fcd_at};
use roadsight::traffic::{
    Class, Frame, RoadBox, Traffic, TrafficModel, TrafficSource, TrafficSpec,
};

fn spec() -> TrafficSpec {
    TrafficSpec {
        source: TrafficSource::Csv {
            path: PathBuf::from("t.csv"),
        },
        every: 1,
        class_weights: [1.0; 6],
        min_points: Class::ALL.map(Class::default_min_points),
    }
}

fn boxed(id: u32, class: Class, x: f64, y: f64, dims: [f64; 3], yaw: f64) -> RoadBox {
    RoadBox {
        id,
        class,
        x,
        y,
        z: 0.0,
        length_m: dims[0],
        width_m: dims[1],
        height_m: dims[2],
        yaw_deg: yaw,
    }
}

/// The sample's reference lidar sees a car 34 m down road A; in frame 0 a truck stands across
/// the line between them, in frame 1 it has driven on.
pub fn hidden_car() -> Traffic {
    let car = boxed(1, Class::Car, 25.0, -4.0, [4.5, 1.8, 1.5], 0.0);
    let across = boxed(2, Class::Truck, 10.0, -6.5, [10.0, 2.5, 3.5], 99.46);
    let gone = boxed(2, Class::Truck, 45.0, 4.0, [10.0, 2.5, 3.5], 0.0);
    Traffic {
        frames: vec![
            Frame {
                frame: 0,
                boxes: vec![car, across],
            },
            Frame {
                frame: 1,
                boxes: vec![car, gone],
            },
        ],
        ..Traffic::default()
    }
}

pub const REFERENCE: Pose = Pose {
    x: -8.6,
    y: -9.6,
    z: 4.5,
    roll_deg: 0.0,
    pitch_deg: 0.0,
    yaw_deg: 0.0,
};

#[test]
fn a_truck_hides_a_car_in_one_frame_and_not_the_next() -> roadsight::Result<()> {
    let space = roadsight::synth::bench_space()?;
    let model = TrafficModel::new(&space, hidden_car(), &spec());
    let lidar = Beams::new(&preset("pandar40p")?);
    for kernel in [Kernel::Auto, Kernel::Plain] {
        let eval = Evaluator::new(&space, Traversal::Exact, Metric::RoadUsersSeen)
            .with_kernel(kernel)
            .with_traffic(Some(&model));
        let points = eval.points_of(&[(&lidar, REFERENCE)]).remove(0);
        // Pairs: frame 0 car, truck; frame 1 car, truck.
        assert_eq!(points.len(), 4);
        assert_eq!(points[0], 0, "the hidden car got points: {points:?}");
        assert!(points[1] >= 50, "the truck across the road: {points:?}");
        assert!(points[2] >= 10, "the car in the open: {points:?}");
        let r = eval.evaluate(&[(&lidar, REFERENCE)]);
        let car_seen = usize::from(points[2] >= 10);
        let trucks_seen = usize::from(points[1] >= 10) + usize::from(points[3] >= 10);
        assert_eq!(r.total, car_seen + trucks_seen);
        assert_eq!(r.alone, vec![r.total]);
    }
    // The same scene without the truck in frame 0: the car is seen there too.
    let mut open = hidden_car();
    open.frames[0].boxes.truncate(1);
    let model = TrafficModel::new(&space, open, &spec());
    let eval =
        Evaluator::new(&space, Traversal::Exact, Metric::RoadUsersSeen).with_traffic(Some(&model));
    let points = eval.points_of(&[(&lidar, REFERENCE)]).remove(0);
    assert!(points[0] >= 10, "{points:?}");
    Ok(())
}

#[test]
fn a_second_sensor_adds_what_the_first_cannot_see() -> roadsight::Result<()> {
    let space = roadsight::synth::bench_space()?;
    let model = TrafficModel::new(&space, hidden_car(), &spec());
    let lidar = Beams::new(&preset("pandar40p")?);
    let eval =
        Evaluator::new(&space, Traversal::Exact, Metric::RoadUsersSeen).with_traffic(Some(&model));
    // Beyond the car, on the other side of road A: the truck of frame 0 no longer stands
    // between them.
    let other = Pose::at(40.0, 10.0, 4.5);
    let fixed = eval.union_of(&[(&lidar, REFERENCE)]);
    let mut scratch = Scratch::new(&space);
    let s = eval.score_with(&fixed, &lidar, &other, &mut scratch);
    let both = eval.evaluate(&[(&lidar, REFERENCE), (&lidar, other)]);
    assert_eq!(s.total, both.total);
    assert_eq!(s.gain, both.total - fixed.value);
    assert!(s.gain >= 1, "the second sensor sees the hidden car: {s:?}");
    // Its items are the pairs it brings to min_points beside the fixed one.
    let items = eval.items(&fixed, &lidar, &other, &mut scratch);
    assert!(items.contains(0), "{items:?}");
    Ok(())
}

#[test]
fn the_greedy_bound_on_pairs_holds_over_every_pair_of_candidates() -> roadsight::Result<()> {
    let space = roadsight::synth::bench_space()?;
    let model = TrafficModel::new(&space, hidden_car(), &spec());
    let lidar = Beams::new(&preset("pandar40p")?);
    let eval =
        Evaluator::new(&space, Traversal::Exact, Metric::RoadUsersSeen).with_traffic(Some(&model));
    let fixed = Fixed {
        voxels: roadsight::grid::BitGrid::new(space.voxel_count()),
        points: vec![0; model.scene.pairs()],
        value: 0,
    };
    let poses: Vec<Pose> = [
        (-8.6, -9.6),
        (40.0, 10.0),
        (10.0, 10.0),
        (-30.0, -9.5),
        (30.0, -10.0),
        (0.0, 12.0),
    ]
    .iter()
    .map(|&(x, y)| Pose::at(x, y, 4.5))
    .collect();
    let cands: Vec<(&Beams, Pose)> = poses.iter().map(|p| (&lidar, *p)).collect();
    let items = roadsight::placement::lo_items(&eval, &fixed, &cands, |_| {});
    let sets = CoverageSets::from_weighted_items(&items, |v| eval.item_weight(v));
    for k in 1..=2 {
        let sel = lazy_greedy(&sets, &Constraints::cardinality(poses.len(), k))?;
        // Every selection of k candidates, on the model the bound is of.
        let mut best = 0;
        for a in 0..poses.len() {
            for b in a..poses.len() {
                let chosen = if k == 1 {
                    vec![a]
                } else if a == b {
                    continue;
                } else {
                    vec![a, b]
                };
                let mut u = roaring::RoaringBitmap::new();
                for &c in &chosen {
                    u |= &items[c];
                }
                best = best.max(u.len());
            }
        }
        assert!(
            sel.value <= best && best as f64 <= sel.bound + 1e-9,
            "{sel:?} best {best}"
        );
        // The full rule (points of all sensors summed) sees at least the model's value.
        let placed: Vec<(&Beams, Pose)> = sel.chosen.iter().map(|&c| cands[c]).collect();
        assert!(eval.evaluate(&placed).total as u64 >= sel.value);
    }
    Ok(())
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write a test file");
    p
}

#[test]
fn fcd_becomes_boxes_from_the_front_bumper_and_the_heading() -> roadsight::Result<()> {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let net = write(
        dir.path(),
        "n.net.xml",
        r#"<?xml version="1.0" encoding="UTF-8"?>
<net version="1.20">
    <location netOffset="100.00,200.00" convBoundary="0,0,300,300" origBoundary="-100,-200,200,100" projParameter="!"/>
</net>
"#,
    );
    let routes = write(
        dir.path(),
        "r.rou.xml",
        r#"<routes>
    <vType id="van" vClass="delivery" length="6.00" width="2.10"/>
    <vType id="coach" vClass="coach" length="13.5" width="2.55" height="3.8"/>
</routes>
"#,
    );
    let fcd = write(
        dir.path(),
        "fcd.xml",
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fcd-export>
    <timestep time="0.00">
        <vehicle id="v0" x="110.00" y="205.00" angle="90.00" type="van" speed="10" pos="3" lane="e_0" slope="0"/>
        <person id="p0" x="100.00" y="200.00" angle="0.00" speed="1.2" pos="1" edge="e" slope="0"/>
    </timestep>
    <timestep time="0.10">
        <vehicle id="v0" x="111.00" y="205.00" angle="90.00" type="van" speed="10" pos="4" lane="e_0" slope="0"/>
        <vehicle id="bus1" x="150.00" y="150.00" angle="180.00" type="coach" speed="5" pos="4" lane="f_0" slope="0"/>
        <vehicle id="b0" x="90.00" y="200.00" angle="270.00" type="DEFAULT_BIKETYPE" speed="5" pos="4" lane="g_0" slope="0"/>
        <vehicle id="x0" x="90.00" y="190.00" angle="45.00" type="mystery" speed="5" pos="4" lane="g_0" slope="0"/>
    </timestep>
    <timestep time="0.20"/>
</fcd-export>
"#,
    );
    let src = FcdSource {
        path: fcd.clone(),
        coordinates: Coordinates::Net(net.clone()),
        vtypes: vec![routes.clone()],
    };
    let r = read_fcd(&src, None)?;
    let t = &r.traffic;
    assert_eq!(t.frames.len(), 3, "an empty time step is a frame too");
    assert_eq!(r.times, vec![0.0, 0.1, 0.2]);
    let v = t.frames[0].boxes[0];
    // Front bumper at (10, 5) heading east: the centre 3 m behind, yaw 0.
    assert_eq!((v.class, v.id), (Class::Car, 1));
    assert!(
        (v.x - 7.0).abs() < 1e-9 && (v.y - 5.0).abs() < 1e-9,
        "{v:?}"
    );
    assert_eq!((v.length_m, v.width_m, v.height_m), (6.0, 2.1, 1.5));
    assert!(v.yaw_deg.abs() < 1e-9);
    // A person heading north: yaw 90, centre half its length south of its front.
    let p = t.frames[0].boxes[1];
    assert_eq!(p.class, Class::Pedestrian);
    assert!((p.yaw_deg - 90.0).abs() < 1e-9);
    assert!(
        (p.y + 0.5 * 0.215).abs() < 1e-9 && p.x.abs() < 1e-9,
        "{p:?}"
    );
    let f1 = &t.frames[1].boxes;
    assert_eq!(f1[0].id, 1, "the same vehicle keeps its id");
    // The coach heading south (angle 180): yaw 270, its centre 6.75 m north of its front.
    let bus = f1[1];
    assert_eq!(bus.class, Class::Bus);
    assert!((bus.yaw_deg - 270.0).abs() < 1e-9);
    assert!(
        (bus.x - 50.0).abs() < 1e-9 && (bus.y - (-50.0 + 6.75)).abs() < 1e-9,
        "{bus:?}"
    );
    assert_eq!(bus.height_m, 3.8);
    assert_eq!(f1[2].class, Class::Bicycle);
    assert_eq!(f1[2].length_m, Class::Bicycle.default_dims()[0]);
    assert_eq!(f1[3].class, Class::Car);
    assert!(r.undeclared_types.contains("mystery"));
    // At 5 Hz only the first step of each 0.2 s tick is kept.
    let at5 = read_fcd_at(&src, None, Some(5.0))?;
    assert_eq!(
        at5.traffic
            .frames
            .iter()
            .map(|f| f.frame)
            .collect::<Vec<_>>(),
        vec![0, 1]
    );
    assert_eq!(at5.times, vec![0.0, 0.2]);

    // A UTM network: the same vehicle put at the Helsinki site's origin by its projection.
    let utm = write(
        dir.path(),
        "u.net.xml",
        r#"<net><location netOffset="-385000.00,-6672000.00" projParameter="+proj=utm +zone=35 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/></net>"#,
    );
    let fcd2 = write(
        dir.path(),
        "f2.xml",
        r#"<fcd-export><timestep time="0"><vehicle id="a" x="693.6638" y="177.1032" angle="90" type="van"/></timestep></fcd-export>"#,
    );
    let origin = roadsight::geo::Origin {
        lat: 60.17045,
        lon: 24.93985,
        height_m: 0.0,
    };
    let src2 = FcdSource {
        path: fcd2,
        coordinates: Coordinates::Net(utm),
        vtypes: vec![routes],
    };
    let b = read_fcd(&src2, Some(&origin))?.traffic.frames[0].boxes[0];
    assert!((b.x + 3.0).abs() < 0.01 && b.y.abs() < 0.01, "{b:?}");
    let e = match read_fcd(&src2, None) {
        Err(e) => e.to_string(),
        Ok(_) => "accepted".into(),
    };
    assert!(e.contains("[site] origin"), "{e}");
    Ok(())
}

#[test]
fn a_malformed_fcd_names_its_line() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let fcd = write(
        dir.path(),
        "fcd.xml",
        "<fcd-export>\n<timestep time=\"0\">\n<vehicle id=\"a\" x=\"1\" y=\"zz\" angle=\"0\"/>\n</timestep>\n</fcd-export>\n",
    );
    let src = FcdSource {
        path: fcd,
        coordinates: Coordinates::Geo,
        vtypes: vec![],
    };
    let origin = roadsight::geo::Origin {
        lat: 60.0,
        lon: 25.0,
        height_m: 0.0,
    };
    let e = match read_fcd(&src, Some(&origin)) {
        Err(e) => e.to_string(),
        Ok(_) => "accepted".into(),
    };
    assert!(e.contains("line 3") && e.contains("`y`"), "{e}");
}
