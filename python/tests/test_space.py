"""Space, Sensor and the scoring functions: shapes, dtypes, errors, and the command line's
numbers."""

import csv
import json
import subprocess
import threading
import time

import numpy as np
import pytest

import roadsight
from conftest import HELSINKI, INTERSECTION, without_timings


def ground(n=100, step=0.2, z=0.1):
    """A flat ground of points, n x n at `step` metres, centred on the origin."""
    xs = (np.arange(n) - n / 2) * step
    gx, gy = np.meshgrid(xs, xs, indexing="ij")
    return np.column_stack([gx.ravel(), gy.ravel(), np.full(gx.size, z)])


# Sensors


def test_presets_and_sensor():
    names = roadsight.presets()
    assert "pandar40p" in names and "vlp16" in names
    s = roadsight.sensor("pandar40p")
    assert isinstance(s, roadsight.Sensor)
    assert s.name == "pandar40p" and s.kind == "spinning_lidar"
    assert s.channels == 40 and s.range_m == 200.0
    dirs = s.beam_directions()
    assert dirs.shape == (s.beams, 3) and dirs.dtype == np.float64
    np.testing.assert_allclose(np.linalg.norm(dirs, axis=1), 1.0, atol=1e-9)
    assert roadsight.Sensor.preset("vlp16").channels == 16


def test_an_unknown_preset_is_bad_input():
    with pytest.raises(roadsight.BadInput, match="pandar40"):
        roadsight.sensor("pandar40")
    # BadInput is a ValueError, and a roadsight.Error.
    with pytest.raises(ValueError):
        roadsight.sensor("nope")
    with pytest.raises(roadsight.Error):
        roadsight.sensor("nope")


MODEL = {
    "name": "my-lidar",
    "kind": "spinning_lidar",
    "range_m": 100.0,
    "horizontal_resolution_deg": 0.4,
    "uniform_elevations_deg": {"min": -15.0, "max": 15.0, "channels": 16},
}


def test_sensor_from_dict_and_toml(tmp_path):
    a = roadsight.Sensor.from_dict(MODEL)
    assert a.name == "my-lidar" and a.channels == 16 and a.beams == 16 * 900
    f = tmp_path / "my-lidar.toml"
    f.write_text(
        'name = "my-lidar"\nkind = "spinning_lidar"\nrange_m = 100.0\nhorizontal_resolution_deg = 0.4\n'
        "uniform_elevations_deg = { min = -15.0, max = 15.0, channels = 16 }\n"
    )
    b = roadsight.Sensor.from_toml(f)
    np.testing.assert_array_equal(a.beam_directions(), b.beam_directions())
    assert repr(b).startswith('Sensor("my-lidar"')


def test_a_misspelt_or_mistyped_sensor_key_is_bad_input(tmp_path):
    with pytest.raises(roadsight.BadInput, match="rnage_m"):
        roadsight.Sensor.from_dict({**MODEL, "rnage_m": 5.0})
    with pytest.raises(roadsight.BadInput, match="range_m"):
        roadsight.Sensor.from_dict({**MODEL, "range_m": "far"})
    with pytest.raises(roadsight.BadInput, match="no-such.toml"):
        roadsight.Sensor.from_toml(tmp_path / "no-such.toml")


# Spaces


def test_space_from_points():
    pts = ground()
    space = roadsight.Space.from_points(pts, [-10, -10, 0], [10, 10, 4], voxel_m=0.4)
    assert space.shape == (50, 50, 10)
    assert space.voxels == 25_000
    # 100 x 100 points at 0.2 m fall into 50 x 50 voxels of the lowest layer.
    assert space.weighted_voxels == 2500
    m = space.weighted_mask()
    assert m.shape == (50, 50, 10) and m.dtype == np.bool_
    assert m.sum() == 2500 and m[:, :, 0].all() and not m[:, :, 1:].any()
    assert space.min == (-10.0, -10.0, 0.0) and space.max == (10.0, 10.0, 4.0)
    assert space.voxel_m == 0.4 and space.metric == "lo" and space.traversal == "exact"
    assert not space.has_traffic
    assert "shape=(50, 50, 10)" in repr(space)


