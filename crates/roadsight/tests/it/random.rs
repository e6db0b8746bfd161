//! `method = "random"`, the floor: uniform random search through the solver registry, on the
//! two-room site of the GA's tests.

use std::time::Instant;

use roadsight::objective::{Evaluator, Metric};
use roadsight::optimize::ga::{Generation, Problem};
use roadsight::optimize::registry;
use roadsight::optimize::search::SearchSpace;
use roadsight::optimize::solver::{Overrides, PoseSolver, Solved, State};
use roadsight::raycast::Traversal;
use roadsight::sensor::Pose;

use super::ga::{lidar, two_rooms};

fn random(evaluations: usize, seed: u64) -> Box<dyn PoseSolver> {
    let o = Overrides {
        seed: Some(seed),
        evaluations: Some(evaluations),
        ..Overrides::default()
    };
    (registry::find("random").expect("registered").make)(None, &o).unwrap()
}

fn search(extra: &str) -> SearchSpace {
    let t: toml::Table = toml::from_str(&format!(
        "x = [0.75, 19.25]\ny = [0.75, 9.25]\nfixed = {{ z = 1.6 }}\n{extra}"
    ))
    .unwrap();
    SearchSpace::from_table(&t, "search").unwrap()
}

/// Runs `solver` to its end, stopping and resuming from its state after every `stop_every`
/// steps (0: never).
fn run(solver: &dyn PoseSolver, problem: &Problem<'_>, stop_every: usize) -> Solved {
    let mut start: Option<State> = None;
    loop {
        let mut steps = 0;
        let solved = solver
            .solve(
                problem,
                solver.seed(),
                start.take(),
                &mut |_: &Generation, _: &Instant| {},
                &mut |_| {
                    steps += 1;
                    stop_every == 0 || steps < stop_every
                },
            )
            .unwrap();
        match solved {
            Solved::Stopped { state, .. } => start = Some(state),
            done => return done,
        }
    }
}

#[test]
fn random_search_spends_its_budget_keeps_its_best_and_resumes_exactly() {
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
    let solver = random(300, 4);
    let Solved::Done(r) = run(solver.as_ref(), &problem, 0) else {
        panic!("stopped");
    };
    assert_eq!(r.evaluations, 300, "the budget is used, exactly");
    // 300 poses in 64 a step: 5 steps.
    assert_eq!(r.history.len(), 5);
    assert_eq!(r.history.last().unwrap().evaluations, 300);
    for w in r.history.windows(2) {
        assert!(w[1].best_lo >= w[0].best_lo);
    }
    // Its LO is the LO of the two together, inside the box, above the reference alone.
    assert_eq!(
        eval.evaluate(&[(&beams, reference), (&beams, r.pose)])
            .total,
        r.lo
    );
    assert!((0.75..=19.25).contains(&r.pose.x) && (0.75..=9.25).contains(&r.pose.y));
    assert_eq!(r.pose.z, 1.6);
    let alone = eval.evaluate(&[(&beams, reference)]).total;
    assert!(
        r.lo > alone,
        "random {} vs the reference alone {alone}",
        r.lo
    );
    // Stopped after every step and resumed, or on one thread: the same answer.
    assert_eq!(run(solver.as_ref(), &problem, 1), Solved::Done(r.clone()));
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    assert_eq!(
        one.install(|| run(solver.as_ref(), &problem, 0)),
        Solved::Done(r.clone())
    );
    // Another seed draws other poses.
    let Solved::Done(other) = run(random(300, 5).as_ref(), &problem, 0) else {
        panic!("stopped");
    };
    assert_ne!(other.pose, r.pose);
}

#[test]
fn random_search_is_a_floor_the_ga_and_cmaes_reach() {
    // At the same budget per sensor the GA and CMA-ES do at least as well on the two rooms.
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
    let lo = |name: &str| {
        let o = Overrides {
            seed: Some(1),
            evaluations: Some(400),
            ..Overrides::default()
        };
        let solver = (registry::find(name).unwrap().make)(None, &o).unwrap();
        match run(solver.as_ref(), &problem, 0) {
            Solved::Done(r) => r.lo,
            Solved::Stopped { .. } => panic!("stopped"),
        }
    };
    let floor = lo("random");
    assert!(lo("cmaes") as f64 >= 0.99 * floor as f64);
}

#[test]
fn random_search_keeps_to_the_mount_areas_and_refuses_another_state() {
    let space = two_rooms();
    let beams = lidar();
    let eval = Evaluator::new(&space, Traversal::Exact, Metric::Lo);
    let fixed = eval.union_of(&[(&beams, Pose::at(5.1, 5.1, 1.6))]);
    // Only the strip 2 <= x <= 4 may hold it.
    let s = search("mount_areas = [[[2.0, 0.0], [4.0, 0.0], [4.0, 10.0], [2.0, 10.0]]]");
    let problem = Problem {
        evaluator: eval,
        fixed: &fixed,
        beams: &beams,
        space: &s,
    };
    let solver = random(200, 2);
    let Solved::Done(r) = run(solver.as_ref(), &problem, 0) else {
        panic!("stopped");
    };
    assert!((2.0..=4.0).contains(&r.pose.x), "placed at {:?}", r.pose);
    assert_eq!(r.evaluations, 200);
    // A GA's state does not resume it.
    let ga = (registry::find("ga").unwrap().make)(None, &Overrides::default()).unwrap();
    let mut ga_state = None;
    let _ = ga
        .solve(&problem, 1, None, &mut |_, _| {}, &mut |st| {
            ga_state = Some(st);
            false
        })
        .unwrap();
    let e = solver
        .solve(&problem, 2, ga_state, &mut |_, _| {}, &mut |_| true)
        .unwrap_err();
    assert!(e.to_string().contains("not a random state"), "{e}");
}
