"""The codegen rewrite of sums that cancel at small arguments (derive/codegen/tails.py): exact
(the tails' definitions give back the sum), only where the Taylor polynomials cancel,
deterministic, and accurate to a few ulps against mpmath where the closed form loses digits;
each tail's series and direct sides within 4 ulps at its switch (benchmarks/tails.py measures
the same at more points)."""
from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from derive.codegen import tails

x = sp.Symbol("x", positive=True)
z = sp.Symbol("z", positive=True)
w = sp.sqrt(1 - z**2)
u = sp.Symbol("u", real=True)

CANCELLING = [
    sp.exp(x) - 1 - x,
    sp.exp(x) - 1,
    1 - sp.cos(x),
    sp.sinh(x) - x,
    sp.cosh(x) - 1,
    x - sp.sin(x),
    # the underdamped hold's first entry of B: e^{-zx} (w e^{zx} - z sin wx - w cos wx) / (w x^2)
    (w * sp.exp(z * x) - z * sp.sin(w * x) - w * sp.cos(w * x)) * sp.exp(-z * x) / (w * x**2),
    # and its second entry's bracket, whose polynomials cancel at order 0 only
    -z**2 * sp.sin(w * x) + z * w * sp.exp(z * x) - z * w * sp.cos(w * x) + sp.sin(w * x) / 2,
    # a coefficient that the order-1 polynomial cancels with everything else
    sp.expand(sp.Symbol("p") * (sp.exp(x) - 1 - x)),
    # the overdamped one
    (sp.sqrt(z**2 - 1) * sp.exp(z * x) - z * sp.sinh(sp.sqrt(z**2 - 1) * x)
     - sp.sqrt(z**2 - 1) * sp.cosh(sp.sqrt(z**2 - 1) * x)) / x**2,
]
"""Sums whose terms cancel at small x."""
KEPT = [sp.exp(x) + 1, sp.sin(x) * sp.cos(z) + x, sp.exp(x) - 2, sp.cos(x) + z, sp.exp(x) - 1 - x / 2]
"""Sums without a cancelling Taylor polynomial (the last cancels only partly: e^x − 1 against a
lower-order term, which the rewrite does not see), left as they are."""


@pytest.mark.parametrize("expr", CANCELLING, ids=str)
def test_the_rewrite_is_exact_and_uses_tails(expr):
    rewritten = tails.rewrite(expr)
    assert rewritten.atoms(tails.Tail)
    assert sp.expand(tails.exact(rewritten) - expr) == 0


@pytest.mark.parametrize("expr", KEPT, ids=str)
def test_sums_that_do_not_cancel_are_kept(expr):
    assert tails.rewrite(expr) == expr


def test_the_rewrite_is_deterministic():
    tails.rewrite.cache_clear()
    first = [sp.srepr(tails.accurate(e)) for e in CANCELLING]
    tails.rewrite.cache_clear()
    assert [sp.srepr(tails.accurate(e)) for e in CANCELLING] == first


def _ulps(expr, symbols, points) -> float:
    """The largest error of the lowered expression in double against the original at 120 digits, in ulps."""
    double = sp.lambdify(symbols, tails.accurate(expr), "math")
    exact = sp.lambdify(symbols, expr, "mpmath")
    worst = 0.0
    with mp.workdps(120):
        for point in points:
            reference = exact(*(mp.mpf(v) for v in point))
            worst = max(worst, float(abs((double(*point) - reference) / reference)) / 2.0 ** -53)
    return worst


@pytest.mark.parametrize("expr", CANCELLING[:6], ids=str)  # one symbol each
def test_the_lowered_sum_is_accurate_at_small_arguments(expr):
    points = [(v,) for v in np.geomspace(1e-7, 5.0, 40)]
    assert _ulps(expr, (x,), points) <= 4


def test_the_hold_entry_is_accurate_where_its_closed_form_lost_digits():
    """The closed form loses about 2 / x^2 ulps (x = 2 pi alpha: 1.9e-13 relative at alpha = 2e-3)."""
    expr = CANCELLING[6]
    points = [(xv, zv) for xv in np.geomspace(2 * math.pi * 1e-3, 2 * math.pi * 0.05, 6) for zv in (1e-3, 0.03, 0.5)]
    assert _ulps(expr, (x, z), points) <= 8
    plain = sp.lambdify((x, z), expr, "math")
    with mp.workdps(120):
        xv, zv = 2 * math.pi * 2e-3, 0.01
        reference = sp.lambdify((x, z), expr, "mpmath")(mp.mpf(xv), mp.mpf(zv))
        assert abs(plain(xv, zv) / reference - 1) > 1e-14  # what the rewrite removes