def test_the_mask_is_indexed_along_x_y_z():
    # One point: voxel (i, j, k) = floor((p - min) / voxel_m).
    p = np.array([[3.3, -1.1, 2.5]])
    space = roadsight.Space.from_points(p, [0, -4, 0], [8, 4, 4], voxel_m=0.5)
    m = space.weighted_mask()
    assert space.shape == (16, 16, 8)
    assert list(zip(*np.nonzero(m))) == [(6, 5, 5)]
    np.testing.assert_allclose(space.voxel_centre(6, 5, 5), (3.25, -1.25, 2.75))
    with pytest.raises(roadsight.BadInput, match="outside the grid"):
        space.voxel_centre(16, 0, 0)


@pytest.mark.parametrize(
    "points, same_as",
    [
        (ground().astype(np.float32), ground().astype(np.float32).astype(np.float64)),
        (ground().astype(np.int64), ground().astype(np.int64).astype(np.float64)),
        (ground().tolist(), ground()),
        (np.asfortranarray(ground()), ground()),
        (np.hstack([ground(), ground()])[:, :3], ground()),
    ],
    ids=["float32", "int64", "list", "fortran", "strided"],
)
def test_points_of_any_dtype_or_layout(points, same_as):
    """Points are converted to float64 (a copy only where they are not C-contiguous float64)."""
    ref = roadsight.Space.from_points(same_as, [-10, -10, 0], [10, 10, 4])
    space = roadsight.Space.from_points(points, [-10, -10, 0], [10, 10, 4])
    np.testing.assert_array_equal(space.weighted_mask(), ref.weighted_mask())
    assert space.weighted_voxels > 0


@pytest.mark.parametrize(
    "points, message",
    [
        (np.zeros((10, 2)), r"shape \(N, 3\), got shape \(10, 2\)"),
        (np.zeros(30), r"got shape \(30,\)"),
        (np.zeros((2, 5, 3)), r"got shape \(2, 5, 3\)"),
        (np.array([["a", "b", "c"]]), "points: expected"),
        ("not points", "points: expected"),
    ],
)
def test_a_wrong_points_array_is_bad_input(points, message):
    with pytest.raises(roadsight.BadInput, match=message):
        roadsight.Space.from_points(points, [-10, -10, 0], [10, 10, 4])


def test_bad_space_arguments():
    pts = ground()
    with pytest.raises(roadsight.BadInput, match="min: give three numbers"):
        roadsight.Space.from_points(pts, [-10, -10], [10, 10, 4])
    with pytest.raises(roadsight.BadInput, match="voxel"):
        roadsight.Space.from_points(pts, [-10, -10, 0], [10, 10, 4], voxel_m=-1.0)
    with pytest.raises(roadsight.BadInput):
        roadsight.Space.from_points(pts, [10, 10, 4], [-10, -10, 0])
    with pytest.raises(roadsight.BadInput, match="MiB"):
        roadsight.Space.from_points(pts, [-1000, -1000, 0], [1000, 1000, 50], voxel_m=0.1, max_memory_mb=64)
    with pytest.raises(roadsight.BadInput, match="metric"):
        roadsight.Space.from_points(pts, [-10, -10, 0], [10, 10, 4], metric="lidar occupancy")
    with pytest.raises(roadsight.BadInput, match="road users"):
        roadsight.Space.from_points(pts, [-10, -10, 0], [10, 10, 4], metric="road_users_seen")
    with pytest.raises(roadsight.BadInput, match="traversal"):
        roadsight.Space.from_points(pts, [-10, -10, 0], [10, 10, 4], traversal="dda")


def test_space_from_a_map_file():
    laz = INTERSECTION / "site.laz"
    whole = roadsight.Space.from_file(laz, voxel_m=0.8)
    part = roadsight.Space.from_file(laz, [-24, -12, -1], [24, 12, 7], 0.4)
    assert part.shape == (120, 60, 20)
    assert whole.voxels > part.voxels > 0
    with pytest.raises(roadsight.BadInput, match="both min and max"):
        roadsight.Space.from_file(laz, [-24, -12, -1])
    with pytest.raises(roadsight.BadInput, match="no-such.laz"):
        roadsight.Space.from_file(INTERSECTION / "no-such.laz")


