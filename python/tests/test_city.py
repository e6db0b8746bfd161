"""roadsight.city: the local engine equals the command line; Ray (a local cluster the test
starts) gives the same city.csv; shards of the command line merged from Python."""

import json
import os
import subprocess

import pytest

import roadsight
import roadsight.city
from conftest import HELSINKI

OSM = HELSINKI / "helsinki-center.osm.pbf"
BBOX = (24.9395, 60.1700, 24.9428, 60.1707)
SMALL = dict(bbox=BBOX, site_radius=30.0, budget=5)


def test_junctions():
    js = roadsight.city.junctions(OSM, bbox=BBOX)
    assert [j["id"] for j in js] == ["j25413711", "j314765526", "j314765527", "j317704054"]
    assert all(60.16 < j["lat"] < 60.18 and j["signals"] for j in js)
    assert len(roadsight.city.junctions(OSM, bbox=BBOX, radius=100.0)) < len(js)
    with pytest.raises(roadsight.BadInput, match="bbox"):
        roadsight.city.junctions(OSM, bbox=(24.94, 60.17))
    with pytest.raises(roadsight.BadInput, match="area"):
        roadsight.city.junctions(OSM)


def test_the_defaults_are_the_command_lines(cli):
    # One source: the library's CityOpts gives both the flags' defaults and DEFAULTS.
    text = subprocess.run([cli, "city", "plan", "--help"], check=True, capture_output=True, text=True).stdout
    shown = {}
    flag = None
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("--"):
            flag = line.split()[0][2:].replace("-", "_")
        if flag and "[default: " in line:
            shown[flag] = line.split("[default: ", 1)[1].split("]", 1)[0]
    assert set(roadsight.city.DEFAULTS) <= set(shown), shown
    for key, value in roadsight.city.DEFAULTS.items():
        assert str(value) == shown[key] or float(value) == float(shown[key]), (key, value, shown[key])


def test_the_local_engine_equals_the_command_line(tmp_path, cli):
    subprocess.run(
        [cli, "city", "plan", str(OSM), "--bbox", ",".join(map(str, BBOX)), "--site-radius", "30", "--budget", "5", "--out", str(tmp_path / "cli")],
        check=True,
        capture_output=True,
    )
    steps = []
    got = roadsight.city.plan(OSM, tmp_path / "py", progress=lambda s, b, e: steps.append(s), **SMALL)
    want = json.loads((tmp_path / "cli" / "city.json").read_text())
    assert got == want
    assert (tmp_path / "py" / "city.csv").read_text() == (tmp_path / "cli" / "city.csv").read_text()
    assert got["sensors"] == 5 and got["junctions"] == 4
    assert steps and max(steps) == 4
    with pytest.raises(roadsight.BadInput, match="--resume"):
        roadsight.city.plan(OSM, tmp_path / "py", **SMALL)
    assert roadsight.city.plan(OSM, tmp_path / "py", resume=True, **SMALL) == want
    with pytest.raises(roadsight.BadInput, match="does not place a city"):
        roadsight.city.plan(OSM, tmp_path / "y", method="es", **SMALL)
    with pytest.raises(roadsight.BadInput, match="engine"):
        roadsight.city.plan(OSM, tmp_path / "x", engine="spark", **SMALL)


def test_shards_of_the_command_line_merge_in_python(tmp_path, cli):
    for shard in ["0/2", "1/2"]:
        subprocess.run(
            [cli, "city", "plan", str(OSM), "--bbox", ",".join(map(str, BBOX)), "--site-radius", "30", "--budget", "5", "--out", str(tmp_path), "--shard", shard],
            check=True,
            capture_output=True,
        )
    merged = roadsight.city.merge(tmp_path)
    local = roadsight.city.plan(OSM, tmp_path / "local", **SMALL)
    assert merged == local
    assert roadsight.city.merge(tmp_path, budget=2)["sensors"] == 2


def test_ray_gives_the_local_result(tmp_path):
    if os.environ.get("ROADSIGHT_REQUIRE_RAY") != "1":
        pytest.importorskip("ray", reason="pip install 'ray[default]' to test the Ray engine (CI installs it)")
    import ray

    local = roadsight.city.plan(OSM, tmp_path / "local", **SMALL)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        done = []
        got = roadsight.city.plan(OSM, tmp_path / "ray", engine="ray", progress=lambda s, b, e: done.append(s), **SMALL)
    finally:
        ray.shutdown()
    assert got == local
    assert (tmp_path / "ray" / "city.csv").read_text() == (tmp_path / "local" / "city.csv").read_text()
    assert (tmp_path / "ray" / "city.geojson").read_text() == (tmp_path / "local" / "city.geojson").read_text()
    assert done == [1, 2, 3, 4]
    for j in got["sites"]:
        # A light report of the sensors the city gave the site, none for a site given none.
        report = tmp_path / "ray" / "sites" / j["junction"] / "report"
        assert (report / "report.html").exists() == (j["sensors"] > 0)
        assert not (report / "coverage.ply").exists()
    # No reports when asked for none; the same plan.
    bare = roadsight.city.plan(OSM, tmp_path / "bare", report=False, **SMALL)
    assert bare["sites"] == local["sites"]
    assert not any((tmp_path / "bare" / "sites" / j["junction"] / "report").exists() for j in bare["sites"])
