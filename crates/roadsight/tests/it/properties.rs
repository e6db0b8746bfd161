//! Invariants over the sample-like synthetic site.

use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::objective::{Beams, Evaluator, Metric};
use roadsight::raycast::Traversal;
use roadsight::sensor::{Pose, preset};

fn site_space(shift: [f64; 3]) -> (OccupancySpace, Vec<[f64; 3]>) {
    let site = roadsight::synth::intersection(1);
    let points: Vec<[f64; 3]> = site
        .points
        .iter()
        .map(|p| [p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]])
        .collect();
    let spec = SpaceSpec {
        min: [-40.0 + shift[0], -20.0 + shift[1], -1.0 + shift[2]],
        max: [40.0 + shift[0], 20.0 + shift[1], 9.0 + shift[2]],
        voxel_m: 0.4,
    };
    (OccupancySpace::from_points(spec, &points).unwrap(), points)
}

#[test]
fn adding_a_sensor_never_lowers_lo() {
    let (space, _) = site_space([0.0; 3]);
    let vlp = Beams::new(&preset("vlp16").unwrap());
    let poses = [
        Pose::at(-8.6, -9.6, 4.5),
        Pose {
            pitch_deg: 8.0,
            yaw_deg: 30.0,
            ..Pose::at(8.6, 9.6, 4.7)
        },
        Pose {
            roll_deg: -4.0,
            ..Pose::at(20.0, -10.0, 3.0)
        },
        Pose::at(-30.0, 0.0, 6.0),
    ];
    for metric in [Metric::Lo, Metric::Surface] {
        let eval = Evaluator::new(&space, Traversal::Exact, metric);
        let mut last = 0;
        for n in 1..=poses.len() {
            let set: Vec<_> = poses[..n].iter().map(|p| (&vlp, *p)).collect();
            let r = eval.evaluate(&set);
            assert!(r.total >= last, "{metric:?}: {} < {last}", r.total);
            assert!(r.total >= *r.alone.iter().max().unwrap());
            assert!(r.total <= r.alone.iter().sum());
            last = r.total;
        }
    }
}

#[test]
fn lo_is_unchanged_when_scene_and_sensors_move_by_whole_voxels() {
    let vlp = Beams::new(&preset("vlp16").unwrap());
    // Whole voxels of 0.4 m in binary floating point: shifts that keep every point's voxel.
    let shift = [0.4 * 25.0, -0.4 * 10.0, 0.4 * 5.0];
    let (a, _) = site_space([0.0; 3]);
    let (b, _) = site_space(shift);
    assert_eq!(a.weighted_count(), b.weighted_count());
    for t in [Traversal::Exact, Traversal::Bresenham] {
        let pa = Pose {
            pitch_deg: 3.0,
            ..Pose::at(-8.6, -9.6, 4.5)
        };
        let pb = Pose {
            x: pa.x + shift[0],
            y: pa.y + shift[1],
            z: pa.z + shift[2],
            ..pa
        };
        let la = Evaluator::new(&a, t, Metric::Lo)
            .evaluate(&[(&vlp, pa)])
            .total;
        let lb = Evaluator::new(&b, t, Metric::Lo)
            .evaluate(&[(&vlp, pb)])
            .total;
        // Rounding of the shifted coordinates may move a grazing beam by one voxel; nothing more.
        let diff = la.abs_diff(lb) as f64 / la as f64;
        assert!(diff < 1e-3, "{t:?}: {la} vs {lb}");
    }
}

#[test]
fn results_are_identical_across_thread_counts() {
    let (space, _) = site_space([0.0; 3]);
    let p40 = Beams::new(&preset("pandar40p").unwrap());
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let fixed = eval.union_of(&[(&p40, Pose::at(-8.6, -9.6, 4.5))]);
    let poses: Vec<Pose> = (0..6)
        .map(|i| Pose::at(-30.0 + 10.0 * i as f64, 9.6, 4.5))
        .collect();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let a = one.install(|| eval.score_all(&fixed, &p40, &poses));
    let b = two.install(|| eval.score_all(&fixed, &p40, &poses));
    assert_eq!(a, b);
}

#[test]
fn every_kernel_gives_the_plain_walks_lo_on_the_sample_site() {
    use rand::{RngExt, SeedableRng};
    use roadsight::objective::Kernel;
    let (space, _) = site_space([0.0; 3]);
    let p40 = Beams::new(&preset("pandar40p").unwrap());
    let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
    for metric in [Metric::Lo, Metric::Surface] {
        let plain = Evaluator::new(&space, Traversal::Exact, metric).with_kernel(Kernel::Plain);
        let auto = plain.with_kernel(Kernel::Auto);
        for _ in 0..4 {
            let pose = Pose {
                x: rng.random_range(-35.0..35.0),
                y: rng.random_range(-15.0..15.0),
                z: rng.random_range(1.0..8.0),
                roll_deg: rng.random_range(-10.0..10.0),
                pitch_deg: rng.random_range(-10.0..10.0),
                yaw_deg: rng.random_range(-180.0..180.0),
            };
            let a = plain.evaluate(&[(&p40, pose)]);
            let b = auto.evaluate(&[(&p40, pose)]);
            assert_eq!(a, b, "{metric:?} {pose:?}");
        }
    }
}
