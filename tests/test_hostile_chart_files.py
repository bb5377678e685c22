"""The chart's files as users expect (issue 21): PNG and CSV with the umask's mode (they
were 0600), a missing folder of ``-o`` refused before any work and created only with
``--mkdir``, and without Matplotlib ``-o x.png --csv x.csv`` refused before the chart is
computed (it computed the whole chart and then wrote neither file)."""
from __future__ import annotations

import importlib.util
import os

import pytest
from conftest import run_cli

CHART = ("chart", "drill", "alpha=1.0", "beta=0.1", "mu=1.0", "--x", "tau:0.1:2:2", "--y", "f:0.3:12:2",
         "--method", "lag", "--backend", "python", "--workers", "1")


@pytest.fixture
def umask_022():
    old = os.umask(0o022)
    yield
    os.umask(old)


def test_the_csv_gets_the_umask_mode(tmp_path, umask_022):
    done = run_cli(*CHART, "--csv", "c.csv", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert {p.name: p.stat().st_mode & 0o777 for p in tmp_path.iterdir()} == {"c.csv": 0o644}


@pytest.mark.slow  # Matplotlib's import and fonts: about 10 s on a loaded machine
def test_the_png_gets_the_umask_mode(tmp_path, umask_022):
    pytest.importorskip("matplotlib")
    done = run_cli(*CHART, "-o", "c.png", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert {p.name: p.stat().st_mode & 0o777 for p in tmp_path.iterdir()} == {"c.png": 0o644}


def test_a_missing_png_folder_is_an_error_unless_mkdir(tmp_path, umask_022):
    done = run_cli(*CHART, "-o", "gone/deeper/c.png", cwd=tmp_path)
    lines = done.stderr.splitlines()
    assert done.returncode == 2 and len(lines) == 1 and "does not exist" in lines[0], done.stderr
    assert list(tmp_path.iterdir()) == []
    made = run_cli(*CHART, "--csv", "made/c.csv", "--mkdir", cwd=tmp_path)
    assert made.returncode == 0, made.stderr
    assert (tmp_path / "made").stat().st_mode & 0o777 == 0o755 and (tmp_path / "made" / "c.csv").is_file()


def test_without_matplotlib_a_png_is_refused_before_the_chart_is_computed(tmp_path, monkeypatch):
    from derive import chart
    real = importlib.util.find_spec

    def no_matplotlib(name, *args, **kwargs):
        return None if name.split(".")[0] == "matplotlib" else real(name, *args, **kwargs)

    def computed(*args, **kwargs):
        raise AssertionError("the chart was computed")

    monkeypatch.setattr(importlib.util, "find_spec", no_matplotlib)
    monkeypatch.setattr(chart, "chart", computed)
    done = run_cli(*CHART, "-o", "x.png", "--csv", "x.csv", cwd=tmp_path)
    lines = done.stderr.splitlines()
    assert done.returncode == 2 and len(lines) == 1 and "needs Matplotlib" in lines[0], done.stderr
    assert list(tmp_path.iterdir()) == []
