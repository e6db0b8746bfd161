"""score_poses from Python against the command line's `evaluate --poses` on the same 1,000 poses
of the shipped Helsinki site (kim.toml: beside its reference Pandar40P), alternating, each
timed REPEATS times; the medians and their ratio (BENCHMARKS.md, "Python").

    python python/bench/score_poses.py [--cli target/release/roadsight] [--poses 1000] [--repeats 3]

The command line's figure is its own `elapsed_ms` (the scoring, without reading the map), and
Python's the wall time of the one `score_poses` call (array in, array out); both score the same
poses with the same fixed sensor and must give the same numbers."""

import argparse
import csv
import json
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

import roadsight

ROOT = Path(__file__).resolve().parents[2]
KIM = ROOT / "examples" / "helsinki" / "kim.toml"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cli", default=str(ROOT / "target" / "release" / "roadsight"))
    ap.add_argument("--poses", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    rng = np.random.default_rng(7)
    k = a.poses
    poses = np.column_stack(
        [rng.uniform(-60, 60, k), rng.uniform(-60, 60, k), rng.uniform(3, 8, k),
         rng.uniform(-10, 10, k), rng.uniform(-10, 10, k), rng.uniform(-180, 180, k)]
    )
    with tempfile.TemporaryDirectory() as tmp:
        f = Path(tmp) / "poses.csv"
        with open(f, "w", newline="") as out:
            w = csv.writer(out)
            for p in poses:
                w.writerow([repr(float(v)) for v in p])
        space = roadsight.Space.from_file(KIM)
        lidar = roadsight.sensor("pandar40p")
        cli_ms, py_ms = [], []
        for _ in range(a.repeats):
            run = subprocess.run(
                [a.cli, "evaluate", str(KIM), "--poses", str(f), "--model", "pandar40p", "--json"],
                check=True, capture_output=True, text=True,
            )
            got = json.loads(run.stdout)
            cli_ms.append(got["elapsed_ms"])
            t = time.perf_counter()
            lo = space.score_poses(lidar, poses)
            py_ms.append((time.perf_counter() - t) * 1e3)
            assert lo.tolist() == [r["lo"] for r in got["results"]], "Python and the command line disagree"
    c, p = statistics.median(cli_ms), statistics.median(py_ms)
    print(f"{k} poses, {a.repeats} runs each, threads {got['threads']}")
    print(f"command line evaluate --poses: median {c:.0f} ms ({', '.join(f'{x:.0f}' for x in cli_ms)})")
    print(f"Python score_poses:            median {p:.0f} ms ({', '.join(f'{x:.0f}' for x in py_ms)})")
    print(f"Python / command line: {p / c:.3f}")


if __name__ == "__main__":
    main()
