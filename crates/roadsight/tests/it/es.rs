//! AutoSCOOP's adding loop on flat ground.

use std::path::Path;

use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::objective::Beams;
use roadsight::objective::coverage::GroundGrid;
use roadsight::optimize::es::{EsParams, Problem};
use roadsight::sensor::SensorModel;

fn flat() -> OccupancySpace {
    let spec = SpaceSpec {
        min: [-10.0, -20.0, 0.0],
        max: [70.0, 20.0, 10.0],
        voxel_m: 0.4,
    };
    let mut s = OccupancySpace::empty(spec).unwrap();
    let [w, d, _] = s.dims();
    for i in 0..w {
        for j in 0..d {
            s.set_weighted([i, j, 0]);
        }
    }
    s
}

#[test]
fn cameras_are_added_until_the_goal_inside_their_areas() {
    let space = flat();
    let text = "name='cam'\nkind='camera'\nrange_m=40\nhorizontal_fov_deg=80\nvertical_fov_deg=60\n\
                sample_rays=2500\nmount_height_m=6.0\npitch_range_deg=[30.0, 70.0]\n";
    let model = SensorModel::from_toml_str(text, Path::new("cam.toml")).unwrap();
    let beams = Beams::new(&model);
    let target = vec![[0.0, -4.0], [60.0, -4.0], [60.0, 4.0], [0.0, 4.0]];
    let grid = GroundGrid::from_polygons(&[target], 1.0).unwrap();
    let areas = vec![
        vec![[0.0, 6.0], [60.0, 6.0], [60.0, 9.0], [0.0, 9.0]],
        vec![[0.0, -9.0], [60.0, -9.0], [60.0, -6.0], [0.0, -6.0]],
    ];
    let ground = |_: f64, _: f64| 0.4;
    let problem = Problem {
        space: &space,
        ground_z: &ground,
        grid: &grid,
        sensor_areas: &areas,
        beams: &beams,
        mount_height_m: model.mount_height_m,
        pitch_range_deg: model.pitch_range_deg,
        chi_per_m2: Some(0.5),
    };
    let params = EsParams {
        mu: 12,
        lambda: 6,
        max_epochs: 15,
        goal: 0.9,
        max_sensors: 12,
        ..EsParams::default()
    };
    let mut trace = Vec::new();
    let r = problem.run(&params, |n, c| trace.push((n, c))).unwrap();
    assert!(
        r.coverage >= 0.9,
        "coverage {} {trace:?} {:#?}",
        r.coverage,
        r.sensors
    );
    // The loop stops at rho: the coverage before the last sensor was below it.
    assert!(
        trace.len() >= 2 && trace[trace.len() - 2].1 < 0.9,
        "{trace:?}"
    );
    assert_eq!(trace.len(), r.sensors.len());
    for s in &r.sensors {
        let inside = areas.iter().any(|a| {
            let (lo, hi) = (a[0], a[2]);
            s.pose.x >= lo[0] && s.pose.x <= hi[0] && s.pose.y >= lo[1] && s.pose.y <= hi[1]
        });
        assert!(inside, "{:?} outside the sensor areas", s.pose);
        assert!((30.0..=70.0).contains(&s.pose.pitch_deg));
        assert!(
            (s.pose.z - 6.4).abs() < 1e-9,
            "mount height above the ground"
        );
        assert!(s.covered_m2 > 0.0 && s.epochs >= 1);
        // The outline encloses about the covered ground (all of it, target or not).
        let outline = roadsight::objective::coverage::ring_area(&s.fov_outline);
        assert!(
            outline >= 0.8 * s.covered_m2,
            "{outline} vs {}",
            s.covered_m2
        );
        // On flat empty ground the site is its own flat reference.
        assert!(
            (s.relative_coverage - 1.0).abs() < 0.05,
            "{}",
            s.relative_coverage
        );
    }
    assert!(r.overlap_factor >= 1.0);
    assert!(r.cluster_ratio > 0.0 && r.cluster_ratio <= 1.0);
    assert_eq!(r.target_cells, 480);
    // Deterministic for a seed.
    let again = problem.run(&params, |_, _| {}).unwrap();
    assert_eq!(again, r);
}

