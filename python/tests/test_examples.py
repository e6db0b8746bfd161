"""The quickstart: the notebook is the script's, and it runs (nbclient), writing the heat map."""

import importlib.util
import os

import pytest

from conftest import ROOT

EXAMPLES = ROOT / "python" / "examples"


def load_maker():
    spec = importlib.util.spec_from_file_location("make_notebook", EXAMPLES / "make_notebook.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_notebook_is_the_scripts():
    pytest.importorskip("nbformat", reason="pip install nbformat nbclient ipykernel (CI installs them)")
    maker = load_maker()
    want = maker.text((EXAMPLES / "quickstart.py").read_text())
    assert (EXAMPLES / "quickstart.ipynb").read_text() == want, (
        "quickstart.ipynb is not quickstart.py's: run python python/examples/make_notebook.py"
    )


def test_the_notebook_runs(tmp_path, monkeypatch):
    if os.environ.get("ROADSIGHT_REQUIRE_NOTEBOOK") != "1":
        pytest.importorskip("nbclient", reason="pip install nbclient ipykernel matplotlib (CI installs them)")
        pytest.importorskip("matplotlib", reason="pip install matplotlib (CI installs it)")
    import nbclient
    import nbformat

    nb = nbformat.read(EXAMPLES / "quickstart.ipynb", as_version=4)
    monkeypatch.setenv("ROADSIGHT_QUICKSTART_OUT", str(tmp_path))
    nbclient.NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(EXAMPLES)}}).execute()
    outputs = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", []))
    assert "961 poses scored" in outputs
    assert "CMA-ES placement:" in outputs
    png = tmp_path / "heatmap.png"
    assert png.exists() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (EXAMPLES / "quickstart-out").exists()
