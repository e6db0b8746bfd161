//! Simulated scans: points on their beams, hidden road users without points, and the labels'
//! counts equal to `road_users_seen`'s.

use std::path::Path;

use roadsight::jobs::simulate::{Layout, Noise, Scan, SimulateOpts, scan_frame, simulate};
use roadsight::jobs::{Ctx, Silent};
use roadsight::objective::{Beams, Evaluator, Metric};
use roadsight::raycast::{Kernel, Traversal};
use roadsight::scenario::Scenario;
use roadsight::sensor::preset;
use roadsight::traffic::seen::{self, SeenBuffers};

fn example() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/intersection/traffic.toml")
}

/// The float32 values of a file, `stride` a point, from byte `from`.
fn floats(bytes: &[u8], from: usize, stride: usize) -> Vec<Vec<f32>> {
    bytes[from..]
        .chunks_exact(4 * stride)
        .map(|c| {
            c.chunks_exact(4)
                .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                .collect()
        })
        .collect()
}

/// Every point lies on a beam, in beam order (each beam gives at most one point), within
/// 1e-4 m of its line; returns how many beams gave none.
fn on_beams(points: &[[f64; 3]], beams: &Beams) -> usize {
    let mut b = 0;
    for (k, p) in points.iter().enumerate() {
        loop {
            assert!(
                b < beams.dirs.len(),
                "point {k} {p:?} lies on no beam after the last"
            );
            let d = beams.dirs[b];
            b += 1;
            let t = p[0] * d[0] + p[1] * d[1] + p[2] * d[2];
            let off = [p[0] - t * d[0], p[1] - t * d[1], p[2] - t * d[2]];
            if t > 0.0 && (off[0] * off[0] + off[1] * off[1] + off[2] * off[2]).sqrt() < 1e-4 {
                break;
            }
        }
    }
    beams.dirs.len() - points.len()
}

#[test]
fn the_written_points_lie_on_their_beams_and_the_labels_count_what_road_users_seen_counts()
-> roadsight::Result<()> {
    let sc = Scenario::from_file(example())?;
    let dir = tempfile::tempdir().unwrap();
    let ctx = Ctx::new(&Silent);
    for layout in [Layout::Kitti, Layout::Pcd, Layout::Opencood] {
        let out = dir.path().join(layout.name());
        let opts = SimulateOpts {
            frames: Some((40, 46)),
            every: 2,
            layout,
            noise_seed: None,
            map_points: false,
            resume: false,
        };
        simulate(&sc, &out, &opts, &ctx)?;
        let manifest: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join("manifest.json")).unwrap()).unwrap();
        assert_eq!(manifest["frames"], serde_json::json!([40, 42, 44]));
        let beams = Beams::new(&preset("pandar40p")?);
        let mut written = 0u64;
        for frame in [40, 42, 44] {
            let points: Vec<[f64; 3]> = match layout {
                Layout::Kitti => {
                    let bin = std::fs::read(out.join(format!("reference/velodyne/{frame:06}.bin")))
                        .unwrap();
                    floats(&bin, 0, 4)
                        .iter()
                        .map(|p| {
                            assert_eq!(p[3], 0.0, "intensity");
                            [f64::from(p[0]), f64::from(p[1]), f64::from(p[2])]
                        })
                        .collect()
                }
                Layout::Pcd | Layout::Opencood => {
                    let (file, fields) = if layout == Layout::Pcd {
                        (format!("reference/{frame:06}.pcd"), "x y z intensity label")
                    } else {
                        (format!("-1/{frame:06}.pcd"), "x y z rgb label")
                    };
                    let pcd = std::fs::read(out.join(file)).unwrap();
                    let at = pcd.windows(12).position(|w| w == b"DATA binary\n").unwrap() + 12;
                    let head = String::from_utf8_lossy(&pcd[..at]);
                    assert!(head.contains(&format!("FIELDS {fields}\n")), "{head}");
                    floats(&pcd, at, 5)
                        .iter()
                        .map(|p| [f64::from(p[0]), f64::from(p[1]), f64::from(p[2])])
                        .collect()
                }
            };
            written += points.len() as u64;
            let missed = on_beams(&points, &beams);
            assert!(
                missed > 0 && points.len() > 10_000,
                "{missed} beams hit nothing"
            );
        }
        assert_eq!(manifest["points"].as_u64(), Some(written));
    }
    // The labels' 16th field: road_users_seen's points on each box of the frame.
    let space = roadsight::jobs::evaluate::load(&sc, 4 << 30)?.0;
    let model = roadsight::jobs::traffic::load(&sc, &space)?.unwrap();
    let eval =
        Evaluator::new(&space, sc.traversal, Metric::RoadUsersSeen).with_traffic(Some(&model));
    let reference = &sc.sensors[0];
    let beams = Beams::new(&reference.model);
    let pose = sc.fixed_sensors(&space)?[0].2;
    let points = &eval.points_of(&[(&beams, pose)])[0];
    let scene = &model.scene;
    for frame in [40u64, 42, 44] {
        let f = scene
            .traffic
            .frames
            .iter()
            .position(|x| x.frame == frame)
            .unwrap();
        let text = std::fs::read_to_string(
            dir.path()
                .join(format!("kitti/reference/label_2/{frame:06}.txt")),
        )
        .unwrap();
        let from_labels: Vec<u64> = text
            .lines()
            .map(|l| l.split(' ').nth(15).unwrap().parse().unwrap())
            .collect();
        let from_metric: Vec<u64> = (scene.first_pair[f]..scene.first_pair[f + 1])
            .map(|p| u64::from(points[p]))
            .filter(|&n| n > 0)
            .collect();
        assert_eq!(from_labels, from_metric, "frame {frame}");
        assert!(!from_labels.is_empty());
    }
    Ok(())
}

