"""Charts of polynomial criteria decide in compiled code: where a method has a generated verdict
function, ``chart.decide_points`` takes that verdict in C (one ``<name>_many`` call) and runs the
Python decider only where it is undecided. At a small grid per model across the stability
boundary the verdicts are those of the decider at every point (the path before), the margins
and root counts those of its roots."""
from __future__ import annotations

import numpy as np
import pytest
import valid_points as vp

from derive import api, chart, lookup

CASES = [("act_and_wait", "jury", "P", "zeta"), ("two_dof_sampled", "schur", "P", "tau"),
         ("cooperating", "lag", "s", "tau")]
SIDE = 9


def _columns(model: str, method: str, x: str, y: str) -> dict:
    """A SIDE x SIDE grid of x and y from 1/30 to 30 times their valid values (log-uniform), the
    other inputs of the method's function at the valid point."""
    m = api.describe(model).stability[method]
    function = api.describe(model).functions[m.function]
    base = vp.valid(model)
    xs, ys = (base[n] * np.geomspace(1 / 30, 30, SIDE) for n in (x, y))
    grid_x, grid_y = np.meshgrid(xs, ys)
    columns = {n: np.full(grid_x.size, base[n]) for n in function.input_names}
    columns[x], columns[y] = grid_x.ravel(), grid_y.ravel()
    return m, columns


@pytest.mark.parametrize("model, method, x, y", CASES, ids=[c[0] for c in CASES])
def test_compiled_verdicts_are_the_deciders(model, method, x, y):
    m, columns = _columns(model, method, x, y)
    assert lookup.verdict_function(model, api.describe(model).functions[m.function]) is not None
    compiled = chart._compiled_verdicts(model, m, "c", columns)
    assert (compiled != chart.UNDECIDED).mean() > 0.5
    now = chart.decide_points(model, m, "c", columns)
    before = chart.decide_points(model, m, "c", columns, compiled=False)
    assert now[0].tolist() == before[0].tolist()
    assert {chart.STABLE, chart.UNSTABLE} <= set(now[0].tolist())
    np.testing.assert_allclose(now[1], before[1], rtol=1e-12, atol=1e-300)
    assert now[2].tolist() == before[2].tolist()


def test_python_backend_and_matrix_kinds_keep_the_decider():
    m, columns = _columns("act_and_wait", "jury", "P", "zeta")
    assert (chart._compiled_verdicts("act_and_wait", m, "python", columns) == chart.UNDECIDED).all()
    eig = api.describe("act_and_wait").stability["eig"]
    assert (chart._compiled_verdicts("act_and_wait", eig, "c", columns) == chart.UNDECIDED).all()


def test_root_margins_are_numpy_roots():
    rng = np.random.default_rng(3)
    rows = rng.normal(size=(40, 5))
    rows[:5, 0] = 0.0          # a lower degree
    rows[5:10, -1] = 0.0       # a root at zero
    rows[10:12, -2:] = 0.0     # two
    rows[12, :] = 0.0          # no polynomial
    rows[13, 2] = np.nan       # not finite
    for discrete in (False, True):
        margin, wrong = chart._root_margins(rows, discrete)
        for k, row in enumerate(rows):
            if k in (12, 13):
                assert np.isnan(margin[k]) and wrong[k] == -1
                continue
            roots = np.roots(row)
            expected = np.abs(roots).max() if discrete else roots.real.max()
            assert margin[k] == pytest.approx(expected, rel=1e-12, abs=1e-15)
            assert wrong[k] == np.count_nonzero(np.abs(roots) >= 1 if discrete else roots.real >= 0)
