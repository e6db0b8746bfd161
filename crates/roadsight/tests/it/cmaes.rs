//! CMA-ES placing lidars (`method = "cmaes"`) on the two-room site of the GA's tests, whose
//! optimum is known: the second room.

use roadsight::objective::{Evaluator, Metric};
use roadsight::optimize::cmaes::CmaesState;
use roadsight::optimize::ga::Problem;
use roadsight::optimize::pose_cmaes::{
    JointOutcome, JointSensor, PoseCmaes, PoseOutcome, place_joint, place_one,
};
use roadsight::optimize::search::SearchSpace;
use roadsight::raycast::Traversal;
use roadsight::sensor::Pose;

// The two rooms of 10 x 10 m joined by a door at x = 10 m, and the small lidar, of `ga.rs`.
use super::ga::{lidar, two_rooms};

fn search(extra: &str) -> SearchSpace {
    let t: toml::Table = toml::from_str(&format!(
        "x = [0.75, 19.25]\ny = [0.75, 9.25]\nfixed = {{ z = 1.6 }}\n{extra}"
    ))
    .unwrap();
    SearchSpace::from_table(&t, "search").unwrap()
}

fn params(evaluations: usize) -> PoseCmaes {
    PoseCmaes {
        evaluations,
        ..PoseCmaes::default()
    }
}

fn run(problem: &Problem<'_>, p: &PoseCmaes, seed: u64) -> roadsight::optimize::ga::GaResult {
    match place_one(problem, p, seed, None, |_, _| {}, |_| true) {
        PoseOutcome::Done(r) => r,
        PoseOutcome::Stopped(..) => panic!("stopped"),
    }
}

#[test]
fn cmaes_puts_the_second_lidar_in_the_room_the_reference_cannot_see() {
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let reference = Pose::at(5.1, 5.1, 1.6);
    let fixed = eval.union_of(&[(&beams, reference)]);
    let s = search("");
    let problem = Problem {
        evaluator: eval,
        fixed: &fixed,
        beams: &beams,
        space: &s,
    };
    let r = run(&problem, &params(400), 1);
    assert!(r.pose.x >= 10.0, "placed at {:?}", r.pose);
    assert_eq!(r.evaluations, 400, "the budget is used, exactly");
    assert!(!r.runs.is_empty());
    // Within 3 % of the best pose of a dense grid (the known optimum), as the GA's test asks.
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
        "CMA-ES {} vs grid optimum {best}",
        r.lo
    );
    // Its LO is the LO of the two together, and the best never falls.
    assert_eq!(
        eval.evaluate(&[(&beams, reference), (&beams, r.pose)])
            .total,
        r.lo
    );
    for w in r.history.windows(2) {
        assert!(w[1].best_lo >= w[0].best_lo);
    }
}

#[test]
fn cmaes_keeps_to_the_mount_areas() {
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let fixed = eval.union_of(&[(&beams, Pose::at(5.1, 5.1, 1.6))]);
    // Only a strip along the first room's south wall: the best there, not in the second room.
    let s = search("mount_areas = [[[0.5, 0.5], [9.5, 0.5], [9.5, 1.5], [0.5, 1.5]]]");
    let problem = Problem {
        evaluator: eval,
        fixed: &fixed,
        beams: &beams,
        space: &s,
    };
    let r = run(&problem, &params(300), 2);
    assert!(
        s.feasible(&r.pose),
        "placed outside the areas at {:?}",
        r.pose
    );
    assert!(r.lo > fixed.value, "it adds something");
}

#[test]
fn the_same_seed_gives_the_same_placement_on_1_and_2_threads_and_resumes_exactly() {
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let fixed = eval.union_of(&[(&beams, Pose::at(5.1, 5.1, 1.6))]);
    let s = search("");
    let problem = Problem {
        evaluator: eval,
        fixed: &fixed,
        beams: &beams,
        space: &s,
    };
    let p = params(300);
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    let a = pool(1).install(|| run(&problem, &p, 7));
    let b = pool(2).install(|| run(&problem, &p, 7));
    assert_eq!(a, b);
    assert_ne!(
        a.history,
        run(&problem, &p, 8).history,
        "another seed, another run"
    );
    for stop_at in [1, 5, 20] {
        let mut n = 0;
        let PoseOutcome::Stopped(st, _, lo) = place_one(
            &problem,
            &p,
            7,
            None,
            |_, _| {},
            |_| {
                n += 1;
                n < stop_at
            },
        ) else {
            panic!("did not stop")
        };
        assert!(lo > 0);
        let st: CmaesState = serde_json::from_str(&serde_json::to_string(&*st).unwrap()).unwrap();
        let PoseOutcome::Done(resumed) = place_one(&problem, &p, 7, Some(st), |_, _| {}, |_| true)
        else {
            panic!("a resumed run stopped")
        };
        assert_eq!(resumed, a, "stopped after {stop_at} generations");
    }
}

#[test]
fn the_joint_answer_is_at_least_the_sequential_one() {
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let fixed = eval.union_of(&[(&beams, Pose::at(5.1, 5.1, 1.6))]);
    let s = search("");
    // A poor sequential answer: both in the first room's corner.
    let sensors = [
        JointSensor {
            beams: &beams,
            space: &s,
            pose: Pose::at(1.0, 1.0, 1.6),
        },
        JointSensor {
            beams: &beams,
            space: &s,
            pose: Pose::at(2.0, 1.0, 1.6),
        },
    ];
    let p = PoseCmaes {
        joint_evaluations: Some(600),
        ..params(300)
    };
    let JointOutcome::Done(j) = place_joint(eval, &fixed, &sensors, &p, None, |_, _| {}, |_| true)
    else {
        panic!("stopped")
    };
    let start = eval
        .evaluate(&[
            (&beams, Pose::at(5.1, 5.1, 1.6)),
            (&beams, sensors[0].pose),
            (&beams, sensors[1].pose),
        ])
        .total;
    assert_eq!(j.sequential_lo, start);
    assert!(
        j.lo > j.sequential_lo,
        "joint {} from {}",
        j.lo,
        j.sequential_lo
    );
    assert!(
        j.evaluations <= 600 + 2,
        "{} walked poses for a budget of 600",
        j.evaluations
    );
    let all = [
        (&beams, Pose::at(5.1, 5.1, 1.6)),
        (&beams, j.poses[0]),
        (&beams, j.poses[1]),
    ];
    assert_eq!(eval.evaluate(&all).total, j.lo);
    // Started at the optimum's neighbourhood it cannot lose: never below its start.
    let good = [
        JointSensor {
            beams: &beams,
            space: &s,
            pose: j.poses[0],
        },
        JointSensor {
            beams: &beams,
            space: &s,
            pose: j.poses[1],
        },
    ];
    let JointOutcome::Done(k) = place_joint(eval, &fixed, &good, &p, None, |_, _| {}, |_| true)
    else {
        panic!("stopped")
    };
    assert!(k.lo >= k.sequential_lo);
    assert_eq!(k.sequential_lo, j.lo);
}
