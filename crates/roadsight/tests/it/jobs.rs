//! The job layer as a library caller sees it: typed results, and the best answer so far of a
//! run that stops.

use roadsight::jobs::optimize::{Resume, optimize, params};
use roadsight::jobs::{Ctx, Outcome, Output, Silent};
use roadsight::optimize::ga::TwoOpt;
use roadsight::scenario::Scenario;

fn scenario() -> Scenario {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/intersection/optimize.toml"
    );
    Scenario::from_file(path).unwrap()
}

#[test]
fn a_stopped_ga_hands_back_its_best_answer_so_far_and_a_finished_one_its_result() {
    let sc = scenario();
    let mut p = params(&sc, Some(3), Some(4), Some(3)).unwrap();
    p.two_opt = TwoOpt::Sampled;
    let dir = tempfile::tempdir().unwrap();
    let ctx = Ctx {
        reports: false,
        ..Ctx::new(&Silent)
    };
    let stop = Resume {
        resume: false,
        stop_after: Some(2),
    };
    let Output::Stopped {
        so_far, cancelled, ..
    } = optimize(&sc, dir.path(), &p, &stop, &ctx).unwrap()
    else {
        panic!("stop_after 2 ran to the end");
    };
    assert!(!cancelled);
    assert_eq!(so_far.method, "ga");
    let last = so_far.sensors.last().unwrap();
    assert!(last.in_progress && !last.fixed, "{so_far:?}");
    assert!(so_far.sensors.iter().filter(|s| s.in_progress).count() == 1);
    assert!(so_far.value > 0.0);
    // Resumed to the end: the typed result is what result.json holds.
    let go_on = Resume {
        resume: true,
        stop_after: None,
    };
    let out = optimize(&sc, dir.path(), &p, &go_on, &ctx).unwrap();
    let Some(Outcome::Pose(run)) = out.result() else {
        panic!("{out:?}");
    };
    let file: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("result.json")).unwrap()).unwrap();
    assert_eq!(serde_json::to_value(run).unwrap(), file);
    assert!(run.lo as f64 >= so_far.value);
}

#[test]
fn job_options_read_from_a_table_refuse_unknown_keys_and_keep_the_defaults() {
    use roadsight::jobs::compare::CompareOpts;
    use roadsight::jobs::traffic::TrafficOpts;
    let mut t = toml::Table::new();
    t.insert("ga_seeds".into(), toml::Value::Integer(2));
    let c: CompareOpts = roadsight::jobs::options("compare", t, CompareOpts::validate).unwrap();
    assert_eq!((c.seeds, c.ga_seeds()), (CompareOpts::SEEDS, 2));
    assert_eq!(
        CompareOpts {
            ga_seeds: None,
            ..c.clone()
        },
        CompareOpts::default()
    );
    let mut t = toml::Table::new();
    t.insert("sedes".into(), toml::Value::Integer(2));
    let e = roadsight::jobs::options("compare", t, CompareOpts::validate)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("compare") && e.contains("sedes") && e.contains("seeds"),
        "{e}"
    );
    let mut t = toml::Table::new();
    t.insert("seeds".into(), toml::Value::Integer(0));
    let e = roadsight::jobs::options("compare", t, CompareOpts::validate)
        .err()
        .unwrap();
    assert!(e.to_string().contains("at least 1"), "{e}");
    let mut t = toml::Table::new();
    t.insert("duration_s".into(), toml::Value::String("long".into()));
    let e = roadsight::jobs::options("traffic", t, TrafficOpts::validate)
        .err()
        .unwrap();
    assert!(e.to_string().contains("traffic"), "{e}");
    let t: TrafficOpts =
        roadsight::jobs::options("traffic", toml::Table::new(), TrafficOpts::validate).unwrap();
    assert_eq!(t, TrafficOpts::default());
    use roadsight::jobs::simulate::{Layout, SimulateOpts};
    let t: toml::Table = toml::from_str("layout = \"pcd\"\nframes = [0, 3]").unwrap();
    let s: SimulateOpts = roadsight::jobs::options("simulate", t, SimulateOpts::validate).unwrap();
    assert_eq!(
        (s.layout, s.frames, s.every),
        (Layout::Pcd, Some((0, 3)), 1)
    );
    let t: toml::Table = toml::from_str("layout = \"las\"").unwrap();
    let e = roadsight::jobs::options("simulate", t, SimulateOpts::validate)
        .err()
        .unwrap();
    assert!(e.to_string().contains("kitti"), "{e}");
    let t: toml::Table = toml::from_str("frames = [3, 3]").unwrap();
    let e = roadsight::jobs::options("simulate", t, SimulateOpts::validate)
        .err()
        .unwrap();
    assert!(e.to_string().contains("empty"), "{e}");
    use roadsight::jobs::optimize::{OptimizeOpts, Resume};
    let t: toml::Table =
        toml::from_str("method = \"cmaes\"\nevaluations = 40\nresume = true\nstop_after = 2")
            .unwrap();
    let o: OptimizeOpts = roadsight::jobs::options("optimize", t, OptimizeOpts::validate).unwrap();
    assert_eq!(
        o,
        OptimizeOpts {
            method: roadsight::scenario::MethodName::parse("cmaes"),
            evaluations: Some(40),
            resume: Resume {
                resume: true,
                stop_after: Some(2),
            },
            ..OptimizeOpts::default()
        }
    );
    for (bad, says) in [
        ("method = \"simplex\"", "unknown method `simplex`"),
        ("populaton = 10", "population"),
        ("population = 1", "at least 2"),
        ("time_limit_s = -1.0", "positive number of seconds"),
        ("solver = \"cplex\"", "microlp"),
    ] {
        let t: toml::Table = toml::from_str(bad).unwrap();
        let e = roadsight::jobs::options("optimize", t, OptimizeOpts::validate)
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains(says), "{bad}: {e}");
    }
}