#[test]
fn a_stopped_run_resumes_to_the_uninterrupted_result() {
    use roadsight::optimize::es::EsCheckpoint;
    let space = flat();
    let text = "name='cam'\nkind='camera'\nrange_m=40\nhorizontal_fov_deg=80\nvertical_fov_deg=60\n\
                sample_rays=1500\nmount_height_m=6.0\npitch_range_deg=[30.0, 70.0]\n";
    let model = SensorModel::from_toml_str(text, Path::new("cam.toml")).unwrap();
    let beams = Beams::new(&model);
    let grid = GroundGrid::from_polygons(
        &[vec![[0.0, -4.0], [60.0, -4.0], [60.0, 4.0], [0.0, 4.0]]],
        1.0,
    )
    .unwrap();
    let areas = vec![vec![[0.0, 6.0], [60.0, 6.0], [60.0, 9.0], [0.0, 9.0]]];
    let ground = |_: f64, _: f64| 0.4;
    let problem = Problem {
        space: &space,
        ground_z: &ground,
        grid: &grid,
        sensor_areas: &areas,
        beams: &beams,
        mount_height_m: model.mount_height_m,
        pitch_range_deg: model.pitch_range_deg,
        chi_per_m2: Some(0.5),
    };
    let params = EsParams {
        mu: 8,
        lambda: 4,
        max_epochs: 6,
        goal: 0.8,
        max_sensors: 5,
        ..EsParams::default()
    };
    let whole = problem.run(&params, |_, _| {}).unwrap();
    assert!(whole.sensors.len() >= 2, "{}", whole.sensors.len());
    // Stop in the middle of the second sensor's search, several times over, through JSON.
    let mut state: Option<EsCheckpoint> = None;
    let mut stops = 0;
    let result = loop {
        let mut seen = 0;
        let r = problem
            .run_resumable(
                &params,
                state.clone(),
                |_, _| {},
                |c| {
                    seen += 1;
                    if seen <= 3 {
                        return true;
                    }
                    state = Some(serde_json::from_str(&serde_json::to_string(c).unwrap()).unwrap());
                    false
                },
            )
            .unwrap();
        match r {
            Some(r) => break r,
            None => stops += 1,
        }
        assert!(stops < 200, "the run makes no progress");
    };
    assert!(stops >= 2, "{stops}");
    assert_eq!(result, whole);
    // A checkpoint of another target grid is refused.
    let other =
        GroundGrid::from_polygons(&[vec![[0.0, 0.0], [5.0, 0.0], [5.0, 5.0]]], 1.0).unwrap();
    let wrong = Problem {
        grid: &other,
        ..problem
    };
    let e = wrong
        .run_resumable(&params, state, |_, _| {}, |_| true)
        .unwrap_err();
    assert!(e.to_string().contains("checkpoint"), "{e}");
}

/// A flat site, a 60 m strip of road and a camera preset: the cases below.
fn strip_problem<'a>(
    space: &'a OccupancySpace,
    grid: &'a GroundGrid,
    areas: &'a [Vec<[f64; 2]>],
    beams: &'a Beams,
    model: &SensorModel,
) -> Problem<'a> {
    Problem {
        space,
        ground_z: &|_: f64, _: f64| 0.4,
        grid,
        sensor_areas: areas,
        beams,
        mount_height_m: model.mount_height_m,
        pitch_range_deg: model.pitch_range_deg,
        chi_per_m2: Some(0.5),
    }
}

fn camera(rays: usize) -> SensorModel {
    let text = format!(
        "name='cam'\nkind='camera'\nrange_m=40\nhorizontal_fov_deg=80\nvertical_fov_deg=60\n\
         sample_rays={rays}\nmount_height_m=6.0\npitch_range_deg=[30.0, 70.0]\n"
    );
    SensorModel::from_toml_str(&text, Path::new("cam.toml")).unwrap()
}

#[test]
fn the_relative_epsilon_rule_fires_where_one_camera_covers_everything() {
    let space = flat();
    let model = camera(2500);
    let beams = Beams::new(&model);
    // A 6 m x 6 m target beside a mast area: one camera covers it all (the known optimum).
    let grid = GroundGrid::from_polygons(
        &[vec![[10.0, -3.0], [16.0, -3.0], [16.0, 3.0], [10.0, 3.0]]],
        1.0,
    )
    .unwrap();
    let areas = vec![vec![[4.0, -1.0], [6.0, -1.0], [6.0, 1.0], [4.0, 1.0]]];
    let problem = strip_problem(&space, &grid, &areas, &beams, &model);
    let params = EsParams {
        mu: 12,
        lambda: 6,
        max_epochs: 100,
        goal: 0.97,
        ..EsParams::default()
    };
    let r = problem.run(&params, |_, _| {}).unwrap();
    assert_eq!(r.sensors.len(), 1, "{:#?}", r.sensors);
    assert_eq!(r.coverage, 1.0);
    let epochs = r.sensors[0].epochs;
    assert!(
        (2..40).contains(&epochs),
        "the ES converged after {epochs} epochs"
    );
}

