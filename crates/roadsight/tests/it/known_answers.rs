//! Scenes whose LO can be computed by hand.

use std::path::Path;

use roadsight::grid::{OccupancySpace, SpaceSpec};
use roadsight::objective::{Beams, Evaluator, Metric};
use roadsight::raycast::Traversal;
use roadsight::sensor::{Pose, SensorModel};

fn lidar(elevations: &str, step_deg: f64) -> Beams {
    let text = format!(
        "name = 'test'\nkind = 'spinning_lidar'\nrange_m = 1000\nhorizontal_resolution_deg = {step_deg}\n\
         elevations_deg = [{elevations}]\n"
    );
    Beams::new(&SensorModel::from_toml_str(&text, Path::new("test.toml")).unwrap())
}

/// A 40 x 40 x 25 grid of 0.4 m voxels with its bottom layer weighted: a flat ground.
fn ground() -> OccupancySpace {
    let spec = SpaceSpec {
        min: [0.0, 0.0, 0.0],
        max: [16.0, 16.0, 10.0],
        voxel_m: 0.4,
    };
    let mut s = OccupancySpace::empty(spec).unwrap();
    for i in 0..40 {
        for j in 0..40 {
            s.set_weighted([i, j, 0]);
        }
    }
    s
}

#[test]
fn straight_down_counts_the_column_to_the_ground() {
    // Sensor at z = 4.5 m, voxel layer 11 (4.4..4.8): the beam traverses layers 11 down to 0,
    // the ground layer included: 12 voxels, one hit.
    let space = ground();
    let beams = lidar("-90", 360.0);
    let pose = Pose::at(8.2, 8.2, 4.5);
    for t in [Traversal::Exact, Traversal::Bresenham] {
        let lo = Evaluator::new(&space, t, Metric::Lo).evaluate(&[(&beams, pose)]);
        assert_eq!(lo.total, 12, "{t:?}");
        let surface = Evaluator::new(&space, t, Metric::Surface).evaluate(&[(&beams, pose)]);
        assert_eq!(surface.total, 1, "{t:?}");
    }
}

#[test]
fn four_beams_at_45_degrees_over_flat_ground() {
    // Sensor at voxel coordinates (20.5, 20.5, 11.25). A beam at -45 deg descends 10.25 voxels
    // to the top of layer 0, crossing 11 z planes (11..1) and 10 x (or y) planes: 22 voxels
    // including the sensor's own. Each beam first crosses z = 11 (after 0.25 voxel of descent)
    // before its x or y plane (after 0.5): the four share the sensor's voxel and the one below
    // it, and nothing else. LO = 4 * 20 + 2 = 82; four first hits.
    let space = ground();
    let beams = lidar("-45", 90.0);
    let pose = Pose::at(8.2, 8.2, 4.5);
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo).evaluate(&[(&beams, pose)]);
    assert_eq!(lo.total, 82);
    let s = Evaluator::new(&space, Traversal::Exact, Metric::Surface).evaluate(&[(&beams, pose)]);
    assert_eq!(s.total, 4);
}

#[test]
fn beams_that_leave_the_space_count_nothing() {
    // Horizontal and upward beams over a flat ground never meet a weighted voxel.
    let space = ground();
    let beams = lidar("0, 10, 45", 1.0);
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo)
        .evaluate(&[(&beams, Pose::at(8.2, 8.2, 4.5))]);
    assert_eq!(lo.total, 0);
}

#[test]
fn beams_end_at_the_sensor_range() {
    // Straight down from 4.5 m with a 3 m range: the ground is out of reach.
    let space = ground();
    let text = "name='short'\nkind='spinning_lidar'\nrange_m=3\nhorizontal_resolution_deg=360\n\
                elevations_deg=[-90]\n";
    let beams = Beams::new(&SensorModel::from_toml_str(text, Path::new("s.toml")).unwrap());
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo)
        .evaluate(&[(&beams, Pose::at(8.2, 8.2, 4.5))]);
    assert_eq!(lo.total, 0);
}

/// A single wall: the voxel layer x = 30 (12.0..12.4 m) weighted over all y and z.
fn wall() -> OccupancySpace {
    let spec = SpaceSpec {
        min: [0.0, 0.0, 0.0],
        max: [16.0, 16.0, 10.0],
        voxel_m: 0.4,
    };
    let mut s = OccupancySpace::empty(spec).unwrap();
    for j in 0..40 {
        for k in 0..25 {
            s.set_weighted([30, j, k]);
        }
    }
    s
}

