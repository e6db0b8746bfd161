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
        for i in 0..8 {
            // Half of them level (the fan walk), half tilted (the packet walk).
            let level = i % 2 == 0;
            let pose = Pose {
                x: rng.random_range(-35.0..35.0),
                y: rng.random_range(-15.0..15.0),
                z: if i == 2 {
                    4.6
                } else {
                    rng.random_range(1.0..8.0)
                },
                roll_deg: if level {
                    0.0
                } else {
                    rng.random_range(-10.0..10.0)
                },
                pitch_deg: if level {
                    0.0
                } else {
                    rng.random_range(-10.0..10.0)
                },
                yaw_deg: if i == 4 {
                    0.0
                } else {
                    rng.random_range(-180.0..180.0)
                },
            };
            let a = plain.evaluate(&[(&p40, pose)]);
            let b = auto.evaluate(&[(&p40, pose)]);
            assert_eq!(a, b, "{metric:?} {pose:?}");
        }
    }
}

#[test]
fn a_lidar_of_many_channels_gets_the_plain_walks_lo_on_the_sample_site() {
    // 128 channels: above fan::MAX_SIMD_CHANNELS, so the layer walk runs on every CPU.
    use roadsight::objective::Kernel;
    let (space, _) = site_space([0.0; 3]);
    let vls = Beams::new(&preset("vls128").unwrap());
    for metric in [Metric::Lo, Metric::Surface] {
        let plain = Evaluator::new(&space, Traversal::Exact, metric).with_kernel(Kernel::Plain);
        for pose in [Pose::at(-8.6, -9.6, 4.5), Pose::at(20.3, 7.1, 2.2)] {
            let pose = Pose {
                yaw_deg: 17.0,
                ..pose
            };
            let a = plain.evaluate(&[(&vls, pose)]);
            let b = plain.with_kernel(Kernel::Auto).evaluate(&[(&vls, pose)]);
            assert_eq!(a, b, "{metric:?} {pose:?}");
        }
    }
}

#[test]
fn the_fan_walk_matches_the_plain_walk_on_random_grids() {
    use std::path::Path;

    use rand::{RngExt, SeedableRng};
    use roadsight::objective::Kernel;
    use roadsight::sensor::SensorModel;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(11);
    let text = "name='t'\nkind='spinning_lidar'\nrange_m=9\nmin_range_m=0.7\nhorizontal_resolution_deg=3\n\
                elevations_deg=[-60, -30, -10, -2, 0, 0.5, 3, 20, 45, 89]\n";
    let beams = Beams::new(&SensorModel::from_toml_str(text, Path::new("t.toml")).unwrap());
    for case in 0..60 {
        let dims = [
            rng.random_range(4..30usize),
            rng.random_range(4..30usize),
            rng.random_range(2..40usize),
        ];
        let spec = SpaceSpec {
            min: [0.0; 3],
            max: [
                dims[0] as f64 * 0.4,
                dims[1] as f64 * 0.4,
                dims[2] as f64 * 0.4,
            ],
            voxel_m: 0.4,
        };
        let mut space = OccupancySpace::empty(spec).unwrap();
        let density = rng.random_range(0.0..0.2);
        for i in 0..dims[0] {
            for j in 0..dims[1] {
                for k in 0..dims[2] {
                    if k == 0 || rng.random_bool(density) {
                        space.set_weighted([i, j, k]);
                    }
                }
            }
        }
        let pose = Pose {
            x: rng.random_range(0.0..spec.max[0]),
            y: rng.random_range(0.0..spec.max[1]),
            z: rng.random_range(0.0..spec.max[2]),
            yaw_deg: rng.random_range(-180.0..180.0),
            ..Pose::default()
        };
        for metric in [Metric::Lo, Metric::Surface] {
            let plain = Evaluator::new(&space, Traversal::Exact, metric).with_kernel(Kernel::Plain);
            let a = plain.evaluate(&[(&beams, pose)]);
            let b = plain.with_kernel(Kernel::Auto).evaluate(&[(&beams, pose)]);
            assert_eq!(a, b, "case {case} {metric:?} {pose:?} dims {dims:?}");
        }
    }
}

#[test]
fn the_packet_walk_and_its_horizon_match_the_plain_walk_on_random_grids() {
    // Tilted poses take the packet walk (where the CPU has AVX2 or AVX-512), whose beams stop
    // where the horizon table says they can meet nothing more: walls of random heights give it
    // something to cut, sensors outside the grid included.
    use std::path::Path;

    use rand::{RngExt, SeedableRng};
    use roadsight::objective::Kernel;
    use roadsight::sensor::SensorModel;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(13);
    let text = "name='t'\nkind='spinning_lidar'\nrange_m=30\nmin_range_m=0.7\nhorizontal_resolution_deg=3\n\
                elevations_deg=[-60, -30, -10, -2, 0, 0.5, 3, 20, 45, 89]\n";
    let beams = Beams::new(&SensorModel::from_toml_str(text, Path::new("t.toml")).unwrap());
    for case in 0..60 {
        let dims = [
            rng.random_range(4..40usize),
            rng.random_range(4..40usize),
            rng.random_range(2..40usize),
        ];
        let spec = SpaceSpec {
            min: [0.0; 3],
            max: dims.map(|d| d as f64 * 0.4),
            voxel_m: 0.4,
        };
        let mut space = OccupancySpace::empty(spec).unwrap();
        let density = rng.random_range(0.0..0.02);
        for i in 0..dims[0] {
            for j in 0..dims[1] {
                let wall = if rng.random_bool(0.05) {
                    rng.random_range(0..dims[2])
                } else {
                    0
                };
                for k in 0..dims[2] {
                    if (k == 0 && rng.random_bool(0.9))
                        || (k > 0 && k <= wall)
                        || rng.random_bool(density)
                    {
                        space.set_weighted([i, j, k]);
                    }
                }
            }
        }
        let pose = Pose {
            x: rng.random_range(-1.0..spec.max[0] + 1.0),
            y: rng.random_range(-1.0..spec.max[1] + 1.0),
            z: rng.random_range(0.0..spec.max[2] + 1.0),
            roll_deg: rng.random_range(-15.0..15.0),
            pitch_deg: rng.random_range(-15.0..15.0),
            yaw_deg: rng.random_range(-180.0..180.0),
        };
        for metric in [Metric::Lo, Metric::Surface] {
            let plain = Evaluator::new(&space, Traversal::Exact, metric).with_kernel(Kernel::Plain);
            let a = plain.evaluate(&[(&beams, pose)]);
            let b = plain.with_kernel(Kernel::Auto).evaluate(&[(&beams, pose)]);
            assert_eq!(a, b, "case {case} {metric:?} {pose:?} dims {dims:?}");
        }
    }
}
