#!/usr/bin/env python3
"""Do two roadsight binaries give the same values? Runs the README's commands, the demo and the
shipped examples with each (small budgets, fixed seeds), then compares every JSON and CSV file
they write (GeoJSON too) and every `--json` they print, leaving out timings.

usage: tools/same_values.py OLD_ROADSIGHT NEW_ROADSIGHT [--work DIR] [--renamed FILE]

Timings left out: keys `elapsed_s`, `elapsed_ms`, `load_ms`, `seconds`, `version`,
`poses_per_s` and CSV columns of those names; paths are compared with each run's own folder
(its output folder, the demo's temporary copy) replaced by a placeholder. `--renamed FILE` takes a JSON object {"old.path": "new.path"} of keys a
result type renamed (CHANGELOG.md lists them): the old value must be found under the new key.
Prints each difference (file, key path, old, new) and exits 1 when there is one, 0 when every
value is the same. Runs from the repository's root (the examples are read from there).
`--compare-only` compares what an earlier run left in `--work` (each binary's files and its
`--json` output, kept as `printed-NAME.json`) without running anything. The journal of
`compare` is compared without its `report` key, a fingerprint of report.html, whose tables
show timings.
"""
import argparse
import csv
import io
import json
import os
import re
import shutil
import subprocess
import sys

TIMING = {"elapsed_s", "elapsed_ms", "load_ms", "seconds", "version", "poses_per_s"}

# (name, arguments; OUT is replaced by the run's output folder). Small budgets: the check is
# about equal values, not good ones.
COMMANDS = [
    ("demo", ["demo", "--json", "--out", "OUT/demo"]),
    ("evaluate", ["evaluate", "examples/intersection/scenario.toml", "--json"]),
    ("evaluate-helsinki", ["evaluate", "examples/helsinki/kim.toml", "--json"]),
    ("evaluate-traffic", ["evaluate", "examples/intersection/traffic.toml", "--json"]),
    ("inspect", ["inspect", "examples/intersection/site.laz", "--json"]),
    ("sensors", ["sensors", "--json"]),
    ("ga", ["optimize", "examples/intersection/optimize.toml", "--out", "OUT/ga",
            "--generations", "3", "--population", "10"]),
    ("cmaes", ["optimize", "examples/intersection/cmaes.toml", "--out", "OUT/cmaes"]),
    ("es", ["optimize", "examples/intersection/autoscoop.toml", "--out", "OUT/es"]),
    ("exact", ["optimize", "examples/intersection/placement.toml", "--out", "OUT/exact",
               "--method", "exact"]),
    ("greedy", ["optimize", "examples/intersection/placement.toml", "--out", "OUT/greedy",
                "--method", "greedy"]),
    ("cover-exact", ["optimize", "examples/intersection/autoscoop.toml", "--out",
                     "OUT/cover-exact", "--method", "exact"]),
    ("simulate", ["simulate", "examples/intersection/traffic.toml", "--frames", "0..3",
                  "--out", "OUT/scans"]),
    ("from-osm", ["site", "from-osm", "examples/helsinki/helsinki-center.osm.pbf",
                  "--center", "60.17045,24.93985", "--radius", "80", "--out", "OUT/site"]),
    ("from-mesh", ["site", "from-mesh", "examples/mesh/street.obj", "--ground", "flat",
                   "--out", "OUT/street"]),
    ("from-cityjson", ["site", "from-cityjson", "examples/cityjson/block.city.json",
                       "--out", "OUT/block"]),
    ("osm-optimize", ["optimize", "OUT/site/scenario.toml", "--out", "OUT/site/results"]),
    ("compare", ["compare", "examples/intersection/optimize.toml", "--out", "OUT/compare",
                 "--seeds", "2", "--methods", "greedy,exact,random,cmaes,joint",
                 "--budget", "300"]),
    ("compare-ground", ["compare", "examples/intersection/autoscoop.toml", "--out",
                        "OUT/compare-ground", "--seeds", "1", "--ga-seeds", "1",
                        "--generations", "3"]),
]


def run_all(binary, out):
    if os.path.exists(out):
        shutil.rmtree(out)
    os.makedirs(out)
    printed = {}
    for name, args in COMMANDS:
        argv = [binary] + [a.replace("OUT", out) for a in args]
        p = subprocess.run(argv, capture_output=True, text=True)
        if p.returncode != 0:
            sys.exit(f"{name}: {' '.join(argv)} exited {p.returncode}:\n{p.stderr[-2000:]}")
        if "--json" in args:
            printed[name] = json.loads(p.stdout)
            with open(os.path.join(out, f"printed-{name}.json"), "w", encoding="utf-8") as f:
                f.write(p.stdout)
        print(f"  {name}: ok", file=sys.stderr)
    return printed


