"""The generated ``tuned_gain`` of act_and_wait (the P of the smallest spectral radius of
the act-and-wait map M, :mod:`derive.models.act_and_wait.tuned`) against a brute-force scan
of the spectral radius over P, with M built here independently: Ahat of (17) by hand,
A = e^{Ahat} and B = ∫_0^1 e^{Ahat s} ds Bhat from one exponential of [[Ahat, Bhat], [0, 0]]
(scipy), M = A^K + A^(K−R−1) B (P, 0) (9) by numpy powers, its eigenvalues by numpy. The
scan: 1001 gains around the closed form over twenty times its size, then a bounded
golden search in the best cell."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.optimize import minimize_scalar

from derive import api
from derive.lookup import _function
from derive.runtime import call


def _pencil(alpha: float, zeta: float, K: int, R: int):
    w = 2 * math.pi * alpha
    aug = np.zeros((3, 3))
    aug[:2, :2] = [[0.0, 1.0], [-w * w, -2 * zeta * w]]
    aug[1, 2] = -w * w  # Bhat: the fed-back P x(j - R) enters as -omega^2 P x
    e = expm(aug)
    a, b = e[:2, :2], e[:2, 2]
    q = np.linalg.matrix_power(a, K - R - 1) @ b
    return np.linalg.matrix_power(a, K), q


def _radius(base, q, P: float) -> float:
    return float(max(abs(np.linalg.eigvals(base + np.outer(q, [P, 0.0])))))


def _tuned(alpha, zeta, K, R):
    out = call("act_and_wait", _function("act_and_wait", "tuned_gain"), "python",
               dict(alpha=alpha, zeta=zeta, K=K, R=R), flatten=False)
    return float(np.ravel(out["P_opt"])[0]), float(np.ravel(out["rho_opt"])[0])


SLOW = pytest.mark.slow
POINTS = [(0.05, 1.57, 2, 1), (0.1, 0.3, 3, 1), pytest.param(0.02474, 1.57, 2, 1, marks=SLOW),
          pytest.param(0.01, 0.05, 4, 2, marks=SLOW), pytest.param(0.3, 0.4, 5, 3, marks=SLOW),
          pytest.param(0.004, 5.0, 3, 2, marks=SLOW), pytest.param(0.2, 0.02, 2, 1, marks=SLOW),
          pytest.param(0.0015, 0.5, 10, 4, marks=SLOW)]


@pytest.mark.parametrize("alpha, zeta, K, R", POINTS)
def test_tuned_gain_is_the_minimum_of_a_brute_force_scan(alpha, zeta, K, R):
    base, q = _pencil(alpha, zeta, K, R)
    p_opt, rho_opt = _tuned(alpha, zeta, K, R)
    assert rho_opt == pytest.approx(_radius(base, q, p_opt), rel=1e-7, abs=1e-12)
    span = 10 * (abs(p_opt) + 1)
    grid = np.linspace(p_opt - span, p_opt + span, 1001)
    radii = np.array([_radius(base, q, p) for p in grid])
    i = int(np.argmin(radii))
    fine = minimize_scalar(lambda p: _radius(base, q, p), bounds=(grid[max(i - 1, 0)], grid[min(i + 1, 1000)]),
                           method="bounded", options={"xatol": 1e-12 * span})
    assert rho_opt <= fine.fun * (1 + 1e-7) + 1e-12
    assert rho_opt <= radii.min() * (1 + 1e-7) + 1e-12
    assert fine.x == pytest.approx(p_opt, rel=1e-4, abs=1e-4 * span)


@pytest.mark.slow
def test_tuned_gain_agrees_with_tune_and_refuses_outside_its_domain():
    """At test a (alpha = 0.02474, zeta = 1.57, K = 2) the bracketing search of ``api.tune``
    over P finds the same gain; K = 1 (the continuous controller) and a point beyond the accurate
bound 2 pi alpha K zeta < 4 are refused."""
    p_opt, rho_opt = _tuned(0.02474, 1.57, 2, 1)
    found = api.tune("act_and_wait", "P", p_opt - 5.0, p_opt + 5.0, method="eig", alpha=0.02474, zeta=1.57,
                     K=2, R=1)
    assert found.best == pytest.approx(p_opt, rel=1e-5)
    assert found.measure == pytest.approx(rho_opt, rel=1e-6)
    with pytest.raises(ValueError, match="K >= R \\+ 1"):
        _tuned(0.05, 1.57, 1, 1)
    with pytest.raises(ValueError, match="2 pi alpha K zeta < 4"):
        _tuned(0.13, 2.44, 12, 1)
