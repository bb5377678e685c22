"""Certified exact-delay and Padé verdicts in balls (derive.certify_delay): Krawczyk-proven
unstable roots, the argument-principle count on a proven half-disk against an mpmath
winding number, the boundary left undecided, and points where the double engine was
undecided now decided (checked against mpmath roots of the same characteristic function)."""
from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from derive import balls, certify_delay, decide, pade, runtime
from derive.lookup import _function, _method

flint = pytest.importorskip("flint")


def _constant(matrices):
    """``evaluate(bits)`` of fixed double matrices (exact balls)."""
    return lambda bits: [[[flint.arb(float(x)) for x in row] for row in np.atleast_2d(a)] for a in matrices]


def _mp_det(a0, mats, taus, lam):
    n = len(a0)
    m = mpmath.matrix(n, n)
    for i in range(n):
        for j in range(n):
            m[i, j] = (lam if i == j else 0) - a0[i][j] - sum(a[i][j] * mpmath.exp(-lam * t) for a, t in zip(mats, taus))
    return mpmath.det(m)


def _mp_winding(a0, mats, taus, radius, samples=400) -> int:
    """Roots inside the right half-disk of ``radius``: the winding number of det Δ along
    its boundary (imaginary axis from iR to −iR, then the arc), sampled finely in mpmath
    at 30 digits, independent of the ball code."""
    with mpmath.workdps(30):
        path = [1j * radius * (1 - 2 * k / samples) for k in range(samples + 1)]
        path += [radius * mpmath.exp(1j * (-mpmath.pi / 2 + mpmath.pi * k / samples)) for k in range(1, samples + 1)]
        values = [_mp_det(a0, mats, taus, z) for z in path]
        turn = sum(mpmath.arg(b / a) for a, b in zip(values, values[1:]))
        return int(mpmath.nint(turn / (2 * mpmath.pi)))


@pytest.mark.parametrize("a, b, tau", [(0.1, -1.0, 2.0), (2.0, -1.0, 1.0),
                                       pytest.param(-1.0, -2.0, 1.0, marks=pytest.mark.slow),
                                       pytest.param(-1.0, -0.5, 4.0, marks=pytest.mark.slow)])
def test_contour_count_matches_the_mpmath_winding_number(a, b, tau, monkeypatch):
    """x' = a x + b x(t − τ): the certified count in the right half-disk equals the
    winding number mpmath finds on the same contour."""
    a0, mats = [[a]], [[[b]]]
    monkeypatch.setattr(flint.ctx, "prec", 53)
    system = certify_delay._System(flint, [[flint.arb(a)]], [[[flint.arb(b)]]], [tau])
    radius = certify_delay.root_radius(flint, [[flint.arb(a)]], [[[flint.arb(b)]]])
    assert radius >= (abs(a) + abs(b)) / math.sin(math.pi / 2)  # the bound of the docstring, n = 1
    found, why = certify_delay._count(system, [tau], radius, 1)
    assert why == ""
    assert found == _mp_winding(a0, mats, [tau], radius)


def test_stable_proven_by_the_contour():
    """x' = −x − 0.5 x(t − 1) is stable for every delay (|b| < −a): proven by a count of 0."""
    result = certify_delay.exact_delay(_constant([[[-1.0]], [[-0.5]]]), [1.0], [], 1)
    assert result.stable is True
    assert result.enclosures["roots in the closed right half-disk"][0] == 0


def test_unstable_root_proven_by_krawczyk():
    """x' = 0.1 x − x(t − 2) (unstable beyond τ = arccos(0.1)/√0.99 ≈ 1.478): the engine's root right of the axis is enclosed by the
    Krawczyk test; mpmath's findroot from it lands inside the box."""
    guess = complex(decide._engine_delay(np.array([[0.1]]), [(np.array([[-1.0]]), 2.0)]).roots[0])
    result = certify_delay.exact_delay(_constant([[[0.1]], [[-1.0]]]), [2.0], [guess], 1)
    assert result.stable is False
    (re, re_radius), (im, im_radius) = result.enclosures.values()
    with mpmath.workdps(50):
        root = mpmath.findroot(lambda z: z - 0.1 + mpmath.exp(-2 * z), mpmath.mpc(guess))
    assert abs(float(root.real) - re) <= re_radius + 1e-15 and abs(float(root.imag) - im) <= im_radius + 1e-15
    assert root.real > 0