#[test]
fn a_single_wall() {
    // Horizontal beams every 90 deg from voxel (10, 20, 11): only the +x beam meets the wall, after
    // crossing voxels 10..=30 along x: 21 voxels.
    let space = wall();
    let beams = lidar("0", 90.0);
    let pose = Pose::at(4.2, 8.2, 4.5);
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo).evaluate(&[(&beams, pose)]);
    assert_eq!(lo.total, 21);
    // Turned by 180 deg of yaw, the +x beam now looks away; the -x beam looks at the wall.
    let turned = Pose {
        yaw_deg: 180.0,
        ..pose
    };
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo).evaluate(&[(&beams, turned)]);
    assert_eq!(lo.total, 21);
    // A fan of horizontal beams over +-40 deg: every first hit lies on the wall, one per
    // distinct y voxel reached. At 4.5 m the fan spans y = 8.2 + 7.8 tan(a) (at the wall's face
    // x = 12.0).
    let text = "name='fan'\nkind='spinning_lidar'\nrange_m=100\nhorizontal_fov_deg=80\n\
                horizontal_resolution_deg=0.5\nelevations_deg=[0]\n";
    let fan = Beams::new(&SensorModel::from_toml_str(text, Path::new("f.toml")).unwrap());
    let s = Evaluator::new(&space, Traversal::Exact, Metric::Surface).evaluate(&[(&fan, pose)]);
    let mut ys: Vec<i64> = (0..=160)
        .map(|b| {
            let a = (-40.0 + 0.5 * b as f64).to_radians();
            ((8.2 + (12.0 - 4.2) * a.tan()) / 0.4).floor() as i64
        })
        .collect();
    ys.dedup();
    assert_eq!(s.total, ys.len());
}

#[test]
fn weighted_voxels_nearer_than_the_minimum_range_are_passed() {
    // A pole voxel right beside the sensor (0.2 m away) does not blind it; with no minimum
    // range it would stop the beam at once.
    let mut space = wall();
    space.set_weighted([11, 20, 11]);
    let beams = lidar("0", 90.0);
    let pose = Pose::at(4.2, 8.2, 4.5);
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo).evaluate(&[(&beams, pose)]);
    assert_eq!(lo.total, 21);
    let text = "name='z'\nkind='spinning_lidar'\nrange_m=100\nmin_range_m=0\n\
                horizontal_resolution_deg=90\nelevations_deg=[0]\n";
    let zero = Beams::new(&SensorModel::from_toml_str(text, Path::new("z.toml")).unwrap());
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo).evaluate(&[(&zero, pose)]);
    assert_eq!(lo.total, 2);
}

#[test]
fn the_sensors_own_voxel_is_passed_through() {
    // The sensor stands inside a weighted voxel (its pole) with no minimum range.
    let mut space = wall();
    space.set_weighted([10, 20, 11]);
    let text = "name='z'\nkind='spinning_lidar'\nrange_m=100\nmin_range_m=0\n\
                horizontal_resolution_deg=90\nelevations_deg=[0]\n";
    let zero = Beams::new(&SensorModel::from_toml_str(text, Path::new("z.toml")).unwrap());
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo)
        .evaluate(&[(&zero, Pose::at(4.2, 8.2, 4.5))]);
    assert_eq!(lo.total, 21);
}

#[test]
fn a_sensor_outside_the_space_starts_where_its_beams_enter() {
    // 2 m in front of the space (x = -2), looking along +x at the wall: the beam enters at
    // x = 0 and crosses voxels 0..=30.
    let space = wall();
    let beams = lidar("0", 360.0);
    let lo = Evaluator::new(&space, Traversal::Exact, Metric::Lo)
        .evaluate(&[(&beams, Pose::at(-2.0, 8.2, 4.5))]);
    assert_eq!(lo.total, 31);
}

#[test]
fn several_sensors_take_the_union_and_report_gains() {
    let space = ground();
    let beams = lidar("-90", 360.0);
    let a = Pose::at(8.2, 8.2, 4.5);
    let b = Pose::at(8.2, 8.2, 4.5);
    let c = Pose::at(2.2, 8.2, 4.5);
    let r = Evaluator::new(&space, Traversal::Exact, Metric::Lo).evaluate(&[
        (&beams, a),
        (&beams, b),
        (&beams, c),
    ]);
    assert_eq!(r.total, 24, "a union, never a sum");
    assert_eq!(r.alone, vec![12, 12, 12]);
    assert_eq!(r.gain, vec![0, 0, 12]);
}