#[test]
fn the_zeta_penalty_keeps_the_second_camera_off_the_first_ones_cells() {
    let space = flat();
    let model = camera(2500);
    let beams = Beams::new(&model);
    let target = vec![[0.0, -4.0], [60.0, -4.0], [60.0, 4.0], [0.0, 4.0]];
    let grid = GroundGrid::from_polygons(&[target], 1.0).unwrap();
    let areas = vec![vec![[0.0, 6.0], [60.0, 6.0], [60.0, 9.0], [0.0, 9.0]]];
    let problem = strip_problem(&space, &grid, &areas, &beams, &model);
    let params = EsParams {
        mu: 16,
        lambda: 8,
        max_sensors: 2,
        goal: 1.0,
        ..EsParams::default()
    };
    let r = problem.run(&params, |_, _| {}).unwrap();
    assert_eq!(r.sensors.len(), 2);
    let (s1, s2) = (&r.sensors[0], &r.sensors[1]);
    assert!(s1.coverage_after < 0.9, "uncovered cells remain");
    // The second camera's cells that the first one covered already.
    let target_m2 = r.target_cells as f64;
    let new_m2 = (s2.coverage_after - s1.coverage_after) * target_m2;
    let shared = s2.covered_m2 - new_m2;
    assert!(
        shared <= 0.1 * s2.covered_m2,
        "camera 2 re-covers {shared} of its {} m2",
        s2.covered_m2
    );
    // The paper's overlap factor, by hand from the sensors: covered areas over the target.
    let sum: f64 = r.sensors.iter().map(|s| s.covered_m2).sum();
    assert!((r.overlap_factor - sum / target_m2).abs() < 1e-12);
    assert!((r.overlap_of_covered - sum / (r.coverage * target_m2)).abs() < 1e-12);
    assert!(r.overlap_factor <= r.overlap_of_covered);
}

#[test]
fn a_camera_at_31_degrees_has_a_field_of_view_even_behind_a_wall() {
    // The AutoSCOOP camera at its lowest pitch: its far rays graze the ground, so their hits
    // thin out; a wall 20 m ahead cuts the view. Its field of view is one piece with an
    // outline, whose area the outline encloses, and it covers the cells in front of the wall.
    let mut space = flat();
    let [_, d, h] = space.dims();
    for y in 0..d {
        for z in 0..h {
            space.set_weighted([75, y, z]); // x = 20 m
        }
    }
    let model = roadsight::sensor::preset("autoscoop-camera").unwrap();
    let beams = Beams::new(&model);
    let grid = GroundGrid::from_polygons(
        &[vec![
            [-10.0, -20.0],
            [70.0, -20.0],
            [70.0, 20.0],
            [-10.0, 20.0],
        ]],
        1.0,
    )
    .unwrap();
    let pose = roadsight::sensor::Pose {
        x: 0.0,
        y: 0.0,
        z: 7.4,
        roll_deg: 0.0,
        pitch_deg: 31.0,
        yaw_deg: 0.0,
    };
    let hits = roadsight::objective::coverage::ground_hits(&space, &beams, &pose, &grid);
    let fov = hits.fov(&grid);
    let rings = fov.outline();
    assert!(!rings.is_empty(), "no outline at 31 degrees");
    let outline = roadsight::objective::coverage::ring_area(&rings[0]);
    assert!(fov.area_m2() > 300.0, "{}", fov.area_m2());
    assert!(
        (outline - fov.area_m2()).abs() < 0.05 * fov.area_m2(),
        "{outline} vs {}",
        fov.area_m2()
    );
    // Nothing beyond the wall (its foot at x = 20 m, the hits on it projected there).
    assert!(rings[0].iter().all(|p| p[0] <= 20.5), "{:?}", rings[0]);
    let c = fov.centroid().unwrap();
    assert!(c[0] > 5.0 && c[0] < 20.0 && c[1].abs() < 2.0, "{c:?}");
}
