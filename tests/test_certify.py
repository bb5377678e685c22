"""Certified verdicts (derive.certify): where the double deciders stay undecided, ball
arithmetic with precision escalation decides, against 50-digit references built with
mpmath from the same double data; what lies within the declared accuracy of the
boundary stays undecided; python-flint is not imported on the fast path (tests/test_layers.py)."""
import mpmath
import numpy as np
import pytest

from derive import api, certify, decide, polynomials

mpmath.mp.dps = 50


def _roots(coeffs):
    """50-digit roots of the polynomial with exactly these double coefficients."""
    return mpmath.polyroots([mpmath.mpf(c) for c in coeffs], maxsteps=500, extraprec=400)


def _poly(roots):
    return [float(c.real) for c in np.poly(np.array(roots, dtype=complex))]


# a root 3e-13 inside the unit circle beside others: the double Schur-Cohn margins are within their rounding bounds
NEAR_CIRCLE = _poly([1 - 3e-13, 0.999, -0.5, 0.3 + 0.6j, 0.3 - 0.6j, 0.9])
# a pair 1e-15 left (right) of the imaginary axis beside a fast root: the double minors are within their bounds
NEAR_AXIS = _poly([-1e-15 + 1j, -1e-15 - 1j, -1.0, -2.0, -3.0 + 4j, -3.0 - 4j, -100.0])
RIGHT_OF_AXIS = _poly([1e-15 + 1j, 1e-15 - 1j, -1.0, -2.0, -3.0 + 4j, -3.0 - 4j, -100.0])


@pytest.mark.parametrize("coeffs, discrete", [(NEAR_CIRCLE, True), (NEAR_AXIS, False),
                                              (RIGHT_OF_AXIS, False)])
def test_the_certified_polynomial_verdict_is_the_50_digit_one(coeffs, discrete):
    roots = _roots(coeffs)
    truth = all(abs(z) < 1 for z in roots) if discrete else all(mpmath.re(z) < 0 for z in roots)
    test = polynomials.schur_cohn if discrete else polynomials.lienard_chipart
    fast, _ = test(coeffs, 0.0)
    assert fast is None  # the double path does not decide these
    certified = (certify.schur if discrete else certify.hurwitz)(coeffs, 0.0)
    assert certified.stable is truth


def test_a_polynomial_decider_escalates_where_double_is_undecided():
    method = api.describe("two_dof_sampled").stability["schur"]
    decision = decide.decide(method, [np.array(NEAR_CIRCLE)], {}, 0.0)
    truth = all(abs(z) < 1 for z in _roots(NEAR_CIRCLE))
    assert decision.stable is truth and "certified" in decision.details


def test_within_the_declared_accuracy_stays_undecided():
    # the root 3e-13 inside is within rtol = 1e-10 of the circle: on the boundary
    result = certify.schur(NEAR_CIRCLE, 1e-10)
    assert result.stable is None and "declared accuracy" in result.reason


def test_a_root_exactly_on_the_boundary_is_undecided():
    # z^2 - 1: roots +-1 exactly; the exact margin 1 - k^2 is 0
    assert certify.schur([1.0, 0.0, -1.0]).stable is None
    assert certify.hurwitz([1.0, 0.0, 1.0]).stable is None


@pytest.mark.parametrize("discrete", [True, False])
def test_clustered_eigenvalues_are_enclosed_apart(discrete):
    """A nearly defective cluster 1e-9 from the boundary: the first-order bounds
    (condition numbers about 1e7) leave it undecided, the enclosures decide; the
    reference is the 50-digit spectrum of the same double matrix."""
    shift = 1.0 if discrete else 0.0
    base = np.array([[shift - 1e-9, 1.0, 0.0], [0.0, shift - 1e-9, 1.0], [0.0, 0.0, shift - 0.5]])
    base[1, 0] = 1e-14
    roots, bounds = decide.eigenvalue_bounds(base, 0.0)
    assert decide._eigen_decision(roots, bounds, discrete).stable is None
    eig = mpmath.eig(mpmath.matrix(base.tolist()))[0]
    truth = all(abs(z) < 1 for z in eig) if discrete else all(mpmath.re(z) < 0 for z in eig)
    assert certify.spectrum(base, 0.0, discrete).stable is truth
    assert decide._matrix_decision(base, 0.0, discrete).stable is truth


def test_two_dof_sampled_default_decides_the_papers_question():
    """The reporter's call: the default method answers where ``map`` stayed undecided."""
    assert next(iter(api.describe("two_dof_sampled").stability)) == "schur"
    found = api.stable_intervals("two_dof_sampled", "P", -2, 20, tau=0.001)
    assert len(found) == 1
    lo, hi = found[0]
    # the edges: a multiplier at 1 where P crosses 0 and where P crosses 1 (spectral radius by mpmath at 50 digits)
    for p, stable in ((-0.009, False), (0.5, True), (2.44, False), (lo - 1e-3, False), (hi + 1e-3, False)):
        out = api.evaluate("two_dof_sampled", "map_matrix", P=p, tau=0.001)
        matrix = mpmath.matrix([[out[f"A[{i},{j}]"] for j in range(6)] for i in range(6)])
        radius = max(abs(z) for z in mpmath.eig(matrix)[0])
        assert (radius < 1) is stable
        assert api.stability("two_dof_sampled", P=p, tau=0.001).stable is stable

