"""Writes quickstart.ipynb from quickstart.py: each `# %%` block a code cell, each
`# %% [markdown]` block a markdown cell (the `# ` prefixes removed). The tests check that the
notebook is this script's output, then run it."""

import sys
from pathlib import Path

import nbformat

HERE = Path(__file__).resolve().parent


def notebook(script: str) -> nbformat.NotebookNode:
    cells = []
    kind, lines = None, []

    def flush():
        text = "\n".join(lines).strip("\n")
        if kind == "markdown":
            md = "\n".join(line[2:] if line.startswith("# ") else line.lstrip("#") for line in text.splitlines())
            cells.append(nbformat.v4.new_markdown_cell(md))
        elif kind == "code" and text:
            cells.append(nbformat.v4.new_code_cell(text))

    for line in script.splitlines():
        if line.startswith("# %%"):
            flush()
            kind, lines = ("markdown" if "[markdown]" in line else "code"), []
        else:
            lines.append(line)
    flush()
    nb = nbformat.v4.new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.metadata["language_info"] = {"name": "python"}
    # Stable cell ids, so that the file only changes when the script does.
    for i, cell in enumerate(nb.cells):
        cell["id"] = f"cell-{i}"
    return nb


def text(script: str) -> str:
    return nbformat.writes(notebook(script)) + "\n"


if __name__ == "__main__":
    out = HERE / "quickstart.ipynb"
    out.write_text(text((HERE / "quickstart.py").read_text()))
    print("wrote", out, file=sys.stderr)