#[test]
fn a_car_hidden_by_a_truck_has_no_points() -> roadsight::Result<()> {
    let space = roadsight::synth::bench_space()?;
    let beams = Beams::new(&preset("pandar40p")?);
    let traffic = super::traffic::hidden_car();
    let pose = super::traffic::REFERENCE;
    let mut bufs = seen::prepared(&space, Traversal::Exact, Kernel::Auto, &beams, &pose);
    let mut scan = Scan::default();
    let car = |scan: &Scan| scan.label.iter().filter(|&&l| l == 1).count();
    scan_frame(
        &traffic.frames[0].boxes,
        &beams,
        &pose,
        &mut bufs,
        &mut scan,
        None,
        None,
    );
    assert_eq!(car(&scan), 0, "hidden by the truck");
    assert!(scan.label.contains(&2), "the truck has points");
    assert!(
        scan.per_box[0].1 > 0,
        "the car would be reached without the truck"
    );
    scan_frame(
        &traffic.frames[1].boxes,
        &beams,
        &pose,
        &mut bufs,
        &mut scan,
        None,
        None,
    );
    assert!(
        car(&scan) >= 10,
        "seen once the truck has gone: {}",
        car(&scan)
    );
    Ok(())
}

#[test]
fn noise_and_dropout_are_seeded_and_of_the_models_size() -> roadsight::Result<()> {
    let space = roadsight::synth::bench_space()?;
    let mut model = preset("pandar40p")?;
    model.range_noise_m = 0.05;
    model.dropout = 0.1;
    let beams = Beams::new(&model);
    let pose = super::traffic::REFERENCE;
    let boxes = &super::traffic::hidden_car().frames[1].boxes;
    let mut bufs = seen::prepared(&space, Traversal::Exact, Kernel::Auto, &beams, &pose);
    let scan = |noise: Option<Noise>, bufs: &mut SeenBuffers| {
        let mut s = Scan::default();
        let mut noise = noise;
        scan_frame(boxes, &beams, &pose, bufs, &mut s, noise.as_mut(), None);
        s
    };
    let clean = scan(None, &mut bufs);
    let a = scan(Some(Noise::new(&model, 7, 3, 0)), &mut bufs);
    let b = scan(Some(Noise::new(&model, 7, 3, 0)), &mut bufs);
    let c = scan(Some(Noise::new(&model, 8, 3, 0)), &mut bufs);
    assert_eq!(a.xyz, b.xyz, "the same seed, the same scan");
    assert_ne!(a.xyz, c.xyz, "another seed, another scan");
    let kept = a.xyz.len() as f64 / clean.xyz.len() as f64;
    assert!(
        (kept - 0.9).abs() < 0.01,
        "{kept} of the returns kept, 0.9 asked"
    );
    // The kept points are the clean ones moved along their beams by about 5 cm.
    let norm = |p: &[f32; 3]| (p.iter().map(|v| f64::from(*v).powi(2)).sum::<f64>()).sqrt();
    let clean_by_dir: std::collections::HashMap<[i64; 3], f64> = clean
        .xyz
        .iter()
        .map(|p| {
            let r = norm(p);
            (
                [p[0], p[1], p[2]].map(|v| (f64::from(v) / r * 1e5).round() as i64),
                r,
            )
        })
        .collect();
    let mut dev = Vec::new();
    for p in &a.xyz {
        let r = norm(p);
        let key = [p[0], p[1], p[2]].map(|v| (f64::from(v) / r * 1e5).round() as i64);
        if let Some(r0) = clean_by_dir.get(&key) {
            dev.push(r - r0);
        }
    }
    assert!(dev.len() > a.xyz.len() / 2);
    let sd = (dev.iter().map(|d| d * d).sum::<f64>() / dev.len() as f64).sqrt();
    assert!((sd - 0.05).abs() < 0.005, "range noise {sd} m, 0.05 asked");
    Ok(())
}