@pytest.mark.parametrize("f", list(tails.TAILS), ids=lambda f: f.__name__)
@pytest.mark.parametrize("order", range(tails.MAX_ORDER + 1))
def test_both_sides_of_every_tail_are_within_4_ulps_at_its_switch(f, order):
    s = tails.SWITCH[order]
    tail = tails.TAILS[f](order, u)
    below = [sign * v for v in np.geomspace(1e-3 * s, s, 12)[:-1] for sign in (1, -1)]
    above = [sign * v for v in np.linspace(s, 8 * s, 12) for sign in (1, -1)]
    for lowered, points in ((tails.series(f, order, u), below), (tail.direct(), above)):
        double = sp.lambdify(u, lowered, "math")
        exact = sp.lambdify(u, tail.definition(), "mpmath")
        with mp.workdps(120):
            errors = [float(abs(double(v) / exact(mp.mpf(v)) - 1)) / 2.0 ** -53 for v in points]
        assert max(errors) <= 4, (f, order)


a = sp.Symbol("a", positive=True)
k = sp.Symbol("k", positive=True)
PHASES = [2 * sp.pi * a * k * w, sp.pi * a * w * (k - 3), 2 * sp.pi * a * w]
"""Phases of 2π times a π-free number of turns (the hold's ω_d h): reduced (:func:`tails.reduce_phases`)."""


@pytest.mark.parametrize("phase", PHASES, ids=str)
def test_reduced_phases_are_exact_and_accurate_to_ulps_at_large_phases(phase):
    """sin and cos of a phase of 10^4 turns: the plain product rounds the phase by 1e-12 rad, the
    reduced form keeps sin and cos to about 1e-16 of 1 where the damping is light (act_and_wait's column A^16 B: 1e-12 of P_star)."""
    for f in (sp.sin, sp.cos):
        reduced = tails.reduce_phases(f(phase))
        assert reduced != f(phase) and reduced.has(sp.floor)
        double = sp.lambdify((a, k, z), reduced, "math")
        exact = sp.lambdify((a, k, z), f(phase), "mpmath")
        with mp.workdps(50):
            for point in [(8.211897860133828, 307.0, 0.002839395324088575), (9.87654321, 999.0, 0.01),
                          (1.2345e-3, 17.0, 1e-3)]:
                assert abs(double(*point) - exact(*(mp.mpf(v) for v in point))) < 4 * 2.0 ** -53


def test_phases_with_pi_in_their_turns_are_kept():
    assert tails.reduce_phases(sp.sin(x * w)) == sp.sin(x * w)
    assert tails.reduce_phases(sp.cos(2 * sp.pi * sp.exp(x))) == sp.cos(2 * sp.pi * sp.exp(x))


def test_the_shared_subtree_walks_are_atoms_and_xreplace():
    """:func:`tails._calls` and :func:`tails._replaced` visit a repeated subtree once; they give what
    ``atoms`` and ``xreplace`` give."""
    inner = sp.sin(x * z) * sp.cos(x) + sp.exp(-z * x) * sp.sin(x * z)
    expr = sp.Piecewise((inner**2 + sp.cos(inner), x < 1), (inner * sp.sin(x), True))
    assert tails._calls(expr, (sp.sin, sp.cos)) == expr.atoms(sp.sin, sp.cos)
    mapping = {sp.sin(x * z): u + 1, sp.cos(x): sp.Integer(2)}
    assert sp.srepr(tails._replaced(expr, mapping)) == sp.srepr(expr.xreplace(mapping))
    assert tails._replaced(expr, {}) is expr


def test_the_taylor_coefficients_are_the_derivatives_at_zero():
    """SymPy's ``taylor_term`` at 1 is the k-th derivative at 0 over k!."""
    for f in (sp.exp, sp.sin, sp.cos, sp.sinh, sp.cosh):
        derivatives = [sp.diff(f(u), u, k).subs(u, 0) / sp.factorial(k) for k in range(12)]
        assert list(tails.coefficients(f)[:12]) == derivatives
