"""Tests of tools/readme_check.py (CI: python3 -m unittest tools/test_readme_check.py)."""

import contextlib
import io
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import readme_check  # noqa: E402

README = """# A tool

```sh
# a comment, not a command
echo "56  junctions" \\
    && mkdir -p out && touch out/a.txt   # --out out
# prints: 56 junctions
# writes: out/a.txt
exit 3   # exits 3
```

<!-- readme-check: long (too slow) -->
```sh
sleep 1000
```
"""


def run(text: str):
    """readme_check's exit code and output on a README holding `text`."""
    with tempfile.TemporaryDirectory() as tmp:
        readme = Path(tmp) / "README.md"
        readme.write_text(text)
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
            code = readme_check.main(["--roadsight", sys.executable, "--readme", str(readme)])
        return code, out.getvalue()


class Parse(unittest.TestCase):
    def test_blocks_marks_and_states(self):
        got = readme_check.blocks(README)
        self.assertEqual([(m, len(c)) for _, m, c in got], [(None, 2), ("long", 1)])
        (first, states), (second, none) = got[0][2]
        self.assertTrue(first.startswith('echo "56  junctions"'), first)
        self.assertIn("&& mkdir -p out", first)
        self.assertEqual(states, {"prints": ["56 junctions"], "writes": ["out/a.txt"]})
        self.assertEqual(second, "exit 3   # exits 3")
        self.assertEqual(none, {"prints": [], "writes": []})

    def test_spaces_count_as_one(self):
        states = {"prints": ["LO  119,630 chosen"], "writes": []}
        self.assertEqual(readme_check.check_states(states, "over: LO 119,630   chosen\n", Path(".")), [])
        states = {"prints": ["LO 119,631"], "writes": ["nowhere.txt"]}
        problems = readme_check.check_states(states, "LO 119,630", Path("."))
        self.assertEqual(len(problems), 2, problems)


class Run(unittest.TestCase):
    def test_as_stated_passes(self):
        code, out = run(README)
        self.assertEqual(code, 0, out)
        self.assertIn("2 commands run, 1 left out, 0 failed", out)

    def test_a_number_that_differs_fails(self):
        code, out = run(README.replace("# prints: 56 junctions", "# prints: 57 junctions"))
        self.assertEqual(code, 1, out)
        self.assertIn('says it prints "57 junctions"', out)

    def test_a_file_not_written_fails(self):
        code, out = run(README.replace("# writes: out/a.txt", "# writes: out/b.txt"))
        self.assertEqual(code, 1, out)
        self.assertIn("writes out/b.txt; it did not", out)

    def test_another_exit_code_fails(self):
        code, out = run(README.replace("# exits 3", "# exits 0"))
        self.assertEqual(code, 1, out)
        self.assertIn("exited 3, the README says 0", out)

    def test_a_missing_readme_is_a_usage_error(self):
        out = io.StringIO()
        with contextlib.redirect_stderr(out):
            code = readme_check.main(["--roadsight", sys.executable, "--readme", "/nonexistent/README.md"])
        self.assertEqual(code, 2)
        self.assertIn("--readme /nonexistent/README.md", out.getvalue())


if __name__ == "__main__":
    unittest.main()