#[test]
fn map_points_are_the_maps_own_points() -> roadsight::Result<()> {
    let sc = Scenario::from_file(example())?;
    let dir = tempfile::tempdir().unwrap();
    let opts = SimulateOpts {
        frames: Some((0, 1)),
        every: 1,
        layout: Layout::Pcd,
        noise_seed: None,
        map_points: true,
        resume: false,
    };
    simulate(&sc, dir.path(), &opts, &Ctx::new(&Silent))?;
    let pcd = std::fs::read(dir.path().join("reference/000000.pcd")).unwrap();
    let at = pcd.windows(12).position(|w| w == b"DATA binary\n").unwrap() + 12;
    let rows: Vec<Vec<u8>> = pcd[at..].chunks_exact(20).map(<[u8]>::to_vec).collect();
    let cloud = roadsight::map::read_map(&sc.map_path)?;
    let space = roadsight::jobs::evaluate::load(&sc, 4 << 30)?.0;
    let mut by_voxel: std::collections::HashMap<usize, Vec<[f64; 3]>> = Default::default();
    for p in &cloud.points {
        if let Some(v) = space.voxel_of(*p) {
            by_voxel.entry(space.index(v)).or_default().push(*p);
        }
    }
    let o = sc.fixed_sensors(&space)?[0].2;
    assert_eq!((o.roll_deg, o.pitch_deg, o.yaw_deg), (0.0, 0.0, 0.0));
    let mut statics = 0;
    for r in &rows {
        let f = |k: usize| f64::from(f32::from_le_bytes([r[k], r[k + 1], r[k + 2], r[k + 3]]));
        let label = u32::from_le_bytes([r[16], r[17], r[18], r[19]]);
        if label != 0 {
            continue;
        }
        statics += 1;
        // A level sensor: site = sensor frame + its position.
        let w = [f(0) + o.x, f(4) + o.y, f(8) + o.z];
        // Its voxel and the neighbours (a point on a face may round to either side in f32).
        let [a, b, c] = space.voxel_of(w).unwrap();
        let mut near = f64::INFINITY;
        for v in (0..27).map(|k| [a + k % 3, b + k / 3 % 3, c + k / 9].map(|x| x.saturating_sub(1)))
        {
            for p in by_voxel.get(&space.index(v)).into_iter().flatten() {
                let d =
                    ((p[0] - w[0]).powi(2) + (p[1] - w[1]).powi(2) + (p[2] - w[2]).powi(2)).sqrt();
                near = near.min(d);
            }
        }
        assert!(near < 1e-4, "{w:?} is {near} m from the nearest map point");
    }
    assert!(statics > 10_000);
    Ok(())
}
