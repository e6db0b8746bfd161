//! Statistics of one Pandar40P pose's beam walks on the sample site: voxels per beam, the share
//! of beams that hit, and how busy the lanes of 8-beam packets would be.
//!
//! `cargo run --release -p roadsight --example walkstats`
use roadsight::objective::Beams;
use roadsight::raycast::{Ray, exact};
use roadsight::sensor::{Pose, preset};

fn main() -> roadsight::Result<()> {
    let space = roadsight::synth::bench_space()?;
    let beams = Beams::new(&preset("pandar40p")?);
    let [x, y, z] = roadsight::synth::BENCH_SENSOR;
    let pose = Pose::at(x, y, z);
    let (min, v) = (space.spec().min, space.voxel_m());
    let o = [
        (pose.x - min[0]) / v,
        (pose.y - min[1]) / v,
        (pose.z - min[2]) / v,
    ];
    let (mut voxels, mut hits, mut hit_voxels, mut iters) = (0usize, 0usize, 0usize, 0usize);
    let mut path = Vec::new();
    for chunk in beams.dirs.chunks(8) {
        let mut longest = 0;
        for d in chunk {
            let ray = Ray {
                origin: o,
                dir: *d,
                t_max: 200.0 / 0.4,
                t_min_hit: 0.5 / 0.4,
            };
            let h = exact::walk(&space, &ray, &mut path);
            voxels += path.len();
            longest = longest.max(path.len());
            if h.is_some() {
                hits += 1;
                hit_voxels += path.len();
            }
        }
        iters += longest;
    }
    let n = beams.dirs.len() as f64;
    println!(
        "beams {n}, voxels/beam {:.1}, hit fraction {:.3}, voxels/hitting beam {:.1}, \
         8-lane packet utilisation {:.3}",
        voxels as f64 / n,
        hits as f64 / n,
        hit_voxels as f64 / hits as f64,
        voxels as f64 / (8 * iters) as f64
    );
    Ok(())
}
