"""Exact crossing gains cancellation-free next to resonances of D (issue 26): the crossing gain is
|D(iω)|/|N(iω)| where Im D cancels (the drill with β = 0: at ω² = (1 + μ)/μ, over a width of about
α). The helpers evaluate D, R and N on the axis by a compensated Horner scheme (Dekker's
TwoProduct by Veltkamp's splitting, no fused multiply-add), take the gain at the crossing itself
(a fraction of an ulp from the refined double, on the linear model of W and N there) and state
its condition from the structured effect of the coefficients' rounding, so that ``fstar_exact``
and ``kF_star_exact`` answer to their stated accuracy next to resonances 1e-9 wide, where they
refused (α below about 1e-5) or, before that, were off by up to 4.5e-3. Expectations: exact
rational arithmetic (fractions) for the error-free transformations, 50-digit mpmath for the
values on the axis and for the crossing gains (tests/test_crossings_resonance.py's level-set
scan, built from the state matrices of Newton's laws; tests/test_crossings_refuse.py's delay margin from
the 50-digit roots of |D|² − f²|N|²). The delay margins take the phase θ from C = D + f N with
coefficients exact to ε² (small θ: a root of D + f N next to the axis) and answer there too."""
from __future__ import annotations

import math
from fractions import Fraction

import mpmath as mp
import numpy as np
import pytest
from test_crossings_refuse import margin_reference
from test_crossings_resonance import smallest_gain

from derive import api, gain_delay
from derive.decide import Undecided

EPSILON = 2.0**-52


def test_two_product_and_two_sum_are_exact():
    rng = np.random.default_rng(26)
    for _ in range(500):
        a, b = (float(rng.uniform(-1.0, 1.0) * 10.0 ** rng.uniform(-100, 100)) for _ in range(2))
        p, e = gain_delay._two_product(a, b)
        assert Fraction(p) + Fraction(e) == Fraction(a) * Fraction(b)
        s, e = gain_delay._two_sum(a, b)
        assert Fraction(s) + Fraction(e) == Fraction(a) + Fraction(b)


def _axis_by_the_steps(c, w):
    """The compensated Horner scheme composed of the two error-free steps (what
    :func:`gain_delay._axis` writes out for speed)."""
    re = im = rel = iml = dre = dim = 0.0
    for k in range(len(c) - 1, -1, -1):
        dre, dim = re - dim * w, im + dre * w
        ph, pl = gain_delay._two_product(im, w)
        qh, ql = gain_delay._two_product(re, w)
        sh, sl = gain_delay._two_sum(c[k], -ph)
        re, rel, im, iml = sh, sl - (pl + iml * w), qh, ql + rel * w
    return re + rel, im + iml, dre, dim


@pytest.mark.parametrize("cases", [4000, pytest.param(20000, marks=pytest.mark.slow)])
def test_the_written_out_axis_and_slope_are_the_steps_bit_for_bit(cases):
    """The scan's inner loop (``_axis``, ``_slope`` on ``_slope_terms``) computes the same doubles as the
    error-free steps composed, signed zeros, infinities, NaN and the split limit included (seeded random
    cases: the default run the first 4000, the slow tier all 20000)."""
    rng = np.random.default_rng(23)
    special = (0.0, -0.0, math.inf, -math.inf, math.nan, gain_delay.SPLIT_LIMIT, -2.0 * gain_delay.SPLIT_LIMIT, 1e-310)

    def value():
        if rng.random() < 0.1:
            return special[int(rng.integers(len(special)))]
        return float(rng.choice((-1.0, 1.0)) * 10.0 ** rng.uniform(-300.0, 300.0 if rng.random() < 0.3 else 20.0))

    bits = np.array  # compared as the doubles' bit patterns: NaN and signed zeros exactly
    for _ in range(cases):
        c = [value() for _ in range(int(rng.integers(1, 9)))]
        w = abs(value()) if rng.random() < 0.9 else value()
        assert bits(gain_delay._axis(c, w)).view(np.uint64).tolist() == \
            bits(_axis_by_the_steps(c, w)).view(np.uint64).tolist()
        by_terms = 0.0
        for k in range(len(c) - 1, 0, -1):
            by_terms = by_terms * w + k * abs(c[k])
        slope = gain_delay._slope(gain_delay._slope_terms(c), w)
        assert bits([slope]).view(np.uint64).tolist() == bits([by_terms]).view(np.uint64).tolist()


