//! Statistics of one pose's beam walks on the sample site: steps per beam, hits.
use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::objective::Beams;
use roadsight::raycast::{Ray, column, exact};
use roadsight::sensor::{Pose, preset};

fn main() -> roadsight::Result<()> {
    let points = roadsight::synth::intersection(1).points;
    let spec = SpaceSpec { min: [-80.0, -36.0, -1.0], max: [80.0, 36.0, 9.0], voxel_m: 0.4 };
    let space = OccupancySpace::from_points(spec, &points)?;
    let beams = Beams::new(&preset("pandar40p")?);
    let pose = Pose::at(-8.6, -9.6, 4.5);
    let o = [(pose.x + 80.0) / 0.4, (pose.y + 36.0) / 0.4, (pose.z + 1.0) / 0.4];
    let (mut voxels, mut cols, mut hits, mut hit_voxels) = (0usize, 0usize, 0usize, 0usize);
    let mut path = Vec::new();
    let mut runs = Vec::new();
    for d in &beams.dirs {
        let ray = Ray { origin: o, dir: *d, t_max: 500.0, t_min_hit: 1.25 };
        let h = exact::walk(&space, &ray, &mut path);
        column::walk(&space, &ray, &mut runs);
        voxels += path.len();
        cols += runs.len();
        if h.is_some() {
            hits += 1;
            hit_voxels += path.len();
        }
    }
    let n = beams.dirs.len() as f64;
    let mut iters = 0usize;
    let mut lane_steps = 0usize;
    for chunk in beams.dirs.chunks(8) {
        let lens: Vec<usize> = chunk.iter().map(|d| {
            let ray = Ray { origin: o, dir: *d, t_max: 500.0, t_min_hit: 1.25 };
            exact::walk(&space, &ray, &mut path);
            path.len()
        }).collect();
        iters += lens.iter().max().unwrap();
        lane_steps += lens.iter().sum::<usize>();
    }
    println!("packet iterations {iters}, lane utilisation {:.3}", lane_steps as f64 / (8 * iters) as f64);
    for round in 0..3 {
        let t = std::time::Instant::now();
        let mut c = 0usize;
        for d in &beams.dirs {
            let ray = Ray { origin: o, dir: *d, t_max: 500.0, t_min_hit: 1.25 };
            c += exact::walk(&space, &ray, &mut path).is_some() as usize;
        }
        let te = t.elapsed();
        let t = std::time::Instant::now();
        for d in &beams.dirs {
            let ray = Ray { origin: o, dir: *d, t_max: 500.0, t_min_hit: 1.25 };
            c += column::walk(&space, &ray, &mut runs).is_some() as usize;
        }
        println!("round {round}: exact {:?}, column {:?} ({c})", te, t.elapsed());
    }
    let eval = roadsight::objective::Evaluator::new(&space, roadsight::raycast::Traversal::Exact, roadsight::objective::Metric::Lo);
    for k in [roadsight::objective::Kernel::Plain, roadsight::objective::Kernel::Auto] {
        let e = eval.with_kernel(k);
        let t = std::time::Instant::now();
        let r = e.evaluate(&[(&beams, pose)]);
        println!("{k:?}: evaluate {:?} lo {}", t.elapsed(), r.total);
    }
    if std::env::var_os("FAN_ONLY").is_some() {
        let e = eval.with_kernel(roadsight::objective::Kernel::Auto);
        let t = std::time::Instant::now();
        for _ in 0..5 { e.evaluate(&[(&beams, pose)]); }
        println!("fan only: {:?} per pose", t.elapsed() / 5);
    }
    println!("beams {n}, voxels/beam {:.1}, columns/beam {:.1}, hit fraction {:.3}, voxels/hitting beam {:.1}",
        voxels as f64 / n, cols as f64 / n, hits as f64 / n, hit_voxels as f64 / hits as f64);
    Ok(())
}
