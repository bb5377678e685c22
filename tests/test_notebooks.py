"""Every notebook in ``notebooks/`` executes from top to bottom without a cell error,
headless (``FORCESTAB_HEADLESS=1``: the exploration cells run once at the slider values),
with a time limit per cell on the executor; and every notebook is stored with its
outputs stripped (no outputs, execution counts or widget state in git).

Needs nbclient, nbformat and ipykernel (extra ``notebook``). Without them the test is
skipped locally; where the environment variable CI is set it fails instead, because
the CI installs them and a skip there would hide a broken notebook.
"""
from __future__ import annotations

import importlib
import json
import os
from pathlib import Path

import pytest

NOTEBOOK_DIR = Path(__file__).resolve().parent.parent / "notebooks"
NOTEBOOKS = sorted(NOTEBOOK_DIR.glob("*.ipynb"))


def _in_ci() -> bool:
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def _require(name: str):
    """The module ``name``; skipped if missing, except in CI, where it must be there."""
    if _in_ci():
        try:
            return importlib.import_module(name)
        except ImportError as exc:
            pytest.fail(f"{name} is not importable but CI is set (install the 'notebook' extra): {exc}")
    return pytest.importorskip(name)


def test_notebooks_exist():
    assert NOTEBOOKS, f"no notebooks in {NOTEBOOK_DIR}"


PAPERS = ("drill", "cooperating", "two_dof_delay", "act_and_wait")
"""The papers with a live notebook each."""
CELL_LIMIT = 600
"""Seconds the executor allows one cell (a hang fails the run instead of blocking it)."""


def test_one_notebook_per_paper():
    assert {p.stem for p in NOTEBOOKS} >= set(PAPERS)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_is_stored_without_outputs(path: Path):
    nb = json.loads(path.read_text(encoding="utf-8"))
    for cell in nb["cells"]:
        if cell["cell_type"] == "code":
            assert cell["outputs"] == [] and cell["execution_count"] is None, f"{path.name}: strip the outputs"
    assert "widgets" not in nb["metadata"], f"{path.name}: strip the widget state"


BUILD_RUN = ("drill",)
"""Notebooks executed with ``-m build``; the others (half a minute each) with ``-m slow``.
CI runs both."""


@pytest.mark.parametrize("path", [pytest.param(p, marks=pytest.mark.build if p.stem in BUILD_RUN else pytest.mark.slow)
                                  for p in NOTEBOOKS], ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path: Path, monkeypatch):
    nbformat = _require("nbformat")
    nbclient = _require("nbclient")
    _require("ipykernel")
    monkeypatch.setenv("FORCESTAB_HEADLESS", "1")  # the kernel inherits it
    monkeypatch.setenv("MPLBACKEND", "Agg")
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=CELL_LIMIT, startup_timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}})
    client.execute()  # raises CellExecutionError on the first failing cell
