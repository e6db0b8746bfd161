"""Runs the README's commands as a new user would, in order, on a fresh copy of the repository,
and checks that each exits as stated and writes what it names. CI runs it (.ci/run).

    python3 tools/readme_check.py [--roadsight target/debug/roadsight] [--long] [--keep DIR]

Every ```sh block of README.md is run, line by line (a line ending in a backslash continues on
the next), with `bash` in a copy of the repository's committed files (`git archive HEAD`), the
folder of `--roadsight` first on PATH (the README calls the tool `roadsight`, installed once at
its top). A block is left out when an HTML comment just above it says so:

    <!-- readme-check: long -->            too long for CI (an install, the tests, a full GA)
    <!-- readme-check: skip: why -->       not runnable as written (placeholders, a cluster)

`--long` runs the long blocks too. A command exits 0 unless its line ends with the comment
`# exits N`. After each command, every `--out DIR` it names must exist and hold a file, and
every path it reads (an `examples/...` file, or a name with a map, scenario or data extension
that is not an output) must exist. Comment lines just below a command state what it shows,
and are checked too:

    # prints: 56 junctions        its output (stdout and stderr) holds this text, runs of
                                  spaces in either counting as one
    # writes: city/city.html      this file exists after it ran (relative to the copy)

so a number the prose gives beside a block is one the block's command prints (the prose's
timings are the exception: BENCHMARKS.md says where each comes from). Exits 1 naming every
command that failed, 2 on bad arguments.
"""

import argparse
import os
import re
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
MARK = re.compile(r"<!--\s*readme-check:\s*(long|skip)\b[^>]*-->")
EXITS = re.compile(r"#\s*exits\s+(\d+)\s*$")
STATES = re.compile(r"^#\s*(prints|writes):\s*(.+?)\s*$")
READS = (".toml", ".laz", ".las", ".pcd", ".ply", ".xyz", ".pbf", ".osm", ".json", ".csv", ".obj", ".glb", ".gltf", ".geojson")


def blocks(readme: str):
    """The ```sh blocks as (first line number, mark or None, commands)."""
    lines = readme.splitlines()
    out = []
    i = 0
    while i < len(lines):
        if lines[i].strip() == "```sh":
            above = "\n".join(lines[max(0, i - 3) : i])
            mark = MARK.findall(above)
            start = i + 1
            body = []
            i += 1
            while i < len(lines) and not lines[i].strip().startswith("```"):
                body.append(lines[i])
                i += 1
            out.append((start, mark[-1] if mark else None, commands(body)))
        i += 1
    return out


def commands(body):
    """The block's commands as (command, {"prints": [...], "writes": [...]}): continuations
    joined, blank lines and other comment lines left out."""
    out, cur = [], ""
    for line in body:
        s = line.rstrip()
        state = STATES.match(s.strip())
        if not cur and state and out:
            out[-1][1][state.group(1)].append(state.group(2))
            continue
        if not cur and (not s.strip() or s.strip().startswith("#")):
            continue
        if s.endswith("\\"):
            cur += s[:-1] + " "
            continue
        out.append(((cur + s).strip(), {"prints": [], "writes": []}))
        cur = ""
    if cur:
        out.append((cur.strip(), {"prints": [], "writes": []}))
    return out


def squeeze(text: str) -> str:
    return re.sub(r"[ \t]+", " ", text)


def check_states(states, output: str, work: Path):
    """What the command's output or files lack of what the README says it shows."""
    problems = []
    shown = squeeze(output)
    for want in states["prints"]:
        if squeeze(want) not in shown:
            problems.append(f"the README says it prints \"{want}\"; it did not")
    for path in states["writes"]:
        if not (work / path).exists():
            problems.append(f"the README says it writes {path}; it did not")
    return problems


def words(cmd: str):
    try:
        return shlex.split(cmd, comments=True)
    except ValueError:
        return cmd.split()


def check_files(cmd: str, work: Path, written: set):
    """What is wrong with the files `cmd` names, after it ran."""
    problems = []
    w = words(cmd)
    for i, word in enumerate(w):
        prev = w[i - 1] if i else ""
        if prev in ("--out", "--resume"):
            p = work / word
            written.add(word.rstrip("/"))
            if not p.exists() or (p.is_dir() and not any(p.iterdir())):
                problems.append(f"--out {word} was not written")
            continue
        if word.startswith("-") or "://" in word or "$" in word or any(c.isupper() for c in word):
            continue
        if word.startswith("examples/") or (word.endswith(READS) and "/" in word):
            by_earlier = any(word == d or word.startswith(d + "/") for d in written)
            if not (work / word).exists() and not by_earlier:
                problems.append(f"{word} does not exist")
    return problems


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--roadsight", default=str(ROOT / "target" / "debug" / "roadsight"))
    ap.add_argument("--long", action="store_true", help="run the blocks marked long too")
    ap.add_argument("--keep", help="run in this (new) folder and keep it")
    ap.add_argument("--timeout", type=float, default=900.0, help="seconds a command may take")
    ap.add_argument("--readme", default=str(ROOT / "README.md"), help="the Markdown file whose commands are run (README.md)")
    a = ap.parse_args(argv)
    exe = Path(a.roadsight).resolve()
    if not exe.is_file():
        print(f"readme_check: {exe}: no such program; build it (cargo build -p roadsight-cli) or give --roadsight", file=sys.stderr)
        return 2
    try:
        readme = Path(a.readme).read_text()
    except OSError as e:
        print(f"readme_check: --readme {a.readme}: {e.strerror}", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(a.keep).resolve() if a.keep else Path(tmp) / "clone"
        if work.exists():
            print(f"readme_check: --keep {work}: give a folder that does not exist yet", file=sys.stderr)
            return 2
        work.mkdir(parents=True)
        archive = subprocess.run(["git", "-C", str(ROOT), "archive", "HEAD"], check=True, capture_output=True)
        subprocess.run(["tar", "-x", "-C", str(work)], input=archive.stdout, check=True)
        env = dict(os.environ, PATH=f"{exe.parent}{os.pathsep}{os.environ.get('PATH', '')}")
        failed, ran, left = [], 0, 0
        written: set = set()
        name = Path(a.readme).name
        for start, mark, cmds in blocks(readme):
            if mark == "skip" or (mark == "long" and not a.long):
                left += len(cmds)
                print(f"{name}:{start}: {len(cmds)} command(s) left out ({mark})")
                continue
            for cmd, states in cmds:
                want = int(EXITS.search(cmd).group(1)) if EXITS.search(cmd) else 0
                t = time.monotonic()
                try:
                    r = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], cwd=work, env=env, capture_output=True, text=True, timeout=a.timeout)
                    code, out, err = r.returncode, r.stdout, r.stderr
                except subprocess.TimeoutExpired:
                    code, out, err = None, "", f"timed out after {a.timeout:.0f} s"
                secs = time.monotonic() - t
                ran += 1
                problems = [] if code == want else [f"exited {code}, the README says {want}: {err.strip()[-800:]}"]
                if code == want:
                    problems += check_files(cmd, work, written)
                    problems += check_states(states, out + "\n" + err, work)
                status = "ok" if not problems else "FAILED"
                print(f"{name}:{start}: {status} ({secs:.1f} s) {cmd}")
                for p in problems:
                    print(f"    {p}")
                if problems:
                    failed.append(f"{name}:{start}: {cmd}")
        print(f"{ran} commands run, {left} left out, {len(failed)} failed")
        for f in failed:
            print(f"failed: {f}", file=sys.stderr)
        return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
