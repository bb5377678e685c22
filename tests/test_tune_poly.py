"""The optimum of a polynomial loop D + g N solved as a value (``derive.tune_poly``) against
independent numerics: the level point of docs/simulate-and-tune.md's counterexample against a
50-digit mpmath solution of its equations; seeded random (D, N) of degree 2 to 6, in s and in
z, against a brute-force scan written here (numpy roots of the polynomial on a dense grid, the
best grid gain's bracket narrowed by golden-section search); built-in methods against the
eigenvalues of their state matrix or map and against act_and_wait's generated tuned gain, and
the state matrix's refined search (``derive.tune_delay``) against the polynomial's solved point."""
from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from derive import api, tune_poly

D3 = [1.0, 1.3853, 2.5176, 1.3458]
N3 = [0.6488, -0.9173]


def _measure(D, N, g, discrete):
    roots = np.roots(np.polyadd(D, g * np.asarray(N, float)))
    return float((np.abs(roots) if discrete else roots.real).max())


def _measures(D, N, gains, discrete):
    """``_measure`` at every gain of ``gains`` in one batch: the eigenvalues of the stacked
    companion matrices np.roots builds (the same matrices, so the same roots); a gain whose
    polynomial ends in a zero coefficient (np.roots strips it) by ``_measure`` itself."""
    coefficients = np.array([np.polyadd(D, g * np.asarray(N, float)) for g in gains])
    n = coefficients.shape[1] - 1
    companion = np.zeros((len(gains), n, n))
    companion[:, 1:, :-1] = np.eye(n - 1)
    companion[:, 0, :] = -coefficients[:, 1:] / coefficients[:, :1]
    roots = np.linalg.eigvals(companion)
    values = (np.abs(roots) if discrete else roots.real).max(axis=1)
    for i in np.flatnonzero((coefficients[:, -1] == 0) | (coefficients[:, 0] == 0)):
        values[i] = _measure(D, N, gains[i], discrete)
    return values


def _scanned(fun, lo, hi, points, grid=None):
    """The brute force: the smallest of ``points`` equidistant values (``grid``: ``fun`` at
    every gain at once), then golden-section search in its bracket to 1e-13 of the range:
    (measure, gain)."""
    gains = np.linspace(lo, hi, points)
    values = grid(gains) if grid is not None else np.array([fun(g) for g in gains])
    i = int(np.argmin(values))
    a, b = gains[max(i - 1, 0)], gains[min(i + 1, points - 1)]
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    c, d = b - ratio * (b - a), a + ratio * (b - a)
    fc, fd = fun(c), fun(d)
    while b - a > 1e-13 * (hi - lo):
        if fc <= fd:
            b, d, fd = d, c, fc
            c = b - ratio * (b - a)
            fc = fun(c)
        else:
            a, c, fc = c, d, fd
            d = a + ratio * (b - a)
            fd = fun(d)
    return min((values[i], gains[i]), (fc, c), (fd, d))


def test_the_counterexample_is_a_real_root_level_with_a_pair_to_50_digits():
    found = tune_poly.optimum(D3, N3, 0.0, 5.0, discrete=False).best
    assert found.kind == "level: pair and real root"
    mpmath.mp.dps = 50

    def p(lam, g):
        return mpmath.polyval([mpmath.mpf(c) for c in D3], lam) + g * mpmath.polyval([mpmath.mpf(c) for c in N3], lam)

    def system(g, sigma, omega):
        value = p(mpmath.mpc(sigma, omega), g)
        return [p(sigma, g), value.real, value.imag / omega]

    pair = next(z for z in found.roots if z.imag != 0)
    g, sigma, _ = mpmath.findroot(system, (found.gain, pair.real, pair.imag))
    assert abs(found.gain - float(g)) <= 1e-12 * abs(float(g))
    assert abs(found.measure - float(sigma)) <= 1e-12 * abs(float(sigma))
    # what the docs state: -0.4617 at 0.3124, better than every multiple-root gain and end
    assert round(found.measure, 4) == -0.4618 and round(found.gain, 4) == 0.3124
    scan, _ = _scanned(lambda x: _measure(D3, N3, x, False), 0.0, 5.0, 2001,
                       lambda gains: _measures(D3, N3, gains, False))
    assert found.measure <= scan + 1e-12