def test_root_exactly_on_the_axis_is_undecided():
    """x' = −x + x(t − 1) has the root λ = 0 exactly: no precision separates det Δ from 0
    there; the verdict is undecided and says where."""
    result = certify_delay.exact_delay(_constant([[[-1.0]], [[1.0]]]), [1.0], [], 1)
    assert result.stable is None and result.boundary
    assert "on or within" in result.reason and "imaginary axis" in result.reason


def test_pade_in_balls_matches_the_roots_of_the_pade_polynomial():
    """x' = −a x(t − τ) with e^{−s} → Padé [m/n]: the characteristic polynomial
    λ D(λτ) + a N(λτ) by numpy roots (independent of the realization) decides the same."""
    for m, n in [(1, 1), (1, 2), (2, 3), (3, 3)]:
        num, den = (np.array([float(c) for c in cs]) for cs in pade.coefficients(m, n))
        for a, tau in [(1.0, 1.0), (1.0, 2.5), (0.3, 4.0), (2.0, 0.5)]:
            poly = np.polyadd(np.polymul([1.0, 0.0], (den * tau ** np.arange(n + 1))[::-1]),
                              a * (num * tau ** np.arange(m + 1))[::-1])
            expected = bool(np.all(np.roots(poly).real < 0))
            result = certify_delay.pade_exact(_constant([[[0.0]], [[-a]]]), [tau], m, n, 1)
            assert result.stable is expected, (m, n, a, tau)


def _two_dof(values):
    method = _method("two_dof_delay", "exact")
    spec = _function("two_dof_delay", method.function)
    inputs = {k: values[k] for k in spec.input_names}
    out = runtime.call("two_dof_delay", spec, "python", inputs, flatten=False)
    return method, [out[o.name] for o in spec.outputs], balls.evaluator("two_dof_delay", spec, inputs)


def _mp_rightmost_real(matrices, tau, guess) -> float:
    """The real part of the root of det Δ (the generated double matrices, 50 digits) that
    mpmath's findroot reaches from ``guess``."""
    a0, a1 = ([[mpmath.mpf(float(x)) for x in row] for row in m] for m in matrices)
    with mpmath.workdps(50):
        root = mpmath.findroot(lambda z: _mp_det(a0, [a1], [mpmath.mpf(tau)], z), mpmath.mpc(guess))
        return float(root.real)


@pytest.mark.slow
@pytest.mark.parametrize("values, expected", [
    ({"P": 0.019557304741411447, "m": 34.27348642718967, "M": 6765.953346698724, "k": 302688026.2186847,
      "ks": 8001.086811733587, "tau": 0.08488863550179955}, True),
    ({"P": 0.01989397097578668, "m": 1.5376977227002186, "M": 60.17834194372857, "k": 101414299.2312554,
      "ks": 79423.79838572461, "tau": 0.0012185840941843172}, False),
])
def test_double_undecided_now_decided(values, expected):
    """Two two_dof_delay points (seeded benchmark draws) where the double engine's root lies
    within its band of the axis: the balls decide, as the 50-digit root says."""
    method, outputs, enclose = _two_dof(values)
    double = decide.decide(method, outputs, values, 0.0)
    assert double.stable is None
    found = decide.decide(method, outputs, values, 0.0, enclose)
    assert found.stable is expected and "certified" in found.details
    near = complex(double.roots[np.argmin(np.abs(double.roots.real))])
    margin = _mp_rightmost_real(outputs, values["tau"], near)
    assert (margin < 0) is expected


def test_purely_imaginary_roots_are_undecided_where_they_lie():
    """x'' = −x with a vanishing delayed term: the roots ±i lie exactly on the axis; the
    contour cannot exclude 0 at ω = 1 at any precision, and the reason says near 1j."""
    result = certify_delay.exact_delay(_constant([[[0.0, 1.0], [-1.0, 0.0]], [[0.0, 0.0], [0.0, 0.0]]]), [1.0], [], 1)
    assert result.stable is None and result.boundary
    assert "near 1j" in result.reason
