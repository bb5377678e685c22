"""``simulate`` and ``tune`` on a model of one's own (examples/force_1dof.py, generated
into a temporary folder): the fitted rate against the exact engine's rightmost root on
both sides of its independent critical gain, and the command line with ``--models``."""
from __future__ import annotations

import pytest
from conftest import run_cli

from derive import api, runtime

pytestmark = pytest.mark.build


@pytest.fixture(scope="module")
def folder(own_models):
    out = own_models["force_1dof"]
    runtime.use(out)
    yield out
    runtime._EXTRA.clear()
    runtime.clear()


@pytest.mark.parametrize("share", [0.7, 1.3])
def test_own_model_rate_beside_the_rightmost_root(folder, share):
    T = 0.002
    kp = share * api.critical_gain("force_1dof", "kp", T=T).critical
    root = api.stability("force_1dof", kp=kp, T=T).abscissa
    run = api.simulate("force_1dof", kp=kp, T=T)
    assert (root < 0) == (share < 1)
    assert abs(run.fitted_rate - root) <= 0.02 * abs(root) + 1e-4


def test_own_model_through_the_command_line(folder, tmp_path):
    done = run_cli("simulate", "force_1dof", "kp=0.5", "T=0.002", "--models", folder, "--csv", tmp_path / "r.csv")
    assert done.returncode == 0, done.stderr
    done = run_cli("tune", "force_1dof", "kp", "--range", "0:2", "T=0.002", "--points", "21", "--models", folder)
    assert done.returncode == 0, done.stderr
    assert "T_margin" in done.stdout or "tau_margin" in done.stdout or "margin" in done.stdout
