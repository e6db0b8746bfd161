"""A city plan of every signal-controlled junction within 800 m of the shipped Helsinki
extract's centre (examples/helsinki/within-800m.geojson), on this machine's cores
(engine="local", the command line's job) and on a local Ray cluster of N workers
(engine="ray"): wall time, peak memory (the summed RSS of this process and every Ray process,
sampled every 0.1 s), and whether both wrote the same city.csv (BENCHMARKS.md, "City plans").

    python python/bench/city.py [--workers 2] [--budget 40] [--out /tmp/city-bench]
"""

import argparse
import shutil
import threading
import time
from pathlib import Path

import psutil

import roadsight.city

ROOT = Path(__file__).resolve().parents[2]
OSM = ROOT / "examples" / "helsinki" / "helsinki-center.osm.pbf"
AREA = ROOT / "examples" / "helsinki" / "within-800m.geojson"


class Peak:
    """The largest summed RSS of this process and its descendants while running."""

    def __init__(self):
        self.peak = 0
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self.sample, daemon=True)

    def sample(self):
        me = psutil.Process()
        while not self.stop.is_set():
            total = 0
            for p in [me, *me.children(recursive=True)]:
                try:
                    total += p.memory_info().rss
                except psutil.Error:
                    pass
            self.peak = max(self.peak, total)
            time.sleep(0.1)

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.stop.set()
        self.thread.join()


def run(engine, out, budget):
    shutil.rmtree(out, ignore_errors=True)
    with Peak() as peak:
        t = time.perf_counter()
        result = roadsight.city.plan(OSM, out, polygon=AREA, budget=budget, engine=engine)
        wall = time.perf_counter() - t
    return result, wall, peak.peak


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--budget", type=int, default=40)
    ap.add_argument("--out", default="/tmp/city-bench")
    a = ap.parse_args()
    out = Path(a.out)
    local, lw, lm = run("local", out / "local", a.budget)
    import ray

    t = time.perf_counter()
    ray.init(num_cpus=a.workers, include_dashboard=False, log_to_driver=False)
    start = time.perf_counter() - t
    try:
        remote, rw, rm = run("ray", out / "ray", a.budget)
    finally:
        ray.shutdown()
    same = (out / "local" / "city.csv").read_text() == (out / "ray" / "city.csv").read_text()
    n = local["junctions"]
    print(f"{n} junctions, {local['sensors']} sensors, LO {local['total_lo']:,}, bound {local['bound']:,.0f} (gap {100 * local['gap']:.2f} %)")
    print(f"local (rayon, {psutil.cpu_count()} cores): {lw:.1f} s, peak {lm / 2**20:.0f} MiB, {lw / n:.2f} s per junction")
    print(f"Ray ({a.workers} local workers): {rw:.1f} s (+ {start:.1f} s to start the cluster), peak {rm / 2**20:.0f} MiB, {rw / n:.2f} s per junction")
    print("the same city.csv:", same)
    if not same or remote != local:
        raise SystemExit("the engines disagree")


if __name__ == "__main__":
    main()
