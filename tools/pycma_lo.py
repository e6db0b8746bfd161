"""pycma driving roadsight as its evaluator: one searched lidar beside a scenario's fixed ones,
the other half of issue 45's CMA-ES comparison (tools/pycma_reference.py holds the synthetic
half). Run:

    pip install ./python cma==4.6.0 numpy
    python3 tools/pycma_lo.py SCENARIO.toml --evaluations 5561 --seeds 1-10

SCENARIO has one searched `[[sensors]]` entry (`search = {...}`, no mount areas); the rest are
fixed. pycma searches the same space as `roadsight optimize --method cmaes`: each searched
component a coordinate of [0, 1] (value = lo + (hi - lo) u), a sample mapped into the box by
reflection at its bounds, the first run from the box's centre with sigma0 0.3 of each side,
IPOP restarts (twice the population) from uniform points in the box, tolfun 0.5 (LO is a count)
and tolx 1e-6, within `--evaluations` poses in all. pycma's own defaults do the rest (active
CMA, its weights, rates and stopping rules). Prints one line per seed and the mean; `--json`
writes them.
"""

import argparse
import json
import sys
import tomllib

import cma
import numpy as np

import roadsight

COMPONENTS = ["x", "y", "z", "roll_deg", "pitch_deg", "yaw_deg"]


def reflect01(y: np.ndarray) -> np.ndarray:
    """The triangle wave of period 2 that maps R onto [0, 1] (roadsight's `reflect01`)."""
    r = np.mod(y, 2.0)
    return np.where(r > 1.0, 2.0 - r, r)


def searched(path: str):
    """The searched entry's index among the scenario's sensors, its bounds per component, and
    the fixed values of the components it does not search."""
    with open(path, "rb") as f:
        sc = tomllib.load(f)
    found = [(i, s) for i, s in enumerate(sc.get("sensors", [])) if "search" in s]
    if len(found) != 1:
        sys.exit(f"{path}: give exactly one searched [[sensors]] entry (found {len(found)})")
    index, entry = found[0]
    search = entry["search"]
    if "mount_areas" in search:
        sys.exit(f"{path}: mount areas are not mapped here; search a box")
    bounds = [(c, search[c]) for c in COMPONENTS if c in search]
    fixed = {c: search.get("fixed", {}).get(c, 0.0) for c in COMPONENTS if c not in search}
    return index, bounds, fixed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario")
    ap.add_argument("--evaluations", type=int, default=5561)
    ap.add_argument("--seeds", default="1-10", help="A-B or a comma list")
    ap.add_argument("--json", help="write the results here")
    a = ap.parse_args()
    if "-" in a.seeds:
        lo, hi = a.seeds.split("-")
        seeds = list(range(int(lo), int(hi) + 1))
    else:
        seeds = [int(s) for s in a.seeds.split(",")]
    scenario = roadsight.Scenario.from_file(a.scenario)
    space = scenario.space()
    index, bounds, fixed = searched(a.scenario)
    sensor = scenario.sensor(index)
    n = len(bounds)
    lo = np.array([b[0] for _, b in bounds])
    hi = np.array([b[1] for _, b in bounds])

    def poses(us) -> np.ndarray:
        out = np.zeros((len(us), 6))
        for c, v in fixed.items():
            out[:, COMPONENTS.index(c)] = v
        vals = lo + (hi - lo) * reflect01(np.asarray(us))
        for k, (c, _) in enumerate(bounds):
            out[:, COMPONENTS.index(c)] = vals[:, k]
        return out

    def inside(p: np.ndarray) -> np.ndarray:
        return np.all((p[:, :3] >= np.array(space.min)) & (p[:, :3] <= np.array(space.max)), axis=1)

    results = []
    for seed in seeds:
        rng = np.random.default_rng(seed)
        first = [True]

        def start():
            # The first run from the box's centre, every restart from a uniform point in it.
            if first[0]:
                first[0] = False
                return np.full(n, 0.5)
            return rng.uniform(0.0, 1.0, n)

        seen = {"best": 0, "evaluations": 0}

        def scores(us):
            p = poses(us)
            ok = inside(p)
            lo_ = np.full(len(us), -1.0)
            if ok.any():
                lo_[ok] = space.score_poses(sensor, p[ok])
            # The best over every run (pycma's result is its last run's), within the budget.
            left = a.evaluations - seen["evaluations"]
            if left > 0:
                seen["best"] = max(seen["best"], int(lo_[:left].max()))
            seen["evaluations"] += len(us)
            return list(-lo_)

        opts = {
            "seed": seed,
            "maxfevals": a.evaluations,
            "tolfun": 0.5,
            "tolx": 1e-6,
            "verbose": -9,
        }
        cma.fmin2(None, start, 0.3, opts, parallel_objective=scores, restarts=9, incpopsize=2, bipop=False)
        evals = min(seen["evaluations"], a.evaluations)
        results.append({"seed": seed, "lo": seen["best"], "evaluations": evals})
        print(f"seed {seed}: LO {seen['best']:,} after {evals} evaluations", flush=True)
    mean = float(np.mean([r["lo"] for r in results]))
    print(f"mean {mean:,.1f} over {len(results)} seeds", flush=True)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"pycma": cma.__version__, "results": results, "mean": mean}, f, indent=1)


if __name__ == "__main__":
    main()
