"""``tune`` against brute force: the tuned gain and its measure against a dense scan of
the spectral radius of the generated map by numpy's eigenvalues, and of the exact delay
engine's abscissa (the search's optimum refined to the level point of its two rightmost
branches: level in the engine's roots); the margins at the tuned gain against the
critical-gain and delay-margin searches; the command line."""
from __future__ import annotations

import numpy as np
import pytest
from conftest import run_cli

from derive import api


def _radius(P: float) -> float:
    out = api.evaluate("two_dof_sampled", "map_matrix", P=P, tau=0.01)
    a = np.array([[out[f"A[{i},{j}]"] for j in range(6)] for i in range(6)])
    return float(np.abs(np.linalg.eigvals(a)).max())


def test_the_tuned_map_gain_against_a_dense_numpy_scan():
    found = api.tune("two_dof_sampled", "P", 0.0, 1.4, tau=0.01, points=41)
    scan = np.linspace(0.28, 0.34, 401)
    radii = np.array([_radius(p) for p in scan])
    assert found.measure <= radii.min() + 1e-12  # at least as good as the brute-force best
    assert abs(found.best - scan[int(np.argmin(radii))]) <= 2 * (scan[1] - scan[0])
    assert found.measure == pytest.approx(_radius(found.best), abs=1e-14)


@pytest.mark.slow
def test_the_tuned_delay_gain_against_a_dense_exact_scan():
    params = dict(alpha=1.0, beta=0.0, mu=1.0, f=0.5, v=1.0, tau=0.5)
    found = api.tune("cooperating", "s", 0.05, 1.5, points=30, **params)
    scan = np.linspace(found.best - 0.05, found.best + 0.05, 201)
    values = np.array([api.stability("cooperating", s=s, **params).abscissa for s in scan])
    assert found.measure <= values.min() + 1e-9
    assert abs(found.best - scan[int(np.argmin(values))]) <= 2 * (scan[1] - scan[0])
    # the search's optimum is solved as the level point of a real root and a pair
    assert found.kind == "level of two branches (refined)" and found.verdict is True
    roots = api.stability("cooperating", s=found.best, **params).roots
    top = sorted(roots, key=lambda z: -z[0])[:3]
    assert max(z[0] for z in top) - min(z[0] for z in top) <= 1e-12
    assert found.measure == pytest.approx(top[0][0], abs=1e-13)
    assert found.critical == pytest.approx(api.critical_gain("cooperating", "s", **params).critical)
    assert found.gain_margin == pytest.approx(found.critical / found.best)
    margin = api.delay_margin("cooperating", "tau", s=found.best, **{k: v for k, v in params.items() if k != "tau"})
    assert found.delay_margin == pytest.approx(margin.margin)


def test_the_command_line_and_bad_input():
    done = run_cli("tune", "two_dof_sampled", "P", "--range", "0:1.4", "tau=0.01", "--points", "21", "--json")
    assert done.returncode == 0, done.stderr
    assert '"spectral_radius"' in done.stdout and '"P"' in done.stdout
    for args, words in ((["--range", "1:0"], "lo < hi"), (["--range", "0:1", "P=0.3"], "tuned gain"),
                        (["--range", "a:b"], "two numbers")):
        done = run_cli("tune", "two_dof_sampled", "P", "tau=0.01", *args)
        assert done.returncode == 2 and words in done.stderr, done.stderr
