"""AutoSCOOP's two readings side by side on three sites (BENCHMARKS.md, "AutoSCOOP as published").

    python3 tools/autoscoop_readings.py [--roadsight target/debug/roadsight] [--seeds 1,2] [--sites sample,helsinki,allroads] [--greedy]

Runs `roadsight optimize` (the ES, `--no-report`) on each site with the paper's reading (the
defaults) and with the reading before it (`coverage_test = "density"`, `chi_score = "capped"`,
`tau = "mean"`, `centroid = "hits"`, `selection = "best"`), in a temporary copy of `examples/`,
and prints one Markdown row per run: cameras, coverage, masts, cluster ratio, overlap factor,
relative coverage, epochs a sensor, the median chi(i) and the share of covered cells at chi's
cap, and the wall time. The sites: the sample (`examples/intersection/autoscoop.toml`), the
Helsinki example (`examples/helsinki/autoscoop.toml`) and Helsinki's all roads (that file with
every road of `roads.geojson` as the target and a 1.5 m square around each of the 30 poles of
`poles.csv` as sensor areas). `--greedy` adds the greedy cover of each site under either test.
"""

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EARLIER = {
    "objective": ['coverage_test = "density"', 'chi_score = "capped"', 'tau = "mean"', 'centroid = "hits"'],
    "optimize": ['selection = "best"'],
}
SITES = {
    "sample": "intersection/autoscoop.toml",
    "helsinki": "helsinki/autoscoop.toml",
    "allroads": "helsinki/allroads.toml",
}


def all_roads(examples: Path) -> None:
    """Writes helsinki/allroads.toml beside the Helsinki example."""
    h = examples / "helsinki"
    text = (h / "autoscoop.toml").read_text().replace('geojson = "roads-centre.geojson"', 'geojson = "roads.geojson"')
    head, rest = text.split("[[sensor_areas]]", 1)
    tail = rest[rest.index("[[sensors]]"):]
    areas = ""
    for line in (h / "poles.csv").read_text().splitlines()[1:]:
        if not line.strip():
            continue
        x, y = (float(v) for v in line.split(",")[:2])
        ring = [[x - 0.75, y - 0.75], [x + 0.75, y - 0.75], [x + 0.75, y + 0.75], [x - 0.75, y + 0.75]]
        areas += "[[sensor_areas]]\npolygon = " + json.dumps([[round(a, 2), round(b, 2)] for a, b in ring]) + "\n"
    (h / "allroads.toml").write_text(head + areas + tail)


def variant(path: Path, name: str, keys: dict) -> Path:
    text = path.read_text()
    for table, lines in keys.items():
        if lines:
            text = text.replace(f"[{table}]\n", f"[{table}]\n" + "\n".join(lines) + "\n", 1)
    out = path.with_name(f"{path.stem}-{name}.toml")
    out.write_text(text)
    return out


def run(exe: str, scenario: Path, out: Path, args: list) -> tuple:
    t = time.monotonic()
    r = subprocess.run([exe, "optimize", str(scenario), "--out", str(out), "--no-report", "--quiet", *args], capture_output=True, text=True)
    secs = time.monotonic() - t
    if r.returncode:
        return None, r.stderr.strip().splitlines()[-1] if r.stderr.strip() else f"exit {r.returncode}", secs
    return json.loads((out / "result.json").read_text()), None, secs


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--roadsight", default=str(ROOT / "target" / "debug" / "roadsight"))
    ap.add_argument("--seeds", default="1")
    ap.add_argument("--sites", default="sample,helsinki,allroads")
    ap.add_argument("--greedy", action="store_true")
    a = ap.parse_args()
    sites = a.sites.split(",")
    if any(s not in SITES for s in sites):
        print(f"autoscoop_readings: --sites takes {', '.join(SITES)}", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        examples = Path(tmp) / "examples"
        shutil.copytree(ROOT / "examples", examples)
        all_roads(examples)
        print("| site | reading | seed | cameras | coverage % | masts | cluster ratio | overlap factor | relative coverage | epochs a sensor | chi median | chi at cap | s |")
        print("| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
        for site in sites:
            path = examples / SITES[site]
            for seed in a.seeds.split(","):
                for reading, keys in (("paper", {}), ("earlier", EARLIER)):
                    sc = variant(path, reading, keys)
                    j, err, secs = run(a.roadsight, sc, Path(tmp) / f"{site}-{reading}-{seed}", ["--seed", seed])
                    if err:
                        print(f"| {site} | {reading} | {seed} | {err} |")
                        continue
                    ss = j["sensors"]
                    n = max(len(ss), 1)
                    chi = sum(s["chi_median"] for s in ss) / n
                    cap = sum(s["chi_at_cap"] for s in ss) / n
                    print(f"| {site} | {reading} | {seed} | {len(ss)} | {100 * j['coverage']:.2f} | {len(j['masts'])} | "
                          f"{j['cluster_ratio']:.2f} | {j['overlap_factor']:.2f} | {j['relative_coverage']:.2f} | "
                          f"{j['epochs_per_sensor']:.1f} | {chi:.2f} | {100 * cap:.1f} % | {secs:.0f} |", flush=True)
            if a.greedy:
                for reading, keys in (("paper", {}), ("earlier", {"objective": ['coverage_test = "density"']})):
                    sc = variant(path, "greedy-" + reading, keys)
                    j, err, secs = run(a.roadsight, sc, Path(tmp) / f"{site}-greedy-{reading}", ["--method", "greedy"])
                    if err:
                        print(f"| {site} | greedy, {reading} test | | {err} |")
                        continue
                    print(f"| {site} | greedy cover, {reading} test | | {j['count']} | {100 * j['coverage']:.2f} | | | "
                          f"{j.get('overlap_factor', 0):.2f} | | | | | {secs:.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
