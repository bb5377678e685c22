"""``--backend casadi`` without CasADi installed is one line with exit 2 naming what to
install (issue 21: a missing optional package is bad input, not a traceback; it raised
ModuleNotFoundError from the generated CasADi module)."""
from __future__ import annotations

import sys

import pytest
from conftest import run_cli


@pytest.fixture
def no_casadi(monkeypatch):
    from derive import runtime
    runtime.clear()  # a CasADi module loaded by an earlier test would hide the missing package
    monkeypatch.setitem(sys.modules, "casadi", None)  # import casadi now raises ImportError
    yield
    monkeypatch.undo()
    runtime.clear()


@pytest.mark.parametrize("extra", [(), ("--sensitivities",)])
def test_the_casadi_backend_without_casadi_names_what_to_install(extra, no_casadi):
    done = run_cli("eval", "drill", "fstar", "alpha=0.5", "beta=0", "mu=0.3", "tau=0.1", "--backend", "casadi", *extra)
    lines = done.stderr.splitlines()
    assert done.returncode == 2 and len(lines) == 1 and "Traceback" not in done.stderr, done.stderr
    assert "--backend casadi needs casadi" in lines[0] and "[casadi] extra" in lines[0], lines[0]