def test_space_from_a_scenario():
    space = roadsight.Space.from_file(HELSINKI / "kim.toml")
    assert space.shape == (400, 400, 64)
    with pytest.raises(roadsight.BadInput, match="states its own space"):
        roadsight.Space.from_file(HELSINKI / "kim.toml", voxel_m=0.2)


def test_a_malformed_scenario_names_its_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[map]\npath = "site.laz"\n[evaluation]\nmetrc = "lo"\n')
    with pytest.raises(roadsight.BadInput, match=r"bad.toml.*line 4"):
        roadsight.Space.from_file(bad)


# Scoring, against the command line


@pytest.fixture(scope="module")
def kim():
    return roadsight.Space.from_file(HELSINKI / "kim.toml")


def poses_grid(k=24, seed=3):
    rng = np.random.default_rng(seed)
    return np.column_stack(
        [
            rng.uniform(-60, 60, k),
            rng.uniform(-60, 60, k),
            rng.uniform(3, 8, k),
            rng.uniform(-10, 10, k),
            rng.uniform(-10, 10, k),
            rng.uniform(-180, 180, k),
        ]
    )


def test_evaluate_equals_the_command_lines_json(kim, cli):
    scenario = str(HELSINKI / "kim.toml")
    want = json.loads(subprocess.run([cli, "evaluate", scenario, "--json"], check=True, capture_output=True, text=True).stdout)
    got = kim.evaluate()
    assert list(got) == list(want)
    assert without_timings(got) == without_timings(want)
    # The same sensors given by hand: the same numbers.
    ref = (roadsight.sensor("pandar40p"), [0.222, 2.039, 6.5, 0, 0, 0], "reference")
    assert without_timings(kim.evaluate([ref])) == without_timings(want)
    # Scenario.evaluate is the same job.
    sc = roadsight.Scenario.from_file(scenario)
    assert without_timings(sc.evaluate()) == without_timings(want)


def test_score_poses_equals_the_command_lines_poses(kim, cli, tmp_path):
    poses = poses_grid()
    f = tmp_path / "poses.csv"
    with open(f, "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"])
        for p in poses:
            w.writerow([repr(float(v)) for v in p])
    run = subprocess.run(
        [cli, "evaluate", str(HELSINKI / "kim.toml"), "--poses", str(f), "--model", "pandar40p", "--json"],
        check=True,
        capture_output=True,
        text=True,
    )
    want = json.loads(run.stdout)["results"]
    lidar = roadsight.sensor("pandar40p")
    total = kim.score_poses(lidar, poses)
    assert total.dtype == np.int64 and total.shape == (len(poses),)
    assert total.tolist() == [r["lo"] for r in want]
    assert kim.score_poses(lidar, poses, returns="alone").tolist() == [r["alone"] for r in want]
    assert kim.score_poses(lidar, poses, returns="gain").tolist() == [r["gain"] for r in want]
    # float32 poses, a list, and a transposed (non-contiguous) view: the same scores after the
    # float64 conversion.
    as32 = poses.astype(np.float32)
    assert kim.score_poses(lidar, as32).tolist() == kim.score_poses(lidar, as32.astype(np.float64)).tolist()
    assert kim.score_poses(lidar, poses.tolist()).tolist() == total.tolist()
    assert kim.score_poses(lidar, np.ascontiguousarray(poses.T).T).tolist() == total.tolist()


def test_score_poses_fixed_and_metric(kim):
    lidar = roadsight.sensor("pandar40p")
    poses = poses_grid(6)
    alone = kim.score_poses(lidar, poses, fixed=[], returns="total")
    assert alone.tolist() == kim.score_poses(lidar, poses, returns="alone").tolist()
    ref = [(lidar, [0.222, 2.039, 6.5, 0.0, 0.0, 0.0])]
    assert kim.score_poses(lidar, poses, fixed=ref).tolist() == kim.score_poses(lidar, poses).tolist()
    surface = kim.score_poses(lidar, poses, metric="surface")
    assert (surface < kim.score_poses(lidar, poses)).all()
    assert kim.score_poses(lidar, np.zeros((0, 6))).shape == (0,)