def test_a_triple_root_at_the_range_end_is_solved_as_a_multiple_root():
    N = np.array([1.0, 0.5, 0.0])
    D = np.array([1.0, 3.0, 3.0, 1.0]) - np.concatenate([[0.0], N])  # D + N = (s + 1)^3
    for lo, hi in ((0.0, 2.0), (1.0, 2.0), (0.0, 1.0)):
        found = tune_poly.optimum(D, N, lo, hi, discrete=False)
        assert found.best.kind == "multiple root" and found.unresolved == 0
        assert found.best.gain == pytest.approx(1.0, abs=1e-12)
        assert found.best.measure == pytest.approx(-1.0, abs=1e-12)


def _random_loops(seed: int, count: int):
    rng = np.random.default_rng(seed)
    for case in range(count):
        n = int(rng.integers(2, 7))
        D = np.concatenate([[1.0], rng.normal(size=n)])
        N = rng.normal(size=int(rng.integers(1, n + 1)))
        yield D, N, 0.0, float(rng.uniform(0.5, 5.0)), case % 2 == 1


def _check_against_the_scan(D, N, lo, hi, discrete):
    found = tune_poly.optimum(D, N, lo, hi, discrete)
    assert found.unresolved == 0
    best = found.best
    scale = max(1.0, abs(best.measure))
    # the solved measure is the polynomial's at the solved gain (numpy roots, no polishing) ...
    assert _measure(D, N, best.gain, discrete) == pytest.approx(best.measure, abs=1e-7 * scale)
    # ... and no gain of the brute force does better
    scan, gain = _scanned(lambda g: _measure(D, N, g, discrete), lo, hi, 2001,
                          lambda gains: _measures(D, N, gains, discrete))
    assert best.measure <= scan + 1e-9 * scale, (D, N, hi, discrete, best, gain)
    return best.kind


def test_random_loops_against_a_brute_force_scan():
    for loop in _random_loops(2024, 8):
        _check_against_the_scan(*loop)


@pytest.mark.slow
def test_many_random_loops_against_a_brute_force_scan():
    kinds = [_check_against_the_scan(*loop) for loop in _random_loops(7, 120)]
    assert {"end", "multiple root", "stationary"} <= set(kinds)
    assert any(k.startswith("level") for k in kinds)


def test_act_and_wait_jury_against_its_generated_tuned_gain():
    params = dict(alpha=0.05, zeta=0.02, K=2, R=1)
    found = api.tune("act_and_wait", "P", -2.0, 2.0, method="jury", points=11, **params)
    closed = api.evaluate("act_and_wait", "tuned_gain", **params)
    assert found.kind == "multiple root" and found.verdict is True
    assert found.best == pytest.approx(closed["P_opt"], rel=1e-12)
    assert found.measure == pytest.approx(closed["rho_opt"], rel=1e-12)


def _drill_lag_abscissa(f: float, params: dict) -> float:
    out = api.evaluate("drill", "state_matrix", f=f, **params)
    n = int(round(math.sqrt(len(out))))
    matrix = np.array([[out[f"A[{i},{j}]"] for j in range(n)] for i in range(n)])
    roots = np.linalg.eigvals(matrix)
    roots = roots[np.abs(roots) > 1e-12]  # the structural root at the origin the charpoly excludes
    return float(roots.real.max())


@pytest.mark.slow
def test_the_drill_lag_against_its_state_matrix_and_the_refined_matrix_search():
    params = dict(alpha=2.0, beta=0.1, mu=1.0, tau=0.1)
    found = api.tune("drill", "f", 0.01, 5.0, method="lag", points=11, **params)
    assert found.kind is not None and found.kind.startswith("level") and found.verdict is True
    scan, _ = _scanned(lambda f: _drill_lag_abscissa(f, params), 0.01, 5.0, 1001)
    assert found.measure <= scan + 1e-9
    assert _drill_lag_abscissa(found.best, params) == pytest.approx(found.measure, abs=1e-9)
    # the state matrix's search, refined to its level point (derive.tune_delay), lands on the same point
    refined = api.tune("drill", "f", 0.01, 5.0, method="eig", points=41, **params)
    assert refined.kind == "level of two branches (refined)"
    assert refined.best == pytest.approx(found.best, rel=1e-10)
    assert refined.measure == pytest.approx(found.measure, rel=1e-12)


def test_a_gain_that_enters_nonlinearly_keeps_the_search():
    params = dict(alpha=1.0, beta=0.0, mu=1.0, f=0.5, v=1.0, tau=0.5)
    found = api.tune("cooperating", "s", 0.05, 1.5, method="lag", points=11, **params)
    assert found.kind is None and "bracket of width" in found.to_dict()["accuracy"]
