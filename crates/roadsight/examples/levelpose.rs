//! Scores the benches' level Pandar40P pose on the sample site three times with the fastest
//! kernel, for counting the walk's instructions (`lo` by default, or `surface`; `tilted` for the
//! benches' tilted pose, roll 3, pitch -4, yaw 30 degrees, which takes the packet walk):
//!
//! `cargo build --release -p roadsight --example levelpose`
//! `valgrind --tool=cachegrind --cache-sim=no target/release/examples/levelpose [lo|surface] [tilted]`
use roadsight::objective::{Beams, Evaluator, Kernel, Metric, Scratch};
use roadsight::raycast::Traversal;
use roadsight::sensor::{Pose, preset};

fn main() -> roadsight::Result<()> {
    let metric = match std::env::args().nth(1).as_deref() {
        Some("surface") => Metric::Surface,
        _ => Metric::Lo,
    };
    let space = roadsight::synth::bench_space()?;
    let beams = Beams::new(&preset("pandar40p")?);
    let [x, y, z] = roadsight::synth::BENCH_SENSOR;
    let pose = if std::env::args().nth(2).as_deref() == Some("tilted") {
        Pose {
            roll_deg: 3.0,
            pitch_deg: -4.0,
            yaw_deg: 30.0,
            ..Pose::at(x, y, z)
        }
    } else {
        Pose::at(x, y, z)
    };
    let eval = Evaluator::new(&space, Traversal::Exact, metric).with_kernel(Kernel::Auto);
    let fixed = eval.union_of(&[]);
    let mut scratch = Scratch::new(&space);
    for _ in 0..3 {
        let score = eval.score_with(&fixed, &beams, &pose, &mut scratch);
        println!("{} {}", metric.name(), score.alone);
    }
    Ok(())
}
