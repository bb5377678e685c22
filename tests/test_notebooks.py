"""Every notebook in ``notebooks/`` executes from top to bottom without a cell error.

Needs nbclient, nbformat and ipykernel (extra ``notebook``). Without them the test is
skipped locally; where the environment variable CI is set it fails instead, because
the CI installs them and a skip there would hide a broken notebook.
"""
from __future__ import annotations

import importlib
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


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path: Path):
    nbformat = _require("nbformat")
    nbclient = _require("nbclient")
    _require("ipykernel")
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=None, startup_timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}})
    client.execute()  # raises CellExecutionError on the first failing cell
