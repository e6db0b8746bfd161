//! Scoring one lidar pose on a 400 x 180 x 25 grid of 0.4 m voxels.
#![allow(clippy::expect_used, clippy::unwrap_used)]
//!
//! The site is the synthetic sample intersection (`synth::intersection(1)`, the very points of
//! `examples/intersection/site.laz`). Point `ROADSIGHT_BENCH_MAP` at another map to use it
//! instead; the space is then the 160 x 72 x 10 m box around `ROADSIGHT_BENCH_CENTER`
//! ("x,y,z_ground", default the map's centre and lowest point), and the sensor stands 4.5 m
//! above that.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::objective::{Beams, Evaluator, Kernel, Metric, Scratch};
use roadsight::raycast::Traversal;
use roadsight::sensor::{Pose, preset};

fn site() -> (OccupancySpace, Pose) {
    match std::env::var_os("ROADSIGHT_BENCH_MAP") {
        None => {
            let space = roadsight::synth::bench_space().expect("sample space");
            let [x, y, z] = roadsight::synth::BENCH_SENSOR;
            (space, Pose::at(x, y, z))
        }
        Some(path) => {
            let cloud = roadsight::map::read_map(&path).expect("ROADSIGHT_BENCH_MAP must be a map");
            let b = cloud.bounds();
            let c: Vec<f64> = std::env::var("ROADSIGHT_BENCH_CENTER")
                .ok()
                .map(|s| s.split(',').filter_map(|v| v.trim().parse().ok()).collect())
                .unwrap_or_else(|| {
                    vec![
                        (b.min[0] + b.max[0]) / 2.0,
                        (b.min[1] + b.max[1]) / 2.0,
                        b.min[2],
                    ]
                });
            let spec = SpaceSpec {
                min: [c[0] - 80.0, c[1] - 36.0, c[2] - 0.5],
                max: [c[0] + 80.0, c[1] + 36.0, c[2] + 9.5],
                voxel_m: 0.4,
            };
            let space = OccupancySpace::from_points(spec, &cloud.points).expect("space");
            (space, Pose::at(c[0], c[1], c[2] + 4.5))
        }
    }
}

fn one_pose(c: &mut Criterion) {
    let (space, pose) = site();
    assert_eq!(space.dims(), [400, 180, 25]);
    let mut group = c.benchmark_group("pose");
    for (name, model) in [("pandar40p", "pandar40p"), ("vls128", "vls128")] {
        let beams = Beams::new(&preset(model).expect("preset"));
        group.throughput(Throughput::Elements(beams.dirs.len() as u64));
        for (metric, traversal, kernel, kname) in [
            (Metric::Lo, Traversal::Exact, Kernel::Plain, "plain"),
            (Metric::Lo, Traversal::Exact, Kernel::Auto, "fast"),
            (Metric::Surface, Traversal::Exact, Kernel::Plain, "plain"),
            (Metric::Surface, Traversal::Exact, Kernel::Auto, "fast"),
            (Metric::Lo, Traversal::Bresenham, Kernel::Plain, "plain"),
        ] {
            if name == "vls128" && (metric, traversal) != (Metric::Lo, Traversal::Exact) {
                continue;
            }
            let eval = Evaluator::new(&space, traversal, metric).with_kernel(kernel);
            let fixed = eval.union_of(&[]);
            let mut scratch = Scratch::new(&space);
            group.bench_function(
                format!("{name}/{}/{}/{kname}", metric.name(), traversal.name()),
                |b| b.iter(|| eval.score_with(&fixed, &beams, &pose, &mut scratch)),
            );
        }
    }
    // A tilted pose: the fan walk does not apply, the packet walk does.
    let tilted = Pose {
        roll_deg: 3.0,
        pitch_deg: -4.0,
        yaw_deg: 30.0,
        ..pose
    };
    let beams = Beams::new(&preset("pandar40p").expect("preset"));
    group.throughput(Throughput::Elements(beams.dirs.len() as u64));
    for (kernel, kname) in [(Kernel::Plain, "plain"), (Kernel::Auto, "fast")] {
        let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo).with_kernel(kernel);
        let fixed = eval.union_of(&[]);
        let mut scratch = Scratch::new(&space);
        group.bench_function(format!("pandar40p-tilted/lo/exact/{kname}"), |b| {
            b.iter(|| eval.score_with(&fixed, &beams, &tilted, &mut scratch))
        });
    }
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = one_pose
}
criterion_main!(benches);