def files(root):
    out = {}
    for d, _, names in os.walk(root):
        for n in names:
            if n.endswith((".json", ".geojson", ".csv")) and not n.startswith("checkpoint"):
                p = os.path.join(d, n)
                out[os.path.relpath(p, root)] = p
    return out


def load(path):
    text = open(path, encoding="utf-8").read()
    if path.endswith((".json", ".geojson")):
        return json.loads(text)
    return list(csv.DictReader(io.StringIO(text)))


# Paths that name each run's own folders: the run's output folder (its `old` or `new`) and the
# demo's temporary copy of the sites (named by its process id).
PLACES = [
    (re.compile(r"/(old|new)/"), "/RUN/"),
    (re.compile(r"roadsight-demo-[0-9]+"), "roadsight-demo-PID"),
]


def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in TIMING}
    if isinstance(v, list):
        return [strip(x) for x in v]
    if isinstance(v, str):
        for pattern, to in PLACES:
            v = pattern.sub(to, v)
    return v


def rename(v, renamed):
    """Moves the values at renamed keys (dotted paths, `*` for any list item) to their new keys."""
    for old, new in renamed.items():
        v = move(v, old.split("."), new.split("."))
    return v


def move(v, old, new):
    if not old:
        return v
    if old[0] == "*" and isinstance(v, list):
        return [move(x, old[1:], new[1:]) for x in v]
    if isinstance(v, dict) and old[0] in v:
        if len(old) == 1:
            v = dict(v)
            v[new[0]] = v.pop(old[0])
            return v
        v = dict(v)
        v[old[0]] = move(v[old[0]], old[1:], new[1:])
        if old[0] != new[0]:
            v[new[0]] = v.pop(old[0])
        return v
    return v


def diff(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a:
                out.append((path + [k], "(absent)", b[k]))
            elif k not in b:
                out.append((path + [k], a[k], "(absent)"))
            else:
                diff(a[k], b[k], path + [k], out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append((path, f"{len(a)} items", f"{len(b)} items"))
        for i, (x, y) in enumerate(zip(a, b)):
            diff(x, y, path + [str(i)], out)
    elif a != b:
        out.append((path, a, b))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--work", default="target/same-values")
    ap.add_argument("--renamed", help="JSON file of renamed keys {old.path: new.path}")
    ap.add_argument("--keep-old", action="store_true",
                    help="take OLD's outputs that an earlier run left in --work; run NEW only")
    ap.add_argument("--compare-only", action="store_true",
                    help="compare what an earlier run left in --work, without running")
    ap.add_argument("--allow-new-keys", action="store_true",
                    help="keys only the new binary writes are not differences")
    a = ap.parse_args()
    renamed = json.load(open(a.renamed)) if a.renamed else {}
    if not a.compare_only:
        if not a.keep_old:
            print(f"old: {a.old}", file=sys.stderr)
            run_all(os.path.abspath(a.old), os.path.join(a.work, "old"))
        print(f"new: {a.new}", file=sys.stderr)
        run_all(os.path.abspath(a.new), os.path.join(a.work, "new"))
    # What `--json` printed is kept as printed-NAME.json in each run's folder.
    pairs = []
    of, nf = files(os.path.join(a.work, "old")), files(os.path.join(a.work, "new"))
    for rel in sorted(set(of) | set(nf)):
        if rel not in of or rel not in nf:
            print(f"{rel}: written by {'new' if rel in nf else 'old'} only")
            if rel in of:
                pairs.append((rel, load(of[rel]), None))
            continue
        x, y = load(of[rel]), load(nf[rel])
        if rel.endswith("compare-runs.json"):
            # The journal's `report` is a fingerprint of report.html, whose tables show the
            # runs' times.
            x.pop("report", None)
            y.pop("report", None)
        pairs.append((rel, x, y))
    differences = 0
    checked = 0
    for name, x, y in pairs:
        if y is None:
            differences += 1
            continue
        checked += 1
        out = []
        diff(strip(rename(x, renamed)), strip(y), [], out)
        for p, u, v in out:
            if a.allow_new_keys and u == "(absent)":
                continue
            differences += 1
            print(f"{name}: {'.'.join(p) or '(top)'}: {u!r} -> {v!r}")
    print(f"{checked} outputs compared, {differences} differences")
    sys.exit(1 if differences else 0)


if __name__ == "__main__":
    main()
