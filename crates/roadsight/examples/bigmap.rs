//! Writes a large map for read and voxelisation benchmarks: the sample intersection resampled
//! to N points (default 10 M) with a seeded jitter, as the file named on the command line.
//!
//! `cargo run --release -p roadsight --example bigmap -- /tmp/big.laz 10000000`
use rand::{RngExt, SeedableRng};

fn main() -> roadsight::Result<()> {
    let mut args = std::env::args().skip(1);
    let out = args.next().unwrap_or_else(|| "big.laz".into());
    let n: usize = args
        .next()
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000_000);
    let site = roadsight::synth::intersection(1);
    let mut rng = rand_pcg::Pcg64::seed_from_u64(1);
    let points: Vec<[f64; 3]> = (0..n)
        .map(|i| {
            let p = site.points[i % site.points.len()];
            [
                p[0] + rng.random_range(-0.1..0.1),
                p[1] + rng.random_range(-0.1..0.1),
                p[2] + rng.random_range(-0.05..0.05),
            ]
        })
        .collect();
    let classes: Vec<u8> = (0..n)
        .map(|i| site.classification[i % site.classification.len()])
        .collect();
    roadsight::map::write_map(&out, &points, Some(&classes))?;
    println!("wrote {n} points to {out}");
    Ok(())
}