def test_score_poses_bad_input(kim):
    lidar = roadsight.sensor("pandar40p")
    with pytest.raises(roadsight.BadInput, match=r"poses: expected an array of shape \(N, 6\), got shape \(4, 3\)"):
        kim.score_poses(lidar, np.zeros((4, 3)))
    with pytest.raises(roadsight.BadInput, match=r"poses\[1\]"):
        kim.score_poses(lidar, [[0, 0, 5, 0, 0, 0], [500, 0, 5, 0, 0, 0]])
    with pytest.raises(roadsight.BadInput, match="returns"):
        kim.score_poses(lidar, poses_grid(2), returns="lo")
    with pytest.raises(roadsight.BadInput, match="road users"):
        kim.score_poses(lidar, poses_grid(2), metric="traffic_entropy")
    with pytest.raises(roadsight.BadInput, match=r"fixed\[0\]"):
        kim.score_poses(lidar, poses_grid(2), fixed=[("pandar40p", [0, 0, 5])])
    with pytest.raises(roadsight.BadInput, match=r"fixed\[0\] pose: give 6 numbers"):
        kim.score_poses(lidar, poses_grid(2), fixed=[(lidar, [0, 0, 5, 0])])
    with pytest.raises(TypeError):
        kim.score_poses("pandar40p", poses_grid(2))


def test_score_poses_releases_the_gil(kim):
    """A Python thread keeps running while score_poses walks its poses."""
    lidar = roadsight.sensor("pandar40p")
    poses = poses_grid(60)
    ticks = []
    started = threading.Event()
    stop = threading.Event()

    def count():
        started.set()
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    started.wait()
    t0 = time.perf_counter()
    kim.score_poses(lidar, poses)
    t1 = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if t0 < x < t1]
    # The call takes about a second; with the GIL held the thread could not tick at all.
    assert t1 - t0 > 0.05
    assert len(during) >= 10, f"the other thread ticked {len(during)} times in {t1 - t0:.2f} s"


def test_covered_mask(kim):
    lidar = roadsight.sensor("pandar40p")
    pose = [10.0, 5.0, 6.0, 0.0, 0.0, 0.0]
    m = kim.covered_mask([(lidar, pose)])
    assert m.shape == kim.shape and m.dtype == np.bool_
    alone = kim.score_poses(lidar, [pose], fixed=[])
    assert m.sum() == alone[0]
    # The module's function is the same, and the scenario's sensors are the default.
    assert (roadsight.covered_mask(kim, [(lidar, pose)]) == m).all()
    assert kim.covered_mask().sum() == kim.evaluate()["lo"]
    # A covered voxel is reachable: every occupied covered voxel is a first hit.
    assert (m & kim.weighted_mask()).sum() > 0


# Road users


def test_road_users_equal_the_command_line(cli, tmp_path):
    """A scenario with [traffic]: evaluate's `traffic` block and road_users_seen per pose, as the
    command line gives them."""
    scenario = str(INTERSECTION / "traffic.toml")
    space = roadsight.Space.from_file(scenario)
    assert space.has_traffic and space.metric == "road_users_seen"
    want = json.loads(subprocess.run([cli, "evaluate", scenario, "--json"], check=True, capture_output=True, text=True).stdout)
    got = space.evaluate()
    assert without_timings(got) == without_timings(want)
    assert got["traffic"]["road_users"]["pairs"] > 0
    poses = np.array([[x, y, 4.5, 0.0, 5.0, yaw] for x in (-30.0, 0.0, 25.0) for y in (-10.0, 10.0) for yaw in (0.0, 90.0)])
    f = tmp_path / "poses.csv"
    np.savetxt(f, poses, delimiter=",", fmt="%.17g")
    run = subprocess.run(
        [cli, "evaluate", scenario, "--poses", str(f), "--json"], check=True, capture_output=True, text=True
    )
    want_poses = [r["lo"] for r in json.loads(run.stdout)["results"]]
    lidar = roadsight.sensor("pandar40p")
    seen = space.score_poses(lidar, poses)
    assert seen.tolist() == want_poses
    # Road users seen are counted in (frame, road user) pairs, at most all of them.
    assert (seen <= got["traffic"]["road_users"]["pairs"]).all()
    entropy = space.score_poses(lidar, poses, metric="traffic_entropy")
    lo = space.score_poses(lidar, poses, metric="lo")
    assert entropy.shape == lo.shape == seen.shape and (lo > 0).all()
