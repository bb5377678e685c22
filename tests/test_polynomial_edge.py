"""The report's Padé edges (:func:`derive.studies.comparison.polynomial_gain_edge`): the nearest
positive crossing gain of D(λ) + g N(λ) by the exact crossing scan at zero delay, against the
bisection of the Liénard–Chipart verdict it replaces (within that bisection's tolerance), numpy's
roots on either side of the edge, 50-digit crossings of drill's Padé loops (mpmath), and the Python
scan (the same bits). Seeded random affine families like the report's loops."""
from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from derive import gain_delay, models, polynomials, search
from derive.studies import comparison, drill


def _families(count: int = 25, seed: int = 23):
    """(D, N) ascending in λ: D a stable quartic (a resonance and two real roots), N of degree 2."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        pole = complex(-10 ** rng.uniform(-2, 1), 10 ** rng.uniform(-1, 1))
        d = np.real(np.poly([pole, pole.conjugate(), -10 ** rng.uniform(-2, 1), -10 ** rng.uniform(-2, 1)]))
        n = [0.0, 0.0, rng.uniform(-1, 1), -rng.uniform(0.01, 2), rng.uniform(0.1, 2)]
        yield tuple(float(c) for c in d[::-1]), tuple(float(c) for c in n[::-1])


def _bisected(d, n) -> float:
    """The edge as the report computed it before: first_edge on the scalar Liénard–Chipart verdict."""
    def stable(g):
        return polynomials.lienard_chipart([x + g * y for x, y in zip(d[::-1], (0.0,) * (len(d) - len(n))
                                                                         + n[::-1])])[0]
    edge = search.first_edge(stable, 1e-6, 1e-6, search.Policy(scan=64, rtol=1e-12, limit=1e12))
    if edge.start_unstable:
        return math.nan
    return 0.5 * (edge.stable + edge.unstable) if edge.found else math.inf


def _unstable_roots(d, n, g) -> int:
    coefficients = [x + g * (n[i] if i < len(n) else 0.0) for i, x in enumerate(d)]
    return int((np.roots(coefficients[::-1]).real > 0).sum())


def test_edges_are_the_bisected_edges_and_numpy_roots_change_there():
    finite = 0
    for d, n in _families():
        edge, bisected = comparison.polynomial_gain_edge(d, n), _bisected(d, n)
        if not math.isfinite(bisected):
            assert repr(edge) == repr(bisected)
            continue
        finite += 1
        assert abs(edge - bisected) <= 1e-11 * bisected, (d, n, edge, bisected)
        assert _unstable_roots(d, n, edge * (1 - 1e-7)) == 0
        assert _unstable_roots(d, n, edge * (1 + 1e-7)) > 0
    assert finite >= 20


def test_python_scan_gives_the_same_bits():
    for d, n in _families(8, 5):
        factor = (d, (0.0,), n, 0, comparison.squared_magnitude(d), (0.0,), comparison.squared_magnitude(n), False)
        python = gain_delay._nearest_factors((factor,), 0.0, 2, True)[2]
        assert repr(comparison.polynomial_gain_edge(d, n)) == repr(python)


def test_unstable_start_and_no_crossing():
    assert math.isnan(comparison.polynomial_gain_edge((1.0, -1.0, 1.0), (1.0,)))   # λ² − λ + 1: unstable at 0
    assert comparison.polynomial_gain_edge((1.0, 1.0), (1.0,)) == math.inf          # λ + 1 + g: never crosses
    assert comparison.polynomial_gain_edge((2.0, 3.0, 1.0), (-1.0,)) == pytest.approx(2.0, rel=1e-15)  # static


def test_squared_magnitude():
    c = (3.0, -2.0, 5.0, 7.0)
    w = 0.7
    value = sum(x * (1j * w) ** k for k, x in enumerate(c))
    assert np.polynomial.polynomial.polyval(w * w, comparison.squared_magnitude(c)) == pytest.approx(abs(value) ** 2)


def _reference_edge(d, n, digits: int = 50):
    """The nearest positive crossing gain at 50 digits: the positive roots x = ω² of Im D(iω) conj N(iω) / ω
    and the static root, g = −D/N there."""
    with mpmath.workdps(digits):
        d, n = [mpmath.mpf(x) for x in d], [mpmath.mpf(x) for x in n]
        at = lambda c, s: sum(x * s ** k for k, x in enumerate(c))  # noqa: E731
        size = len(d) + len(n)
        samples = [mpmath.mpf(k + 1) / 3 for k in range(size)]
        values = [mpmath.im(at(d, 1j * mpmath.sqrt(x)) * mpmath.conj(at(n, 1j * mpmath.sqrt(x))))
                  / mpmath.sqrt(x) for x in samples]
        q = mpmath.matrix([[x ** k for k in range(size)] for x in samples]) ** -1 * mpmath.matrix(values)
        coefficients = [q[k] for k in range(size)]
        while abs(coefficients[-1]) < mpmath.mpf(10) ** (-digits + 10) * max(abs(c) for c in coefficients):
            coefficients.pop()
        gains = [-d[0] / n[0]] if n[0] else []
        for x in mpmath.polyroots(coefficients[::-1], maxsteps=200, extraprec=200):
            if abs(mpmath.im(x)) < mpmath.mpf(10) ** -30 and mpmath.re(x) > 0:
                s = 1j * mpmath.sqrt(mpmath.re(x))
                gains.append(mpmath.re(-at(d, s) / at(n, s)))
        return float(min(g for g in gains if g > 0))


@pytest.mark.build
def test_drill_pade_edges_against_fifty_digits():
    """drill's Padé [1/1] and [2/2] edges at the report's points (the paper's and the damped one, four delays)."""
    num = drill.Numerics(models.derivation("drill"))
    for alpha, beta, mu in ((0.0417, 0.0, 0.00417), (1.0, 0.1, 1.0)):
        for tau in (1e-3, 0.03, 0.3, 3.0):
            for name in num.pade_methods:
                d, n = num.pade[name](alpha, beta, mu, tau)
                edge = num.fstar_pade(name, alpha, beta, mu, tau)
                assert edge == pytest.approx(_reference_edge(d, n), rel=1e-12), (name, alpha, beta, mu, tau)