def test_two_product_beyond_the_split_limit_stays_finite():
    """A factor whose splitting would overflow keeps the plain product (error term 0), finite."""
    for a, b in ((1e300, 1e-5), (-1e308, 1e-300), (3e299, 1.0)):
        p, e = gain_delay._two_product(a, b)
        assert p == a * b and math.isfinite(e)


def _drill_d(alpha, mu):
    """D of the drill with β = 0, ascending (the generated coefficient code: α, μ + 1, αμ, μ)."""
    return [alpha, mu + 1.0, alpha * mu, mu]


@pytest.mark.parametrize("alpha, mu", [(1e-9, 1.0), (3e-8, 0.02), (2e-7, 5.0)])
def test_the_axis_value_keeps_its_digits_at_a_resonance(alpha, mu):
    """D(iω) at the doubles next to the resonance, where Σ|d_k| ω^k / |D(iω)| is up to 1e9: within
    the compensated bound (:func:`gain_delay._rounding`) of the 50-digit value of the same
    polynomial at the same double ω, i.e. a few ε of |D(iω)|."""
    d = _drill_d(alpha, mu)
    resonance = math.sqrt(d[1] / d[3])
    for w in (resonance, math.nextafter(resonance, 0.0), resonance * (1.0 + alpha)):
        re, im, _, _ = gain_delay._axis(d, w)
        with mp.workdps(50):
            exact = mp.polyval([mp.mpf(c) for c in d[::-1]], mp.mpc(0, w))
            error = float(abs(mp.mpc(re, im) - exact))
            size = float(abs(exact))
        assert gain_delay._magnitude(d, w) / size > 1e2
        assert error <= EPSILON * gain_delay._rounding(d, w, size) and error <= 8 * EPSILON * size


def _answered(backend, point):
    try:
        return api.evaluate("drill", "fstar_exact", backend=backend, **point)["fstar_exact"]
    except Undecided:
        return None


def _right(point, backends) -> int:
    """Every answer within the stated accuracy of the 50-digit crossing gain; returns how many answered."""
    answered = 0
    for backend in backends:
        value = _answered(backend, point)
        if value is None:
            continue
        truth = smallest_gain(**point, level=1.01 * value)
        assert truth is not None, (backend, point, value)
        assert abs(value - float(truth)) <= gain_delay.ACCURACY * float(truth), (backend, point, value, truth)
        answered += 1
    return answered


@pytest.mark.parametrize("point", [dict(alpha=1e-9, beta=0.0, mu=1.0, tau=0.5),
                                   dict(alpha=4.9e-10, beta=0.0, mu=0.022, tau=0.98)])
def test_gains_next_to_resonances_1e9_narrow_are_answered_and_right(point):
    """On main these refused (the condition ε Σ|d_k| ω^k / |D| of the plain evaluation, α ≤ 1.3e-5);
    before, they were answered up to 4.5e-3 off."""
    assert _right(point, ("python",)) == 1


def _points(count: int, seed: int):
    """Log-uniform α in [1e-9, 1e3], β zero (two in three) or in [1e-3, 1e2], μ in [1e-2, 1e2], τ in [1e-2, 10]."""
    rng = np.random.default_rng(seed)
    return [dict(alpha=float(10 ** rng.uniform(-9, 3)),
                 beta=0.0 if rng.random() < 2 / 3 else float(10 ** rng.uniform(-3, 2)),
                 mu=float(10 ** rng.uniform(-2, 2)), tau=float(10 ** rng.uniform(-2, 1))) for _ in range(count)]


