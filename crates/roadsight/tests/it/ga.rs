//! Kim et al.'s GA end to end on a site whose optimum is known.

use std::path::Path;

use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::objective::{Beams, Evaluator, Metric};
use roadsight::optimize::ga::{GaParams, Problem};
use roadsight::optimize::search::SearchSpace;
use roadsight::raycast::Traversal;
use roadsight::sensor::{Pose, SensorModel};

/// Two rooms of 10 x 10 m, 3 m high, joined by a 1 m door in the wall at x = 10 m; floor,
/// ceiling and walls weighted; 0.5 m voxels.
pub(crate) fn two_rooms() -> OccupancySpace {
    let spec = SpaceSpec {
        min: [0.0, 0.0, 0.0],
        max: [20.0, 10.0, 3.0],
        voxel_m: 0.5,
    };
    let mut s = OccupancySpace::empty(spec).unwrap();
    let [w, d, h] = s.dims();
    for i in 0..w {
        for j in 0..d {
            for k in 0..h {
                let outer = i == 0 || j == 0 || i == w - 1 || j == d - 1 || k == 0 || k == h - 1;
                let wall = i == 20 && !(9..11).contains(&j) && k < h - 1;
                if outer || wall {
                    s.set_weighted([i, j, k]);
                }
            }
        }
    }
    s
}

pub(crate) fn lidar() -> Beams {
    let text = "name='small'\nkind='spinning_lidar'\nrange_m=50\nhorizontal_resolution_deg=2\n\
                elevations_deg=[-30, -15, -5, 0, 5, 15, 30]\n";
    Beams::new(&SensorModel::from_toml_str(text, Path::new("small.toml")).unwrap())
}

fn search() -> SearchSpace {
    let t: toml::Table =
        toml::from_str("x = [0.75, 19.25]\ny = [0.75, 9.25]\nfixed = { z = 1.6 }").unwrap();
    SearchSpace::from_table(&t, "search").unwrap()
}

fn params(seed: u64) -> GaParams {
    GaParams {
        population: 30,
        generations: 25,
        seed,
        ..GaParams::default()
    }
}

#[test]
fn the_second_lidar_goes_into_the_room_the_reference_cannot_see() {
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let reference = Pose::at(5.1, 5.1, 1.6);
    let fixed = eval.union_of(&[(&beams, reference)]);
    let search = search();
    let problem = Problem {
        evaluator: eval,
        fixed: &fixed,
        beams: &beams,
        space: &search,
    };
    let r = problem.run(&params(1), |_, _| {});
    // In the second room, or in the wall's voxels beside it, which the sensor's own voxel
    // passes through (its beams reach both rooms from there).
    assert!(r.pose.x >= 10.0, "placed at {:?}", r.pose);
    assert_eq!(r.history.len(), 26);
    // The best never falls; the budget is counted.
    for w in r.history.windows(2) {
        assert!(w[1].best_lo >= w[0].best_lo);
    }
    // 2-opt walks more than the population alone: the whole neighbourhood (10 x 10 bits) of
    // the first best at least.
    assert!(r.evaluations >= 100, "{}", r.evaluations);
    assert!(r.evaluations + r.memo_hits >= 30 * 26);
    // Within 3 % of the best pose of a dense grid over the search space (the known optimum).
    let grid: Vec<Pose> = (0..38)
        .flat_map(|i| {
            (0..18).map(move |j| Pose::at(0.75 + 0.5 * i as f64, 0.75 + 0.5 * j as f64, 1.6))
        })
        .collect();
    let best = eval
        .score_all(&fixed, &beams, &grid)
        .iter()
        .map(|s| s.total)
        .max()
        .unwrap();
    assert!(
        r.lo as f64 >= 0.97 * best as f64,
        "GA {} vs grid optimum {best}",
        r.lo
    );
    // Random search at the same number of walked poses runs too (the baseline of `compare`).
    let (_, random_lo) = problem.random_search(r.evaluations, 99);
    assert!(random_lo > 0);
    // The GA's LO is the LO of the two together.
    let both = eval.evaluate(&[(&beams, reference), (&beams, r.pose)]);
    assert_eq!(both.total, r.lo);
}

#[test]
fn the_same_seed_gives_the_same_placement_on_1_and_2_threads() {
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let fixed = eval.union_of(&[(&beams, Pose::at(5.1, 5.1, 1.6))]);
    let search = search();
    let problem = Problem {
        evaluator: eval,
        fixed: &fixed,
        beams: &beams,
        space: &search,
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let a = one.install(|| problem.run(&params(7), |_, _| {}));
    let b = two.install(|| problem.run(&params(7), |_, _| {}));
    assert_eq!(a, b);
    let c = two.install(|| problem.run(&params(8), |_, _| {}));
    assert_ne!(a.history, c.history, "another seed, another run");
}

#[test]
fn results_per_seed_are_kept() {
    // Regression values: any change to the operators, the random stream or the walks shows here.
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let fixed = eval.union_of(&[(&beams, Pose::at(5.1, 5.1, 1.6))]);
    let search = search();
    let problem = Problem {
        evaluator: eval,
        fixed: &fixed,
        beams: &beams,
        space: &search,
    };
    let got: Vec<(usize, usize)> = (1..=3)
        .map(|seed| {
            let r = problem.run(&params(seed), |_, _| {});
            (r.lo, r.evaluations)
        })
        .collect();
    eprintln!("{got:?}");
    assert_eq!(got, REGRESSION);
}

const REGRESSION: [(usize, usize); 3] = [(3160, 865), (3164, 569), (3158, 895)];

#[test]
fn a_stopped_run_resumes_to_the_uninterrupted_result() {
    use roadsight::optimize::ga::{GaState, Outcome};
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let fixed = eval.union_of(&[(&beams, Pose::at(5.1, 5.1, 1.6))]);
    let search = search();
    let problem = Problem {
        evaluator: eval,
        fixed: &fixed,
        beams: &beams,
        space: &search,
    };
    let whole = problem.run(&params(3), |_, _| {});
    for stop_at in [0, 1, 7, 24] {
        let stopped =
            problem.run_resumable(&params(3), None, |_, _| {}, |s| s.generation < stop_at);
        let Outcome::Stopped(state) = stopped else {
            panic!("did not stop at {stop_at}")
        };
        assert_eq!(state.generation, stop_at);
        // Through a checkpoint file's JSON and back.
        let json = serde_json::to_string(&*state).unwrap();
        let state: GaState = serde_json::from_str(&json).unwrap();
        let Outcome::Done(resumed) =
            problem.run_resumable(&params(3), Some(state), |_, _| {}, |_| true)
        else {
            panic!("a resumed run stopped")
        };
        assert_eq!(resumed, whole, "stopped at {stop_at}");
    }
}
