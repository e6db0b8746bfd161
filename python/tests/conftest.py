"""Fixtures of the Python package's tests: the repository's sample sites, a small scenario, and
the command line to compare against."""

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HELSINKI = ROOT / "examples" / "helsinki"
INTERSECTION = ROOT / "examples" / "intersection"

# The keys that time a run: the only ones the command line and Python may differ in.
TIMINGS = {"load_ms", "elapsed_ms", "ms_per_pose", "elapsed_s"}


def without_timings(value):
    """`value` (a result dict) with its timing keys left out, at every depth."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


@pytest.fixture(scope="session")
def cli():
    """The `roadsight` command line: $ROADSIGHT_CLI, else the workspace's release build in
    $CARGO_TARGET_DIR (default ROOT/target), built here when missing."""
    given = os.environ.get("ROADSIGHT_CLI")
    if given:
        return given
    target = Path(os.environ.get("CARGO_TARGET_DIR") or ROOT / "target")
    if not target.is_absolute():
        target = ROOT / target
    exe = target / "release" / "roadsight"
    if not exe.exists():
        cargo = shutil.which("cargo")
        assert cargo, "the tests compare with the command line: install Rust (rustup) or set ROADSIGHT_CLI"
        subprocess.run(
            [cargo, "build", "--release", "--locked", "-p", "roadsight-cli"], cwd=ROOT, check=True
        )
    return str(exe)


SMALL = """
[map]
path = "{map}"

[space]
min = [-24.0, -12.0, -1.0]
max = [24.0, 12.0, 7.0]
voxel_m = 0.4

[[sensors]]
name = "reference"
model = "vlp16"
pose = {{ x = -8.6, y = -9.6, z = 4.5 }}

[[sensors]]
name = "GA #1"
model = "vlp16"
search = {{ x = [-20.0, 20.0], y = [-10.0, 10.0], z = [3.0, 6.0], roll_deg = [-10.0, 10.0], pitch_deg = [-10.0, 10.0] }}

[optimize]
method = "ga"
population = 10
generations = {generations}
two_opt = "off"
seed = 1
"""


def write_small(folder: Path, generations: int = 6) -> Path:
    """A small scenario (a 48 x 24 x 8 m space of the synthetic intersection, one VLP-16 fixed and
    one placed by a small GA) in `folder`."""
    path = folder / "small.toml"
    path.write_text(SMALL.format(map=INTERSECTION / "site.laz", generations=generations))
    return path


@pytest.fixture
def small(tmp_path):
    return write_small(tmp_path)