@pytest.mark.slow
def test_gains_over_the_domain_are_right_and_answered():
    """Python and C double at seeded points: every answer right to 1e-9, at least 95 % answered."""
    points = _points(12, 2026122126)
    answered = sum(_right(point, ("python", "c")) for point in points)
    assert answered >= 0.95 * 2 * len(points)


ROBOT = dict(m1=2.0, k=8e3, T=0.01, b=0.0, JG=1.14e-6, r=0.057, j=350.0, Mp=0.0147, Mn=0.0049, phi_n=628.0,
             Un=27.0, M2=0.5)


@pytest.mark.slow
@pytest.mark.filterwarnings("ignore::derive.plausible.PlausibilityWarning")
@pytest.mark.parametrize("backend", ["python", "c"])
@pytest.mark.parametrize("changes", [{}, dict(phi_n=6.28e5, k=5e6, T=4e-4),
                                     dict(phi_n=6.28e5, k=5e6, T=4e-4, Mn=0.99 * ROBOT["Mp"])])
def test_kF_star_exact_of_a_robot_with_a_sharp_resonance_is_right(backend, changes):
    """kF_star_exact with b = 0: α = 0.98, 3.9e-5 (a fast motor, a stiff sensor) and 5.9e-7 (Mp − Mn a hundredth
    of Mp; much closer, d2 ∝ Mp − Mn cancels in the inputs themselves, an ill-conditioning of the data the
    crossing's condition does not see). The reference: the 50-digit crossing gain at the robot's
    dimensionless groups (the generated ``dimensionless``, accurate to 1e-14, at kF = 1), over the f of kF = 1."""
    robot = dict(ROBOT, **changes)
    groups = api.evaluate("drill", "dimensionless", backend="python", kF=1.0, **robot)
    value = api.evaluate("drill", "kF_star_exact", backend=backend, **robot)["kF_star_exact"]
    point = {name: groups[name] for name in ("alpha", "beta", "mu", "tau")}
    truth = smallest_gain(**point, level=1.01 * value * groups["f"]) / groups["f"]
    assert abs(value - float(truth)) <= gain_delay.ACCURACY * float(truth), (value, truth, point)


def _margin(backend, point):
    try:
        return api.evaluate("drill", "tau_margin_exact", backend=backend, **point)["tau_margin"]
    except Undecided:
        return None


def test_the_delay_margin_at_a_sharp_resonance_is_answered_and_right():
    """b = 0, α = 3e-8, μ = 8e-4, f = 9e-6 (the reporter's robot: +inf once, refused on main): 2.66e-6."""
    point = dict(alpha=3e-8, beta=0.0, mu=8e-4, f=9e-6)
    value, truth = _margin("python", point), margin_reference(**point)
    assert value is not None and abs(value - float(truth)) <= gain_delay.ACCURACY * float(truth), (value, truth)


def _margin_points(count: int, seed: int):
    """Log-uniform α in [1e-9, 1], β zero (seven in ten) or in [1e-3, 10], μ in [1e-3, 1e2], f in [1e-3, 1e3]."""
    rng = np.random.default_rng(seed)
    return [dict(alpha=float(10 ** rng.uniform(-9, 0)),
                 beta=0.0 if rng.random() < 0.7 else float(10 ** rng.uniform(-3, 1)),
                 mu=float(10 ** rng.uniform(-3, 2)), f=float(10 ** rng.uniform(-3, 3))) for _ in range(count)]


@pytest.mark.slow
def test_delay_margins_next_to_resonances_are_right_and_answered():
    """Python and C double: every answer right to 1e-9, at least 95 % of the points stable at zero delay answered
    (on main a quarter refused: the phase θ of a small margin and the resonances)."""
    answered = total = 0
    for point in _margin_points(30, 2026122127):
        truth = margin_reference(**point)
        if truth is None:
            continue
        for backend in ("python", "c"):
            total += 1
            value = _margin(backend, point)
            if value is None:
                continue
            answered += 1
            if truth == mp.inf:
                assert value == math.inf, (backend, point, value)
            else:
                assert abs(value - float(truth)) <= gain_delay.ACCURACY * float(truth), (backend, point, value, truth)
    assert total and answered >= 0.95 * total
